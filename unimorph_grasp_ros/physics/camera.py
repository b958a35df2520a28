"""A simulated RGB-D camera over a table scene, for tests and benchmarks: pybullet's depth renderer, one view.

The scene is an object mesh standing on a table top (z = 0 in the world, +z up); the camera looks at the object
from `distance` at `elevation` above the table and `azimuth` around it, with the intrinsics of a common 640 x 480
RGB-D camera (fx = fy = 615 px) scaled to `width`, and depth noise that grows with the square of the distance as a
structured-light sensor's does. The cloud comes back in the camera's optical frame (z forward, x right, y down;
the sensor at the origin), as a camera driver publishes it, with the object's pixels marked (pybullet's
segmentation), the table plane and the true mesh in that frame, so a benchmark can check grasps on the real shape.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh

from .sim.bullet import pb, quiet

FX_640 = 615.0  # px at 640 x 480


@dataclass
class CameraView:
    """One rendered view, everything in the camera's optical frame."""

    points: np.ndarray  # (N, 3) every valid depth pixel (object and table), row-major
    object_mask: np.ndarray  # (N,) bool: the pixel saw the object
    table_plane: np.ndarray  # (4,) a, b, c, d with (a, b, c) toward free space (up)
    mesh: trimesh.Trimesh  # the object's true surface
    camera_in_world: np.ndarray  # 4x4

    @property
    def object_points(self) -> np.ndarray:
        return self.points[self.object_mask]


def look_at(eye: np.ndarray, target: np.ndarray) -> np.ndarray:
    """4x4 optical-frame pose (z toward target, x right, y down: world +z is image up) of a camera at `eye`."""
    z = np.asarray(target, float) - np.asarray(eye, float)
    z /= np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0])
    if np.linalg.norm(x) < 1e-6:  # looking straight down: image up = world +y
        x = np.cross(z, [0.0, 1.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    T = np.eye(4)
    T[:3, :3] = np.stack([x, y, z], 1)
    T[:3, 3] = eye
    return T


def render_table_scene(mesh: trimesh.Trimesh, distance: float = 0.6, elevation: float = np.radians(40),
                       azimuth: float = 0.0, width: int = 320, noise: bool = True, seed: int = 0,
                       table_size: float = 0.6) -> CameraView:
    """Render `mesh` standing on the table (its lowest point on z = 0, centred over the origin) from one camera."""
    obj = mesh.copy()
    lo, hi = obj.bounds
    obj.apply_translation([-(lo[0] + hi[0]) / 2, -(lo[1] + hi[1]) / 2, -lo[2]])
    target = np.array([0.0, 0.0, 0.5 * (hi[2] - lo[2])])
    eye = target + distance * np.array([np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth),
                                        np.sin(elevation)])
    T_wc = look_at(eye, target)
    height = width * 3 // 4
    fx = FX_640 * width / 640.0
    near, far = 0.05, 5.0
    c = pb.connect(pb.DIRECT)
    try:
        with quiet():
            vis = pb.createVisualShape(pb.GEOM_MESH, vertices=np.asarray(obj.vertices).tolist(),
                                       indices=np.asarray(obj.faces).reshape(-1).tolist(), physicsClientId=c)
            body = pb.createMultiBody(0, -1, vis, physicsClientId=c)
            table_vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=[table_size / 2, table_size / 2, 0.01],
                                             physicsClientId=c)
            pb.createMultiBody(0, -1, table_vis, basePosition=[0, 0, -0.01], physicsClientId=c)
        up = -T_wc[:3, 1]  # image up
        view = pb.computeViewMatrix(eye.tolist(), target.tolist(), up.tolist())
        fov = float(np.degrees(2 * np.arctan(height / 2 / fx)))
        proj = pb.computeProjectionMatrixFOV(fov, width / height, near, far)
        _, _, _, depth, seg = pb.getCameraImage(width, height, view, proj, renderer=pb.ER_TINY_RENDERER,
                                                flags=pb.ER_SEGMENTATION_MASK_OBJECT_AND_LINKINDEX,
                                                physicsClientId=c)
    finally:
        pb.disconnect(c)
    depth = np.asarray(depth, dtype=np.float64).reshape(height, width)
    seg = np.asarray(seg).reshape(height, width)
    z = far * near / (far - (far - near) * depth)
    valid = depth < 1.0 - 1e-6
    if noise:
        rng = np.random.default_rng(seed)
        z = z + rng.normal(size=z.shape) * (0.0012 + 0.0019 * (z - 0.4) ** 2)
    v, u = np.mgrid[0:height, 0:width]
    x = (u + 0.5 - width / 2) / fx * z
    y = (v + 0.5 - height / 2) / fx * z
    pts = np.stack([x, y, z], -1)[valid]
    is_object = ((seg & ((1 << 24) - 1)) == body)[valid]
    T_cw = np.linalg.inv(T_wc)
    n_c = T_cw[:3, :3] @ np.array([0.0, 0.0, 1.0])
    plane = np.append(n_c, -n_c @ T_cw[:3, 3])  # the world's z = 0, normal up, in the camera frame
    mesh_c = obj.copy()
    mesh_c.apply_transform(T_cw)
    return CameraView(pts, is_object, plane, mesh_c, T_wc)
