"""Settings of a specialization run and how its time is shared out between the stages."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path

#: shares of the run's minutes: synthesis, fine-tuning, evaluation (checking the hand and the report take
#: seconds). Fine-tuning gets the most: the data engine's first minutes already give hundreds of grasps.
TIME_SHARES = {'synthesize': 0.40, 'finetune': 0.45, 'evaluate': 0.15}


def repo_base_data() -> Path | None:
    """The dataset the shipped weights were trained on, where a source checkout has it (a replay share of it would
    keep the fine-tuned weights near what they knew); None elsewhere."""
    path = Path(__file__).resolve().parents[2] / 'data' / 'grasps_v1'
    return path if (path / 'manifest.json').is_file() else None


@dataclass
class SynthesisSettings:
    """The data engine's settings (docs/synthesis.md), the objects capped by `max_objects` and by time."""

    max_objects: int = 0  # training-split objects to synthesize at most (0: as many as the time allows)
    grasps_per_object: int = 16
    candidates: int = 48
    steps: int = 150
    shard_size: int = 4  # objects per shard: the unit of resume, and how far a time box may overrun
    profile: str = 'paper'


@dataclass
class FinetuneSettings:
    """Fine-tuning of the base weights (docs/model.md "Continuing the training"), steps capped by `max_steps` and
    by time."""

    max_steps: int = 0  # 0: as many as the time allows
    lr: float = 1e-4
    warmup: int = 50
    objects_per_batch: int = 8
    grasps_per_object: int = 16
    #: share of the training objects drawn from the base dataset (0: the hand's data alone). 0: on the real Allegro
    #: a 0.25 replay was level or worse (robust passes of 192 held-out proposals, 15 min: pure 23 vs 26, node 93 vs
    #: 96; 100 steps: 23 vs 29, 73 vs 82 of 160; docs/decisions.md)
    replay: float = 0.0
    replay_hands: int = 8  # base-dataset hands the replay draws from
    cloud_points: int = 2048


@dataclass
class EvalSettings:
    """Held-out evaluation: test-split objects (never synthesized), the same seeded clouds for both weights."""

    objects: int = 12  # at most; fewer when the time share runs out (at least one)
    samples: int = 16  # proposals per object, setting and weights
    settings: tuple[str, ...] = ('pure', 'node')


@dataclass
class SpecializeConfig:
    minutes: float = 30.0
    seed: int = 0
    workers: int = 2
    #: torch threads for fine-tuning (0: one per core). 1: on a 2-core machine that also runs other work, 2 threads
    #: spin-wait (0.4-21 s per step, 88 steps in 400 s), 1 thread steps steadily (0.6-1.0 s, 100 steps in 76 s)
    threads: int = 1
    base: str | None = None  # base weights (None: the shipped checkpoint)
    base_data: str | None = None  # replay dataset (None: the repository's data/grasps_v1 when present)
    synthesis: SynthesisSettings = field(default_factory=SynthesisSettings)
    finetune: FinetuneSettings = field(default_factory=FinetuneSettings)
    evaluation: EvalSettings = field(default_factory=EvalSettings)

    def seconds(self, stage: str) -> float:
        """The time box of a stage (s)."""
        return 60.0 * self.minutes * TIME_SHARES[stage]

    def to_dict(self) -> dict:
        d = asdict(self)
        d['evaluation']['settings'] = list(d['evaluation']['settings'])
        return d

    @classmethod
    def from_dict(cls, d: dict) -> SpecializeConfig:
        d = dict(d)
        ev = dict(d.pop('evaluation'))
        ev['settings'] = tuple(ev['settings'])
        syn, fin = SynthesisSettings(**d.pop('synthesis')), FinetuneSettings(**d.pop('finetune'))
        return cls(**d, synthesis=syn, finetune=fin, evaluation=EvalSettings(**ev))
