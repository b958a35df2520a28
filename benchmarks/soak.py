"""Soak: the installed node serving many requests over loopback DDS, with a camera streaming clouds and the hand
re-published now and then; memory, threads and file descriptors of the node and of every verifier worker sampled
throughout; requests lost, answered twice or crashed counted; processes left behind checked after shutdown.

Processes (each its own, talking over DDS on a private domain, loopback only): the installed `server`, a
robot_description publisher (unimorph_harness/ros_tools.py), a cloud streamer at --stream-hz
(unimorph_harness/load_tools.py), and this script, which is the client (service, action, parameters) and samples
/proc.

Requests are drawn from a seeded mix of cheap kinds (optimization planner, 4 samples, 1-6 s timeouts, 1024-point
clouds, verification on for some): `fast` (service, unverified, topic cloud), `verify` (service, paper profile),
`own_cloud` (service, the cloud in the request), `action` (goal to completion), `cancel` (goal cancelled 0.5 s after
acceptance), `invalid` (empty / NaN cloud, unknown planner, negative timeout: answered at once). Streaming mode is on
for the requests between --streaming-from and --streaming-to (fractions of the run): the node then plans on its own
and service calls meet BUSY. Every --republish-every requests the same hand is published again; every
--switch-every requests the other hand (a new verifier: its worker processes are replaced).

  source scripts/env.sh
  nice -n 10 python benchmarks/soak.py --requests 1000 --figure docs/figures/soak.png  # the full soak (~11 min)
  nice -n 10 python benchmarks/soak.py --requests 200 --out /tmp/soak.json             # a shorter one
Writes the summary (benchmarks/results/soak.json), the per-request records and samples (JSON lines in the run's
folder under out/, written as the run goes: a run cut short still leaves them) and, with --figure, a figure.
Stops early, with a full report, after --max-minutes. test/test_soak.py is its smoke run (30 requests).
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import sys
import threading
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from unimorph_grasp_ros.local_dds import isolate_dds
from unimorph_harness import proc_stats
from unimorph_harness.bench import REPO, Run, result_path, write_result

KINDS = {'fast': 0.40, 'verify': 0.12, 'own_cloud': 0.10, 'action': 0.10, 'cancel': 0.06, 'invalid': 0.22}
HANDS = ('barrett_like', 'allegro_like')
OBJECT_CENTER = np.array([0.42, -0.07, 0.55])
FRAME = 'camera_depth_optical_frame'
NODE_PARAMS = {'verifier.workers': 2, 'voxel_size': 0.0, 'max_points': 1024, 'num_grasps': 1, 'num_samples': 4,
               'timeout': 3.0, 'verify': False, 'verifier.profile': 'paper'}
NO_CLOUD, BUSY, CANCELED = 2, 6, 9


@dataclass
class Record:
    i: int
    kind: str
    t: float  # s since the run started
    latency: float  # s, client side, call to answer
    status: int = -1  # -1: lost (no answer in time)
    message: str = ''
    grasps: int = 0
    request_number: str = ''  # the node's request number, from the grasp ids ('' without grasps)
    streaming: bool = False
    hand: str = ''


@dataclass
class ProcSample:
    t: float
    i: int  # requests answered when sampled
    node: dict
    children: list[dict] = field(default_factory=list)


def clouds(out_dir: Path, points: int) -> tuple[list[Path], np.ndarray]:
    """Two streamed objects (files for the streamer) and one for requests that carry their own cloud."""
    from unimorph_grasp_ros.synthesis.catalog import sample_cloud, scaled_mesh

    files = []
    for k, (name, size) in enumerate((('pb_duck', 0.08), ('pb_mug', 0.09))):
        try:
            pts = sample_cloud(scaled_mesh(name, size), points, seed=k)[0]
        except Exception:  # noqa: BLE001  an object the catalog lacks: a box of points instead
            pts = np.random.default_rng(k).uniform(-0.035, 0.035, (points, 3))
        path = out_dir / f'stream_{k}.npy'
        np.save(path, pts.astype(np.float64) + OBJECT_CENTER)
        files.append(path)
    own = sample_cloud(scaled_mesh('pb_duck', 0.07), points, seed=7)[0].astype(np.float64) + OBJECT_CENTER
    return files, own


class Client:
    """This process's ROS side: service, action, parameters, hand status; spun on a background thread."""

    def __init__(self):
        import rclpy
        from rcl_interfaces.srv import SetParameters
        from rclpy.action import ActionClient
        from rclpy.executors import MultiThreadedExecutor
        from rclpy.node import Node
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

        from unimorph_grasp_interfaces.action import PlanGrasps
        from unimorph_grasp_interfaces.msg import HandStatus
        from unimorph_grasp_interfaces.srv import GenerateGrasps

        rclpy.init()
        self.node = Node('soak_client')
        self.srv = self.node.create_client(GenerateGrasps, '/unimorph_grasp/generate_grasps')
        self.action = ActionClient(self.node, PlanGrasps, '/unimorph_grasp/plan_grasps')
        self.params = self.node.create_client(SetParameters, '/unimorph_grasp/set_parameters')
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                             reliability=ReliabilityPolicy.RELIABLE)
        self.statuses: list[tuple[int, str, str]] = []  # (state, hand name, sha1)
        self.node.create_subscription(HandStatus, '/unimorph_grasp/hand_status',
                                      lambda m: self.statuses.append((m.state, m.hand_name, m.sha1)), latched)
        self.executor = MultiThreadedExecutor(num_threads=3)
        self.executor.add_node(self.node)
        threading.Thread(target=self.executor.spin, daemon=True).start()
        self.Request, self.Goal = GenerateGrasps.Request, PlanGrasps.Goal

    @staticmethod
    def wait(future, seconds: float):
        end = time.monotonic() + seconds
        while not future.done() and time.monotonic() < end:
            time.sleep(0.002)
        return future.result() if future.done() else None

    def wait_hand(self, sha1: str, seconds: float = 120.0) -> bool:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            if any(s == sha1 for _, _, s in self.statuses[-5:]):
                return True
            time.sleep(0.05)
        return False

    def wait_cloud(self, seconds: float = 120.0) -> bool:
        """Until the node has a streamed cloud: probe requests (not counted) while it still answers NO_CLOUD, so a
        streamer that is slow to start (its imports, discovery on a loaded machine) does not turn the first
        requests of the run into NO_CLOUD answers."""
        end = time.monotonic() + seconds
        while time.monotonic() < end and self.srv.wait_for_service(timeout_sec=max(0.1, end - time.monotonic())):
            req = self.Request()
            req.planner, req.num_samples, req.num_grasps, req.verify, req.timeout = 'optimization', 4, 1, False, 1.0
            resp = self.wait(self.srv.call_async(req), 30)
            if resp is not None and int(resp.status) not in (NO_CLOUD, BUSY):
                return True
            time.sleep(0.2)
        return False

    def set_param(self, name: str, value) -> bool:
        from rcl_interfaces.srv import SetParameters
        from rclpy.parameter import Parameter
        if not self.params.wait_for_service(timeout_sec=20):
            return False
        resp = self.wait(self.params.call_async(SetParameters.Request(
            parameters=[Parameter(name, value=value).to_parameter_msg()])), 20)
        return bool(resp and resp.results[0].successful)

    def close(self) -> None:
        import rclpy
        self.executor.shutdown(timeout_sec=1.0)
        self.node.destroy_node()
        rclpy.try_shutdown()


