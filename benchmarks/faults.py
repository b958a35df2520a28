"""Fault timings: runs the node fault tests (test/test_node_faults.py: real processes over loopback DDS) --runs times
with measurement recording on, and reports what each fault cost: a corrupt or missing checkpoint, a verifier worker
killed mid-request, a URDF update mid-request, a 200 Hz cloud flood, SIGINT and SIGTERM mid-request.

  source scripts/env.sh
  nice -n 10 python benchmarks/faults.py --runs 3 --figure docs/figures/faults.png   # ~3 min per run, 2 cores
  python benchmarks/faults.py --runs 1 -k sigint --out /tmp/faults.json           # smoke: one fault
Writes benchmarks/results/faults.json and, with --figure, a figure.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from unimorph_harness.bench import REPO, Run, result_path, write_result


def summarize(records: list[dict]) -> dict:
    import numpy as np

    by: dict[str, list[dict]] = {}
    for r in records:
        by.setdefault(r['fault'], []).append(r)
    out = {}
    for name, rs in by.items():
        keys = [k for k, v in rs[0].items() if isinstance(v, (int, float)) and not isinstance(v, bool)]
        out[name] = {'runs': len(rs), **{k: {'min': float(min(r[k] for r in rs)), 'max': float(max(r[k] for r in rs)),
                                             'mean': float(np.mean([r[k] for r in rs]))} for k in keys}}
        for k in ('message', 'status', 'hand'):
            if k in rs[0]:
                out[name][k + '_seen'] = sorted({str(r[k]) for r in rs})
    return out


def figure(path: Path, records: list[dict]) -> None:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for k, r in enumerate(x for x in records if x['fault'] == 'cloud_flood'):
        t = [a for a, _ in r['rss_trace']]
        m = [b for _, b in r['rss_trace']]
        ax[0].plot([0] + t, [r['rss_before']] + m, '-o', ms=3, label=f'run {k + 1}: {r["rate"]:.0f} Hz')
    ax[0].set_xlabel('s into the flood')
    ax[0].set_ylabel('node resident memory (MB)')
    ax[0].set_title('200 Hz cloud flood (1024-point clouds)')
    ax[0].legend(fontsize=8)
    bars = [('SIGINT: exit', 'sigint', 'exit_seconds'), ('SIGINT: tree gone', 'sigint', 'tree_gone_seconds'),
            ('SIGTERM: exit', 'sigterm', 'exit_seconds'), ('SIGTERM: tree gone', 'sigterm', 'tree_gone_seconds'),
            ('worker killed: kill -> answer', 'worker_killed', 'kill_to_answer_seconds'),
            ('URDF update: request', 'urdf_update', 'request_seconds'),
            ('URDF update: old workers gone', 'urdf_update', 'old_workers_gone_seconds')]
    for i, (_label, fault, key) in enumerate(bars):
        vals = [r[key] for r in records if r['fault'] == fault and r.get(key) is not None]
        if vals:
            ax[1].barh(i, max(vals), color='tab:orange', alpha=0.4)
            ax[1].plot(vals, [i] * len(vals), 'k|', ms=12)
    ax[1].axvline(5.0, color='tab:red', ls='--', lw=1, label='5 s bound (signals)')
    ax[1].set_yticks(range(len(bars)))
    ax[1].set_yticklabels([b[0] for b in bars], fontsize=8)
    ax[1].set_xlabel('seconds (bar: worst run, ticks: each run)')
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--runs', type=int, default=3)
    ap.add_argument('-k', dest='select', default='', help="pytest's -k: only the fault tests it selects")
    ap.add_argument('--out', default=str(result_path('faults')))
    ap.add_argument('--figure', default='', help='a PNG of the timings (default: none)')
    args = ap.parse_args()
    run = Run('faults')
    records_path = Path(tempfile.mkdtemp(prefix='faults_')) / 'faults.jsonl'
    env = {**os.environ, 'UNIMORPH_FAULTS_OUT': str(records_path)}
    failed = 0
    for k in range(args.runs):
        print(f'faults: run {k + 1}/{args.runs}', flush=True)
        proc = subprocess.run([sys.executable, '-m', 'pytest', '-q', '-p', 'no:cacheprovider',
                               *(['-k', args.select] if args.select else []),
                               str(REPO / 'test' / 'test_node_faults.py')], cwd=REPO, env=env, capture_output=True,
                              text=True)
        print(proc.stdout.strip().splitlines()[-1] if proc.stdout.strip() else proc.stderr[-2000:], flush=True)
        failed += proc.returncode != 0
    records = [json.loads(line) for line in records_path.read_text().splitlines()] if records_path.is_file() else []
    summary = {'runs': args.runs, 'failed_runs': failed, 'selected': args.select or 'all',
               'faults': summarize(records), 'records': records}
    write_result(args.out, run.record(summary))
    if args.figure and records:
        figure(Path(args.figure), records)
    print(json.dumps(summary['faults'], indent=1)[:4000], flush=True)
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
