"""Fuzz benchmark: the test suite's hostile-input properties (unimorph_harness/hostile.py) for thousands of
hypothesis cases, at the library boundary and over the wire, with every case's outcome and time recorded.

Boundaries (--boundary, several allowed):
  library   clouds (decode + preprocess + collision shape), URDFs (hand loading), requests (grasp service with
            stand-in planner and verifier): no exception but the node's own errors, < 5 s per case
  wire      the installed node over loopback DDS, cases sent by a client process: clouds, requests (long ones as
            goals, cancelled after 1 s), URDFs on robot_description; answers within deadline + 2 s, node alive after
  hands     mutated URDFs that load, then planned and verified (real optimization planner and pybullet, 8 s
            requests): SUCCESS / TIMEOUT / FAILED with a reason, never 'planning failed'
--cases is split over each boundary's inputs by MIX. Failures do not stop the run: each is recorded with its
spec (a hypothesis example prints nothing; rerun one with `hostile.check_*`). Chunked: --seed picks the
hypothesis seed, so several smaller runs with different seeds add up (results merge into --out by boundary and
seed, each with the command, date and machine of its own run).

  source scripts/env.sh
  nice -n 10 python benchmarks/fuzz.py --boundary library --cases 8000 --seed 1
  nice -n 10 python benchmarks/fuzz.py --boundary wire --cases 2400 --seed 1
  nice -n 10 python benchmarks/fuzz.py --boundary hands --cases 500 --seed 1
  python benchmarks/fuzz.py --boundary library --cases 40 --out /tmp/fuzz.json     # smoke
Results: benchmarks/results/fuzz.json.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import traceback
from collections import Counter
from pathlib import Path

import numpy as np
from hypothesis import HealthCheck, Phase, given, seed, settings

from unimorph_harness import hostile
from unimorph_harness.bench import REPO, Run, read_result, result_path, write_result

MIX = {'library': {'cloud': 0.5, 'urdf': 0.25, 'request': 0.25},
       'wire': {'cloud': 0.55, 'request': 0.3, 'urdf': 0.15}, 'hands': {'urdf': 1.0}}


class Tally:
    """Outcomes, per-case times and failures of one (boundary, input) run."""

    def __init__(self, name: str):
        self.name, self.outcomes, self.times, self.over, self.failures = name, Counter(), [], [], []

    def run(self, fn, spec) -> None:
        t0 = time.monotonic()
        try:
            out = fn(spec)
            label, over = out if isinstance(out, tuple) else (out, None)
        except Exception as exc:  # noqa: BLE001  an AssertionError is a property violation; anything else a crash
            label, over = ('violation' if isinstance(exc, AssertionError) else 'crash'), None
            self.failures.append({'spec': spec if not isinstance(spec, dict) else _short(spec),
                                  'error': f'{type(exc).__name__}: {str(exc)[:500]}',
                                  'where': traceback.format_exc(limit=-3)[-1500:]})
        self.times.append(time.monotonic() - t0)
        if over is not None:
            self.over.append(over)
        self.outcomes[str(label)] += 1
        n = len(self.times)
        if n % 250 == 0:
            print(f'fuzz {self.name}: {n} cases, {len(self.failures)} failures, '
                  f'{np.mean(self.times) * 1000:.0f} ms/case', flush=True)

    def summary(self) -> dict:
        t = np.asarray(self.times) if self.times else np.zeros(1)
        out = {'cases': len(self.times), 'failures': len(self.failures), 'outcomes': dict(self.outcomes),
               'seconds_per_case': {'mean': float(t.mean()), 'p50': float(np.percentile(t, 50)),
                                    'p99': float(np.percentile(t, 99)), 'max': float(t.max())},
               'total_seconds': float(t.sum()), 'failure_examples': self.failures[:20],
               'times': [round(float(x), 4) for x in self.times]}
        if self.over:
            o = np.asarray(self.over)
            out['seconds_over_deadline'] = {'p50': float(np.percentile(o, 50)), 'p99': float(np.percentile(o, 99)),
                                            'max': float(o.max())}
            out['over'] = [round(float(x), 4) for x in self.over]
        return out


def _short(spec: dict) -> dict:
    return {k: (v[:200] if isinstance(v, str) else v) for k, v in spec.items()}


def run_cases(strategy, fn, n: int, seed_value: int, tally: Tally) -> None:
    if n <= 0:
        return
    test = settings(max_examples=n, database=None, deadline=None, phases=[Phase.generate],
                    suppress_health_check=list(HealthCheck))(given(strategy)(lambda spec: tally.run(fn, spec)))
    seed(seed_value)(test)()


def library(n: dict[str, int], seed_value: int, work: Path) -> dict:
    assets = hostile.mesh_assets(work / 'meshes')
    service = hostile.instant_service()
    out = {}
    for name, strategy, fn in (('cloud', hostile.cloud_specs(), hostile.check_cloud),
                               ('urdf', hostile.urdf_specs(), lambda s: hostile.check_urdf(s, assets)),
                               ('request', hostile.request_specs(), lambda s: hostile.check_request(service, s))):
        tally = Tally(f'library/{name}')
        run_cases(strategy, fn, n.get(name, 0), seed_value, tally)
        out[name] = tally.summary()
    service.close()
    return out


def wire(n: dict[str, int], seed_value: int, work: Path) -> dict:
    from unimorph_grasp_ros.local_dds import isolate_dds
    from unimorph_grasp_ros.morphology import embedded_hands_dir
    from unimorph_harness.node_harness import ServerProc

    isolate_dds()
    assets = hostile.mesh_assets(work / 'meshes')
    server = ServerProc(work, hostile.WIRE_NODE)
    server.wait_ready(180)
    client = hostile.fuzz_client(work)
    out: dict = {}
    try:
        client.wait_ready()
        good = (embedded_hands_dir() / 'barrett_like.urdf').read_text()
        assert client.send('urdf', text=good, wait=120).get('state') == 0
        for name, strategy, fn in (('cloud', hostile.cloud_specs(), lambda s: hostile.check_wire_cloud(client, s)),
                                   ('request', hostile.request_specs(),
                                    lambda s: hostile.check_wire_request(client, s)),
                                   ('urdf', hostile.urdf_specs(),
                                    lambda s: hostile.check_wire_urdf(client, s, assets))):
            tally = Tally(f'wire/{name}')
            run_cases(strategy, fn, n.get(name, 0), seed_value, tally)
            out[name] = tally.summary()
            if not server.alive():
                break
        client.send('urdf', text=good, wait=60)
        final = client.send('request', request={'num_grasps': 1, 'num_samples': 8, 'timeout': 30.0, 'verify': True},
                            via='service', wait=60)
        out['after'] = {'node_alive': server.alive(), 'final_request_status': final.get('status'),
                        'node_tracebacks': server.stderr().count('Traceback')}
    finally:
        client.close()
        if server.alive():
            out.setdefault('after', {})['exit_code'] = server.stop()
    return out


def hands(n: dict[str, int], seed_value: int, work: Path) -> dict:
    """Mutated URDFs that load, planned and verified for real (8 s requests)."""
    from unimorph_grasp_ros.clouds.preprocess import CloudConfig
    from unimorph_grasp_ros.grasp_service import GraspRequest, GraspService, HandOptions, Settings, Status
    from unimorph_grasp_ros.planning import make_planner
    from unimorph_grasp_ros.synthesis.catalog import sample_cloud, scaled_mesh

    assets = hostile.mesh_assets(work / 'meshes')
    svc = GraspService(make_planner)
    cloud = sample_cloud(scaled_mesh('pb_duck', 0.08), 1024, seed=0)[0].astype(np.float64)
    tally = Tally('hands/urdf')

    def check(spec):
        st = svc.set_description(hostile.build_urdf(spec, assets), HandOptions(), warm=('paper', 2))
        if not st.loaded:
            return 'rejected', None
        job = svc.begin()
        t0 = time.monotonic()
        with job:
            res = svc.plan(job, GraspRequest(cloud=cloud, num_grasps=1, num_samples=8, timeout=8.0, verify=True,
                                             verifier_profile='paper'),
                           Settings(verifier_workers=2, cloud=CloudConfig(voxel_size=0.0)))
        over = time.monotonic() - t0 - 8.0
        assert res.status in (Status.SUCCESS, Status.TIMEOUT, Status.FAILED), res.message
        assert not res.message.startswith('planning failed'), res.message
        assert over <= hostile.SLACK, f'{over:.1f} s over the deadline'
        return res.status.name, over
    run_cases(hostile.urdf_specs(), check, n.get('urdf', 0), seed_value, tally)
    svc.close()
    return {'urdf': tally.summary()}


def figure(path: Path, results: dict) -> None:
    """Per-case time (CDF) of every boundary/input over all seeds, and the wire answers' time over the deadline."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for b, seeds in results.items():
        for name in ('cloud', 'urdf', 'request'):
            times = [t for r in seeds.values() for t in (r.get(name) or {}).get('times', [])]
            fails = sum((r.get(name) or {}).get('failures', 0) for r in seeds.values())
            if times:
                x = np.sort(np.maximum(times, 1e-5))
                ax[0].plot(x, np.arange(1, len(x) + 1) / len(x), label=f'{b}/{name}: {len(x)} cases, {fails} failed')
            over = [t for r in seeds.values() for t in (r.get(name) or {}).get('over', [])]
            if over and b == 'wire':
                x = np.sort(over)
                ax[1].plot(x, np.arange(1, len(x) + 1) / len(x), label=f'{name}: max {x[-1]:+.2f} s')
    ax[0].set_xscale('log')
    ax[0].set_xlabel('seconds per case')
    ax[0].set_ylabel('share of cases')
    ax[0].legend(fontsize=7)
    ax[1].axvline(2.0, color='tab:red', ls='--', lw=1, label='deadline + 2 s')
    ax[1].set_xlabel('answer time minus deadline (s; after a cancel for long goals)')
    ax[1].set_title('over the wire')
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--boundary', nargs='+', choices=list(MIX), default=['library'])
    ap.add_argument('--cases', type=int, default=1000, help='cases per boundary, split by MIX')
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--out', default=str(result_path('fuzz')))
    ap.add_argument('--figure', default='', help='a PNG of per-case times (default: none)')
    ap.add_argument('--figure-only', action='store_true', help='redraw --figure from --out and exit')
    args = ap.parse_args()
    out_path = Path(args.out)
    if args.figure_only:
        figure(Path(args.figure), read_result(out_path, 'fuzz')['boundaries'])
        return 0
    run = Run('fuzz')
    work = REPO / 'out' / 'fuzz'
    work.mkdir(parents=True, exist_ok=True)
    results = (read_result(out_path, 'fuzz') or {}).get('boundaries', {})
    runners = {'library': library, 'wire': wire, 'hands': hands}
    failures = 0
    for b in args.boundary:
        n = {k: int(round(v * args.cases)) for k, v in MIX[b].items()}
        t0 = time.monotonic()
        res = runners[b](n, args.seed, work)
        res['seconds'] = time.monotonic() - t0
        res['run'] = run.header()
        results.setdefault(b, {})[str(args.seed)] = res
        failures += sum(v.get('failures', 0) for v in res.values() if isinstance(v, dict))
        write_result(out_path, run.record({'boundaries': results}))
        print(json.dumps({b: {k: {kk: v[kk] for kk in ('cases', 'failures', 'outcomes', 'seconds_per_case')}
                              for k, v in res.items() if isinstance(v, dict) and 'cases' in v}}, indent=1),
              flush=True)
    if args.figure:
        figure(Path(args.figure), results)
    total = sum(v['cases'] for b in results.values() for s in b.values() for v in s.values()
                if isinstance(v, dict) and 'cases' in v)
    print(f'fuzz: {total} cases in {out_path} over all runs; {failures} failures in this one', flush=True)
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
