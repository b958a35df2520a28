"""The simulation side, all a worker process imports: pybullet world, test protocol, process pool, config, results.

Nothing here imports torch or the morphology package (test/test_layout.py checks it): a worker starts in a second.
"""
