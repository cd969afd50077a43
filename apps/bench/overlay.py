"""Pictures people would rather look at than read: box, part mask and grasps drawn on the image."""
from __future__ import annotations

import cv2
import numpy as np

from anypart.geometry import Intrinsics, project
from anypart.hand import FINGER_Z
from anypart.grasps import GraspSet

FINGER_BASE_Z = FINGER_Z[0]  # TCP frame, metres
HAND_Z = -0.105  # the hand frame's origin, behind the TCP


def gripper_polyline(T: np.ndarray, width: float) -> np.ndarray:
    """Panda gripper outline in the grasp's frame: finger tips, finger bases, and the stem to the hand."""
    h = width / 2
    pts = np.array([[0, -h, 0], [0, -h, FINGER_BASE_Z], [0, h, FINGER_BASE_Z], [0, h, 0],
                    [0, 0, FINGER_BASE_Z], [0, 0, HAND_Z]])
    return pts @ T[:3, :3].T + T[:3, 3]


def draw_overlay(rgb: np.ndarray, K: Intrinsics, mask: np.ndarray | None = None,
                 box: tuple[float, float, float, float] | None = None, grasps: GraspSet | None = None,
                 top: int = 5, label: str = "") -> np.ndarray:
    img = np.ascontiguousarray(rgb.copy())
    if mask is not None and mask.shape == img.shape[:2] and mask.any():
        tint = np.array([255, 0, 255], np.float32)
        img[mask] = (0.55 * img[mask] + 0.45 * tint).astype(np.uint8)
        contours, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        cv2.drawContours(img, contours, -1, (255, 0, 255), 1)
    if box is not None:
        x0, y0, x1, y1 = (int(round(v)) for v in box)
        cv2.rectangle(img, (x0, y0), (x1, y1), (0, 255, 0), 2)
        if label:
            cv2.putText(img, label, (x0, max(12, y0 - 4)), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 255, 0), 1)
    if grasps is not None and len(grasps):
        n = min(top, len(grasps))
        for i in reversed(range(n)):  # best drawn last, on top
            color = (255, 60, 0) if i == 0 else (255, 200, 0)
            uv = project(gripper_polyline(grasps.poses[i], grasps.widths[i]), K).round().astype(np.int32)
            cv2.polylines(img, [uv[:4]], False, color, 2 if i == 0 else 1, cv2.LINE_AA)
            cv2.line(img, tuple(uv[4]), tuple(uv[5]), color, 2 if i == 0 else 1, cv2.LINE_AA)
    return img


def save_rgb(path: str, rgb: np.ndarray) -> None:
    cv2.imwrite(path, cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
