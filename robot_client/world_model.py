"""The robot's own world model: what it may use to decide whether a motion is safe.

Three things, and nothing else (never the simulator's bodies):

1. **Its own body**, from the URDF's collision meshes (Pinocchio places them): surface samples of
   every link for checks against the world, and each link's convex hull for self-collision.
2. **The support plane**: the installation's known table height (``WorldModelConfig.table_height_m``)
   or, by default, estimated from the captured depth (the dominant horizontal plane near the base's
   height, refined by a least-squares fit of its inliers).
3. **An occupancy grid** in the base frame built from the captured depth clouds (one or several
   views fused): a voxel is occupied when a depth point above the support plane falls in it.
   Unobserved space (behind a surface, or outside every camera's view) is **free** by default
   (``unobserved="free"``: only observed surfaces are obstacles, as most grasping stacks do) or
   **occupied** with ``unobserved="occupied"`` (every voxel that no camera saw as empty, within the
   grid's bounds and above the plane, is an obstacle: conservative, and it rejects grasps that
   reach behind an object).

The grasped object: the connected occupied voxels that contain the part's points (the part mask
the robot sent or the cluster returned, back-projected through the robot's own depth) are the
target. The fingers may enter the target's voxels during the second half of the approach and
during the lift (that is the grasp), and during the lift the target moves with the hand (attached,
as MoveIt attaches a grasped object); every other link and every other voxel is checked.

Units: metres, radians. Frames: ``base`` = panda_link0 (the world frame of the simulation).
"""
from __future__ import annotations

import hashlib
import os
from collections import OrderedDict
from dataclasses import dataclass, field

import numpy as np

from anypart.geometry import backproject, transform_points
from anypart.robot.errors import CollisionDetected, RobotError
from anypart.hand import MAX_OPENING_M
from anypart.robot.panda import Q_READY, urdf_path

FINGER_GEOMS = ("panda_leftfinger_0", "panda_rightfinger_0")
HAND_GEOM = "panda_hand_0"
BASE_GEOMS = ("panda_link0_0", "panda_link1_0")  # stand on the table at the base: no plane check


@dataclass
class WorldModelConfig:
    voxel_m: float = 0.004  # occupancy voxel edge, m
    bounds_min_m: tuple[float, float, float] = (0.10, -0.50, -0.02)  # grid corner in the base frame, m
    bounds_max_m: tuple[float, float, float] = (0.90, 0.50, 0.40)  # opposite corner, m
    unobserved: str = "free"  # "free": only observed surfaces are obstacles; "occupied": unseen space is too
    table_height_m: float | None = None  # the installation's known table height in the base frame; None: estimate
    plane_band_m: float = 0.006  # points closer than this to the support plane belong to the table, m
    plane_tolerance_m: float = 0.002  # how far a link may reach below the estimated plane (its noise), m
    max_range_m: float = 1.5  # depth beyond this is not used, m
    stride: int = 6  # check every stride-th trajectory sample (240 Hz) and the last one
    finger_spacing_m: float = 0.004  # surface sample spacing on the hand and fingers, m
    arm_spacing_m: float = 0.012  # surface sample spacing on the arm links, m

    def validate(self) -> "WorldModelConfig":
        if self.unobserved not in ("free", "occupied"):
            raise ValueError(f"unobserved must be 'free' or 'occupied', got {self.unobserved!r}")
        if not 0.001 <= self.voxel_m <= 0.05:
            raise ValueError("voxel_m must lie in [0.001, 0.05] m")
        if any(a >= b for a, b in zip(self.bounds_min_m, self.bounds_max_m)):
            raise ValueError("bounds_min_m must lie below bounds_max_m on every axis")
        return self


# ---------------------------------------------------------------------------------------- the body
def _read_obj(path: str) -> tuple[np.ndarray, np.ndarray]:
    verts, faces = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                verts.append([float(x) for x in line.split()[1:4]])
            elif line.startswith("f "):
                idx = [int(t.split("/")[0]) - 1 for t in line.split()[1:]]
                faces += [(idx[0], idx[i], idx[i + 1]) for i in range(1, len(idx) - 1)]
    return np.asarray(verts), np.asarray(faces, dtype=np.int64)


