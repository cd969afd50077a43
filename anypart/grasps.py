"""The one grasp convention, and the array type grasps travel in.

Convention (the Panda TCP, ``panda_grasptarget``): origin between the fingertips,
z = approach direction (from the hand into the object), y = closing direction of the
fingers, x = y cross z. Width is the opening in metres, clipped to [0, ``anypart.hand.MAX_OPENING_M``].
A grasp is symmetric under a 180-degree turn about z (the fingers swap).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from anypart.v1 import common_pb2 as pb


MIN_MASK_PIXELS = 5  # a part mask needs this many pixels with valid depth: the orchestrator and the grasp stage alike

def grasp_frame(approach: np.ndarray, closing: np.ndarray, center: np.ndarray) -> np.ndarray:
    """A 4x4 TCP pose from an approach vector (z) and a closing vector (y, orthogonalised).

    The result is asserted orthonormal and right-handed.
    """
    z = np.asarray(approach, dtype=np.float64)
    z = z / np.linalg.norm(z)
    y = np.asarray(closing, dtype=np.float64)
    y = y - z * np.dot(y, z)
    n = np.linalg.norm(y)
    if n < 1e-9:
        raise ValueError("closing vector is parallel to the approach vector")
    y = y / n
    x = np.cross(y, z)
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3] = x, y, z, center
    R = T[:3, :3]
    assert np.allclose(R.T @ R, np.eye(3), atol=1e-9) and np.linalg.det(R) > 0
    return T


def stack_poses(R: np.ndarray, t: np.ndarray) -> np.ndarray:
    """(N, 4, 4) poses from rotations (N, 3, 3) and translations (N, 3)."""
    poses = np.tile(np.eye(4), (len(R), 1, 1))
    poses[:, :3, :3], poses[:, :3, 3] = R, t
    return poses


def quat_from_matrix(R: np.ndarray) -> np.ndarray:
    """Unit quaternion (x, y, z, w) of a 3x3 rotation, w >= 0."""
    R = np.asarray(R, dtype=np.float64)
    m00, m11, m22 = R[0, 0], R[1, 1], R[2, 2]
    tr = m00 + m11 + m22
    if tr > 0:
        s = np.sqrt(tr + 1.0) * 2
        q = [(R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s, 0.25 * s]
    elif m00 > m11 and m00 > m22:
        s = np.sqrt(1.0 + m00 - m11 - m22) * 2
        q = [0.25 * s, (R[0, 1] + R[1, 0]) / s, (R[0, 2] + R[2, 0]) / s, (R[2, 1] - R[1, 2]) / s]
    elif m11 > m22:
        s = np.sqrt(1.0 + m11 - m00 - m22) * 2
        q = [(R[0, 1] + R[1, 0]) / s, 0.25 * s, (R[1, 2] + R[2, 1]) / s, (R[0, 2] - R[2, 0]) / s]
    else:
        s = np.sqrt(1.0 + m22 - m00 - m11) * 2
        q = [(R[0, 2] + R[2, 0]) / s, (R[1, 2] + R[2, 1]) / s, 0.25 * s, (R[1, 0] - R[0, 1]) / s]
    q = np.array(q)
    q /= np.linalg.norm(q)
    return -q if q[3] < 0 else q


def matrix_from_quat(q: np.ndarray) -> np.ndarray:
    x, y, z, w = np.asarray(q, dtype=np.float64) / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


@dataclass
class GraspSet:
    """N grasps in one frame: TCP poses (N, 4, 4), widths (N,) m, scores (N,), contacts (N, 2, 3) m, and each one's
    torque ratio (N,): the object's estimated gravity torque about the closing axis over what the pads hold there
    (``anypart.grasp.quality.torque_ratio``; 0 where not estimated)."""

    poses: np.ndarray = field(default_factory=lambda: np.zeros((0, 4, 4)))
    widths: np.ndarray = field(default_factory=lambda: np.zeros(0))
    scores: np.ndarray = field(default_factory=lambda: np.zeros(0))
    contacts: np.ndarray = field(default_factory=lambda: np.zeros((0, 2, 3)))
    torque_ratio: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.torque_ratio is None:
            self.torque_ratio = np.zeros(len(self.poses))
        elif len(self.torque_ratio) != len(self.poses):
            raise ValueError(f"{len(self.torque_ratio)} torque ratios for {len(self.poses)} grasps")

    def __len__(self) -> int:
        return int(self.poses.shape[0])

    def take(self, idx) -> "GraspSet":
        idx = np.asarray(idx, dtype=np.int64)
        return GraspSet(self.poses[idx], self.widths[idx], self.scores[idx], self.contacts[idx], self.torque_ratio[idx])

    def sorted(self) -> "GraspSet":
        return self.take(np.argsort(-self.scores, kind="stable"))

    @staticmethod
    def concat(sets: list["GraspSet"]) -> "GraspSet":
        sets = [s for s in sets if len(s)]
        if not sets:
            return GraspSet()
        return GraspSet(*(np.concatenate([getattr(s, f) for s in sets])
                          for f in ("poses", "widths", "scores", "contacts", "torque_ratio")))

    def transformed(self, T: np.ndarray) -> "GraspSet":
        """The same grasps expressed in another frame: ``T`` maps this frame to that one."""
        poses = T[None] @ self.poses
        c = self.contacts @ T[:3, :3].T + T[:3, 3]
        return GraspSet(poses, self.widths.copy(), self.scores.copy(), c, self.torque_ratio.copy())


def _vec(v) -> pb.Vec3:
    return pb.Vec3(x=float(v[0]), y=float(v[1]), z=float(v[2]))


def _pose(T: np.ndarray) -> pb.Pose:
    q = quat_from_matrix(T[:3, :3])
    return pb.Pose(position=_vec(T[:3, 3]), qx=q[0], qy=q[1], qz=q[2], qw=q[3])


def to_proto(grasps: GraspSet, T_base_cam: np.ndarray | None = None) -> list[pb.Grasp]:
    out = []
    base = grasps.transformed(T_base_cam) if T_base_cam is not None else None
    for i in range(len(grasps)):
        g = pb.Grasp(
            pose_cam=_pose(grasps.poses[i]),
            width=float(grasps.widths[i]),
            score=float(grasps.scores[i]),
            approach_cam=_vec(grasps.poses[i][:3, 2]),
            contact_a_cam=_vec(grasps.contacts[i, 0]),
            contact_b_cam=_vec(grasps.contacts[i, 1]),
            torque_ratio=float(grasps.torque_ratio[i]),
        )
        if base is not None:
            g.pose_base.CopyFrom(_pose(base.poses[i]))
            g.has_pose_base = True
        out.append(g)
    return out


def pose_matrix(p: pb.Pose) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = matrix_from_quat([p.qx, p.qy, p.qz, p.qw])
    T[:3, 3] = [p.position.x, p.position.y, p.position.z]
    return T


def from_proto(grasps: list[pb.Grasp], frame: str = "cam") -> GraspSet:
    """Grasps from messages, in the camera frame or (``frame="base"``) the base frame, contacts included."""
    if not grasps:
        return GraspSet()
    poses_cam = np.stack([pose_matrix(g.pose_cam) for g in grasps])
    contacts = np.array([[[g.contact_a_cam.x, g.contact_a_cam.y, g.contact_a_cam.z],
                          [g.contact_b_cam.x, g.contact_b_cam.y, g.contact_b_cam.z]] for g in grasps])
    poses = poses_cam
    if frame == "base":
        poses = np.stack([pose_matrix(g.pose_base) for g in grasps])
        T_base_cam = poses @ np.linalg.inv(poses_cam)  # the same transform for every grasp
        contacts = np.einsum("nij,nkj->nki", T_base_cam[:, :3, :3], contacts) + T_base_cam[:, None, :3, 3]
    return GraspSet(poses, np.array([g.width for g in grasps]), np.array([g.score for g in grasps]), contacts,
                    np.array([g.torque_ratio for g in grasps]))
