"""Judging grasps against the true primitives of a synthetic scene, independently of the planner's own filters
(which check observed points): the hand (its palm box and its tapered fingers, as the collision mesh) stays out of
every true body and above the table, and the part lies between the fingers."""
from __future__ import annotations

import numpy as np

from anypart import gripper
from anypart.hand import finger_thickness_y
from anypart.synthetic import Box


def _grid(lo, hi, step_m: float = 0.003) -> np.ndarray:
    """Points filling the box (lo, hi) no farther apart than ``step_m``, its faces included."""
    axes = [np.linspace(a, b, max(2, int(np.ceil((b - a) / step_m)) + 1)) for a, b in zip(lo, hi)]
    return np.stack(np.meshgrid(*axes), -1).reshape(-1, 3)


def inside(points: np.ndarray, prim, tol: float = 1e-3) -> np.ndarray:
    """Which world points lie inside a primitive (shrunk by ``tol``)."""
    if isinstance(prim, Box):
        c, s = np.cos(prim.yaw), np.sin(prim.yaw)
        local = (points - np.asarray(prim.center)) @ np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
        return np.all(np.abs(local) < np.asarray(prim.size) / 2 - tol, axis=1)
    d = points - np.asarray(prim.center)
    return (d[:, 0] ** 2 + d[:, 1] ** 2 < (prim.radius - tol) ** 2) & (np.abs(d[:, 2]) < prim.height / 2 - tol)


def check_grasps(scene, grasps, part: str, part_prims=None) -> None:
    """Assert, for every grasp (camera frame) of a :class:`SyntheticScene`, that no sample of the palm or the
    fingers lies inside a true body or below the table, and that a sample between the fingers lies in the part
    (``part_prims``: the target's primitives when several objects share the part's label)."""
    parts = part_prims if part_prims is not None else [p for p in scene.primitives if p.label == part]
    for T_cam, w in zip(grasps.poses, grasps.widths):
        T = scene.T_world_cam @ T_cam
        boxes = gripper.boxes(w)
        fingers = np.concatenate([_grid(*boxes[k]) for k in ("finger_pos", "finger_neg")])
        fingers = fingers[np.abs(fingers[:, 1]) - w / 2 <= finger_thickness_y(fingers[:, 2]) + 1e-9]  # the taper
        hand = np.concatenate([_grid(*boxes["palm"]), _grid(*boxes["plate"]), fingers]) @ T[:3, :3].T + T[:3, 3]
        assert hand[:, 2].min() > -0.002, f"the hand goes {-hand[:, 2].min() * 1000:.1f} mm below the table"
        for prim in scene.primitives:
            assert not inside(hand, prim).any(), f"the hand enters the {prim.label} (grasp at {np.round(T[:3, 3], 3)})"
        closing = _grid(*boxes["closing"]) @ T[:3, :3].T + T[:3, 3]
        assert any(inside(closing, p, tol=0.0).any() for p in parts), \
            f"no part of the {part} between the fingers (grasp at {np.round(T[:3, 3], 3)})"


def first_surfaces(scene, T_cam, width_m: float, edge_m: float = 0.001, step_m: float = 0.001) -> tuple:
    """The label of the first true primitive each pad meets as it closes from ``width_m`` / 2 inward, (-y pad, +y pad)
    (None where it meets nothing): samples of the closing region (the pads' footprint, less ``edge_m`` at the pads'
    edges: a surface grazing an edge is not met by it) ``step_m`` apart, the one nearest each pad inside a primitive."""
    T = scene.T_world_cam @ T_cam
    lo, hi = gripper.boxes(width_m)["closing"]
    shrink = np.array([edge_m, 0.0, edge_m])
    local = _grid(lo + shrink, hi - shrink, step_m)
    world = local @ T[:3, :3].T + T[:3, 3]
    label, hit = np.empty(len(local), dtype=object), np.zeros(len(local), dtype=bool)
    for prim in scene.primitives:
        new = inside(world, prim, tol=0.0) & ~hit
        label[new], hit = prim.label, hit | new
    met = np.flatnonzero(hit)
    if len(met) == 0:
        return None, None
    y = local[met, 1]
    return label[met[np.argmin(y)]], label[met[np.argmax(y)]]

