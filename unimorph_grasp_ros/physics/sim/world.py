"""A persistent pybullet world: the hand (static held part + finger chains) loaded once, and a free object.

Between grasps only states are reset, so one worker pays the URDF load once; `set_object` swaps the object
(its collision shape is built once per object and kept) without touching the hand; an object on a support plane
brings the plane as a static body that collides with the hand only. Every run starts from the state saved right
after the hand was loaded (`pb.restoreState`), with object and plane bodies re-created from cached collision
shapes: re-creating the object alone dropped its contact caches but not the solver's warm-start state of the
hand's joints, and a task's run could end a few control periods differently after some other tasks (measured: one
run of ~500, after 2 of 31 predecessors; docs/verifier.md). Now the same task gives bit-identical results whatever
ran before it (tested), the results a fresh world gives. Hand parts never collide with each other (pybullet's
default for one body without self-collision); hand and object do.
"""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .bullet import pb, quiet
from .config import VerifierConfig
from .obj_io import write_obj_hulls
from .parts import HandParts

if TYPE_CHECKING:  # the object arrives pickled; sim/ itself imports only sim/
    from ..shapes.sim_object import SimObject

HAND_GROUP, OBJECT_GROUP, PLANE_GROUP = 1, 2, 4


@dataclass
class Body:
    """One hand body in the world and how its links map to URDF link names."""

    uid: int
    link_names: dict[int, str]  # pybullet link index (-1 = base) -> URDF link name
    joint_index: dict[str, int]  # actuated joint name -> pybullet joint index