def _sample_surface(verts: np.ndarray, faces: np.ndarray, spacing: float, rng: np.random.Generator) -> np.ndarray:
    """The vertices plus area-weighted random points on the triangles, about one per spacing**2."""
    a, b, c = verts[faces[:, 0]], verts[faces[:, 1]], verts[faces[:, 2]]
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    n = int(np.ceil(area.sum() / spacing ** 2))
    tri = rng.choice(len(faces), size=n, p=area / area.sum())
    r1, r2 = rng.random(n), rng.random(n)
    s = np.sqrt(r1)
    pts = (1 - s)[:, None] * a[tri] + (s * (1 - r2))[:, None] * b[tri] + (s * r2)[:, None] * c[tri]
    return np.concatenate([verts, pts])


class PandaBody:
    """The Panda's collision geometry from its URDF, placed by Pinocchio at any arm configuration and opening."""

    def __init__(self, config: WorldModelConfig | None = None, seed: int = 0):
        import pinocchio as pin
        from scipy.spatial import ConvexHull

        cfg = config or WorldModelConfig()
        self.pin = pin
        path = urdf_path()
        self.model = pin.buildModelFromUrdf(path)
        self.geom = pin.buildGeomFromUrdf(self.model, path, pin.GeometryType.COLLISION,
                                          package_dirs=[os.path.dirname(path)])
        self.data = self.model.createData()
        self.gdata = pin.GeometryData(self.geom)
        rng = np.random.default_rng(seed)
        self.names = [o.name for o in self.geom.geometryObjects]
        self.points: list[np.ndarray] = []  # per geometry, in the geometry's frame
        self.hulls: list[np.ndarray] = []  # per geometry, facet equations (a . x + b <= 0 inside)
        for o in self.geom.geometryObjects:
            v, f = _read_obj(o.meshPath)
            v = v * np.asarray(o.meshScale)
            fine = o.name in FINGER_GEOMS or o.name == HAND_GEOM
            self.points.append(_sample_surface(v, f, cfg.finger_spacing_m if fine else cfg.arm_spacing_m, rng))
            self.hulls.append(ConvexHull(v).equations)
        self.spheres = [(0.5 * (p.min(0) + p.max(0)),) for p in self.points]  # bounding sphere centre, radius
        self.spheres = [(c, float(np.linalg.norm(p - c, axis=1).max())) for (c,), p in zip(self.spheres, self.points)]
        self.points32 = [p.astype(np.float32) for p in self.points]
        # self-collision tests a coarser subset (about 250 samples per link, the vertices first)
        self.self_points = [p[:: max(1, len(p) // 250)] for p in self.points]
        self.finger_idx = [self.names.index(n) for n in FINGER_GEOMS]
        self.hand_idx = self.names.index(HAND_GEOM)
        self.base_idx = [self.names.index(n) for n in BASE_GEOMS]
        self.self_pairs = self._self_collision_pairs()
        # the same pairs as arrays: every pair's bounding spheres tested at once (self_collision)
        self._pair_i = np.array([i for i, _ in self.self_pairs], int)
        self._pair_j = np.array([j for _, j in self.self_pairs], int)
        self._centres = np.array([c for c, _ in self.spheres])  # (G, 3), in each geometry's frame
        self._radii = np.array([r for _, r in self.spheres])
        self.clear_paths: OrderedDict = OrderedDict()  # path_is_clear's answers, by the path's bytes (at most 256)

    def placements(self, q_arm: np.ndarray, opening_m: float = MAX_OPENING_M) -> np.ndarray:
        """T_base_geom (G, 4, 4) of every collision geometry."""
        q = np.concatenate([np.asarray(q_arm, np.float64), [opening_m / 2, opening_m / 2]])
        self.pin.updateGeometryPlacements(self.model, self.data, self.geom, self.gdata, q)
        return np.stack([m.homogeneous for m in self.gdata.oMg])

    def _self_collision_pairs(self) -> list[tuple[int, int]]:
        """Geometry pairs two or more joints apart that are apart at the ready pose (as MoveIt's setup
        assistant disables adjacent and default-colliding pairs); the hand and its fingers never pair."""
        parents = [o.parentJoint for o in self.geom.geometryObjects]
        gripper = set(self.finger_idx) | {self.hand_idx}
        pairs = []
        T = self.placements(Q_READY)
        for i in range(len(parents)):
            for j in range(i + 1, len(parents)):
                if abs(parents[i] - parents[j]) < 2 or (i in gripper and j in gripper):
                    continue
                if not self._penetrates(T, i, j, 0.0):
                    pairs.append((i, j))
        return pairs

    def _penetrates(self, T: np.ndarray, i: int, j: int, tol: float) -> bool:
        """Does a surface sample of geometry i lie inside geometry j's hull (deeper than tol), or vice versa?"""
        (ci, ri), (cj, rj) = self.spheres[i], self.spheres[j]
        if np.linalg.norm(transform_points(T[i], ci) - transform_points(T[j], cj)) > ri + rj - 2 * tol:
            return False  # bounding spheres apart
        for a, b in ((i, j), (j, i)):
            T_b_a = np.linalg.inv(T[b]) @ T[a]
            p = transform_points(T_b_a, self.self_points[a])
            eq = self.hulls[b]
            if np.any(np.all(p @ eq[:, :3].T + eq[:, 3] < -tol, axis=1)):
                return True
        return False

    def self_collision(self, q_arm: np.ndarray, opening_m: float = MAX_OPENING_M, tol: float = 0.002) -> str | None:
        """The names of the first pair of links that interpenetrate at q (deeper than tol), or None."""
        T = self.placements(q_arm, opening_m)
        c = np.einsum("gij,gj->gi", T[:, :3, :3], self._centres) + T[:, :3, 3]
        d = np.linalg.norm(c[self._pair_i] - c[self._pair_j], axis=1)
        near = d <= self._radii[self._pair_i] + self._radii[self._pair_j] - 2 * tol  # the rest: spheres apart
        for k in np.flatnonzero(near):  # in the pairs' order: the first pair that interpenetrates, as before
            i, j = self.self_pairs[k]
            if self._penetrates(T, i, j, tol):
                return f"{self.names[i]} / {self.names[j]}"
        return None


# ---------------------------------------------------------------------------------------- the world
@dataclass
class Capture:
    """One depth view as the robot's sensor gave it."""

    depth_m: np.ndarray  # H x W float32, 0 = no return
    K: object  # anypart.codec.Intrinsics
    T_base_cam: np.ndarray  # 4 x 4


@dataclass
class SupportPlane:
    normal: np.ndarray  # unit, pointing up (base frame)
    offset_m: float  # n . p + offset = 0 on the plane
    estimated: bool  # from depth (True) or the installation's known height (False)

    def height(self, points: np.ndarray) -> np.ndarray:
        """Signed distance of points (N, 3) above the plane, m."""
        return points @ self.normal + self.offset_m


@dataclass
class WorldModel:
    config: WorldModelConfig
    plane: SupportPlane
    occupied: np.ndarray  # (X, Y, Z) bool
    target: np.ndarray = field(default=None)  # (X, Y, Z) bool, the grasped object's voxels
    n_points: int = 0
    others: np.ndarray = field(default=None)  # occupied & ~target, kept with the target
    observed: np.ndarray = field(default=None)  # (X, Y, Z) bool: voxels holding an observed point (None: occupied)

    def __post_init__(self):
        if self.target is None:
            self.target = np.zeros_like(self.occupied)
        self.others = self.occupied & ~self.target
        # the occupied voxels' bounding box (base frame): links whose bounding sphere misses it skip the lookup
        idx = np.argwhere(self.occupied)
        lo, vox = np.asarray(self.config.bounds_min_m), self.config.voxel_m
        self.occupied_box = (lo + idx.min(0) * vox, lo + (idx.max(0) + 1) * vox) if len(idx) else None

    def outside_observed(self, point_m: np.ndarray, max_gap_m: float = 0.03) -> str:
        """Why a grasp point (base frame, metres) is not where the robot has seen anything ("" when it is): outside
        the world model's grid, or farther than ``max_gap_m`` from every point the cameras saw (the table's surface
        included: a flat part lies in its band; unseen space never counts, whatever ``unobserved`` says). A grasp
        the cluster places in space the robot never observed is not one it executes."""
        p = np.asarray(point_m, dtype=float).reshape(3)
        idx = self._index(p[None])[0]
        if not self._inside(idx[None])[0]:
            return f"grasp point {np.round(p, 3).tolist()} m lies outside the world model's workspace"
        seen = self.observed if self.observed is not None else self.occupied
        r = int(np.ceil(max_gap_m / self.config.voxel_m))
        lo, hi = np.maximum(idx - r, 0), np.minimum(idx + r + 1, seen.shape)
        near = np.argwhere(seen[lo[0]:hi[0], lo[1]:hi[1], lo[2]:hi[2]]) + lo
        centres = np.asarray(self.config.bounds_min_m) + (near + 0.5) * self.config.voxel_m
        if not len(near) or np.linalg.norm(centres - p, axis=1).min() > max_gap_m:  # a ball, not the cube
            return f"grasp point {np.round(p, 3).tolist()} m is more than {max_gap_m * 100:.0f} cm from anything observed"
        return ""

    def near_occupied(self, centres: np.ndarray, radius: float) -> np.ndarray:
        """Which spheres (centres (C, 3), one radius) may touch an occupied voxel."""
        if self.occupied_box is None:
            return np.zeros(len(centres), bool)
        lo, hi = self.occupied_box
        gap = np.maximum(lo - centres, 0) + np.maximum(centres - hi, 0)
        return np.linalg.norm(gap, axis=1) <= radius

    # ------------------------------------------------------------------ building
    @classmethod
    def from_captures(cls, captures: list[Capture], config: WorldModelConfig | None = None) -> "WorldModel":
        cfg = (config or WorldModelConfig()).validate()
        clouds = []
        for c in captures:
            d = np.where(c.depth_m < cfg.max_range_m, c.depth_m, 0).astype(np.float32)
            pts, _ = backproject(d, c.K)
            clouds.append(transform_points(c.T_base_cam, pts))
        cloud = np.concatenate(clouds) if clouds else np.zeros((0, 3))
        plane = cls._plane(cloud, cfg)
        lo, hi, vox = np.asarray(cfg.bounds_min_m), np.asarray(cfg.bounds_max_m), cfg.voxel_m
        shape = tuple(np.ceil((hi - lo) / vox).astype(int))
        occ = np.zeros(shape, bool)
        above = cloud[plane.height(cloud) > cfg.plane_band_m]
        idx = np.floor((above - lo) / vox).astype(np.int64)
        ok = np.all((idx >= 0) & (idx < shape), axis=1)
        occ[tuple(idx[ok].T)] = True
        seen = np.zeros(shape, bool)  # every surface a camera saw, the table's band included (outside_observed)
        idx_all = np.floor((cloud - lo) / vox).astype(np.int64)
        ok_all = np.all((idx_all >= 0) & (idx_all < shape), axis=1)
        seen[tuple(idx_all[ok_all].T)] = True
        if cfg.unobserved == "occupied":
            occ |= cls._unseen(captures, cfg, shape, plane)
        return cls(cfg, plane, occ, n_points=len(cloud), observed=seen)

    @staticmethod
    def _plane(cloud: np.ndarray, cfg: WorldModelConfig) -> SupportPlane:
        up = np.array([0.0, 0.0, 1.0])
        if cfg.table_height_m is not None:
            return SupportPlane(up, -float(cfg.table_height_m), False)
        z = cloud[:, 2]
        near = z[np.abs(z) < 0.15]  # the table is at the base's height (within 15 cm) on this installation
        if len(near) < 100:
            raise ValueError("no support plane in the captured depth near the robot base's height; "
                             "give the installation's table height (table_height_m)")
        hist, edges = np.histogram(near, bins=np.arange(-0.15, 0.1505, 0.002))
        z0 = edges[np.argmax(hist)] + 0.001
        inl = cloud[np.abs(z - z0) < 0.004]
        c = inl.mean(axis=0)
        n = np.linalg.svd(inl - c, full_matrices=False)[2][2]
        n = n if n[2] > 0 else -n
        if n[2] < np.cos(np.radians(10)):
            n = up  # a fit tilted by more than 10 degrees is not this table: keep it horizontal
        return SupportPlane(n, -float(n @ c), True)

    @staticmethod
    def _unseen(captures, cfg, shape, plane) -> np.ndarray:
        """Voxels above the plane that no capture saw as empty (in front of its depth)."""
        lo, vox = np.asarray(cfg.bounds_min_m), cfg.voxel_m
        grid = np.stack(np.meshgrid(*[np.arange(s) for s in shape], indexing="ij"), -1).reshape(-1, 3)
        centres = lo + (grid + 0.5) * vox
        seen_free = np.zeros(len(centres), bool)
        for c in captures:
            p = transform_points(np.linalg.inv(c.T_base_cam), centres)
            z = p[:, 2]
            with np.errstate(divide="ignore", invalid="ignore"):
                u = np.round(c.K.fx * p[:, 0] / z + c.K.cx)
                v = np.round(c.K.fy * p[:, 1] / z + c.K.cy)
            h, w = c.depth_m.shape
            inside = (z > 0) & (u >= 0) & (u < w) & (v >= 0) & (v < h)
            d = np.zeros(len(centres))
            d[inside] = c.depth_m[v[inside].astype(int), u[inside].astype(int)]
            seen_free |= inside & (d > 0) & (z < d - vox)
        above = plane.height(centres) > cfg.plane_band_m
        return (~seen_free & above).reshape(shape)

    def set_target(self, points_base: np.ndarray) -> int:
        """Mark as the target the connected occupied voxels (26-connected) that hold these points; returns
        the number of target voxels."""
        from scipy import ndimage

        self.target = np.zeros_like(self.occupied)
        idx = self._index(points_base)
        ok = self._inside(idx)
        if ok.any():
            labels, _ = ndimage.label(self.occupied, structure=np.ones((3, 3, 3)))
            hit = np.unique(labels[tuple(idx[ok].T)])
            self.target = np.isin(labels, hit[hit > 0])
        self.others = self.occupied & ~self.target
        return int(self.target.sum())

    def target_reach(self, point_m: np.ndarray) -> float | None:
        """How far from ``point_m`` (base frame) the target's voxels reach (to their far corners), m; None without a
        target."""
        if self.target is None or not self.target.any():
            return None
        vox = self.config.voxel_m
        centres = np.asarray(self.config.bounds_min_m) + (np.argwhere(self.target) + 0.5) * vox
        return float(np.linalg.norm(centres - np.asarray(point_m, float), axis=1).max()) + vox * np.sqrt(3) / 2

    # ------------------------------------------------------------------ queries
    def _index(self, points: np.ndarray) -> np.ndarray:
        return np.floor((points - np.asarray(self.config.bounds_min_m)) / self.config.voxel_m).astype(np.int64)

    def _inside(self, idx: np.ndarray) -> np.ndarray:
        return np.all((idx >= 0) & (idx < self.occupied.shape), axis=-1)

    def lookup(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(in any occupied voxel, in an occupied voxel not the target's) for points (..., 3)."""
        idx = self._index(points)
        ok = self._inside(idx)
        flat = np.ravel_multi_index(tuple(np.where(ok[..., None], idx, 0)[..., i] for i in range(3)), self.occupied.shape)
        return (self.occupied.ravel()[flat] & ok), (self.others.ravel()[flat] & ok)

    def hits(self, points: np.ndarray, ignore_target: bool = False) -> np.ndarray:
        """Which points (..., 3) lie in an occupied voxel (not counting the target's when asked)."""
        any_voxel, other_voxel = self.lookup(points)
        return other_voxel if ignore_target else any_voxel


class WorldModelChecker:
    """Collision checks of a planned segment against the robot's own world model (see the module docstring).

    Called by the executor as ``checker(segment_name, trajectory, opening_m)`` before anything
    moves; raises :class:`CollisionDetected` naming the link, the obstacle and the time.
    """

    def __init__(self, world: WorldModel, body: PandaBody):
        self.world = world
        self.body = body

    def __call__(self, name: str, traj, opening_m: float = MAX_OPENING_M) -> None:
        w, b, cfg = self.world, self.body, self.world.config
        n = len(traj.q)
        ks = np.array(sorted(set(range(0, n, cfg.stride)) | {n - 1}))
        T = np.stack([b.placements(traj.q[k], opening_m) for k in ks]).astype(np.float32)  # (C, G, 4, 4)
        # the fingers may touch the target in the second half of the approach; in the probe and the lift it is attached
        fingers_allowed = np.full(len(ks), name in ("probe", "lift")) | ((name == "approach") & (ks > n // 2))
        first, reason = len(ks), ""
        for g, pts in enumerate(b.points32):
            P = np.matmul(pts[None], T[:, g, :3, :3].transpose(0, 2, 1)) + T[:, g, None, :3, 3]  # (C, N, 3)
            if g not in b.base_idx:
                depth = -w.plane.height(P).min(axis=1)
                bad = np.flatnonzero(depth > cfg.plane_tolerance_m)
                if len(bad) and bad[0] < first:
                    first, reason = bad[0], f"{b.names[g]} reaches {depth[bad[0]] * 1000:.1f} mm below the support plane"
            c, r = b.spheres[g]
            near = w.near_occupied(np.matmul(T[:, g, :3, :3], c.astype(np.float32)) + T[:, g, :3, 3], r)
            hit_all, hit_other = np.zeros(len(ks), bool), np.zeros(len(ks), bool)
            if near.any():
                ha, ho = w.lookup(P[near])
                hit_all[near], hit_other[near] = ha.any(axis=1), ho.any(axis=1)
            if name in ("probe", "lift"):  # the hand carries the target
                hit = hit_other
            elif g in b.finger_idx:
                hit = np.where(fingers_allowed, hit_other, hit_all)
            else:
                hit = hit_all
            bad = np.flatnonzero(hit)
            if len(bad) and bad[0] < first:
                what = "an observed obstacle" if hit_other[bad[0]] else "the target"
                first, reason = bad[0], f"{b.names[g]} enters {what}"
        for c in range(0, min(first, len(ks)), 3):  # self-collision on every third checked sample
            pair = b.self_collision(traj.q[ks[c]], opening_m)
            if pair:
                first, reason = c, f"self-collision {pair}"
                break
        if first < len(ks):
            raise CollisionDetected(f"{name}: {reason} at t={traj.t[ks[first]]:.2f} s")


# ---------------------------------------------------------------------------------------------- view paths
VIEW_DYNAMICS_FACTOR = 0.2  # trials' view motions: of the Panda's limits (the runner takes its cell config's)
VIEW_PLANE_MARGIN_M = 0.02  # trials' view motions: links this far above the support plane (the runner: config)
MAX_CHECK_STEP_RAD = 0.01  # joint motion between two checked samples of a path, rad (about 1 cm at the hand)


def check_samples(q: np.ndarray, max_step_rad: float = MAX_CHECK_STEP_RAD) -> list[int]:
    """Indices of a joint path's samples such that no joint moves more than ``max_step_rad`` between two
    consecutive ones (the first and the last always)."""
    out, last = [0], q[0]
    for k in range(1, len(q)):
        if np.abs(q[k] - last).max() > max_step_rad:
            if out[-1] != k - 1:
                out.append(k - 1)
                last = q[k - 1]
            if np.abs(q[k] - last).max() > max_step_rad:  # one step alone is larger: check both its ends
                out.append(k)
                last = q[k]
    if out[-1] != len(q) - 1:
        out.append(len(q) - 1)
    return out


def path_is_clear(kin_body, traj, plane_z_m: float, margin_m: float) -> str:
    """'' when every checked configuration of ``traj`` (no joint moving more than MAX_CHECK_STEP_RAD between
    two) keeps the arm's links (not its base) ``margin_m`` above the support plane at height ``plane_z_m``
    and free of self-collision; else why not."""
    body = kin_body
    # a pure function of the joint path and the plane: the same path (each trial's first view from the ready pose,
    # the calibration's poses) is checked once per body (the answer is kept by the path's exact bytes)
    q = np.ascontiguousarray(traj.q, np.float64)
    key = (hashlib.blake2b(q.tobytes(), digest_size=16).digest(), q.shape, float(plane_z_m), float(margin_m))
    memo = body.clear_paths
    if key in memo:
        memo.move_to_end(key)
        return memo[key]
    why = _path_problem(body, traj, plane_z_m, margin_m)
    memo[key] = why
    while len(memo) > 256:
        memo.popitem(last=False)
    return why


def _path_problem(body, traj, plane_z_m: float, margin_m: float) -> str:
    for k in check_samples(traj.q):
        T = body.placements(traj.q[k])
        for g, pts in enumerate(body.points):
            if g in body.base_idx:
                continue
            z = (pts @ T[g, :3, :3].T + T[g, :3, 3])[:, 2]
            if z.min() < plane_z_m + margin_m:
                return f"{body.names[g]} passes {1000 * (z.min() - plane_z_m):.0f} mm above the support plane"
        why = body.self_collision(traj.q[k])
        if why:
            return why
    return ""


def view_path_problem(body, traj, frames: list[dict], world_config, plane_z_m: float, margin_m: float) -> str:
    """Why the arm may not follow ``traj`` to an observation view ('' when it may): every checked sample (at most
    0.01 rad apart) ``margin_m`` above the support plane at ``plane_z_m`` and free of self-collision, and, once
    views have been captured (``frames``), clear of the world model of what they saw."""
    why = path_is_clear(body, traj, plane_z_m, margin_m)
    if not why and frames:
        wm = WorldModel.from_captures([Capture(f["depth"], f["K"], f["T_base_cam"]) for f in frames], world_config)
        try:
            WorldModelChecker(wm, body)("view", traj)
        except RobotError as e:
            why = f"{type(e).__name__}: {e}"
    return why
