"""A 30-request mini-soak over DDS (the short version of benchmarks/soak.py, run as its own process): the installed
node serves a seeded mix of requests (service and action, cancelled goals, invalid ones) while a streamer publishes
clouds at 30 Hz, the hand is re-published and switched once, and streaming mode runs for part of the time. Nothing
may be lost or answered twice, the node may not log a traceback, its resident memory may grow by at most
RSS_GROWTH_MB after warm-up, and once it is stopped no process of its tree may be left (within 5 s)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
import torch

from unimorph_grasp_ros.server import EXECUTOR_THREADS
from unimorph_harness.node_harness import REPO

pytestmark = [pytest.mark.system, pytest.mark.timeout(400)]
REQUESTS, SEED = 30, 3
# Seed 3 draws 13 fast, 5 verify, 2 own_cloud, 3 action, 3 cancel and 4 invalid requests. Streaming is on for requests
# 15-20, where fast 15, 18, 19 and action 16, 17 may meet BUSY. Outside it stand 13 unverified plannable requests
# (10 fast, 2 own_cloud, 1 action: 1-2 s deadlines, four optimizer samples), each SUCCESS on a working node, and 5
# verified ones (paper profile, 6 s) that may end in TIMEOUT. MIN_SUCCESS is those 13 less 4 TIMEOUTs allowed on a
# loaded 2-core machine (the requests right after the start and the hand switch build the hand's caches), counting
# none of the verified or streaming-phase requests.
# What it catches: a node that answers every request but does not plan (NO_CLOUD for a stream it lost, NO_HAND after
# the switch, FAILED from a broken planner, TIMEOUT everywhere from a planner grown several times slower) loses
# nothing, logs no traceback and exits cleanly: every other check here passes, only this count sees it. Higher would
# fail where other work shares the machine (1 s is a tight deadline there); lower would pass a node that fails most
# of what it can plan.
MIN_SUCCESS = 9
# The 3 cancel goals (requests 7, 13, 25; outside streaming) ask for 50 verified grasps in 30 s and are cancelled
# 0.5 s after acceptance: each ends CANCELED, or BUSY where another request was running when it came (seen on a
# clean-clone run: 2 CANCELED + one refused); never more CANCELED than goals cancelled.
CANCELLED_GOALS = 3
RSS_GROWTH_MB = 150.0  # measured growth over such runs: 10-60 MB (the second hand's model and caches included)
# Threads the node creates lazily, so a short warm-up may not have seen them yet: the executor's pool grows to
# EXECUTOR_THREADS as callbacks overlap, and each thread that first runs torch gets its own intra-op team
# (torch.get_num_threads() - 1 helpers); the object-field builder is one more such thread. Anything beyond is a leak.
# (The 1000-request soak plateaus at 28-29 threads on 2 cores: docs/reliability.md.)
LAZY_THREADS = (EXECUTOR_THREADS + 1) * torch.get_num_threads()


def test_mini_soak(tmp_path):
    out = tmp_path / 'soak.json'
    args = ['--requests', str(REQUESTS), '--seed', str(SEED), '--switch-every', '15', '--republish-every', '6',
            '--streaming-from', '0.5', '--streaming-to', '0.7', '--warmup', '0.2', '--sample-every', '1.0',
            '--max-minutes', '5', '--out', str(out), '--figure', '']
    proc = subprocess.run([sys.executable, str(REPO / 'benchmarks' / 'soak.py'), *args], capture_output=True,
                          text=True, timeout=380, cwd=REPO)
    assert out.is_file(), proc.stdout[-3000:] + proc.stderr[-3000:]
    s = json.loads(out.read_text())
    report = json.dumps({k: s[k] for k in ('statuses', 'lost', 'answered_twice', 'exit_code', 'leaked_processes',
                                           'node_rss_mb', 'node_threads', 'node_fds')})
    assert s['requests'] == REQUESTS and s['lost'] == 0 and s['answered_twice'] == 0, report
    assert s['exit_code'] == 0 and s['leaked_processes'] == [] and s['shutdown_seconds'] < 6.0, report
    assert s['node_tracebacks'] == 0, report
    assert s['statuses'].get('SUCCESS', 0) >= MIN_SUCCESS, report
    assert 1 <= s['statuses'].get('CANCELED', 0) <= CANCELLED_GOALS, report
    assert s['node_rss_mb']['last'] - s['node_rss_mb']['after_warmup'] < RSS_GROWTH_MB, report
    assert s['node_threads']['max'] <= s['node_threads']['after_warmup'] + LAZY_THREADS, report
    assert s['node_fds']['last'] <= s['node_fds']['after_warmup'] + 5, report
    assert s['workers_at_end'] == 2 and s['streamer']['published'] > 0, report
    assert proc.returncode == 0, proc.stdout[-3000:]
