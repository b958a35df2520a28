"""Process harness for tests and benchmarks that start ROS nodes: the installed server, helper processes, the ros2
command-line tools.

Every process started here inherits the environment of the process that starts it; tests run under the `ros_domain`
fixture (in the tests' conftest.py: ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST, the loopback-only Fast DDS profile and a
ROS_DOMAIN_ID drawn per test module), so parallel runs and other machines never cross. Helper processes are modules
of this package, started as `python -m unimorph_harness.<module>` (`harness_command`).
"""

from __future__ import annotations

import json
import os
import queue
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path

from unimorph_harness.paths import REPO, SHARED

#: where the requests' object lies in the camera frame: somewhere in view, not at the frame's origin
CLOUD_CENTER = (0.42, -0.07, 0.55)
CLOUD_FRAME = 'camera_depth_optical_frame'


def write_duck_cloud(path: Path, points: int = 2048, center: tuple[float, float, float] = CLOUD_CENTER) -> Path:
    """`points` surface points (seed 0) of pybullet_data's duck, 8 cm long, at `center`, saved as (N, 3) float64 .npy:
    the cloud the node tests and benchmarks send."""
    import numpy as np

    from unimorph_grasp_ros.synthesis.catalog import sample_cloud, scaled_mesh

    pts, _ = sample_cloud(scaled_mesh('pb_duck', 0.08), points, seed=0)
    np.save(path, pts.astype(np.float64) + np.asarray(center))
    return path


def harness_command(module: str, *args: str) -> list[str]:
    """The command line that runs harness module `module` (ros_tools, load_tools, scene_client) as a process."""
    return [sys.executable, '-m', f'unimorph_harness.{module}', *args]


def server_executable() -> Path:
    """`ros2 run unimorph_grasp_ros server` resolution: ament index prefix + lib/<package>/<executable>."""
    from ament_index_python.packages import get_package_prefix
    return Path(get_package_prefix('unimorph_grasp_ros')) / 'lib' / 'unimorph_grasp_ros' / 'server'


