"""Training curve of a run: loss (smoothed) and the probe's numbers per checkpoint, as a PNG and a compact JSON.

Reads a run's history.json (`unimorph-grasp train` writes it next to last.pt, also in a bundle's run on another
machine: docs/scale.md); keeps every probe row and the loss every --every steps, so the record is small. A tool
for a training run's figures (docs/figures/training_*.png), not a regression benchmark.

  source scripts/env.sh && python benchmarks/plot_training.py runs/NAME/history.json \
      --png docs/figures/training_NAME.png [--out runs/NAME/curve.json]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

PROBE = (('t5_pos_mm', 'x0-hat error at t = 5 (mm)'), ('t40_pos_mm', 'x0-hat error at t = 40 (mm)'),
         ('sample_holding', 'pure samples holding (share)'), ('sample_penetrating', 'pure samples penetrating (share)'))
SETS = (('', 'held-out', '-'), ('turned_', 'held-out, turned root frames', '--'), ('train_', 'training objects', ':'))


def compact(history: list[dict], every: int) -> dict:
    """Loss every `every` steps (means over the window) and all probe rows."""
    steps = np.array([r['step'] for r in history])
    out = {'loss': [], 'probe': [r for r in history if any(k.startswith('probe/') for k in r)]}
    for start in range(0, len(history), every):
        window = history[start:start + every]
        out['loss'].append({'step': int(steps[start + len(window) - 1]),
                            **{k: float(np.mean([r[k] for r in window if k in r])) for k in ('total', 'recon')}})
    return out


def plot(record: dict, png: Path, title: str) -> None:
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 1 + len(PROBE), figsize=(4 * (1 + len(PROBE)), 3.4))
    loss = record['loss']
    axes[0].plot([r['step'] for r in loss], [r['total'] for r in loss], label='total')
    axes[0].plot([r['step'] for r in loss], [r['recon'] for r in loss], label='denoising')
    axes[0].set_title('training loss')
    axes[0].legend(fontsize=8)
    for ax, (key, label) in zip(axes[1:], PROBE):
        for prefix, name, style in SETS:
            rows = [r for r in record['probe'] if f'probe/{prefix}{key}' in r]
            if rows:
                ax.plot([r['step'] for r in rows], [r[f'probe/{prefix}{key}'] for r in rows], style, marker='o',
                        markersize=3, label=name)
        base = record.get('baseline', {})
        for prefix, _, style in SETS:
            if f'probe/{prefix}{key}' in base:
                ax.axhline(base[f'probe/{prefix}{key}'], linestyle=style, color='grey', linewidth=0.8)
        ax.set_title(label, fontsize=9)
        ax.set_xlabel('step')
    axes[1].legend(fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('history', help="a run's history.json")
    ap.add_argument('--out', default=None, help='also the compact JSON record (loss every --every steps, probes)')
    ap.add_argument('--png', required=True)
    ap.add_argument('--every', type=int, default=25, help='loss averaged over this many steps')
    ap.add_argument('--baseline', default=None, help='`unimorph-grasp probe --json` of the starting weights '
                    '(grey lines)')
    ap.add_argument('--baseline-turned', default=None, help='the same with --turned DEG')
    ap.add_argument('--title', default='')
    args = ap.parse_args()
    record = compact(json.loads(Path(args.history).read_text()), args.every)
    record['baseline'] = {}
    for path, prefix in ((args.baseline, ''), (args.baseline_turned, 'turned_')):
        if path:
            record['baseline'] |= {f'probe/{prefix}{k}': v for k, v in json.loads(Path(path).read_text()).items()}
    if args.out:
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(json.dumps(record) + '\n')
    Path(args.png).parent.mkdir(parents=True, exist_ok=True)
    plot(record, Path(args.png), args.title or Path(args.history).parent.name)
    print(f'wrote {args.png}' + (f' and {args.out}' if args.out else ''))
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