def make_request(client: Client, kind: str, rng: np.random.Generator, own_cloud: np.ndarray, seed: int):
    """(request fields, answer deadline in s) for one request of `kind`."""
    import msg_adapters as ma

    req = client.Request()
    req.planner, req.num_samples, req.seed = 'optimization', 4, seed
    if kind in ('fast', 'own_cloud', 'action'):
        req.verify, req.num_grasps, req.timeout = False, 2, 1.0 if kind != 'action' else 2.0
    elif kind == 'verify':
        req.verify, req.num_grasps, req.timeout, req.verifier_profile = True, 1, 6.0, 'paper'
    elif kind == 'cancel':
        req.verify, req.num_grasps, req.timeout = True, 50, 30.0
    if kind == 'own_cloud':
        req.cloud = ma.xyz_to_pointcloud2(own_cloud, frame_id=FRAME)
    if kind == 'invalid':
        what = ['empty', 'nan', 'planner', 'timeout'][int(rng.integers(4))]
        req.timeout = -1.0 if what == 'timeout' else 1.0
        req.planner = 'no_such_planner' if what == 'planner' else 'optimization'
        if what == 'empty':
            req.cloud = ma.empty_cloud(frame_id=FRAME)
        elif what == 'nan':
            req.cloud = ma.xyz_to_pointcloud2(np.full((64, 3), np.nan), frame_id=FRAME)
    return req, max(req.timeout, 1.0) + 30.0


