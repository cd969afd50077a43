"""The simulated world: pybullet (DIRECT, seeded), a table, the Panda with its gripper, the wrist camera.

World frame = robot base frame (panda_link0), table top at z = 0, metres. The fingers are coupled
by a gear constraint (the URDF's mimic tag is ignored by pybullet) and squeeze with a set force.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from anypart.grasps import quat_from_matrix
from anypart.hand import GRIP_FORCE_N, MAX_OPENING_M
from anypart.robot.camera import CameraSpec

from anypart.robot.panda import Q_READY, urdf_path

ARM_JOINTS = list(range(7))
FINGER_JOINTS = (9, 10)
HAND_LINK, TCP_LINK = 8, 11
FINGER_FORCE_N = GRIP_FORCE_N / 2  # N per finger: the Panda gripper's continuous force shared by the fingers
FRICTION = 1.0  # the table and the finger pads (objects carry their own in their URDF <contact>)
# torsional friction of the table top, m (Bullet: torque limit = (this x the object's friction + the object's
# spinning friction x 1.0) x normal force): an object's footprint resists turning in place, as a real one's does
TABLE_SPINNING_FRICTION_M = 0.005
TABLE_ROLLING_FRICTION_M = 0.002  # rolling resistance, the same way: a round handle rocks to rest instead of rolling on
TABLE_SIZE = (1.2, 1.4, 0.05)  # m
TABLE_CENTER_X = 0.45  # m
REST_CLEARANCE_M = 0.001  # an object's lowest point starts this far above the table top
REST_MAX_TILT_DEG = 20.0  # settling may turn an object at most this much (more: it fell over)
REST_MAX_SHIFT_M = 0.03  # ... and move it at most this far across the table (more: it rolled or slid away)
REST_WINDOW_STEPS = 60  # the last 0.25 s of settling: an object at rest ...
REST_MAX_DRIFT_M = 0.002  # ... moves less than this in it ...
REST_MAX_TURN_DEG = 2.0  # ... and turns less than this (an instant's velocity spikes in contact jitter)


class ObjectRestError(RuntimeError):
    """An object that does not rest where it was placed: it fell over, rolled away or left the table."""




@dataclass
class PlacedObject:
    spec: "ObjectSpec"  # anypart.robot.objects.ObjectSpec (not imported: the objects package stands on the sim)
    body: int
    links: dict[int, str] = field(default_factory=dict)  # link index (-1 base) -> part name

    def part_links(self, part: str) -> frozenset[int]:
        """The link indices of a named part."""
        return frozenset(l for l, n in self.links.items() if n == part)


class SimWorld:
    def __init__(self, camera: CameraSpec | None = None, seed: int = 0, gravity: float = -9.81, robot: bool = True):
        import pybullet as p
        import pybullet_data

        self.p = p
        self.cid = p.connect(p.DIRECT)
        self.camera = camera or CameraSpec()
        self.rng = np.random.default_rng(seed)
        p.resetSimulation(physicsClientId=self.cid)
        p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=self.cid)
        p.setGravity(0, 0, gravity, physicsClientId=self.cid)
        p.setTimeStep(1.0 / 240.0, physicsClientId=self.cid)
        half = [s / 2 for s in TABLE_SIZE]
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=self.cid)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=[0.67, 0.59, 0.47, 1],
                                  physicsClientId=self.cid)
        self.table = p.createMultiBody(0, col, vis, [TABLE_CENTER_X, 0, -half[2]], physicsClientId=self.cid)
        p.changeDynamics(self.table, -1, lateralFriction=FRICTION, spinningFriction=TABLE_SPINNING_FRICTION_M,
                         rollingFriction=TABLE_ROLLING_FRICTION_M, physicsClientId=self.cid)
        self.objects: list[PlacedObject] = []
        self._textures: dict[str, int] = {}  # texture file -> pybullet texture id
        if not robot:  # a scene without the Panda (training renders)
            self.robot = None
            return
        self.robot = p.loadURDF(urdf_path(), [0, 0, 0], useFixedBase=True,
                                flags=p.URDF_USE_SELF_COLLISION_EXCLUDE_PARENT, physicsClientId=self.cid)
        c = p.createConstraint(self.robot, FINGER_JOINTS[0], self.robot, FINGER_JOINTS[1], p.JOINT_GEAR, [1, 0, 0],
                               [0, 0, 0], [0, 0, 0], physicsClientId=self.cid)
        p.changeConstraint(c, gearRatio=-1, erp=0.1, maxForce=50, physicsClientId=self.cid)
        for j in FINGER_JOINTS:
            p.changeDynamics(self.robot, j, lateralFriction=FRICTION, spinningFriction=0.001,
                             physicsClientId=self.cid)
        # the hand's visual mesh right at the camera makes TinyRenderer frames take ~20 s: hide it
        for link in (HAND_LINK, *FINGER_JOINTS):
            p.changeVisualShape(self.robot, link, rgbaColor=[0, 0, 0, 0], physicsClientId=self.cid)
        self.reset_arm(Q_READY)

    # ------------------------------------------------------------------ state
    def close(self) -> None:
        if self.cid is not None:
            self.p.disconnect(self.cid)
            self.cid = None

    def reset_arm(self, q: np.ndarray, opening_m: float = MAX_OPENING_M) -> None:
        p = self.p
        for j, v in zip(ARM_JOINTS, q):
            p.resetJointState(self.robot, j, float(v), physicsClientId=self.cid)
            p.setJointMotorControl2(self.robot, j, p.POSITION_CONTROL, targetPosition=float(v), force=300,
                                    physicsClientId=self.cid)
        for j in FINGER_JOINTS:
            p.resetJointState(self.robot, j, opening_m / 2, physicsClientId=self.cid)
        self.set_gripper(opening_m)

    def q(self) -> np.ndarray:
        return np.array([self.p.getJointState(self.robot, j, physicsClientId=self.cid)[0] for j in ARM_JOINTS])

    def finger_opening(self) -> float:
        return float(sum(self.p.getJointState(self.robot, j, physicsClientId=self.cid)[0] for j in FINGER_JOINTS))

    def link_pose(self, link: int) -> np.ndarray:
        ls = self.p.getLinkState(self.robot, link, computeForwardKinematics=True, physicsClientId=self.cid)
        T = np.eye(4)
        T[:3, :3] = np.array(self.p.getMatrixFromQuaternion(ls[5])).reshape(3, 3)
        T[:3, 3] = ls[4]
        return T

    def T_base_cam(self) -> np.ndarray:
        return self.link_pose(HAND_LINK) @ self.camera.T_hand_cam

    # ------------------------------------------------------------------ objects
    def add_object(self, spec: ObjectSpec, xy: tuple[float, float], yaw: float,
                   rest_quat: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)) -> PlacedObject:
        """Load an object URDF resting at (x, y) on the table: turned by ``rest_quat`` (x, y, z, w: a resting
        orientation of the object's own frame) and then by yaw (rad) about the vertical, and lowered so that
        its lowest point (the axis-aligned bounds of every link) is 1 mm above the table top, wherever the
        file's frame lies. Its friction comes from the file. Call :meth:`settle_objects` once all are placed."""
        p = self.p
        quat = p.multiplyTransforms([0, 0, 0], p.getQuaternionFromEuler([0, 0, yaw]), [0, 0, 0], rest_quat)[1]
        body = p.loadURDF(spec.path, [xy[0], xy[1], 1.0], quat, physicsClientId=self.cid)
        z_low = self.lowest_point(body)
        pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=self.cid)  # the centre of mass
        p.resetBasePositionAndOrientation(body, [pos[0], pos[1], pos[2] - z_low + REST_CLEARANCE_M], orn,
                                          physicsClientId=self.cid)
        links = {-1: p.getBodyInfo(body, physicsClientId=self.cid)[0].decode()}
        for j in range(p.getNumJoints(body, physicsClientId=self.cid)):
            links[j] = p.getJointInfo(body, j, physicsClientId=self.cid)[12].decode()
        self._apply_textures(body, spec.path, links)
        obj = PlacedObject(spec, body, links)
        self.objects.append(obj)
        return obj

    def _apply_textures(self, body: int, urdf_path: str, links: dict[int, str]) -> None:
        """The URDF's ``<material><texture filename>`` on links whose visuals are all meshes (pybullet's URDF
        loader ignores textures; primitives have no texture coordinates). The texture's own colours show."""
        import os
        import xml.etree.ElementTree as ET

        p = self.p
        by_name = {}
        for link in ET.parse(urdf_path).getroot().findall("link"):
            vis = link.findall("visual")
            tex = [v.find("material/texture") for v in vis]
            if vis and all(t is not None for t in tex) and all(v.find("geometry/mesh") is not None for v in vis):
                by_name[link.get("name")] = os.path.join(os.path.dirname(urdf_path), tex[0].get("filename"))
        for index, name in links.items():
            f = by_name.get(name)
            if f and os.path.exists(f):
                if f not in self._textures:
                    self._textures[f] = p.loadTexture(f, physicsClientId=self.cid)
                p.changeVisualShape(body, index, textureUniqueId=self._textures[f], rgbaColor=[1, 1, 1, 1],
                                    physicsClientId=self.cid)

    def aabb(self, body: int) -> tuple[np.ndarray, np.ndarray]:
        """A posed body's axis-aligned bounds over all its links, (lo, hi), world frame, m."""
        p = self.p
        boxes = [p.getAABB(body, link, physicsClientId=self.cid)
                 for link in range(-1, p.getNumJoints(body, physicsClientId=self.cid))]
        return np.min([b[0] for b in boxes], 0), np.max([b[1] for b in boxes], 0)

    def mass_properties(self, body: int) -> tuple[float, np.ndarray]:
        """A body's true mass (kg) and centre of mass (world frame, m) over all its links."""
        p, cid = self.p, self.cid
        masses, coms = [], []
        for link in range(-1, p.getNumJoints(body, physicsClientId=cid)):
            masses.append(p.getDynamicsInfo(body, link, physicsClientId=cid)[0])
            coms.append(p.getBasePositionAndOrientation(body, physicsClientId=cid)[0] if link == -1 else
                        p.getLinkState(body, link, computeForwardKinematics=True, physicsClientId=cid)[0])
        masses = np.asarray(masses, dtype=np.float64)
        total = float(masses.sum())
        return total, (masses[:, None] * np.asarray(coms)).sum(0) / max(total, 1e-12)

    def hand_load(self, steps: int = 24) -> np.ndarray:
        """What an ideal wrist force-torque sensor, tared with the hand empty, reads now: the wrench the bodies
        between the fingers load the hand with, ``[F (3) N, M (3) N m]`` in the world frame, the moment about the
        TCP, averaged over ``steps`` simulation steps (0.1 s at 24). Each such body's weight at its centre of mass
        less what its other contacts (the table, other objects) carry of it, at rest: a sensor reading made from
        the physics state, as a render makes the depth image; the robot reads it through
        :meth:`anypart.robot.robot.SimRobot.wrench`, never the states behind it."""
        p, cid = self.p, self.cid
        g = np.array(p.getPhysicsEngineParameters(physicsClientId=cid)["gravityAccelerationZ"] * np.array([0, 0, 1.0]))
        acc = np.zeros(6)
        for _ in range(max(1, steps)):
            p.stepSimulation(physicsClientId=cid)
            o = self.link_pose(TCP_LINK)[:3, 3]
            held = {c[2] for j in FINGER_JOINTS for c in p.getContactPoints(bodyA=self.robot, linkIndexA=j,
                                                                              physicsClientId=cid)
                    if c[2] != self.robot}
            w = np.zeros(6)
            for body in held:
                m, com = self.mass_properties(body)
                f = m * g
                w += np.r_[f, np.cross(com - o, f)]
                for c in p.getContactPoints(bodyA=body, physicsClientId=cid):
                    if c[2] == self.robot:
                        continue
                    # the force on ``body`` from the other body: normal (contactNormalOnB points from B to A)
                    # and the two friction directions
                    f = c[9] * np.asarray(c[7]) + c[10] * np.asarray(c[11]) + c[12] * np.asarray(c[13])
                    w += np.r_[f, np.cross(np.asarray(c[5]) - o, f)]
            acc += w
        return acc / max(1, steps)

    def lowest_point(self, body: int) -> float:
        """The lowest point of a posed body (its links' axis-aligned bounds), m above the table top."""
        return float(self.aabb(body)[0][2])

    def settle(self, steps: int = 120) -> None:
        for _ in range(steps):
            self.p.stepSimulation(physicsClientId=self.cid)

    def settle_objects(self, steps: int = 240, objects: list[PlacedObject] | None = None) -> list[dict]:
        """Let the placed objects settle; each must stay where it was put. Returns each one's settled pose
        (``{"name", "position_m", "quat_xyzw"}`` of its URDF frame); raises :class:`ObjectRestError` naming
        every object that fell over (tilted more than ``REST_MAX_TILT_DEG``), rolled or slid away (more
        than ``REST_MAX_SHIFT_M``), left the table or is still moving."""
        p = self.p
        objs = list(self.objects if objects is None else objects)
        before = {o.body: self.base_frame(o) for o in objs}
        self.settle(max(steps - REST_WINDOW_STEPS, 0))
        late = {o.body: self.base_frame(o) for o in objs}  # still moving: it moved in the last window
        self.settle(min(steps, REST_WINDOW_STEPS))
        problems, poses = [], []
        x0, x1 = TABLE_CENTER_X - TABLE_SIZE[0] / 2, TABLE_CENTER_X + TABLE_SIZE[0] / 2
        for o in objs:
            T0, T1 = before[o.body], self.base_frame(o)
            shift = float(np.linalg.norm(T1[:2, 3] - T0[:2, 3]))
            cos = np.clip((np.trace(T0[:3, :3].T @ T1[:3, :3]) - 1) / 2, -1.0, 1.0)
            turn_total = float(np.degrees(np.arccos(cos)))  # any rotation, spin about the vertical included
            up0, up1 = T0[:3, :3].T @ [0, 0, 1.0], T1[:3, :3].T @ [0, 0, 1.0]
            tilt = float(np.degrees(np.arccos(np.clip(up0 @ up1, -1.0, 1.0))))  # its up direction, in its own frame
            drift = float(np.linalg.norm(T1[:3, 3] - late[o.body][:3, 3]))
            turn = float(np.degrees(np.arccos(np.clip((np.trace(late[o.body][:3, :3].T @ T1[:3, :3]) - 1) / 2, -1, 1))))
            low = self.lowest_point(o.body)
            on_table = x0 <= T1[0, 3] <= x1 and abs(T1[1, 3]) <= TABLE_SIZE[1] / 2 and low > -0.01
            why = ("left the table" if not on_table else
                   f"fell over (tilted {tilt:.0f} deg)" if tilt > REST_MAX_TILT_DEG else
                   f"turned {turn_total:.0f} deg in place" if turn_total > REST_MAX_TILT_DEG else
                   f"rolled or slid {100 * shift:.1f} cm" if shift > REST_MAX_SHIFT_M else
                   f"is still moving ({1000 * drift:.1f} mm, {turn:.1f} deg in the last "
                   f"{REST_WINDOW_STEPS / 240:.2f} s)" if drift > REST_MAX_DRIFT_M or turn > REST_MAX_TURN_DEG else "")
            if why:
                problems.append(f"{o.spec.name!r} ({o.spec.path}) {why}")
            quat = quat_from_matrix(T1[:3, :3])
            poses.append({"name": o.spec.name, "position_m": [round(float(v), 5) for v in T1[:3, 3]],
                          "quat_xyzw": [round(float(v), 6) for v in quat]})
        if problems:
            raise ObjectRestError("objects that do not rest on the table: " + "; ".join(problems))
        return poses

    def object_height(self, obj: PlacedObject) -> float:
        """Height of the object's URDF base frame above the table, m (not its centre of mass)."""
        return float(self.base_frame(obj)[2, 3])

    def base_frame(self, obj: PlacedObject) -> np.ndarray:
        p = self.p
        pos, orn = p.getBasePositionAndOrientation(obj.body, physicsClientId=self.cid)  # the centre of mass
        local = p.getDynamicsInfo(obj.body, -1, physicsClientId=self.cid)[3]  # inertial frame in the link frame
        T_w_com = np.eye(4)
        T_w_com[:3, :3] = np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)
        T_w_com[:3, 3] = pos
        T_link_com = np.eye(4)
        T_link_com[:3, 3] = local
        return T_w_com @ np.linalg.inv(T_link_com)

    def set_object_pose(self, obj: PlacedObject, position_m, quat_xyzw) -> None:
        """Put an object's URDF frame at a pose (world frame, as :meth:`settle_objects` reports it), at rest."""
        p = self.p
        local = np.asarray(p.getDynamicsInfo(obj.body, -1, physicsClientId=self.cid)[3])  # inertial in the link
        R = np.array(p.getMatrixFromQuaternion(list(quat_xyzw))).reshape(3, 3)
        com = np.asarray(position_m, dtype=np.float64) + R @ local
        p.resetBasePositionAndOrientation(obj.body, com.tolist(), list(quat_xyzw), physicsClientId=self.cid)
        p.resetBaseVelocity(obj.body, [0, 0, 0], [0, 0, 0], physicsClientId=self.cid)

    # ------------------------------------------------------------------ camera
    def capture(self) -> dict:
        """The wrist camera's frame: RGB (H x W x 3 uint8), metric depth (H x W float32, m), part labels, K, T_base_cam."""
        cam = self.camera
        return self.render(self.T_base_cam(), cam.K, cam.width, cam.height)

    def render(self, T: np.ndarray, K, w: int, h: int, light: dict | None = None) -> dict:
        """A frame from any camera pose T (base frame, OpenCV axes) with intrinsics K; ``light``: pybullet's
        lightDirection / lightColor / lightAmbientCoeff / lightDiffuseCoeff / lightSpecularCoeff / shadow."""
        p = self.p
        cam = self.camera
        eye = T[:3, 3]
        fwd = T[:3, 2]
        up = -T[:3, 1]  # OpenCV y points down
        view = p.computeViewMatrix(eye.tolist(), (eye + fwd).tolist(), up.tolist())
        n, f = cam.near_m, cam.far_m
        fov_y = 2 * np.degrees(np.arctan(h / (2 * K.fy)))
        proj = p.computeProjectionMatrixFOV(fov_y, w / h, n, f)
        _, _, rgba, zbuf, seg = p.getCameraImage(
            w, h, view, proj, renderer=p.ER_TINY_RENDERER,
            flags=p.ER_SEGMENTATION_MASK_OBJECT_AND_LINKINDEX, physicsClientId=self.cid, **(light or {}))
        rgb = np.asarray(rgba, np.uint8).reshape(h, w, 4)[:, :, :3].copy()
        zbuf = np.asarray(zbuf, np.float32).reshape(h, w)
        depth = (f * n / (f - (f - n) * zbuf)).astype(np.float32)  # exact metric z
        depth[zbuf >= 1.0] = 0.0
        seg = np.asarray(seg, np.int64).reshape(h, w)
        body = np.where(seg >= 0, seg & ((1 << 24) - 1), -1)
        link = np.where(seg >= 0, (seg >> 24) - 1, -2)
        return {"rgb": rgb, "depth": depth, "body": body, "link": link, "K": K, "T_base_cam": T}

    def part_mask(self, frame: dict, obj: PlacedObject, part: str) -> np.ndarray:
        return (frame["body"] == obj.body) & np.isin(frame["link"], list(obj.part_links(part)))

    # ------------------------------------------------------------------ actuation
    def set_gripper(self, opening_m: float, force_n: float = FINGER_FORCE_N) -> None:
        for j in FINGER_JOINTS:
            self.p.setJointMotorControl2(self.robot, j, self.p.POSITION_CONTROL, targetPosition=opening_m / 2,
                                         force=force_n, physicsClientId=self.cid)

    def follow(self, q_traj: np.ndarray, settle_steps: int = 30) -> None:
        """Stream joint targets at 240 Hz (position control), one per simulation step."""
        p = self.p
        for q in q_traj:
            p.setJointMotorControlArray(self.robot, ARM_JOINTS, p.POSITION_CONTROL, targetPositions=q.tolist(),
                                        forces=[87] * 4 + [12] * 3, physicsClientId=self.cid)
            p.stepSimulation(physicsClientId=self.cid)
        self.settle(settle_steps)

    def close_gripper(self, steps: int = 150, force_n: float = FINGER_FORCE_N) -> None:
        self.set_gripper(0.0, force_n)
        self.settle(steps)

    def finger_contacts(self) -> set[tuple[int, int]]:
        """(body, link) pairs touched by both fingers."""
        p = self.p
        sets = []
        for j in FINGER_JOINTS:
            pts = p.getContactPoints(bodyA=self.robot, linkIndexA=j, physicsClientId=self.cid)
            sets.append({(c[2], c[4]) for c in pts if c[2] != self.robot})
        return sets[0] & sets[1]

    def finger_contact_points(self) -> np.ndarray:
        """Where the fingers touch other bodies now, (N, 3) base frame, m (judging and display only)."""
        pts = [c[5] for j in FINGER_JOINTS
               for c in self.p.getContactPoints(bodyA=self.robot, linkIndexA=j, physicsClientId=self.cid)
               if c[2] != self.robot]
        return np.asarray(pts, dtype=np.float64).reshape(-1, 3)

    def robot_collisions(self, exclude_fingers: bool = False) -> list[tuple[int, int, int]]:
        """(robot link, other body, other link) in contact now (after collision detection)."""
        p = self.p
        p.performCollisionDetection(physicsClientId=self.cid)
        out = []
        for c in p.getContactPoints(bodyA=self.robot, physicsClientId=self.cid):
            if c[2] == self.robot or c[8] > 0.0005:
                continue
            if exclude_fingers and c[3] in FINGER_JOINTS:
                continue
            out.append((c[3], c[2], c[4]))
        return out
