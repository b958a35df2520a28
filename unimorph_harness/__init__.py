"""What the tests and the benchmarks share: hands and clouds of the measurements, process harnesses for nodes,
hostile inputs, calibration grasps. Not part of the product: it is importable where the repository's own venv is
active (scripts/setup.sh puts the repository root on that venv's path), and nothing in unimorph_grasp_ros imports it.
"""