class World:
    """Hand and object in a DIRECT pybullet client; `set_*` place things, `step` advances one control period."""

    def __init__(self, parts: HandParts, cfg: VerifierConfig, obj: SimObject | None = None):
        self.cfg = cfg
        self.parts = parts
        self.client = pb.connect(pb.DIRECT)
        c = self.client
        pb.setPhysicsEngineParameter(fixedTimeStep=cfg.physics_dt, numSubSteps=1,
                                     numSolverIterations=cfg.solver_iterations, deterministicOverlappingPairs=1,
                                     physicsClientId=c)
        pb.setGravity(0, 0, -cfg.gravity, physicsClientId=c)
        self.statics: dict[str, Body] = {}
        self.chains: dict[str, Body] = {}
        with tempfile.TemporaryDirectory(prefix='unimorph_world_') as tmp:
            for name, hulls in parts.meshes:
                write_obj_hulls(os.path.join(tmp, name), list(hulls))
            for part in parts.statics:
                self.statics[part.link] = self._load(tmp, f'static_{len(self.statics)}', part.urdf, part.link)
            for part in parts.chains:
                self.chains[part.root_joint] = self._load(tmp, f'chain_{len(self.chains)}', part.urdf, None)
        self.joint_slots: list[tuple[Body, int, int]] = []  # (body, pybullet index, index in parts.joint_names)
        for body in self.chains.values():
            for name, idx in body.joint_index.items():
                self.joint_slots.append((body, idx, parts.joint_names.index(name)))
        self._chain_joints = [(b.uid, list(b.joint_index.values())) for b in self.chains.values() if b.joint_index]
        self.hand_uids = {b.uid for b in (*self.statics.values(), *self.chains.values())}
        self.link_name = {(b.uid, i): n for b in (*self.statics.values(), *self.chains.values())
                          for i, n in b.link_names.items()}
        self.substeps = cfg.substeps
        self.object_uid: int | None = None
        self.object_key: str | None = None
        self.plane_uid: int | None = None
        self.plane: np.ndarray | None = None
        self._plane_shapes: dict[tuple, int] = {}
        self._shapes: dict[str, tuple] = {}
        self._loaded_state = pb.saveState(physicsClientId=c)  # the hand alone, before any run: see reset_object
        if obj is not None:
            self.set_object(obj)

    # -- construction ---------------------------------------------------------------------------------
    def _load(self, tmp: str, stem: str, urdf: str, base_name: str | None) -> Body:
        path = os.path.join(tmp, f'{stem}.urdf')
        with open(path, 'w') as f:
            f.write(urdf)
        c, cfg = self.client, self.cfg
        with quiet():
            uid = pb.loadURDF(path, useFixedBase=True, flags=pb.URDF_MERGE_FIXED_LINKS | pb.URDF_USE_INERTIA_FROM_FILE,
                              physicsClientId=c)
        names = {-1: base_name or ''}
        joints = {}
        for i in range(pb.getNumJoints(uid, physicsClientId=c)):
            info = pb.getJointInfo(uid, i, physicsClientId=c)
            names[i] = info[12].decode()
            if info[2] != pb.JOINT_FIXED:
                joints[info[1].decode()] = i
        for i in names:
            pb.setCollisionFilterGroupMask(uid, i, HAND_GROUP, OBJECT_GROUP | PLANE_GROUP, physicsClientId=c)
            pb.changeDynamics(uid, i, lateralFriction=cfg.hand_friction, spinningFriction=cfg.spinning_friction,
                              rollingFriction=cfg.rolling_friction, frictionAnchor=int(cfg.friction_anchor),
                              linearDamping=0.0, angularDamping=0.0, jointDamping=0.0, physicsClientId=c)
        if joints:  # pybullet adds velocity motors to every joint; position motors replace them per run
            idx = list(joints.values())
            pb.setJointMotorControlArray(uid, idx, pb.VELOCITY_CONTROL, forces=[0.0] * len(idx), physicsClientId=c)
        return Body(uid, names, joints)

    def set_object(self, obj: SimObject) -> None:
        """Make `obj` the object of the following runs (cheap when it already was)."""
        if obj.key == self.object_key:
            return
        if obj.key not in self._shapes:
            if len(self._shapes) >= 8:  # a node sees a new cloud per request: keep the newest few
                self._shapes.pop(next(iter(self._shapes)))
            self._shapes[obj.key] = self._object_shape(obj)
        self.object_shape, self.object_com, self.object_inertia_quat, self.object_inertia_diag = self._shapes[obj.key]
        self.mass = obj.mass(self.cfg.object_density, self.cfg.object_mass)
        self.object_key = obj.key
        self._remove_scene()  # the last run's bodies; reset_object makes this object's (and its plane's)
        plane = getattr(obj, 'support_plane', None)
        self.plane = None if plane is None else np.asarray(plane, dtype=float)

    def _add_plane(self) -> None:
        """The support plane (if the object stands on one) as a static body colliding with the hand only."""
        c = self.client
        if self.plane is None:
            return
        n = self.plane[:3]
        key = tuple(n.tolist())
        if key not in self._plane_shapes:
            self._plane_shapes[key] = pb.createCollisionShape(pb.GEOM_PLANE, planeNormal=list(key), physicsClientId=c)
        origin = (-float(self.plane[3]) * n).tolist()
        self.plane_uid = pb.createMultiBody(0, self._plane_shapes[key], basePosition=origin, physicsClientId=c)
        pb.setCollisionFilterGroupMask(self.plane_uid, -1, PLANE_GROUP, HAND_GROUP, physicsClientId=c)
        pb.changeDynamics(self.plane_uid, -1, lateralFriction=self.cfg.hand_friction, physicsClientId=c)

    def _remove_scene(self) -> None:
        """Object and plane bodies out of the world (their collision shapes stay cached)."""
        c = self.client
        for uid in (self.object_uid, self.plane_uid):
            if uid is not None:
                pb.removeBody(uid, physicsClientId=c)
        self.object_uid = self.plane_uid = None

    def plane_penetration(self) -> tuple[float, list[str]]:
        """Deepest hand overlap with the support plane (m, >= 0) and the links below it (0, [] without a plane)."""
        if self.plane_uid is None:
            return 0.0, []
        c = self.client
        pb.performCollisionDetection(physicsClientId=c)
        depth, links = 0.0, set()
        for uid in self.hand_uids:
            for pt in pb.getClosestPoints(uid, self.plane_uid, 0.0, physicsClientId=c):
                if pt[8] < 0:
                    depth = max(depth, -pt[8])
                    links.add(self.link_name.get((uid, pt[3]), '?'))
        return depth, sorted(links)

    def _object_shape(self, obj: SimObject) -> tuple:
        """Collision shape, COM and principal inertia frame of an object."""
        from scipy.spatial.transform import Rotation

        c = self.client
        com = np.asarray(obj.com, dtype=float)
        evals, evecs = np.linalg.eigh(obj.inertia_per_mass)
        if np.linalg.det(evecs) < 0:
            evecs[:, 0] = -evecs[:, 0]
        # spheres become 12-vertex hulls: pybullet's createCollisionShapeArray keeps only the first 16 children
        # (measured: a 500-sphere compound collided with 16 of them), a Wavefront file has no such limit
        pieces = list(obj.hulls) + [sphere_hull(centre, r) for centre, r in zip(obj.spheres[:, :3], obj.spheres[:, 3])]
        if not pieces:
            raise ValueError('object has no collision pieces')
        with tempfile.TemporaryDirectory(prefix='unimorph_object_') as tmp:
            path = os.path.join(tmp, 'object.obj')
            write_obj_hulls(path, pieces)
            shape = pb.createCollisionShape(pb.GEOM_MESH, fileName=path, physicsClientId=c)
        return shape, com, Rotation.from_matrix(evecs).as_quat(), np.maximum(evals, 1e-12)

    # -- per run ---------------------------------------------------------------------------------------
    def reset_object(self) -> None:
        """The world as loaded (hand state and the solver's warm-start data restored), then a fresh plane and object
        body at its own frame (= world), at rest: nothing of the last run survives."""
        c, cfg = self.client, self.cfg
        self._remove_scene()
        pb.restoreState(self._loaded_state, physicsClientId=c)
        self._add_plane()
        uid = pb.createMultiBody(self.mass, self.object_shape, basePosition=self.object_com.tolist(),
                                 baseInertialFramePosition=self.object_com.tolist(),
                                 baseInertialFrameOrientation=self.object_inertia_quat.tolist(), physicsClientId=c)
        # createMultiBody takes the COM as base position; the base frame then coincides with the object frame
        pb.resetBasePositionAndOrientation(uid, self.object_com.tolist(), self.object_inertia_quat.tolist(),
                                           physicsClientId=c)
        pb.changeDynamics(uid, -1, lateralFriction=cfg.object_friction, spinningFriction=cfg.spinning_friction,
                          rollingFriction=cfg.rolling_friction, frictionAnchor=int(cfg.friction_anchor),
                          linearDamping=0.0, angularDamping=0.0,
                          localInertiaDiagonal=(self.object_inertia_diag * self.mass).tolist(), physicsClientId=c)
        pb.setCollisionFilterGroupMask(uid, -1, OBJECT_GROUP, HAND_GROUP, physicsClientId=c)
        self.object_uid = uid

    def place_hand(self, wrist: np.ndarray, static_rel: dict[str, np.ndarray], chain_rel: dict[str, np.ndarray],
                   q: np.ndarray) -> None:
        """Wrist at `wrist` (4x4, object frame), static bodies and chain bases at their poses relative to it
        (task_builder.relative_poses), every joint at q (at rest)."""
        c = self.client
        for name, body in self.statics.items():
            _set_pose(body.uid, wrist @ static_rel[name], c)
        for name, body in self.chains.items():
            _set_pose(body.uid, wrist @ chain_rel[name], c)
        self.set_joints(q)

    def set_joints(self, q: np.ndarray) -> None:
        for body, idx, k in self.joint_slots:
            pb.resetJointState(body.uid, idx, float(q[k]), 0.0, physicsClientId=self.client)

    def drive(self, target: np.ndarray) -> None:
        """Position motors toward `target` with the configured time constant and torque limits."""
        c, cfg, forces = self.client, self.cfg, self.parts.max_force
        by_body: dict[int, list[tuple[int, int]]] = {}
        for body, idx, k in self.joint_slots:
            by_body.setdefault(body.uid, []).append((idx, k))
        for uid, rows in by_body.items():
            idx = [i for i, _ in rows]
            pb.setJointMotorControlArray(uid, idx, pb.POSITION_CONTROL,
                                         targetPositions=[float(target[k]) for _, k in rows],
                                         targetVelocities=[0.0] * len(rows), forces=[forces[k] for _, k in rows],
                                         positionGains=[cfg.position_gain(self.substeps)] * len(rows),
                                         velocityGains=[1.0] * len(rows), physicsClientId=c)

    def set_substeps(self, substeps: int, target: np.ndarray) -> None:
        """Change the physics step (time_step / substeps) mid-run; motor gains follow so the drive keeps its
        time constant."""
        if substeps != self.substeps:
            self.substeps = substeps
            pb.setPhysicsEngineParameter(fixedTimeStep=self.cfg.time_step / substeps, physicsClientId=self.client)
            self.drive(target)

    def step(self, force: np.ndarray | None = None) -> None:
        """One control period: `substeps` physics steps, the external force applied at the COM in each."""
        c = self.client
        for _ in range(self.substeps):
            if force is not None:
                pb.applyExternalForce(self.object_uid, -1, force.tolist(), self.object_position().tolist(),
                                      pb.WORLD_FRAME, physicsClientId=c)
            pb.stepSimulation(physicsClientId=c)

    # -- queries ---------------------------------------------------------------------------------------
    def object_position(self) -> np.ndarray:
        """World position of the object's COM."""
        return np.asarray(pb.getBasePositionAndOrientation(self.object_uid, physicsClientId=self.client)[0])

    def object_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """Object frame pose (position, quaternion xyzw) in the world."""
        p, q = pb.getBasePositionAndOrientation(self.object_uid, physicsClientId=self.client)
        inv_p, inv_q = pb.invertTransform(self.object_com.tolist(), self.object_inertia_quat.tolist())
        pos, quat = pb.multiplyTransforms(p, q, inv_p, inv_q)
        return np.asarray(pos), np.asarray(quat)

    def joint_positions(self) -> np.ndarray:
        q = np.zeros(len(self.parts.joint_names))
        for body, idx, k in self.joint_slots:
            q[k] = pb.getJointState(body.uid, idx, physicsClientId=self.client)[0]
        return q

    def contacts(self) -> list[tuple[str, float]]:
        """(hand link, normal force) for every hand-object contact point now."""
        out = []
        for pt in pb.getContactPoints(bodyA=self.object_uid, physicsClientId=self.client):
            if pt[2] in self.hand_uids:
                out.append((self.link_name.get((pt[2], pt[4]), '?'), float(pt[9])))
        return out

    def rest_reading(self, speed: float, joint_speed: float) -> tuple[bool, np.ndarray]:
        """What the settle tests need every control period, from one read of the object and of each chain:
        - at rest: object slower than `speed` (m/s, and `speed` / 0.05 m in rad/s) and every joint slower than
          `joint_speed` (rad/s);
        - where things are: the object's COM and two points 5 cm from it along its own x and y axes (so rotation
          counts as the motion of a point 5 cm out, as in the speed test), then every joint.
        Plain floats until the one array: this runs ~10^4 times per request (a third of the settle cost before)."""
        c = self.client
        (px, py, pz), (x, y, z, w) = pb.getBasePositionAndOrientation(self.object_uid, physicsClientId=c)
        lin, ang = pb.getBaseVelocity(self.object_uid, physicsClientId=c)
        rest = (lin[0] * lin[0] + lin[1] * lin[1] + lin[2] * lin[2] <= speed * speed
                and ang[0] * ang[0] + ang[1] * ang[1] + ang[2] * ang[2] <= (speed / 0.05) ** 2)
        r = 0.05  # the rotation's first two columns, scaled to the 5 cm lever
        out = [px, py, pz,
               px + r * (1 - 2 * (y * y + z * z)), py + r * 2 * (x * y + z * w), pz + r * 2 * (x * z - y * w),
               px + r * 2 * (x * y - z * w), py + r * (1 - 2 * (x * x + z * z)), pz + r * 2 * (y * z + x * w)]
        for states in self._chain_joint_states():
            for s in states:
                out.append(s[0])
                rest = rest and abs(s[1]) <= joint_speed
        return rest, np.array(out)

    def _chain_joint_states(self):
        """pybullet joint states (position, velocity, ...) of each finger chain's actuated joints."""
        for uid, idx in self._chain_joints:
            yield pb.getJointStates(uid, idx, physicsClientId=self.client)

    def in_contact(self) -> bool:
        return any(pt[2] in self.hand_uids
                   for pt in pb.getContactPoints(bodyA=self.object_uid, physicsClientId=self.client))

    def closest_points(self, reach: float, body: int | None = None, link: int | None = None) -> list[tuple[str, float]]:
        """(hand link, signed distance; negative = overlap) of every hand-object point pair closer than `reach`,
        from a fresh collision pass; optionally only for one hand body (uid) and one of its links."""
        c = self.client
        pb.performCollisionDetection(physicsClientId=c)
        kw = {} if link is None else {'linkIndexA': link}
        out = []
        for uid in ([body] if body is not None else self.hand_uids):
            for pt in pb.getClosestPoints(uid, self.object_uid, reach, physicsClientId=c, **kw):
                out.append((self.link_name.get((uid, pt[3]), '?'), pt[8]))
        return out

    def penetration(self, margin: float = 0.0) -> tuple[float, list[str]]:
        """Deepest hand-object overlap (m, >= 0) and the links that overlap."""
        depth, links = 0.0, set()
        for name, d in self.closest_points(margin):
            if d < 0:
                depth = max(depth, -d)
                links.add(name)
        return depth, sorted(links)

    def close(self) -> None:
        if self.client is not None and pb.isConnected(self.client):
            pb.disconnect(self.client)
        self.client = None

    def __del__(self):
        try:
            self.close()
        except Exception:  # interpreter shutdown
            pass


_ICOSAHEDRON = None


def sphere_hull(centre: np.ndarray, radius: float) -> np.ndarray:
    """Icosahedron vertices whose mean of in- and circumradius is `radius`."""
    global _ICOSAHEDRON
    if _ICOSAHEDRON is None:
        import trimesh

        v = np.asarray(trimesh.creation.icosahedron().vertices)
        _ICOSAHEDRON = v / np.linalg.norm(v, axis=1, keepdims=True) / (0.5 * (1 + 0.7947))
    return centre + radius * _ICOSAHEDRON


def _set_pose(uid: int, T: np.ndarray, client: int) -> None:
    from scipy.spatial.transform import Rotation

    pb.resetBasePositionAndOrientation(uid, T[:3, 3].tolist(), Rotation.from_matrix(T[:3, :3]).as_quat().tolist(),
                                       physicsClientId=client)
