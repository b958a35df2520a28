"""ament_python package: library, node and CLI of unimorph_grasp_ros."""

import os
from glob import glob

from setuptools import find_packages, setup

PACKAGE = 'unimorph_grasp_ros'


def tree(src: str, dst: str) -> list[tuple[str, list[str]]]:
    """data_files entries that install every file below `src` into share/PACKAGE/`dst`."""
    out = []
    for root, _dirs, files in os.walk(src):
        if files:
            rel = os.path.relpath(root, src)
            target = os.path.join('share', PACKAGE, dst, rel) if rel != '.' else os.path.join('share', PACKAGE, dst)
            out.append((target, [os.path.join(root, f) for f in sorted(files)]))
    return out


setup(
    name=PACKAGE,
    version='0.1.0',
    packages=find_packages(exclude=['test', 'test.*', 'unimorph_harness', 'unimorph_harness.*']),
    package_data={PACKAGE: ['hands/*.urdf', 'hands/*.yaml', 'checkpoints/*.pt', 'checkpoints/*.json']},
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + PACKAGE]),
        ('share/' + PACKAGE, ['package.xml']),
        *tree('config', 'config'),
        ('share/' + PACKAGE + '/launch', glob('launch/*.py')),
    ],
    install_requires=['setuptools'],
    zip_safe=False,
    maintainer='unimorph_grasp_ros maintainers',
    maintainer_email='maintainers@unimorph-grasp.dev',
    description='Morphology-aware diffusion grasp planning for any robot hand, verified in pybullet.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'server = unimorph_grasp_ros.server:main',
            'unimorph-grasp = unimorph_grasp_ros.cli:main',
        ],
    },
)
