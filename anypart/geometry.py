"""Camera geometry on the floor every service and application stands on: the pinhole camera (intrinsics,
projection), back-projection, look-at, rigid transforms.

Frames and units: metres; the camera frame is OpenCV's (x right, y down, z forward); ``T_a_b`` maps
frame-b coordinates to frame a. Depth is distance along the camera's z; 0 means no return.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

MAX_RANGE_M = 5.0  # depth beyond this is ignored, m


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics in pixels."""

    fx: float
    fy: float
    cx: float
    cy: float

    def matrix(self) -> np.ndarray:
        return np.array([[self.fx, 0, self.cx], [0, self.fy, self.cy], [0, 0, 1]], dtype=np.float64)


def project(points: np.ndarray, K: Intrinsics) -> np.ndarray:
    """Pixel (col, row) coordinates of camera-frame points (N, 3)."""
    z = np.maximum(points[:, 2], 1e-9)
    return np.stack([points[:, 0] * K.fx / z + K.cx, points[:, 1] * K.fy / z + K.cy], axis=1)


def backproject(depth: np.ndarray, K: Intrinsics, mask: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Camera-frame points (N, 3) of valid pixels (inside ``mask`` when given) and their (row, col) indices (N, 2)."""
    valid = (depth > 0) & (depth < MAX_RANGE_M)
    if mask is not None:
        valid &= mask
    rows, cols = np.nonzero(valid)
    z = depth[rows, cols].astype(np.float64)
    x = (cols - K.cx) * z / K.fx
    y = (rows - K.cy) * z / K.fy
    return np.stack([x, y, z], axis=1), np.stack([rows, cols], axis=1)


def transform_points(T_a_b: np.ndarray, points_b: np.ndarray) -> np.ndarray:
    """Points (N, 3) in frame b -> frame a."""
    return np.asarray(points_b) @ T_a_b[:3, :3].T + T_a_b[:3, 3]


def perpendicular(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors completing each row of the unit vectors ``a`` (N, 3) to a right-handed orthonormal basis
    (u, v, a): a plane's two axes from its normal, a grasp's closing axes about its approach."""
    a = np.asarray(a, dtype=np.float64)
    helper = np.where((np.abs(a[:, 0]) < 0.9)[:, None], [[1.0, 0, 0]], [[0, 1.0, 0]])
    u = np.cross(a, helper)
    u /= np.linalg.norm(u, axis=-1, keepdims=True)
    return u, np.cross(a, u)


def look_at(eye, target, up=(0, 0, 1)) -> np.ndarray:
    """T_world_cam for an OpenCV camera at ``eye`` looking at ``target``."""
    eye, target, up = (np.asarray(v, dtype=np.float64) for v in (eye, target, up))
    z = target - eye
    z /= np.linalg.norm(z)
    x = np.cross(z, up)
    if np.linalg.norm(x) < 1e-6:
        x = np.cross(z, [0, 1, 0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3] = x, y, z, eye
    return T


def iou(a: np.ndarray, b: np.ndarray) -> float:
    """Intersection over union of two boolean masks (1.0 when both are empty)."""
    union = np.logical_or(a, b).sum()
    return float(np.logical_and(a, b).sum() / union) if union else 1.0


def box_iou(a, b) -> float:
    """Intersection over union of two boxes (x0, y0, x1, y1), pixels."""
    ix = max(0.0, min(a[2], b[2]) - max(a[0], b[0]))
    iy = max(0.0, min(a[3], b[3]) - max(a[1], b[1]))
    inter = ix * iy
    ua = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter
    return inter / ua if ua > 0 else 0.0
