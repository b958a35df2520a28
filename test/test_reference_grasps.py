"""The request path's grasps and verdicts for fixed seeds, compared with a recorded set (test/data/): a refactor of
the pipeline, the planners or the verifier that changes what a request returns fails here. One verifier process,
so the order of checks (and so which candidates are checked before enough passed) is fixed.

Re-record only for an intended change of results: `python test/test_reference_grasps.py record`. Floats of this
kind depend on torch's version and the CPU kernels it dispatches to: where those differ from the recording the test
skips and names that command.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

from unimorph_grasp_ros.clouds.preprocess import CloudConfig
from unimorph_grasp_ros.grasp_service import GraspRequest, GraspService, HandOptions, Settings
from unimorph_grasp_ros.morphology import embedded_hands_dir
from unimorph_grasp_ros.planning import make_planner

pytestmark = [pytest.mark.integration, pytest.mark.timeout(600)]
REFERENCE = Path(__file__).parent / 'data' / 'reference_grasps.json'
HANDS = ('barrett_like', 'allegro_like', 'shadow_like')
PLANNERS = ('optimization', 'diffusion')


def reference_cloud() -> np.ndarray:
    """2048 points of a catalogue object, 8 cm, somewhere in the cloud's frame (the node latency requests' cloud)."""
    from unimorph_grasp_ros.synthesis.catalog import sample_cloud, scaled_mesh

    return sample_cloud(scaled_mesh('ru_045', 0.08), 2048, seed=0)[0].astype(np.float64) + [0.4, -0.1, 0.6]


def run_requests() -> list[dict]:
    svc = GraspService(make_planner)
    cloud, out = reference_cloud(), []
    try:
        for hand in HANDS:
            assert svc.set_description((embedded_hands_dir() / f'{hand}.urdf').read_text(), HandOptions()).loaded
            for planner in PLANNERS:
                job = svc.begin()
                with job:
                    o = svc.plan(job, GraspRequest(cloud=cloud, num_grasps=2, num_samples=32, seed=5,
                                                   planner=planner),
                                 Settings(verifier_workers=1, cloud=CloudConfig(voxel_size=0.0)))  # as recorded
                out.append({'hand': hand, 'planner': planner, 'status': o.status.name,
                            'num_candidates': o.num_candidates, 'num_checked': o.num_checked,
                            'grasps': [_record(e.grasp) for e in o.grasps]})
    finally:
        svc.close()
    return out


def _record(g) -> dict:
    return {'position': g.position.tolist(), 'quaternion': g.quaternion.tolist(), 'joints': g.joints.tolist(),
            'score': g.score, 'displacement': g.displacement}


def environment() -> dict:
    import torch

    return {'torch': torch.__version__, 'cpu': torch.backends.cpu.get_cpu_capability()}


def test_requests_return_the_recorded_grasps_and_verdicts():
    data = json.loads(REFERENCE.read_text())
    if data['environment'] != environment():
        pytest.skip(f'recorded with {data["environment"]}, this is {environment()}: python '
                    'test/test_reference_grasps.py record records one here')
    recorded, now = data['requests'], run_requests()
    assert [(r['hand'], r['planner']) for r in now] == [(r['hand'], r['planner']) for r in recorded]
    for got, want in zip(now, recorded):
        case = f'{got["hand"]} / {got["planner"]}'
        assert (got['status'], got['num_candidates'], got['num_checked']) == (
            want['status'], want['num_candidates'], want['num_checked']), case
        assert len(got['grasps']) == len(want['grasps']), case
        for g, w in zip(got['grasps'], want['grasps']):
            for key in ('position', 'quaternion', 'joints', 'score', 'displacement'):
                np.testing.assert_allclose(g[key], w[key], rtol=0, atol=1e-6, err_msg=f'{case}: {key}')


if __name__ == '__main__' and sys.argv[1:] == ['record']:
    REFERENCE.parent.mkdir(exist_ok=True)
    REFERENCE.write_text(json.dumps({'environment': environment(), 'requests': run_requests()}) + '\n')
    print(f'wrote {REFERENCE}')
