"""The judge's feasibility check: could any parallel-jaw grasp meet this request at all?

A trial asks for a part in whatever pose its object came to rest in, and some requests no parallel-jaw hand can
meet: a bowl resting upside down asked for its rim (the rim is at the table), a lid wider than the opening on a
closed pot, a cork at the end of a full bottle lying down (any grasp there turns in the pads). A planner that
answers "no grasp" or "cannot hold" there is right, and a success rate that counts it as a failure says little
about the planner. This module tells those requests apart, **from the simulator's truth, for judging only**: the
robot never sees its verdict, and nothing here decides anything the robot does.

How (independent of every planner in the cluster):

1. The scene's true surfaces: noise-free renders of the simulator from ``FeasibilityConfig.views`` around the
   target (upper hemisphere), back-projected, each point labelled with its body and link and given the normal of
   its render (toward the camera that saw it). The robot's own links are left out.
2. Antipodal pairs on the part: every two part points at most the hand's opening apart whose connecting line lies
   within the friction cone of both normals (the object's true friction times the pads').
3. Hand poses: for each pair, the approach turned about the closing axis (``approach_angles``; never from below
   the table), with the TCP ``depths_m`` past the contacts; the Panda hand as boxes (``anypart.gripper``: palm, two
   tapered fingers opened ``clearance_m`` beyond the contacts) against the whole true cloud and the table plane.
4. Holding: the true mass and centre of mass of the object (every link) make a torque about each closing axis;
   the pads hold friction x grip force x ``anypart.hand.PAD_TORSION_RADIUS_M``, and the weight must be below
   friction x grip force.

Verdicts: ``graspable`` (a collision-free pose on a pair that holds), ``cannot be held`` (collision-free poses
exist, none of them holds the object's weight), ``no grasp exists`` (no collision-free pose on any sampled pair).
The last is "none among the samples": the counts say how many were tried.
"""
from __future__ import annotations

import time
from dataclasses import asdict, dataclass

import numpy as np

from anypart import gripper
from anypart.geometry import Intrinsics, look_at
from anypart.hand import GRIP_FORCE_N, MAX_OPENING_M, PAD_TORSION_RADIUS_M

GRASPABLE, CANNOT_BE_HELD, NO_GRASP_EXISTS = "graspable", "cannot be held", "no grasp exists"
VERDICTS = (GRASPABLE, CANNOT_BE_HELD, NO_GRASP_EXISTS)
G_M_S2 = 9.81
MAX_PART_CLOUD = 6000  # the part's true cloud (at voxel_m) that pairs are completed from, points at the most
PAIR_CHUNK = 24  # pairs whose hand poses are checked together


@dataclass(frozen=True)
class FeasibilityConfig:
    view_distance_m: float = 0.45  # the judge's virtual cameras' distance from the target's bounding-box centre
    views: tuple = ((30.0, 8), (55.0, 6), (80.0, 3))  # (elevation deg, how many azimuths) of those cameras
    image_px: tuple = (240, 180)  # their width, height in pixels (about 2 mm a pixel at the distance)
    focal_px: float = 200.0  # their focal length, pixels
    voxel_m: float = 0.003  # the true cloud's resolution for the hand's collision check, m
    part_samples: int = 400  # part points the antipodal pairs are drawn from
    max_pairs: int = 2000  # antipodal pairs tried at the most (a uniform draw when there are more)
    approach_angles: int = 12  # approaches turned about each pair's closing axis
    # the TCP this far past the contacts along the approach, m (the fingertips reach 7.2 mm past the TCP: at -6 mm the
    # contacts are 1.2 mm from the tips, so a thin part lying flat is reached with the tips just above the table)
    depths_m: tuple = (-0.006, 0.0, 0.012, 0.024)
    clearance_m: float = 0.004  # the fingers open this far beyond each contact, m
    max_up: float = 0.2  # an approach may point upward by at most this (its z component): never from below
    table_clearance_m: float = 0.001  # the open hand's lowest corner stays this far above the table top, m
    finger_friction: float = 1.0  # the pads' friction in the simulator (anypart.robot.sim.FRICTION)
    seed: int = 0  # the draws of part points and pairs

    def validate(self) -> "FeasibilityConfig":
        if self.view_distance_m <= 0 or self.voxel_m <= 0 or self.focal_px <= 0:
            raise ValueError("view_distance_m, voxel_m and focal_px must be positive")
        if min(self.part_samples, self.max_pairs, self.approach_angles) < 1 or not self.depths_m:
            raise ValueError("part_samples, max_pairs, approach_angles and depths_m must be at least one")
        return self


