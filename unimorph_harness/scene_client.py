#!/usr/bin/env python3
"""One GenerateGrasps call with the scene fields, for test/test_node_scenes.py: waits until the node reports the
named hand in service, sends the request described by a JSON file, prints the response as one JSON line.

The cloud is an .npy file: (N, 3) points, or (N, 6) points + normals, sent as PointCloud2 normal_x/y/z fields.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np
import rclpy
from geometry_msgs.msg import Point, Vector3
from rclpy.node import Node

import msg_adapters as ma
from unimorph_grasp_interfaces.msg import HandStatus
from unimorph_grasp_interfaces.srv import GenerateGrasps
from unimorph_harness.ros_tools import LATCHED, response_to_json


def cloud_message(arr: np.ndarray, frame_id: str):
    if arr.shape[1] == 3:
        return ma.xyz_to_pointcloud2(arr, frame_id=frame_id)
    names = ('x', 'y', 'z', 'normal_x', 'normal_y', 'normal_z')
    out = np.zeros(len(arr), dtype=[(n, np.float32) for n in names])
    for i, n in enumerate(names):
        out[n] = arr[:, i]
    return ma.array_to_pointcloud2(out, frame_id=frame_id)


def main() -> None:
    spec = json.loads(Path(sys.argv[1]).read_text())
    rclpy.init()
    node = Node('scene_test_client')
    hands: list[str] = []
    node.create_subscription(HandStatus, '/unimorph_grasp/hand_status', lambda m: hands.append(m.hand_name), LATCHED)
    cli = node.create_client(GenerateGrasps, '/unimorph_grasp/generate_grasps')
    end = time.monotonic() + 120
    while spec['hand'] not in hands[-1:] and time.monotonic() < end:
        rclpy.spin_once(node, timeout_sec=0.1)
    if not cli.wait_for_service(timeout_sec=60):
        print(json.dumps({'error': 'service not available'}), flush=True)
        return
    req = GenerateGrasps.Request()
    req.cloud = cloud_message(np.load(spec['cloud']), spec.get('frame_id', 'camera_depth_optical_frame'))
    for k in ('num_grasps', 'num_samples', 'seed', 'timeout', 'approach_half_angle', 'verifier_profile'):
        if k in spec:
            setattr(req, k, spec[k])
    if 'support_plane' in spec:
        req.support_plane.coef = [float(c) for c in spec['support_plane']]
    if 'approach_axis' in spec:
        req.approach_axis = Vector3(x=spec['approach_axis'][0], y=spec['approach_axis'][1], z=spec['approach_axis'][2])
    if 'viewpoint' in spec:
        req.viewpoint = Point(x=spec['viewpoint'][0], y=spec['viewpoint'][1], z=spec['viewpoint'][2])
    future = cli.call_async(req)
    end = time.monotonic() + spec.get('wait', 600)
    while not future.done() and time.monotonic() < end:
        rclpy.spin_once(node, timeout_sec=0.1)
    out = response_to_json(future.result()) if future.done() else {'error': 'no answer'}
    out['hand_seen'] = hands[-1:]
    print(json.dumps(out), flush=True)
    node.destroy_node()
    rclpy.shutdown()


if __name__ == '__main__':
    main()
