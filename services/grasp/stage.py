"""The grasp stage as a function: scene + part mask -> ranked, collision-free grasps on the part.

The same post-processing serves every backend: the on-part filter (contacts reprojected onto the
mask, the paper's post-filter), width clipping, a final collision check of the Panda hand against
the whole scene cloud, near-duplicate suppression and top-k.
"""
from __future__ import annotations

import enum

import cv2
import numpy as np

from anypart.errors import InvalidArgument
from anypart import gripper
from anypart.grasp.base import GraspBackend
from anypart.grasp.collision import PALM_CLEARANCE_M, collision_free
from anypart.geometry import project
from anypart.grasp.scene import Scene
from anypart.grasps import MIN_MASK_PIXELS, GraspSet
from anypart.options import DEFAULT_TOP_K


class Mode(str, enum.Enum):
    MASK = "mask"  # predict only on the part's points
    POST_FILTER = "post_filter"  # predict on the scene around the part, keep grasps on the mask


def check_part_mask(scene: Scene, mask: np.ndarray, field: str = "part_mask") -> None:
    if mask.shape != scene.shape:
        raise InvalidArgument(f"mask is {mask.shape[1]}x{mask.shape[0]} but the depth image is "
                              f"{scene.shape[1]}x{scene.shape[0]}", field=field)
    if not mask.any():
        raise InvalidArgument("part mask is empty: nothing to grasp", field=field)
    if int((mask & (scene.depth > 0)).sum()) < MIN_MASK_PIXELS:
        raise InvalidArgument(f"part mask covers fewer than {MIN_MASK_PIXELS} pixels with valid depth", field=field)


def _around(mask: np.ndarray, grow: float = 0.5) -> np.ndarray:
    rows, cols = np.nonzero(mask)
    r0, r1, c0, c1 = rows.min(), rows.max() + 1, cols.min(), cols.max() + 1
    dr, dc = int((r1 - r0) * grow) + 8, int((c1 - c0) * grow) + 8
    out = np.zeros_like(mask)
    out[max(0, r0 - dr):r1 + dr, max(0, c0 - dc):c1 + dc] = True
    return out


def on_mask(scene: Scene, grasps: GraspSet, mask: np.ndarray, dilate_px: int = 3) -> np.ndarray:
    """Which grasps touch the part: their contact midpoint, or both of their contacts, reproject onto the
    (slightly dilated) mask. Both contacts stand in where the midpoint is not the part: a grasp that spans a loop
    (two arms of a handle, its hole between the pads) or a gap."""
    if len(grasps) == 0:
        return np.zeros(0, dtype=bool)
    m = cv2.dilate(mask.astype(np.uint8), np.ones((2 * dilate_px + 1,) * 2, np.uint8)) > 0
    h, w = mask.shape

    def hits(points: np.ndarray) -> np.ndarray:
        uv = np.round(project(points, scene.K)).astype(int)
        inside = (uv[:, 0] >= 0) & (uv[:, 0] < w) & (uv[:, 1] >= 0) & (uv[:, 1] < h)
        ok = np.zeros(len(points), dtype=bool)
        ok[inside] = m[uv[inside, 1], uv[inside, 0]]
        return ok

    return hits(grasps.contacts.mean(axis=1)) | (hits(grasps.contacts[:, 0]) & hits(grasps.contacts[:, 1]))


BACKOFF_M = (0.004, 0.008, 0.012)  # how far a colliding grasp may retreat along its approach


def part_between_fingers(part_points: np.ndarray, T: np.ndarray, width: float, min_points: int = 3) -> bool:
    """Whether at least ``min_points`` part points lie in the closing region of the open hand."""
    if len(part_points) == 0:
        return False
    local = (part_points - T[:3, 3]) @ T[:3, :3]
    lo, hi = gripper.boxes(width)["closing"]
    return int(gripper.in_box(local, lo, hi).sum()) >= min_points


def back_off(scene: Scene, grasps: GraspSet, part_points: np.ndarray,
             palm_clearance_m: float = PALM_CLEARANCE_M) -> GraspSet:
    """Colliding grasps (the palm nearer an observed point than ``palm_clearance_m`` counts) retreat along their
    approach (4, 8, 12 mm) while the part stays between the fingers; those that are still in collision are dropped.
    Fingertips on the table are the usual cause on flat parts; a part's top against the palm on deep grasps."""
    keep, poses, contacts = [], grasps.poses.copy(), grasps.contacts.copy()
    ok = collision_free(scene, grasps, palm_margin=palm_clearance_m)
    for i in range(len(grasps)):
        if ok[i]:
            keep.append(i)
            continue
        for d in BACKOFF_M:
            T = grasps.poses[i].copy()
            T[:3, 3] -= T[:3, 2] * d
            trial = GraspSet(T[None], grasps.widths[i:i + 1], grasps.scores[i:i + 1], grasps.contacts[i:i + 1])
            if part_between_fingers(part_points, T, grasps.widths[i]) and \
                    collision_free(scene, trial, palm_margin=palm_clearance_m)[0]:
                poses[i] = T
                contacts[i] -= T[:3, 2] * d  # the fingers meet the part that much nearer the hand
                keep.append(i)
                break
    return GraspSet(poses, grasps.widths, grasps.scores, contacts).take(keep)