def call(client: Client, kind: str, req, limit: float, rec: Record) -> None:
    """One request to its answer (or `limit`); fills `rec`."""
    t0 = time.monotonic()
    if kind in ('action', 'cancel'):
        goal = client.Goal()
        for name in client.Goal.get_fields_and_field_types():
            setattr(goal, name, getattr(req, name))
        if not client.action.wait_for_server(timeout_sec=30):
            rec.message = 'action server not available'
            return
        handle = client.wait(client.action.send_goal_async(goal), 30)
        if handle is None:
            rec.message = 'no goal response'
            return
        if not handle.accepted:
            rec.status, rec.message, rec.latency = BUSY, 'goal rejected', time.monotonic() - t0
            return
        result = handle.get_result_async()
        if kind == 'cancel':
            time.sleep(0.5)
            handle.cancel_goal_async()
        wrapped = client.wait(result, limit)
        resp = wrapped.result if wrapped is not None else None
    else:
        if not client.srv.wait_for_service(timeout_sec=30):
            rec.message = 'service not available'
            return
        resp = client.wait(client.srv.call_async(req), limit)
    rec.latency = time.monotonic() - t0
    if resp is None:
        rec.message = f'no answer within {limit:.0f} s'
        return
    rec.status, rec.message, rec.grasps = int(resp.status), resp.message[:300], len(resp.grasps)
    numbers = {g.id.split('/')[-2] for g in resp.grasps if g.id.count('/') >= 2}
    rec.request_number = ','.join(sorted(numbers))


class Sampler:
    """Samples the node and its descendants every `period` s; remembers every pid ever seen below the node."""

    def __init__(self, pid: int, period: float, sink):
        self.pid, self.period, self.sink = pid, period, sink
        self.samples: list[ProcSample] = []
        self.seen: set[int] = set()
        self.answered = 0
        self.t0 = time.monotonic()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def start(self) -> Sampler:
        self._thread.start()
        return self

    def take(self) -> ProcSample | None:
        node = proc_stats.sample(self.pid)
        if node is None:
            return None
        kids = []
        for c in proc_stats.descendants(self.pid):
            s = proc_stats.sample(c)
            if s is not None:
                self.seen.add(c)
                kind = 'worker' if 'multiprocessing' in proc_stats.cmdline(c) and \
                    'resource_tracker' not in proc_stats.cmdline(c) else 'other'
                kids.append({**asdict(s), 'kind': kind})
        sample = ProcSample(time.monotonic() - self.t0, self.answered, asdict(node), kids)
        self.samples.append(sample)
        self.sink(sample)
        return sample

    def _run(self) -> None:
        while not self._stop.wait(self.period):
            self.take()

    def stop(self) -> None:
        self._stop.set()
        self._thread.join(5)


def slope_per_100(xs: list[float], ys: list[float]) -> float | None:
    """Least-squares slope of y over x, times 100 (MB per 100 requests); None with fewer than 5 points."""
    if len(xs) < 5 or np.ptp(xs) == 0:
        return None
    return float(np.polyfit(np.asarray(xs, float), np.asarray(ys, float), 1)[0] * 100)


