"""The frame that crashed the grasp server (issue 12): exact depth of a table plane and a box, seen straight down."""
from __future__ import annotations

import numpy as np

from anypart.codec import Intrinsics

K = Intrinsics(600.0, 600.0, 320.0, 240.0)


def plane_and_box(width: int = 640, height: int = 480, plane_m: float = 0.60, box_m=(0.05, 0.08, 0.07)):
    """float32 depth (ray cast, no noise) of a plane at plane_m and a box (x, y, height) centred on the optical
    axis, and the box top's mask."""
    cols, rows = np.meshgrid(np.arange(width), np.arange(height))
    x = (cols - K.cx) / K.fx  # ray directions with z = 1
    y = (rows - K.cy) / K.fy
    top = plane_m - box_m[2]
    depth = np.full((height, width), plane_m, np.float32)
    on_top = (np.abs(x * top) <= box_m[0] / 2) & (np.abs(y * top) <= box_m[1] / 2)
    depth[on_top] = top
    # the box's sides are vertical: rays that miss the top but pass inside the footprint before the plane
    side = ~on_top & (np.abs(x * plane_m) <= box_m[0] / 2) & (np.abs(y * plane_m) <= box_m[1] / 2)
    zx = np.where(np.abs(x) > 0, (box_m[0] / 2) / np.maximum(np.abs(x), 1e-12), np.inf)
    zy = np.where(np.abs(y) > 0, (box_m[1] / 2) / np.maximum(np.abs(y), 1e-12), np.inf)
    depth[side] = np.minimum(zx, zy)[side].astype(np.float32)
    return depth, K, on_top