@dataclass
class Feasibility:
    verdict: str  # one of VERDICTS
    part_points: int  # true part points the pairs were drawn from
    pairs: int  # antipodal pairs tried
    poses_checked: int  # hand poses checked for collision
    # the lowest torque ratio among collision-free poses (None: none was free, or the weight alone slips)
    min_torque_ratio: float | None
    friction: float  # the object's true friction times the pads'
    mass_kg: float  # the object's true mass
    ms: float  # the check's wall time
    # the free hand found (graspable, cannot be held): TCP pose in the world frame, row-major 4 x 4, and its opening
    T_world_tcp: list | None = None
    width_m: float | None = None

    def as_record(self) -> dict:
        d = asdict(self)
        d["ms"] = round(d["ms"], 1)
        if d["T_world_tcp"] is not None:
            d["T_world_tcp"] = [round(float(v), 5) for v in d["T_world_tcp"]]
            d["width_m"] = round(d["width_m"], 4)
        d["friction"] = round(d["friction"], 3)
        d["mass_kg"] = round(d["mass_kg"], 4)
        r = d["min_torque_ratio"]
        d["min_torque_ratio"] = round(r, 3) if r is not None and np.isfinite(r) else None
        return d


def true_cloud(world, body: int, config: FeasibilityConfig = FeasibilityConfig()) -> dict:
    """The scene's true surfaces around a body (the judge's renders): points, normals (toward the camera that saw
    them), body and link labels, world frame; the robot's and the table's pixels left out."""
    lo, hi = world.aabb(body)
    centre = (lo + hi) / 2
    w, h = config.image_px
    K = Intrinsics(config.focal_px, config.focal_px, (w - 1) / 2, (h - 1) / 2)
    out = {"points": [], "normals": [], "body": [], "link": []}
    for elev, n_az in config.views:
        for k in range(n_az):
            az = 2 * np.pi * k / n_az
            e = np.radians(elev)
            eye = centre + config.view_distance_m * np.array([np.cos(e) * np.cos(az), np.cos(e) * np.sin(az), np.sin(e)])
            T = look_at(eye, centre)
            f = world.render(T, K, w, h)
            pts, nrm, ok = _surface(f["depth"], K)
            ok &= (f["body"] >= 0) & (f["body"] != world.table)
            if world.robot is not None:
                ok &= f["body"] != world.robot
            if not ok.any():
                continue
            out["points"].append(pts[ok] @ T[:3, :3].T + T[:3, 3])
            out["normals"].append(nrm[ok] @ T[:3, :3].T)
            out["body"].append(f["body"][ok])
            out["link"].append(f["link"][ok])
    if not out["points"]:
        return {"points": np.zeros((0, 3)), "normals": np.zeros((0, 3)), "body": np.zeros(0, int),
                "link": np.zeros(0, int)}
    return {k: np.concatenate(v) for k, v in out.items()}