class Proc:
    """A child process with its output in files (read after it stopped)."""

    def __init__(self, cmd: list[str], log_dir: Path, name: str, stdin: bool = False,
                 env: dict[str, str] | None = None, group: bool = False):
        """`group`: own process group, and signals go to the whole group, as Ctrl-C in a terminal does (what
        `ros2 run` relies on: it waits for its child to get the signal too)."""
        self.name, self.group = name, group
        self.out_path, self.err_path = log_dir / f'{name}.out', log_dir / f'{name}.err'
        self._out, self._err = open(self.out_path, 'w'), open(self.err_path, 'w')
        self.p = subprocess.Popen(cmd, stdout=self._out, stderr=self._err, cwd=REPO, env=env,
                                  stdin=subprocess.PIPE if stdin else subprocess.DEVNULL, start_new_session=group)

    def alive(self) -> bool:
        return self.p.poll() is None

    def stop(self, sig: int = signal.SIGINT, timeout: float = 20.0) -> int:
        """Send `sig`, wait; SIGKILL if it does not stop. Returns the exit code."""
        if self.alive():
            self._signal(sig)
            try:
                self.p.wait(timeout)
            except subprocess.TimeoutExpired:
                self._signal(signal.SIGKILL)
                self.p.wait(5)
        if self.group:  # nothing of the group may outlive the test (a node under `ros2 run`, its workers)
            try:
                os.killpg(self.p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        self._out.close()
        self._err.close()
        return self.p.returncode

    def _signal(self, sig: int) -> None:
        if self.group:
            try:
                os.killpg(self.p.pid, sig)
            except ProcessLookupError:
                pass
        else:
            self.p.send_signal(sig)

    def stderr(self) -> str:
        return self.err_path.read_text()

    def stdout(self) -> str:
        return self.out_path.read_text()


class ServerProc(Proc):
    """The installed `server` executable, found like `ros2 run` finds it."""

    def __init__(self, log_dir: Path, params: dict[str, object] | None = None, name: str = 'server'):
        args = []
        for k, v in (params or {}).items():
            args += ['-p', f'{k}:={json.dumps(v) if not isinstance(v, str) else v}']
        super().__init__([str(server_executable()), '--ros-args', *args], log_dir, name)

    def wait_ready(self, timeout: float = 90.0) -> None:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if not self.alive():
                raise RuntimeError(f'server exited with {self.p.returncode}:\n{self.stderr()[-3000:]}')
            if 'ready:' in self.stderr():
                return
            time.sleep(0.1)
        raise TimeoutError(f'server not ready after {timeout} s:\n{self.stderr()[-3000:]}')


class DescriptionPublisher:
    """One robot_description publisher process for the module; `publish` sends a new URDF through the same writer
    (a new process per hand would cost a DDS discovery round, seconds, each time)."""

    def __init__(self, log_dir: Path):
        self.log_dir, self.proc = log_dir, None

    def publish(self, urdf_file: Path) -> str:
        import hashlib

        if self.proc is None or not self.proc.alive():
            self.proc = Proc(harness_command('ros_tools', 'publish-description', '--stdin', str(urdf_file)),
                             self.log_dir, 'description', stdin=True)
        else:
            self.proc.p.stdin.write((str(urdf_file) + '\n').encode())
            self.proc.p.stdin.flush()
        return hashlib.sha1(Path(urdf_file).read_text().encode()).hexdigest()

    def stop(self) -> None:
        if self.proc is not None:
            self.proc.stop()
            self.proc = None


def follow_lines(path: Path, alive: Callable[[], bool], sink: Callable[[str], None], poll: float = 0.02) -> None:
    """Hands each whole line of a file that another process is writing to `sink`, until that process has ended.
    A readline at the end of the file returns what the writer has written so far, the first part of a long line:
    that part waits for the rest (a last line without newline is handed on once the writer has ended)."""
    partial = ''
    with open(path) as f:
        while True:
            chunk = f.readline()
            if chunk:
                partial += chunk
                if partial.endswith('\n'):
                    sink(partial)
                    partial = ''
            elif not alive():
                if partial:
                    sink(partial)
                return
            else:
                time.sleep(poll)


class ClientProc(Proc):
    """A JSON-lines client process: ros_tools.py's `client` by default, or another harness module's command that
    speaks the same protocol (load_tools.py's `fuzz-client`)."""

    def __init__(self, log_dir: Path, name: str = 'client', args: tuple[str, ...] = (),
                 command: tuple[str, str] = ('ros_tools', 'client')):
        super().__init__(harness_command(*command, *args), log_dir, name, stdin=True)
        self._out.close()  # stdout is read live through a pipe instead
        self.p.stdout = None
        self._lines: queue.Queue[str] = queue.Queue()
        self._reader = None

    def _start_reader(self) -> None:
        self._reader = threading.Thread(target=follow_lines, args=(self.out_path, self.alive, self._lines.put),
                                        daemon=True)
        self._reader.start()

    def _next(self, timeout: float) -> dict:
        if self._reader is None:
            self._start_reader()
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            try:
                line = self._lines.get(timeout=0.2)
            except queue.Empty:
                if not self.alive():
                    raise RuntimeError(f'client exited:\n{self.stderr()[-3000:]}') from None
                continue
            if line.startswith('{'):
                return json.loads(line)
        raise TimeoutError(f'client gave no answer in {timeout} s')

    def wait_ready(self, timeout: float = 60.0) -> None:
        assert self._next(timeout).get('ready')

    def send(self, op: str, timeout: float = 600.0, **kw) -> dict:
        self.p.stdin.write((json.dumps({'op': op, **kw}) + '\n').encode())
        self.p.stdin.flush()
        return self._next(timeout)

    def close(self) -> None:
        """Quit; a client still blocked in a call (to a node a test killed) gets SIGINT after 2 s instead."""
        if self.alive():
            try:
                self.p.stdin.write(b'{"op": "quit"}\n')
                self.p.stdin.flush()
                self.p.wait(2)
            except (BrokenPipeError, subprocess.TimeoutExpired):
                pass
        self.stop()


# -- the real ROS 2 command-line tools -----------------------------------------------------------------------------

SHARED_ROS2 = SHARED / 'ros2'
ROS2_PREFIX = REPO / 'build' / 'ros2_tools'


def ros2_cli_environment() -> tuple[dict[str, str] | None, str]:
    """Environment additions under which `ros2` (run, launch, service, action, topic, param) works, and why not
    when it cannot: a user's ROS install has `ros2` on PATH already; here the upstream sources in
    ../shared/ros2 are installed into the venv and a prefix under build/ (its install script is idempotent)."""
    import shutil

    exe = shutil.which('ros2')
    if exe is not None and _has_launch():
        return {}, ''
    if not (SHARED_ROS2 / 'install.sh').is_file():
        return None, f'the ROS 2 command-line tools are not installed and {SHARED_ROS2} is absent'
    venv = Path(os.environ.get('VIRTUAL_ENV', REPO / '.venv'))
    proc = subprocess.run(['bash', str(SHARED_ROS2 / 'install.sh'), str(venv), str(ROS2_PREFIX)],
                          capture_output=True, text=True, timeout=600)
    if proc.returncode != 0:
        return None, f'installing the ROS 2 tools failed: {proc.stdout[-2000:]}{proc.stderr[-2000:]}'
    script = f'source "{ROS2_PREFIX}/local_setup.bash" >/dev/null && env -0'
    dump = subprocess.run(['bash', '-c', script], capture_output=True, timeout=60).stdout.decode()
    env = dict(kv.split('=', 1) for kv in dump.split('\0') if '=' in kv)
    adds = {k: v for k, v in env.items() if os.environ.get(k) != v and k in (
        'AMENT_PREFIX_PATH', 'PYTHONPATH', 'CMAKE_PREFIX_PATH', 'LD_LIBRARY_PATH', 'PATH', 'COLCON_PREFIX_PATH')}
    adds['PATH'] = f'{venv / "bin"}:{adds.get("PATH", os.environ.get("PATH", ""))}'
    return adds, ''


def _has_launch() -> bool:
    """A complete ROS install: ros2launch and the interfaces launch_ros needs are importable as they are."""
    import importlib.util
    return all(importlib.util.find_spec(m) is not None for m in ('ros2launch', 'composition_interfaces'))


class Ros2:
    """Runs the real `ros2` CLI in the test's environment (its ROS_DOMAIN_ID, loopback DDS) plus the tools'."""

    def __init__(self, additions: dict[str, str], log_dir: Path):
        self.additions, self.log_dir = additions, log_dir

    def env(self) -> dict[str, str]:
        return {**os.environ, **self.additions}

    def run(self, *args: str, timeout: float = 120.0) -> subprocess.CompletedProcess:
        """A verb to completion (service call, action send_goal, topic echo --once, param get ...)."""
        return subprocess.run(['ros2', *args], capture_output=True, text=True, timeout=timeout, env=self.env(),
                              cwd=REPO, stdin=subprocess.DEVNULL)

    def start(self, name: str, *args: str) -> Proc:
        """A long-running verb (run, launch) as a process with its output in files."""
        return Proc(['ros2', *args], self.log_dir, name, env=self.env(), group=True)

    def stop_daemon(self) -> None:
        """Verbs without --no-daemon start a ros2 daemon in this environment: never leave it running."""
        try:
            self.run('daemon', 'stop', timeout=30)
        except subprocess.TimeoutExpired:
            pass


def wait_for_output(proc: Proc, text: str, timeout: float = 120.0) -> None:
    """Until `text` appears in the process's stdout or stderr (e.g. the node's 'ready:' line)."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if text in proc.stdout() or text in proc.stderr():
            return
        if not proc.alive():
            raise RuntimeError(f'{proc.name} exited with {proc.p.returncode}:\n{proc.stderr()[-3000:]}'
                               f'\n{proc.stdout()[-3000:]}')
        time.sleep(0.1)
    raise TimeoutError(f'{text!r} not seen from {proc.name} in {timeout} s:\n{proc.stderr()[-3000:]}')