def suppress_duplicates(grasps: GraspSet, dist_m: float = 0.01, angle_rad: float = np.deg2rad(20)) -> GraspSet:
    """Greedy NMS on (position, orientation), treating the 180-degree finger swap as the same grasp."""
    order = np.argsort(-grasps.scores, kind="stable")
    kept: list[int] = []
    cos_lim = np.cos(angle_rad)
    for i in order:
        Ti = grasps.poses[i]
        dup = False
        for j in kept:
            Tj = grasps.poses[j]
            if np.linalg.norm(Ti[:3, 3] - Tj[:3, 3]) > dist_m:
                continue
            same_z = np.dot(Ti[:3, 2], Tj[:3, 2]) > cos_lim
            same_y = abs(np.dot(Ti[:3, 1], Tj[:3, 1])) > cos_lim
            if same_z and same_y:
                dup = True
                break
        if not dup:
            kept.append(int(i))
    return grasps.take(kept)


WIDTH_MARGIN_M = 0.002  # a candidate's width leaves at least this much of the opening on each side
QUALITY_CANDIDATES = 300  # candidates (best by the backend's own score) that the quality model ranks


def rank_by_quality(scene: Scene, cands: GraspSet, part_points: np.ndarray,
                    model: "GripModel | None" = None) -> GraspSet:
    """Every backend's candidates ranked by one quality model (``anypart.grasp.quality``): score =
    quality x (0.5 + 0.5 x the backend's own score clipped to [0, 1]); those with no force closure, or whose part
    spans more than the opening minus WIDTH_MARGIN_M on each side between the open fingers, drop out."""
    from anypart.grasp.quality import GripModel, grasp_quality
    from anypart.torch_utils import ieee_denormals

    if len(cands) == 0:
        return cands
    cands = cands.sorted()
    cands = cands.take(np.arange(min(len(cands), QUALITY_CANDIDATES)))
    with ieee_denormals():  # scipy KD-trees (see ieee_denormals)
        q, terms = grasp_quality(scene, cands, part_points, model or GripModel())
    # force closure possible, and the part between the open fingers no wider than the opening minus a margin
    keep = np.nonzero((q > 0) & (terms["extent_m"] <= gripper.MAX_WIDTH_M - 2 * WIDTH_MARGIN_M))[0]
    out = cands.take(keep)
    out.scores = q[keep] * (0.5 + 0.5 * np.clip(out.scores, 0.0, 1.0))
    return out.sorted()


RANKINGS = ("quality", "backend")  # quality: the one quality model; backend: each backend's own score (ablation)


def resolve_ranking(backend: GraspBackend, ranking: str = "auto") -> str:
    """``auto``: the quality model for backends that ask for it (hybrid), else the backend's own score."""
    if ranking == "auto":
        return "quality" if getattr(backend, "needs_quality_ranking", False) else "backend"
    if ranking not in RANKINGS:
        raise ValueError(f"ranking must be auto or one of {RANKINGS}, got {ranking!r}")
    return ranking


def predict_grasps(backend: GraspBackend, scene: Scene, part_mask: np.ndarray, mode: Mode = Mode.MASK,
                   top_k: int = DEFAULT_TOP_K, seed: int = 0, quality_model: "GripModel | None" = None,
                   ranking: str = "quality") -> GraspSet:
    """Ranked grasps on the part, best first, in the camera frame (TCP convention).

    A backend with a ``cascade`` (a list of backends, ``anypart.grasp.backends.cascade``) is answered by the first
    of them whose grasps after this post-processing are not empty."""
    if ranking not in RANKINGS:
        raise ValueError(f"ranking must be one of {RANKINGS}, got {ranking!r}")
    check_part_mask(scene, part_mask)
    cascade = getattr(backend, "cascade", None)
    if cascade:
        final = GraspSet()
        for part in cascade:
            final = predict_grasps(part, scene, part_mask, mode, top_k, seed, quality_model, ranking)
            if len(final):
                break
        return final
    rng = np.random.default_rng(seed)
    region = part_mask if mode == Mode.MASK else _around(part_mask) & (scene.depth > 0)
    cands = backend.predict(scene, region, rng, max_grasps=max(top_k * 20, 200))
    if len(cands) == 0:
        return cands
    cands = cands.take(np.nonzero(on_mask(scene, cands, part_mask))[0])
    cands.widths = np.clip(cands.widths, 0.0, gripper.MAX_WIDTH_M)
    part_points = scene.region_points(part_mask)
    cands = rank_by_quality(scene, cands, part_points, quality_model) if ranking == "quality" else cands.sorted()
    cands = suppress_duplicates(cands)
    cands = cands.take(np.arange(min(len(cands), max(top_k * 6, 60))))  # bounded final-check work
    # the final collision check (with back-off) runs on the best first, until top_k survive
    out: list[GraspSet] = []
    n = 0
    step = max(top_k, 1) * 2
    for start in range(0, len(cands), step):
        chunk = back_off(scene, cands.take(np.arange(start, min(start + step, len(cands)))), part_points)
        out.append(chunk)
        n += len(chunk)
        if n >= top_k:
            break
    final = GraspSet.concat(out).take(np.arange(min(n, top_k)))
    if len(final):
        from anypart.grasp.quality import GripModel, estimate_object, torque_ratio
        from anypart.torch_utils import ieee_denormals

        model = quality_model or GripModel()
        with ieee_denormals():  # scipy KD-trees (see ieee_denormals)
            obj = estimate_object(scene, part_points, model)
        final.torque_ratio = torque_ratio(obj, final.poses[:, :3, :3], final.poses[:, :3, 3], scene.up, model)[0]
    return final
