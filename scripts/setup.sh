#!/usr/bin/env bash
# Idempotent set-up: venv with pinned requirements, wheel CMake fix, colcon build of both packages.
# Re-running does only what changed (stamps on requirements and interface/package sources).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
VENV="$ROOT/.venv"
PY="${PYTHON:-python3.11}"
command -v "$PY" >/dev/null 2>&1 || PY=python3

if [ ! -x "$VENV/bin/python" ]; then
  echo "[setup] creating venv in $VENV"
  "$PY" -m venv "$VENV"
fi
REQ_HASH=$(sha1sum requirements.txt | cut -d' ' -f1)
if [ "$(cat "$VENV/.req_stamp" 2>/dev/null)" != "$REQ_HASH" ]; then
  echo "[setup] installing pinned requirements"
  "$VENV/bin/python" -m pip install -q --upgrade pip
  "$VENV/bin/python" -m pip install -q -r requirements.txt
  echo "$REQ_HASH" > "$VENV/.req_stamp"
fi

# The ROS wheels' CMake exports name the build machine's Python/numpy include dirs; point them at ours.
PYINC=$("$VENV/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["include"])')
NPINC=$("$VENV/bin/python" -c 'import numpy; print(numpy.get_include())')
{ grep -rlE --include='*.cmake' '/opt/python/cp311-cp311' "$VENV/share" 2>/dev/null || true; } | while read -r f; do
  sed -i -e "s#/opt/python/cp311-cp311/lib/python3.11/site-packages/numpy/_core/include#$NPINC#g" \
         -e "s#/opt/python/cp311-cp311/include/python3.11#$PYINC#g" "$f"
done

# colcon build of the interfaces (ament_cmake) and the package (ament_python, symlinked for development).
SRC_HASH=$(cat package.xml setup.py setup.cfg unimorph_grasp_interfaces/CMakeLists.txt unimorph_grasp_interfaces/package.xml \
  unimorph_grasp_interfaces/msg/* unimorph_grasp_interfaces/srv/* unimorph_grasp_interfaces/action/* | sha1sum | cut -d' ' -f1)
if [ "$(cat install/.build_stamp 2>/dev/null)" != "$SRC_HASH" ] || [ ! -x install/unimorph_grasp_ros/lib/unimorph_grasp_ros/server ]; then
  echo "[setup] colcon build (interfaces + package)"
  mkdir -p build
  (
    # shellcheck disable=SC1091
    source "$VENV/bin/activate"
    export CMAKE_PREFIX_PATH="$VENV${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}"
    export AMENT_PREFIX_PATH="$VENV${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
    export Python3_EXECUTABLE="$VENV/bin/python"
    colcon --log-base build/log build --symlink-install --paths . unimorph_grasp_interfaces \
      --build-base build --install-base install \
      --cmake-args -DPython3_EXECUTABLE="$VENV/bin/python" -DBUILD_TESTING=OFF \
      --event-handlers console_cohesion- status- >build/colcon.log 2>&1 \
      || { tail -50 build/colcon.log; echo "[setup] colcon build failed (log: build/colcon.log)"; exit 1; }
  )
  echo "$SRC_HASH" > install/.build_stamp
fi
# The CLI on PATH inside the venv (ament_python puts console scripts in lib/<pkg>/ for `ros2 run`).
ln -sf "$ROOT/install/unimorph_grasp_ros/lib/unimorph_grasp_ros/unimorph-grasp" "$VENV/bin/unimorph-grasp"
echo "[setup] ready: source scripts/env.sh"
