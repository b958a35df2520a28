#!/usr/bin/env python3
"""Timeline of one anytime search: when each part is proposed and verified (issue 12, where the pipeline waits).

Runs `anytime.search` as the node does (optimization planner 75 steps, parts of 16 with prefetch, 2 verifier
workers, robust profile) on 2048-point clouds of test objects, and prints per part: proposal start / end (s from
the request's start) with the helper thread's CPU, and per verification call: start / end with the workers' run
seconds and passes. A gap between a verification's end and the next part's end is the workers waiting.

  source scripts/env.sh && python benchmarks/timeline_search.py --hand allegro_like --requests 2 3
"""

from __future__ import annotations

import argparse
import time

from startup import EMBEDDED_HANDS, request_cloud

from unimorph_grasp_ros.grasp_service import anytime
from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.physics import Verifier, VerifierConfig, make_object
from unimorph_grasp_ros.planning import make_planner, optimization
from unimorph_grasp_ros.synthesis.catalog import objects_in_split


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--hand', default='allegro_like', choices=list(EMBEDDED_HANDS))
    ap.add_argument('--requests', type=int, nargs='+', default=[2, 3], help='test objects, as bench_node_latency')
    args = ap.parse_args()
    t0, events = [0.0], []

    def now() -> float:
        return time.monotonic() - t0[0]

    propose = anytime.Proposals._propose

    def timed_propose(self, k, j, n, s):
        start, cpu = now(), time.thread_time()
        part = propose(self, k, j, n, s)
        events.append((start, f'part {k}.{j} proposed {start:5.2f} -> {now():5.2f} s '
                              f'(helper CPU {time.thread_time() - cpu:.2f} s, {len(part.candidates)} candidates)'))
        return part

    anytime.Proposals._propose = timed_propose
    hand = load_hand(embedded_hands_dir() / f'{args.hand}.urdf')
    planner = make_planner('optimization', steps=75)
    verifier = Verifier(hand, None, VerifierConfig.robust(), workers=2)
    verifier.start()
    verify = verifier.verify

    def timed_verify(candidates, **kw):
        start = now()
        res = verify(candidates, **kw)
        events.append((start, f'  verified {start:5.2f} -> {now():5.2f} s ({len(candidates)} candidates, workers '
                              f'{sum(x.seconds for r in res for x in r.runs):.2f} s, {sum(r.success for r in res)} '
                              'passed)'))
        return res

    verifier.verify = timed_verify
    objects = [o.object_id for o in objects_in_split('test')]
    try:
        for i in args.requests:
            cloud = request_cloud(objects[i], i)
            verifier.set_object(make_object(cloud))
            optimization.CLOUDS.clear()  # a new cloud, as in the node's requests
            events.clear()
            t0[0] = time.monotonic()
            res = anytime.search(planner, hand, cloud, 5, 64, 1 + i, verifier=anytime.ready(verifier),
                                 part_size=16, prefetch=True)
            print(f'{args.hand} {objects[i]}: {now():.2f} s, {len(res.grasps)} grasps from {res.num_candidates} '
                  'candidates')
            for _, line in sorted(events):
                print('   ', line)
    finally:
        anytime.Proposals._propose = propose
        verifier.close()


if __name__ == '__main__':
    main()