def summarize(args, records: list[Record], samples: list[ProcSample], leaked: list[int], exit_code: int | None,
              shutdown_s: float, seconds: float, stream_stats: dict) -> dict:
    n = len(records)
    warm = int(args.warmup * n)
    statuses: dict[str, int] = {}
    from msg_adapters.status import status_name
    for r in records:
        key = 'LOST' if r.status < 0 else status_name(r.status)
        statuses[key] = statuses.get(key, 0) + 1
    numbers = [x for r in records for x in r.request_number.split(',') if x]
    duplicates = len(numbers) - len(set(numbers))
    after = [s for s in samples if s.i >= warm]
    node_slope = slope_per_100([s.i for s in after], [s.node['rss_mb'] for s in after])
    workers: dict[int, list[tuple[int, float]]] = {}
    for s in after:
        for c in s.children:
            if c['kind'] == 'worker':
                workers.setdefault(c['pid'], []).append((s.i, c['rss_mb']))
    # each worker's own warm-up (its world takes the first object: ~+60 MB) is left out: its first quarter of samples
    worker_slopes = {pid: slope_per_100([i for i, _ in v[len(v) // 4:]], [m for _, m in v[len(v) // 4:]])
                     for pid, v in workers.items()}
    worker_slopes = {k: v for k, v in worker_slopes.items() if v is not None}

    def block(rs: list[Record]) -> dict:
        lat = [r.latency for r in rs if r.status >= 0 and r.kind == 'fast' and r.status != BUSY]
        return {'requests': len(rs), 'fast_answered': len(lat), 'hands': sorted({r.hand for r in rs}),
                'busy': sum(r.status == BUSY for r in rs),
                'fast_p50_s': float(np.percentile(lat, 50)) if lat else None,
                'fast_p99_s': float(np.percentile(lat, 99)) if lat else None,
                'all_p99_s': float(np.percentile([r.latency for r in rs if r.status >= 0], 99)) if rs else None}
    hundred = min(100, max(n // 5, 1))
    blocks = [block(records[k:k + hundred]) for k in range(0, n, hundred)]
    first_after = after[0] if after else None
    last = samples[-1] if samples else None
    return {
        'requests': n, 'seconds': seconds, 'seed': args.seed, 'statuses': statuses,
        'lost': statuses.get('LOST', 0), 'answered_twice': duplicates, 'exit_code': exit_code,
        'shutdown_seconds': shutdown_s, 'leaked_processes': leaked,
        'warmup_requests': warm,
        'node_rss_mb': {'first': samples[0].node['rss_mb'] if samples else None,
                        'after_warmup': first_after.node['rss_mb'] if first_after else None,
                        'last': last.node['rss_mb'] if last else None,
                        'max': max(s.node['rss_mb'] for s in samples) if samples else None,
                        'slope_per_100_requests': node_slope},
        'worker_rss_slope_per_100_requests': {'max': max(worker_slopes.values()) if worker_slopes else None,
                                              'median': float(np.median(list(worker_slopes.values())))
                                              if worker_slopes else None, 'workers_seen': len(workers)},
        'node_threads': {'after_warmup': first_after.node['threads'] if first_after else None,
                         'last': last.node['threads'] if last else None,
                         'max': max(s.node['threads'] for s in samples) if samples else None},
        'node_fds': {'after_warmup': first_after.node['fds'] if first_after else None,
                     'last': last.node['fds'] if last else None,
                     'max': max(s.node['fds'] for s in samples) if samples else None},
        'workers_at_end': sum(c['kind'] == 'worker' for c in last.children) if last else None,
        'latency_blocks': blocks, 'block_size': hundred, 'streamer': stream_stats,
        'settings': {k: getattr(args, k) for k in ('requests', 'stream_hz', 'republish_every', 'switch_every',
                                                   'streaming_from', 'streaming_to', 'points', 'workers')},
        'node_params': NODE_PARAMS,
    }


def figure(path: Path, summary: dict, records: list[Record], samples: list[ProcSample], events: list) -> None:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(3, 1, figsize=(10, 10), sharex=True)
    i = [s.i for s in samples]
    ax[0].plot(i, [s.node['rss_mb'] for s in samples], 'k-', lw=1.5, label='node')
    workers: dict[int, list[tuple[int, float]]] = {}
    for s in samples:
        for c in s.children:
            if c['kind'] == 'worker':
                workers.setdefault(c['pid'], []).append((s.i, c['rss_mb']))
    for k, v in enumerate(workers.values()):
        ax[0].plot([a for a, _ in v], [b for _, b in v], '-', lw=0.8, color='tab:blue',
                   label='verifier workers (one line each)' if k == 0 else None)
    ax[0].set_ylabel('resident memory (MB)')
    slope = summary['node_rss_mb']['slope_per_100_requests']
    ax[0].set_title(f'soak: {summary["requests"]} requests, {summary["seconds"] / 60:.1f} min; node RSS slope after '
                    f'warm-up {slope:+.2f} MB / 100 requests' if slope is not None else 'soak')
    ax[1].plot(i, [s.node['threads'] for s in samples], '-', label='node threads')
    ax[1].plot(i, [s.node['fds'] for s in samples], '-', label='node open fds')
    ax[1].plot(i, [len(s.children) for s in samples], '-', label='node child processes')
    ax[1].set_ylabel('count')
    colors = {'fast': 'tab:green', 'verify': 'tab:red', 'own_cloud': 'tab:olive', 'action': 'tab:purple',
              'cancel': 'tab:orange', 'invalid': 'tab:gray'}
    for kind, c in colors.items():
        rs = [r for r in records if r.kind == kind and r.status >= 0]
        ax[2].scatter([r.i for r in rs], [r.latency for r in rs], s=4, color=c, label=kind)
    bs = summary['block_size']
    p99 = [(k * bs + bs / 2, b['fast_p99_s']) for k, b in enumerate(summary['latency_blocks']) if b['fast_p99_s']]
    if p99:
        ax[2].plot([a for a, _ in p99], [b for _, b in p99], 'k--', lw=1, label=f'fast p99 per {bs}')
    ax[2].set_yscale('log')
    ax[2].set_ylabel('latency (s, client)')
    ax[2].set_xlabel('requests answered')
    lo, hi = summary['settings']['streaming_from'], summary['settings']['streaming_to']
    for a in ax:
        a.axvspan(lo * summary['requests'], hi * summary['requests'], color='yellow', alpha=0.2,
                  label='streaming on' if a is ax[0] else None)
        for x, what in events:
            if what == 'switch':
                a.axvline(x, color='tab:red', lw=0.6, ls=':')
        a.legend(loc='upper left', fontsize=7, ncol=3)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--requests', type=int, default=1000)
    ap.add_argument('--max-minutes', type=float, default=55.0, help='stop early (with a full report) after this')
    ap.add_argument('--seed', type=int, default=0)
    ap.add_argument('--workers', type=int, default=2, help='verifier.workers of the node')
    ap.add_argument('--points', type=int, default=1024, help='points per cloud')
    ap.add_argument('--stream-hz', type=float, default=30.0)
    ap.add_argument('--republish-every', type=int, default=50, help='requests between re-publishing the hand')
    ap.add_argument('--switch-every', type=int, default=250, help='requests between switching to the other hand')
    ap.add_argument('--streaming-from', type=float, default=0.4)
    ap.add_argument('--streaming-to', type=float, default=0.55)
    ap.add_argument('--streaming-gap', type=float, default=1.0,
                    help='seconds between requests while streaming is on (room for the node\'s own plans)')
    ap.add_argument('--warmup', type=float, default=0.1, help='share of requests before slopes are measured')
    ap.add_argument('--sample-every', type=float, default=2.0, help='seconds between /proc samples')
    ap.add_argument('--out', default=str(result_path('soak')))
    ap.add_argument('--records', default='', help="the JSON lines of requests and samples (default: soak.jsonl in "
                                                  "the run's folder under out/)")
    ap.add_argument('--figure', default='', help='a PNG of memory, threads and latency over the run (default: none)')
    args = ap.parse_args()
    run = Run('soak')
    NODE_PARAMS['verifier.workers'] = args.workers
    NODE_PARAMS['max_points'] = args.points
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    work = REPO / 'out' / f'soak_{os.getpid()}'  # out/ is not committed
    work.mkdir(parents=True, exist_ok=True)
    domain = isolate_dds()
    print(f'soak: {args.requests} requests, seed {args.seed}, ROS_DOMAIN_ID {domain}, logs in {work}', flush=True)

    from unimorph_grasp_ros.morphology import embedded_hands_dir
    from unimorph_harness.node_harness import DescriptionPublisher, Proc, ServerProc

    stream_files, own_cloud = clouds(work, args.points)
    server = ServerProc(work, NODE_PARAMS)
    server.wait_ready(180)
    describer = DescriptionPublisher(work)
    streamer = Proc([sys.executable, '-m', 'unimorph_harness.load_tools', 'stream-clouds', *map(str, stream_files),
                     '--rate', str(args.stream_hz), '--switch-every', '30', '--frame', FRAME], work, 'streamer')
    client = Client()
    lines = open(args.records or work / 'soak.jsonl', 'w')

    def sink(obj) -> None:
        lines.write(json.dumps({'sample' if isinstance(obj, ProcSample) else 'request': asdict(obj)}) + '\n')
        lines.flush()
    sampler = Sampler(server.p.pid, args.sample_every, sink).start()
    hand_idx = 0
    records: list[Record] = []
    events: list[tuple[int, str]] = []
    rng = np.random.default_rng(args.seed)
    kinds, weights = list(KINDS), np.array(list(KINDS.values()))
    t_run = time.monotonic()
    streaming = False
    exit_code, shutdown_s, leaked = None, 0.0, []
    try:
        sha = describer.publish(embedded_hands_dir() / f'{HANDS[0]}.urdf')
        if not client.wait_hand(sha):
            raise RuntimeError('the node never reported the hand')
        if not client.wait_cloud():
            raise RuntimeError('the node never received a streamed cloud')
        for i in range(args.requests):
            if time.monotonic() - t_run > args.max_minutes * 60:
                print(f'soak: --max-minutes reached after {i} requests', flush=True)
                break
            want_streaming = args.streaming_from * args.requests <= i < args.streaming_to * args.requests
            if want_streaming != streaming:
                streaming = want_streaming if client.set_param('streaming.enabled', want_streaming) else streaming
                events.append((i, 'streaming on' if streaming else 'streaming off'))
            if i and args.switch_every and i % args.switch_every == 0:
                hand_idx = (hand_idx + 1) % len(HANDS)
                sha = describer.publish(embedded_hands_dir() / f'{HANDS[hand_idx]}.urdf')
                client.wait_hand(sha, 60)
                events.append((i, 'switch'))
            elif i and args.republish_every and i % args.republish_every == 0:
                describer.publish(embedded_hands_dir() / f'{HANDS[hand_idx]}.urdf')
                events.append((i, 'republish'))
            kind = kinds[int(rng.choice(len(kinds), p=weights / weights.sum()))]
            req, limit = make_request(client, kind, rng, own_cloud, seed=1 + i)
            rec = Record(i, kind, time.monotonic() - t_run, 0.0, streaming=streaming, hand=HANDS[hand_idx])
            call(client, kind, req, limit, rec)
            records.append(rec)
            sampler.answered = i + 1
            sink(rec)
            if rec.status == BUSY:
                time.sleep(0.5)  # a client backs off before its next request (the node asks it to retry later)
            elif streaming:
                time.sleep(args.streaming_gap)  # back-to-back requests would leave streaming ticks no free slot
            if not server.alive():
                print(f'soak: the node died after {i + 1} requests', flush=True)
                break
            if (i + 1) % 25 == 0 or i + 1 == args.requests:
                last = sampler.samples[-1].node if sampler.samples else {}
                print(f'soak: {i + 1}/{args.requests} requests, {time.monotonic() - t_run:.0f} s, node RSS '
                      f'{last.get("rss_mb", 0):.0f} MB, threads {last.get("threads")}, fds {last.get("fds")}, '
                      f'lost {sum(r.status < 0 for r in records)}', flush=True)
        if streaming:
            client.set_param('streaming.enabled', False)
        streamer.stop(signal.SIGINT)
        time.sleep(3.0)  # idle: a streaming plan in flight ends, the last sample shows the resting node
        sampler.take()
    finally:
        sampler.stop()
        seen = set(sampler.seen)
        client.close()
        if streamer.alive():
            streamer.stop(signal.SIGINT)
        describer.stop()
        t_stop = time.monotonic()
        if server.alive():
            exit_code = server.stop(signal.SIGINT, timeout=30)
        else:
            exit_code = server.p.returncode
            server.stop()
        end = time.monotonic() + 5.0
        while any(proc_stats.alive(p) for p in seen) and time.monotonic() < end:
            time.sleep(0.05)
        shutdown_s = time.monotonic() - t_stop
        leaked = [p for p in seen if proc_stats.alive(p)]
        lines.close()
    stream_stats = {}
    for line in streamer.stdout().splitlines()[::-1]:
        if line.startswith('{') and '"done"' in line:
            stream_stats = json.loads(line)
            break
    summary = summarize(args, records, sampler.samples, leaked, exit_code, shutdown_s, time.monotonic() - t_run,
                        stream_stats)
    summary['events'] = events
    summary['streaming_plans'] = server.stderr().count(']: streaming: ')
    summary['node_tracebacks'] = server.stderr().count('Traceback')
    write_result(out, run.record(summary))
    if args.figure:
        figure(Path(args.figure), summary, records, sampler.samples, events)
    print(json.dumps({k: summary[k] for k in ('requests', 'statuses', 'lost', 'answered_twice', 'exit_code',
                                              'streaming_plans', 'node_tracebacks',
                                              'leaked_processes', 'node_rss_mb', 'worker_rss_slope_per_100_requests',
                                              'node_threads', 'node_fds')}, indent=1), flush=True)
    ok = summary['lost'] == 0 and summary['answered_twice'] == 0 and not leaked and exit_code == 0 \
        and summary['node_tracebacks'] == 0 \
        and len(records) == args.requests
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
