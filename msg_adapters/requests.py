"""GenerateGrasps requests and PlanGrasps goals -> grasp_service.GraspRequest (the two carry the same fields).

The cloud is decoded lazily (a callable in the request), so decoding counts against the request's deadline and its
errors become INVALID_CLOUD; a request that leaves `cloud` out plans on the latest cloud from the topic.
"""

from __future__ import annotations

from typing import Any

from builtin_interfaces.msg import Time
from sensor_msgs.msg import PointCloud2
from std_msgs.msg import Header

from unimorph_grasp_ros.grasp_service.request import GraspRequest

from .pointcloud2 import is_unset, pointcloud2_to_points


def request_cloud(fields: Any, latest: PointCloud2 | None) -> PointCloud2 | None:
    """The cloud a request plans on: its own, or (left out: default-constructed) the latest from the topic."""
    return latest if is_unset(fields.cloud) else fields.cloud


def result_header(cloud: PointCloud2 | None, now: Time) -> Header:
    """The header of a request's grasps: the cloud's frame and stamp (`now` where the cloud has no stamp)."""
    header = Header(frame_id=cloud.header.frame_id, stamp=cloud.header.stamp) if cloud is not None else Header()
    if header.stamp.sec == 0 and header.stamp.nanosec == 0:
        header.stamp = now
    return header


def grasp_request(fields: Any, latest: PointCloud2 | None, now: Time) -> tuple[GraspRequest, Header]:
    """A GraspRequest from a GenerateGrasps.Request or a PlanGrasps.Goal, and the header its results carry.
    `latest`: the newest cloud from the topic (None: none received), `now`: the node's clock."""
    cloud = request_cloud(fields, latest)
    header = result_header(cloud, now)
    source = (lambda: pointcloud2_to_points(cloud)) if cloud is not None else None
    a, v = fields.approach_axis, fields.viewpoint
    return GraspRequest(cloud=source, num_grasps=fields.num_grasps, num_samples=fields.num_samples,
                        timeout=fields.timeout, seed=fields.seed, verify=bool(fields.verify), planner=fields.planner,
                        verifier_profile=fields.verifier_profile,
                        support_plane=tuple(float(c) for c in fields.support_plane.coef),
                        approach_axis=(a.x, a.y, a.z), approach_half_angle=fields.approach_half_angle,
                        approach_standoff=fields.approach_standoff, viewpoint=(v.x, v.y, v.z),
                        single_view=fields.single_view, frame_id=header.frame_id), header
