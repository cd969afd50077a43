"""Is the hand still holding what it closed on? Decided from the robot's own signals only.

- The finger opening: below ``anypart.hand.EMPTY_GRIP_M`` after the lift the hand holds nothing.
- The wrist camera: it moves with the hand, so an object that rose with the hand stays near where it was in the
  image. A frame captured when the fingers have closed (before the lift) and one after the lift and hold are
  compared on the pixels that showed something above the support plane near the hand (what the hand closed on and
  the object around it). Two shares of those pixels: ``moved`` (depth changed by more than ``changed_m`` or lost)
  and ``fell`` (depth grew by more than ``fell_m``: what was there did not rise with the hand). An object held firmly
  moves few pixels; one that turned in the grip but came up moves many but leaves few behind; one that stayed on the
  table, dropped or hangs from the pads leaves most behind. The verdict reads ``fell``.

After the lift the lowest of the object the camera sees is checked too (``lowest_seen``, ``clear_m``): an object
that turned in the grip and hangs toward the table is not held, whatever stayed in the pads.

``slipped_share`` and ``clear_m`` were set on development trials only (trained types, seed 0; docs/benchmarks.md,
docs/results/dev). Where the camera sees nothing of the object near the hand (closer than its minimum range, hidden
by the fingers) it cannot tell (``None``), never a guess.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from anypart.geometry import Intrinsics, backproject, transform_points
from anypart.hand import EMPTY_GRIP_M


@dataclass(frozen=True)
class HoldCheckConfig:
    above_plane_m: float = 0.01  # a pixel shows the object when its point lies this far above the support plane, m
    within_m: float = 0.35  # ... and this near the camera, m (the hand's surroundings, not the far scene)
    changed_m: float = 0.015  # a depth change beyond this at such a pixel is motion, m (noise is ~1 mm here)
    fell_m: float = 0.07  # a depth grown by more than this: left behind (the lift is 15 cm), m
    min_pixels: int = 200  # fewer such pixels: the camera cannot tell
    slipped_share: float = 0.45  # the share left behind above which the hand lost the object
    # after the lift, the lowest of the object the camera sees must lie at least this far above the support plane,
    # m: one lower turned in the grip and hangs toward the table (None: not checked). Set between the development
    # lifts held and those lost (docs/results/dev/seed0_trained_lowest_seen_ee6bf71.json); the lift is 15 cm
    clear_m: float | None = 0.13
    reach_margin_m: float = 0.01  # ... counting what lies within the object's reach from the hand plus this, m


@dataclass
class Motion:
    moved: float  # share of the object's pixels at the close whose depth changed (or was lost) by the end of the hold
    fell: float  # ... whose depth grew by more than fell_m
    pixels: int  # how many pixels showed the object at the close
    # where the pixels that fell behind (depth grew by more than fell_m) and those that rose past the hand (depth
    # shrank by more than changed_m) were at the close: their centroids, base frame, m (None when none did), and
    # how many each (an object turning in the grip sinks on its heavy side and rises on the other)
    behind_m: np.ndarray | None = None
    behind_n: int = 0
    rose_m: np.ndarray | None = None
    rose_n: int = 0


def object_motion(depth_closed: np.ndarray, depth_after: np.ndarray, K: Intrinsics, T_base_cam: np.ndarray,
                  plane_normal: np.ndarray, plane_offset_m: float,
                  config: HoldCheckConfig = HoldCheckConfig(), held_at_m: np.ndarray | None = None,
                  near_m: float = 0.03, edge_m: float = 0.01) -> Motion | None:
    """How what the wrist camera saw of the object at the close moved by the end of the hold, or None when fewer than
    ``min_pixels`` showed it. ``T_base_cam``: the camera at the close as the robot believes it (its joints and
    hand-eye); the plane: ``normal . p + offset = 0`` in the base frame (the world model's). With ``held_at_m`` (a
    base-frame point between the fingers) only the surface joined to it counts: the above-plane pixels connected,
    without a depth step over ``edge_m``, to those within ``near_m`` of it (the object in the hand, not its
    neighbours in clutter); where none lies that near (closer to the camera than its minimum range), every
    above-plane pixel counts."""
    d0 = np.asarray(depth_closed, np.float32)
    d1 = np.asarray(depth_after, np.float32)
    if d0.shape != d1.shape:
        raise ValueError(f"frames differ in size: {d0.shape} and {d1.shape}")
    surface = _surface(d0, K, T_base_cam, plane_normal, plane_offset_m, config, held_at_m, near_m, edge_m)
    if surface is None:
        return None
    obj, valid, _, pb = surface
    n = int(obj.sum())
    if n < config.min_pixels:
        return None
    moved = obj & ((d1 <= 0) | (np.abs(d1 - d0) > config.changed_m))
    fell = obj & (d1 > d0 + config.fell_m)
    rose = obj & (d1 > 0) & (d1 < d0 - config.changed_m)

    def centroid(m):
        return pb[m[valid]].mean(axis=0) if m.any() else None

    return Motion(float(moved.sum()) / n, float(fell.sum()) / n, n, centroid(fell), int(fell.sum()), centroid(rose),
                  int(rose.sum()))


def _joined_to(depth: np.ndarray, obj: np.ndarray, valid: np.ndarray, points_base: np.ndarray, at_m: np.ndarray,
               near_m: float, edge_m: float) -> np.ndarray:
    """The pixels of ``obj`` connected (4-neighbours, no depth step over ``edge_m``) to those whose base-frame point
    (``points_base``, one per valid pixel) lies within ``near_m`` of ``at_m``; every pixel where none does."""
    import cv2

    d = np.where(valid, depth, 0.0).astype(np.float32)
    step = np.zeros(d.shape, dtype=bool)
    step[:, 1:] |= np.abs(np.diff(d, axis=1)) > edge_m
    step[1:, :] |= np.abs(np.diff(d, axis=0)) > edge_m
    n, labels = cv2.connectedComponents((obj & ~step).astype(np.uint8), connectivity=4)
    near = np.zeros(d.shape, dtype=bool)
    near[valid] = np.linalg.norm(points_base - at_m, axis=1) <= near_m
    keep = np.unique(labels[near & obj & ~step])
    keep = keep[keep > 0]
    return np.isin(labels, keep) if len(keep) else np.ones(d.shape, dtype=bool)


@dataclass
class HoldVerdict:
    holding: bool  # the robot believes it holds the object
    why: str  # the signal that decided
    width_m: float
    motion: Motion | None
    lowest_m: float | None = None  # the lowest of the object the wrist camera saw after the lift, above the table, m
    hanging: bool = False  # held, but it turned in the grip and hangs toward the table (``lowest_m`` under clear_m)


def verdict(width_m: float, motion: Motion | None, config: HoldCheckConfig = HoldCheckConfig(),
            lowest_m: float | None = None) -> HoldVerdict:
    """Empty hand first (the fingers closed on nothing), then what the camera saw left behind, then how low what it
    sees of the object in the hand hangs (``lowest_m``, :func:`lowest_seen`; checked where ``config.clear_m`` is
    set)."""
    if width_m < EMPTY_GRIP_M:
        return HoldVerdict(False, f"the fingers closed to {width_m * 1000:.1f} mm after the lift", width_m, motion,
                           lowest_m)
    if motion is not None and motion.fell > config.slipped_share:
        return HoldVerdict(False, f"{100 * motion.fell:.0f} % of what the wrist camera saw of the object at the close "
                                  "did not rise with the hand", width_m, motion, lowest_m)
    if config.clear_m is not None and lowest_m is not None and lowest_m < config.clear_m:
        return HoldVerdict(False, f"the object hangs {100 * lowest_m:.1f} cm above the table after the lift (at least "
                                  f"{100 * config.clear_m:g}): it turned in the grip", width_m, motion, lowest_m,
                           hanging=True)
    why = "holding" if motion is not None else "holding (the camera could not tell)"
    return HoldVerdict(True, why, width_m, motion, lowest_m)


def wrist_verdict(width_m: float, close: tuple, after: tuple, plane_normal, plane_offset_m: float,
                  tcp_after_m: np.ndarray, reach_m: float | None,
                  config: HoldCheckConfig = HoldCheckConfig()) -> HoldVerdict:
    """:func:`verdict` on the wrist camera's two frames, ``close`` and ``after`` (the lift and hold), each
    ``(depth_m, K, T_base_cam)`` as the robot believes the camera was: what moved of the object between them
    (:func:`object_motion`) and how low what it sees hangs after (:func:`lowest_seen` at the TCP then,
    ``tcp_after_m``, within ``reach_m`` of it). ValueError when the frames differ in size."""
    (d0, K0, T0), (d1, K1, T1) = close, after
    motion = object_motion(d0, d1, K0, T0, plane_normal, plane_offset_m, config)
    lowest = lowest_seen(d1, K1, T1, plane_normal, plane_offset_m, tcp_after_m, config, reach_m=reach_m)
    return verdict(width_m, motion, config, lowest)


@dataclass
class GripTurn:
    """How the object moved in the hand between two wrist frames, as a rigid motion fitted to its surface."""

    turn_deg: float  # rotation about the closing axis (the slip the pads' torsional friction resists), degrees
    tilt_deg: float  # rotation about the two axes across it (the pads' pressure resists: it settles), degrees
    shift_m: float  # translation, m
    points: int  # surface points fitted
    inliers: float = 1.0  # share of them matched within the final trimming distance
    residual_m: float = 0.0  # their median distance to the other frame's surface after the fit, m


def _surface(depth: np.ndarray, K: Intrinsics, T_base_cam, plane_normal, plane_offset_m: float,
             config: HoldCheckConfig, held_at_m=None, near_m: float = 0.03, edge_m: float = 0.01):
    """What a wrist frame shows of the object: (mask of its pixels, mask of the valid pixels, their camera-frame and
    base-frame points, one per valid pixel), the object being the pixels above the plane within ``within_m`` (with
    ``held_at_m``, those joined to it: :func:`_joined_to`); None when fewer than ``config.min_pixels`` are valid."""
    d = np.asarray(depth, np.float32)
    valid = (d > 0) & (d <= config.within_m)
    if int(valid.sum()) < config.min_pixels:
        return None
    pts, _ = backproject(d, K, valid)
    pb = transform_points(T_base_cam, pts)
    obj = np.zeros_like(valid)
    obj[valid] = pb @ np.asarray(plane_normal, float) + plane_offset_m > config.above_plane_m
    if held_at_m is not None and obj.any():
        obj &= _joined_to(d, obj, valid, pb, np.asarray(held_at_m, float), near_m, edge_m)
    return obj, valid, pts, pb


def lowest_seen(depth, K: Intrinsics, T_base_cam, plane_normal, plane_offset_m: float, held_at_m: np.ndarray,
                config: HoldCheckConfig = HoldCheckConfig(), near_m: float = 0.03, edge_m: float = 0.01,
                quantile: float = 0.02, within_m: float = 0.6, reach_m: float | None = None) -> float | None:
    """How high above the support plane the lowest of what the wrist camera sees of the object in the hand lies, m
    (the ``quantile`` of the heights of the above-plane surface joined to ``held_at_m``, a base-frame point between
    the fingers); None when the camera sees too little of it (fewer than ``config.min_pixels`` pixels) to tell.
    After a lift, an object held firmly lies about the lift's height higher than it rested; one that turned in the
    grip hangs lower, its far end toward the table. ``within_m``: how far from the camera the object may reach
    (farther than the hand's surroundings, ``config.within_m``: a hanging end lies well below the hand). ``reach_m``:
    how far the object reached from the hand before the lift (the world model's target,
    :meth:`anypart.robot.world_model.WorldModel.target_reach`); only points within it and ``config.reach_margin_m``
    of ``held_at_m`` count: turning in the grip keeps that distance, a neighbour it touched on the table is left
    farther below."""
    config = replace(config, within_m=within_m)
    surface = _surface(depth, K, T_base_cam, plane_normal, plane_offset_m, config, held_at_m, near_m, edge_m)
    if surface is None:
        return None
    obj, valid, _, pb = surface
    if int(obj.sum()) < config.min_pixels:
        return None
    pts = pb[obj[valid]]
    if reach_m is not None:
        pts = pts[np.linalg.norm(pts - np.asarray(held_at_m, float), axis=1) <= reach_m + config.reach_margin_m]
        if len(pts) < config.min_pixels:
            return None
    heights = pts @ np.asarray(plane_normal, float) + plane_offset_m
    return float(np.quantile(heights, quantile))


def _object_points(depth, K: Intrinsics, T_base_cam, plane_normal, plane_offset_m, held_at_m, config: HoldCheckConfig,
                   near_m: float, edge_m: float) -> np.ndarray:
    """The camera-frame points of the above-plane surface joined to ``held_at_m`` (base frame)."""
    surface = _surface(depth, K, T_base_cam, plane_normal, plane_offset_m, config, held_at_m, near_m, edge_m)
    if surface is None:
        return np.zeros((0, 3))
    obj, valid, pts, _ = surface
    return pts[obj[valid]]


def grip_turn(depth_closed, depth_after, K: Intrinsics, T_base_cam_closed, T_base_cam_after, plane_normal,
              plane_offset_m: float, tcp_closed: np.ndarray, tcp_after: np.ndarray,
              config: HoldCheckConfig = HoldCheckConfig(), near_m: float = 0.03, edge_m: float = 0.01,
              max_points: int = 3000, iterations: int = 20, min_inliers: float = 0.5) -> GripTurn | None:
    """The object's motion in the hand between the frame at the close and one after a lift: the wrist camera moves
    with the hand, so an object held firmly keeps its camera-frame surface. Its surface (the above-plane pixels
    joined to the TCP, :func:`object_motion`'s) in both frames is aligned by ICP (point to point, trimmed at three
    times the median residual), and the rotation split into the part about the closing axis (``tcp_closed``'s y,
    base frame) and the rest. None (the camera cannot tell) when either frame shows fewer than ``config.min_pixels``
    points or fewer than ``min_inliers`` of them lie within 3 mm of the other frame's surface after the fit (the two
    frames did not see the same rigid surface: one rigid motion explains neither)."""
    from scipy.spatial import cKDTree

    a = _object_points(depth_closed, K, T_base_cam_closed, plane_normal, plane_offset_m, tcp_closed[:3, 3], config,
                       near_m, edge_m)
    b = _object_points(depth_after, K, T_base_cam_after, plane_normal, plane_offset_m, tcp_after[:3, 3], config,
                       near_m, edge_m)
    if min(len(a), len(b)) < config.min_pixels:
        return None
    rng = np.random.default_rng(0)
    if len(a) > max_points:
        a = a[rng.choice(len(a), max_points, replace=False)]
    tree = cKDTree(b)
    R, t = np.eye(3), np.zeros(3)
    for _ in range(iterations):
        moved = a @ R.T + t
        d, j = tree.query(moved, k=1)
        keep = d <= max(3.0 * float(np.median(d)), 0.002)
        p, q = moved[keep], b[j[keep]]
        if len(p) < 10:
            return None
        pc, qc = p.mean(0), q.mean(0)
        U, _, Vt = np.linalg.svd((p - pc).T @ (q - qc))
        D = np.diag([1.0, 1.0, np.sign(np.linalg.det(Vt.T @ U.T))])
        dR = Vt.T @ D @ U.T
        R, t = dR @ R, dR @ (t - pc) + qc
    d, _ = tree.query(a @ R.T + t, k=1)
    inliers, residual = float(np.mean(d <= 0.003)), float(np.median(d))
    if inliers < min_inliers:  # the surfaces do not match under one rigid motion: the camera cannot tell
        return None
    # the rotation vector, and its component about the closing axis in the camera frame
    angle = float(np.arccos(np.clip((np.trace(R) - 1) / 2, -1.0, 1.0)))
    if angle < 1e-9:
        rvec = np.zeros(3)
    else:
        rvec = angle / (2 * np.sin(angle)) * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    y_cam = np.asarray(T_base_cam_closed, float)[:3, :3].T @ np.asarray(tcp_closed, float)[:3, 1]
    turn = float(rvec @ y_cam)
    tilt = float(np.linalg.norm(rvec - turn * y_cam))
    return GripTurn(float(np.degrees(abs(turn))), float(np.degrees(tilt)), float(np.linalg.norm(t)), len(a), inliers,
                    residual)