def _surface(depth: np.ndarray, K: Intrinsics) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Camera-frame points (H, W, 3), normals from the depth image's central differences (facing the camera), and
    which pixels have both (valid depth, neighbours within 1 cm)."""
    h, w = depth.shape
    v, u = np.mgrid[0:h, 0:w]
    z = depth.astype(np.float64)
    P = np.stack([(u - K.cx) / K.fx * z, (v - K.cy) / K.fy * z, z], -1)
    ok = z > 0
    dx = np.zeros_like(P)
    dy = np.zeros_like(P)
    dx[:, 1:-1] = P[:, 2:] - P[:, :-2]
    dy[1:-1] = P[2:] - P[:-2]
    n = np.cross(dx, dy)
    norm = np.linalg.norm(n, axis=-1)
    near = np.zeros_like(ok)
    near[1:-1, 1:-1] = ok[1:-1, 2:] & ok[1:-1, :-2] & ok[2:, 1:-1] & ok[:-2, 1:-1]
    near &= (np.abs(dx[..., 2]) < 0.01) & (np.abs(dy[..., 2]) < 0.01) & (norm > 1e-12)
    n = n / np.maximum(norm, 1e-12)[..., None]
    flip = np.einsum("hwj,hwj->hw", n, P) > 0  # facing the camera
    n[flip] *= -1
    return P, n, ok & near


def _voxel_first(points: np.ndarray, voxel: float) -> np.ndarray:
    """Indices of one point per voxel."""
    if len(points) == 0:
        return np.zeros(0, dtype=np.int64)
    keys = np.floor(points / voxel).astype(np.int64)
    _, first = np.unique(keys, axis=0, return_index=True)
    return np.sort(first)


def antipodal_pairs(points: np.ndarray, normals: np.ndarray, others: np.ndarray, other_normals: np.ndarray,
                    friction: float, max_width_m: float, chunk: int = 64) -> tuple[np.ndarray, np.ndarray]:
    """Index pairs (i into ``points``, j into ``others``) whose connecting line lies within both friction cones
    (outward normals), at most ``max_width_m`` apart, and their distances. ``others`` is the part's whole cloud, so
    that the far face of a thin wall is found behind each drawn point, however few points are drawn."""
    cos_cone = 1.0 / np.sqrt(1.0 + friction ** 2)
    out_i, out_j, out_L = [], [], []
    for s in range(0, len(points), chunk):
        Pc, Nc = points[s:s + chunk], normals[s:s + chunk]
        d = others[None, :, :] - Pc[:, None, :]  # from i to j
        L = np.linalg.norm(d, axis=-1)
        u = d / np.maximum(L, 1e-12)[..., None]
        # at i the pad pushes along u, into the surface (inward normal -n_i); at j along -u (inward -n_j)
        at_i = -np.einsum("ijk,ik->ij", u, Nc)
        at_j = np.einsum("ijk,jk->ij", u, other_normals)
        i, j = np.nonzero((L > 1e-3) & (L <= max_width_m) & (at_i >= cos_cone) & (at_j >= cos_cone))
        out_i.append(i + s)
        out_j.append(j)
        out_L.append(L[i, j])
    if not out_i:
        return np.zeros((0, 2), dtype=np.int64), np.zeros(0)
    return np.stack([np.concatenate(out_i), np.concatenate(out_j)], 1), np.concatenate(out_L)


def _poses(y: np.ndarray, centre: np.ndarray, L: np.ndarray, th: np.ndarray, depths: np.ndarray,
           cfg: FeasibilityConfig):
    """Hand poses for pairs (closing axes ``y`` (n, 3), midpoints, distances): approaches turned by ``th`` about
    each closing axis (none from below), the TCP ``depths`` past the contacts along the approach. Rotations
    (A, 3, 3), TCPs (A, 3), openings (A,) and the pair (0 .. n-1) of each."""
    e1 = np.cross(y, [0.0, 0.0, 1.0])
    bad = np.linalg.norm(e1, axis=1) < 1e-6
    e1[bad] = np.cross(y[bad], [1.0, 0.0, 0.0])
    e1 /= np.linalg.norm(e1, axis=1, keepdims=True)
    e2 = np.cross(y, e1)
    z = np.cos(th)[None, :, None] * e1[:, None] + np.sin(th)[None, :, None] * e2[:, None]  # (n, a, 3)
    z = np.repeat(z, len(depths), axis=1)  # (n, a * d, 3)
    dd = np.tile(depths, len(th))
    n, m = z.shape[:2]
    owner = np.repeat(np.arange(n), m)
    z = z.reshape(-1, 3)
    dd = np.tile(dd, n)
    ok = z[:, 2] <= cfg.max_up
    z, dd, owner = z[ok], dd[ok], owner[ok]
    yy = y[owner]
    R = np.stack([np.cross(yy, z), yy, z], -1)  # columns x, y, z
    t = centre[owner] + z * dd[:, None]  # the TCP dd past the contacts along the approach
    return R, t, L[owner] + 2 * cfg.clearance_m, owner


def judge_request(world, body: int, part_links, config: FeasibilityConfig = FeasibilityConfig()) -> Feasibility:
    """The verdict on asking for the links ``part_links`` of ``body`` as the scene now stands (see the module)."""
    from scipy.spatial import cKDTree

    cfg = config.validate()
    t0 = time.perf_counter()
    rng = np.random.default_rng(cfg.seed)
    p, cid = world.p, world.cid
    links = sorted(set(int(l) for l in part_links))
    mass, com = world.mass_properties(body)
    obj_friction = min(p.getDynamicsInfo(body, l, physicsClientId=cid)[1] for l in links) if links else 0.5
    mu = obj_friction * cfg.finger_friction

    def done(verdict, n_part=0, n_pairs=0, n_poses=0, ratio=None, hand=None):
        T, w = (None, None) if hand is None else hand
        return Feasibility(verdict, n_part, n_pairs, n_poses, ratio, mu, mass, (time.perf_counter() - t0) * 1000, T, w)

    cloud = true_cloud(world, body, cfg)
    on_part = (cloud["body"] == body) & np.isin(cloud["link"], links)
    part_all = np.flatnonzero(on_part)
    part_all = part_all[_voxel_first(cloud["points"][part_all], cfg.voxel_m)]
    if len(part_all) > MAX_PART_CLOUD:
        part_all = rng.choice(part_all, MAX_PART_CLOUD, replace=False)
    drawn = part_all if len(part_all) <= cfg.part_samples else rng.choice(part_all, cfg.part_samples, replace=False)
    if len(drawn) < 1 or len(part_all) < 2:
        return done(NO_GRASP_EXISTS, len(part_all))
    pts, nrm = cloud["points"], cloud["normals"]
    pairs, L = antipodal_pairs(pts[drawn], nrm[drawn], pts[part_all], nrm[part_all], mu,
                               MAX_OPENING_M - 2 * cfg.clearance_m)
    if len(pairs) > cfg.max_pairs:
        keep = rng.choice(len(pairs), cfg.max_pairs, replace=False)
        pairs, L = pairs[keep], L[keep]
    if len(pairs) == 0:
        return done(NO_GRASP_EXISTS, len(part_all))
    a, b = pts[drawn][pairs[:, 0]], pts[part_all][pairs[:, 1]]
    centre = (a + b) / 2
    y = (b - a) / L[:, None]
    down = np.array([0.0, 0.0, -1.0])
    # the weight's torque about each closing axis over what the pads hold
    torque = mass * G_M_S2 * np.abs(np.einsum("nj,nj->n", np.cross(com[None] - centre, down[None]), y))
    capacity = mu * GRIP_FORCE_N * PAD_TORSION_RADIUS_M
    ratio = torque / capacity
    if mass * G_M_S2 > mu * GRIP_FORCE_N:  # the pads cannot even carry the weight: nothing holds
        ratio = np.full_like(ratio, np.inf)
    order = np.argsort(ratio, kind="stable")
    S = pts[_voxel_first(pts, cfg.voxel_m)]
    tree = cKDTree(S)
    reach = gripper.REACH_M + 0.01
    up = np.array([0.0, 0.0, 1.0])  # the table top is the plane z = 0
    th = np.arange(cfg.approach_angles) * 2 * np.pi / cfg.approach_angles
    depths = np.asarray(cfg.depths_m, dtype=np.float64)
    n_poses = 0
    best_free = None
    for s0 in range(0, len(order), PAIR_CHUNK):
        ks = order[s0:s0 + PAIR_CHUNK]
        R, t, width, owner = _poses(y[ks], centre[ks], L[ks], th, depths, cfg)
        if len(R) == 0:
            continue
        n_poses += len(R)
        free = gripper.lowest_above_plane(R, t, width, up, 0.0) >= cfg.table_clearance_m
        if free.any():
            idx = tree.query_ball_point(centre[ks], r=reach)
            near = S[np.unique(np.concatenate([np.asarray(i, dtype=np.int64) for i in idx]))]
            if len(near):
                f = np.flatnonzero(free)
                Rf = R[f].astype(np.float32)
                local = np.matmul(near.astype(np.float32)[None], Rf) - np.einsum("aj,ajc->ac", t[f], R[f]).astype(
                    np.float32)[:, None, :]  # (A, K, 3) in each TCP frame
                free[f] = gripper.collision_counts_xyz(local[..., 0], local[..., 1], local[..., 2],
                                                       width[f].astype(np.float32), margin=0.001) == 0
        if not free.any():
            continue
        i = np.flatnonzero(free)[np.argmin(owner[free])]  # a free pose of the lowest ratio in the chunk
        first = ks[owner[i]]
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = R[i], t[i]
        hand = (T.ravel().tolist(), float(width[i]))
        if ratio[first] <= 1.0:
            return done(GRASPABLE, len(part_all), len(pairs), n_poses, float(ratio[first]), hand)
        best_free = (float(ratio[first]), hand)
        break  # sorted by ratio: every later pair holds worse
    if best_free is not None:
        return done(CANNOT_BE_HELD, len(part_all), len(pairs), n_poses, *best_free)
    return done(NO_GRASP_EXISTS, len(part_all), len(pairs), n_poses)


def rebuild_scene(world, placements: list[dict], library: dict) -> dict:
    """Put a recorded trial's objects back where they came to rest (its record's ``placements``, each with the
    settled pose of its URDF frame), without stepping the physics; returns the placed objects by name."""
    placed = {}
    for pl in placements:
        obj = world.add_object(library[pl["name"]], (pl["x_m"], pl["y_m"]), pl["yaw_rad"])
        s = pl["settled"]
        world.set_object_pose(obj, s["position_m"], s["quat_xyzw"])
        placed[pl["name"]] = obj
    return placed
