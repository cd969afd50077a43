"""Scene preparation: back-projection, voxel downsampling, normals and a KD-tree.

All in the camera frame (OpenCV), metres. This is the work ``PrepareScene`` starts at t=0.
"""
from __future__ import annotations

import threading
import time
from collections import OrderedDict
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import cKDTree

from anypart.errors import InvalidArgument
from anypart.geometry import MAX_RANGE_M, Intrinsics, backproject
from anypart.serving.threads import compute_threads

VOXEL_M = 0.004  # scene voxel size, metres
COARSE_VOXEL_M = 0.008  # voxel size of the coarse collision cloud, metres
MAX_SCENE_POINTS = 400_000  # valid pixels back-projected per scene at most (1280x720 with a stride of 2)
MAX_LATERAL_M = 20.0  # back-projected points farther than this from the optical axis (x or y) are dropped, metres
MIN_SCENE_POINTS = 10  # distinct voxels a scene needs (a support plane and any grasp need more than 3)


def voxel_downsample(points: np.ndarray, voxel: float) -> np.ndarray:
    """One point per occupied voxel: the mean of the points in it."""
    if len(points) == 0:
        return points
    # one int64 key per voxel: 21 bits per axis around a fixed bias (+-2^20 voxels: kilometres at any voxel size
    # used here; points lie within MAX_RANGE_M), so no min/max pass over the cloud is needed
    keys = np.floor(points.T * (1.0 / voxel)).astype(np.int64) + (1 << 20)  # 3 x N, each row contiguous
    if keys.min() < 0 or keys.max() >= (1 << 21):
        raise ValueError(f"points beyond +-{(1 << 20) * voxel:.0f} m cannot be voxelised at {voxel} m")
    flat = (keys[0] << 42) | (keys[1] << 21) | keys[2]
    _, inv, counts = np.unique(flat, return_inverse=True, return_counts=True)
    sums = [np.bincount(inv, weights=points[:, j], minlength=counts.size) for j in range(3)]  # 4x np.add.at's speed
    return np.stack(sums, axis=1) / counts[:, None]


def smallest_eigenvectors(cov: np.ndarray) -> np.ndarray:
    """Unit eigenvector of the smallest eigenvalue of each symmetric 3x3 matrix (N x 3 x 3 -> N x 3).

    Closed form (the trigonometric eigenvalue of a symmetric 3x3, then the longest cross product of two
    rows of A - lambda I), about 4x ``np.linalg.eigh`` on a frame's 33k covariances; rows where that is
    ill-conditioned (a repeated smallest eigenvalue: collinear or coincident neighbours) go to eigh.
    """
    a00, a11, a22 = cov[:, 0, 0], cov[:, 1, 1], cov[:, 2, 2]
    a01, a02, a12 = cov[:, 0, 1], cov[:, 0, 2], cov[:, 1, 2]
    q = (a00 + a11 + a22) / 3.0
    b00, b11, b22 = a00 - q, a11 - q, a22 - q
    p = np.sqrt((b00**2 + b11**2 + b22**2 + 2.0 * (a01**2 + a02**2 + a12**2)) / 6.0)
    ps = np.where(p > 0, p, 1.0)
    det_b = b00 * (b11 * b22 - a12 * a12) - a01 * (a01 * b22 - a12 * a02) + a02 * (a01 * a12 - b11 * a02)
    phi = np.arccos(np.clip(det_b / (2.0 * ps**3), -1.0, 1.0)) / 3.0
    lam = q + 2.0 * p * np.cos(phi + 2.0 * np.pi / 3.0)  # the smallest of q + 2 p cos(phi + 2 pi k / 3)
    r0 = np.stack([a00 - lam, a01, a02], 1)
    r1 = np.stack([a01, a11 - lam, a12], 1)
    r2 = np.stack([a02, a12, a22 - lam], 1)
    cands = np.stack([np.cross(r0, r1), np.cross(r0, r2), np.cross(r1, r2)], 1)  # each is orthogonal to 2 rows
    n2 = np.einsum("nki,nki->nk", cands, cands)
    best = n2.argmax(1)
    rows = np.arange(len(cov))
    v, norm = cands[rows, best], np.sqrt(n2[rows, best])
    ill = norm <= 1e-6 * np.maximum(p, 1e-300) ** 2  # the cross products vanish: no unique smallest direction
    out = v / np.where(ill, 1.0, norm)[:, None]
    if ill.any():
        out[ill] = np.linalg.eigh(cov[ill])[1][:, :, 0]
    return out


def estimate_normals(points: np.ndarray, tree: cKDTree, k: int = 12, viewpoint: np.ndarray | None = None,
                     query: np.ndarray | None = None) -> np.ndarray:
    """Unit normals by PCA over the k nearest neighbours, oriented toward the viewpoint (the camera)."""
    q = points if query is None else query
    if len(q) == 0:
        return np.zeros((0, 3))
    k = int(min(k, len(points)))
    # the KD-tree's own threads (the server's compute budget): the same neighbours, about 1.6x faster on 2 idle cores
    _, idx = tree.query(q, k=k, workers=compute_threads())
    idx = np.asarray(idx).reshape(len(q), k)
    nb = points[idx]
    nb = nb - nb.mean(axis=1, keepdims=True)
    cov = np.matmul(nb.transpose(0, 2, 1), nb)  # batched 3x3 scatter matrices (3x faster than the einsum)
    n = smallest_eigenvectors(cov)
    vp = np.zeros(3) if viewpoint is None else viewpoint
    flip = np.einsum("ni,ni->n", n, vp - q) < 0
    n[flip] *= -1
    return n


def support_plane(points: np.ndarray, rng: np.random.Generator, iters: int = 64, tol: float = 0.006,
                  sample: int = 3000) -> tuple[np.ndarray, float, float]:
    """The dominant plane (the table), by RANSAC: unit normal toward the camera, offset d (n.p + d = 0),
    and the fraction of points on it."""
    best = (np.array([0.0, 0.0, -1.0]), 0.0, -1)
    if len(points) < 3:
        return best[0], best[1], 0.0
    sub = points[rng.choice(len(points), size=min(sample, len(points)), replace=False)]
    for _ in range(iters):
        a, b, c = sub[rng.choice(len(sub), 3, replace=False)]
        n = np.cross(b - a, c - a)
        norm = np.linalg.norm(n)
        if norm < 1e-9:
            continue
        n /= norm
        d = -float(n @ a)
        count = int((np.abs(sub @ n + d) < tol).sum())
        if count > best[2]:
            best = (n, d, count)
    n, d, count = best
    # a 3-point hypothesis is off by up to ``tol``: refit the inliers by least squares (twice, tightening), so
    # planners that put fingertips millimetres above the table (a flat blade) trust the plane to ~1 mm
    for band in (tol, tol / 2):
        inl = sub[np.abs(sub @ n + d) < band]
        if len(inl) < 3:
            break
        c = inl.mean(axis=0)
        n_fit = np.linalg.svd(inl - c, full_matrices=False)[2][2]
        n = n_fit if n_fit @ n > 0 else -n_fit
        d = -float(n @ c)
    count = int((np.abs(sub @ n + d) < tol).sum())
    if d < 0:  # the camera (origin) lies on the positive side: n points toward it
        n, d = -n, -d
    return n, d, max(count, 0) / len(sub)


REGION_CACHE = 2  # masks whose points a scene keeps: the part, and the region around it (post-filter mode)


@dataclass
class Scene:
    depth: np.ndarray  # H x W, metres
    K: Intrinsics
    points: np.ndarray  # (N, 3) voxel-downsampled scene cloud, camera frame
    _normals: np.ndarray | None  # (N, 3) unit, toward the camera; None: estimated at first use (``normals``)
    tree: cKDTree
    coarse_points: np.ndarray  # (M, 3) the cloud at COARSE_VOXEL_M, for fast candidate rejection
    coarse_tree: cKDTree
    up: np.ndarray  # unit normal of the support plane (the table), toward the camera
    plane_d: float  # up . p + plane_d = 0 on the support plane
    prepare_ms: float = 0.0
    created: float = field(default_factory=time.monotonic)
    _lock: threading.Lock = field(default_factory=threading.Lock, repr=False, compare=False)
    # back-projections made once per scene and mask (region_points, frame_points): the stage and every backend
    # read the same arrays instead of back-projecting the part again
    _regions: list = field(default_factory=list, repr=False, compare=False)
    _frame_points: np.ndarray | None = field(default=None, repr=False, compare=False)

    def region_points(self, mask: np.ndarray) -> np.ndarray:
        """(P, 3) camera-frame points of the mask's pixels with valid depth (``anypart.geometry.backproject``),
        back-projected once per mask object: the part mask's points are shared by the planner and the stage.
        The arrays are shared: read them, do not write."""
        with self._lock:
            for m, pts in self._regions:
                if m is mask:
                    return pts
        pts, _ = backproject(self.depth, self.K, mask)
        pts.flags.writeable = False
        with self._lock:
            self._regions = [(mask, pts), *self._regions[:REGION_CACHE - 1]]
        return pts

    @property
    def frame_points(self) -> np.ndarray:
        """(N, 3) the frame's valid pixels back-projected (not voxelised, unlike ``points``; strided as
        ``prepare_scene`` strides beyond MAX_SCENE_POINTS, so a scene keeps at most that many), once per scene;
        read-only."""
        if self._frame_points is None:
            n_valid = int(np.count_nonzero((self.depth > 0) & (self.depth < MAX_RANGE_M)))
            stride = max(1, int(np.ceil(np.sqrt(n_valid / MAX_SCENE_POINTS))))
            pts, _ = backproject(self.depth if stride == 1 else _strided(self.depth, stride), self.K)
            pts.flags.writeable = False
            with self._lock:
                self._frame_points = pts
        return self._frame_points

    @property
    def shape(self) -> tuple[int, int]:
        return self.depth.shape  # type: ignore[return-value]

    @property
    def normals(self) -> np.ndarray:
        """(N, 3) unit normals of ``points``, toward the camera: estimated here, once, if the scene was prepared
        without them (only the quality model reads them)."""
        if self._normals is None:
            with self._lock:
                if self._normals is None:
                    self._normals = estimate_normals(self.points, self.tree)
        return self._normals


def _strided(depth: np.ndarray, stride: int) -> np.ndarray:
    """The depth image with every pixel off the ``stride`` grid set to 0 (no reading)."""
    sub = np.zeros_like(depth)
    sub[::stride, ::stride] = depth[::stride, ::stride]
    return sub


def prepare_scene(depth: np.ndarray, K: Intrinsics, voxel: float = VOXEL_M, normals: bool = True) -> Scene:
    """Back-project (at most MAX_SCENE_POINTS points: a pixel stride beyond that), voxelise, KD-tree, support
    plane, and the normals unless ``normals=False`` (then ``Scene.normals`` estimates them at first use: about
    60 % of the preparation of a 640x480 frame, and only the quality model reads them; the grasp server asks for
    them when its ranking is the quality model's)."""
    t0 = time.perf_counter()
    n_valid = int(np.count_nonzero((depth > 0) & (depth < MAX_RANGE_M)))
    if n_valid < 10:
        raise InvalidArgument(f"depth has fewer than 10 valid pixels ({n_valid})", field="depth.data")
    stride = int(np.ceil(np.sqrt(n_valid / MAX_SCENE_POINTS)))
    # bounded memory and time for any image size the codec admits
    depth_for_points = _strided(depth, stride) if stride > 1 else depth
    pts, _ = backproject(depth_for_points, K)
    far = np.abs(pts[:, :2]).max(axis=1) > MAX_LATERAL_M  # (codec's field-of-view bound keeps these few)
    if far.any():
        pts = pts[~far]
    pts = voxel_downsample(pts, voxel)
    if len(pts) < MIN_SCENE_POINTS:
        raise InvalidArgument(f"depth gives {len(pts)} distinct points within {MAX_LATERAL_M:g} m of the optical "
                              f"axis at {voxel * 1000:g} mm, fewer than {MIN_SCENE_POINTS}", field="depth.data")
    tree = cKDTree(pts)
    scene_normals = estimate_normals(pts, tree) if normals else None
    coarse = voxel_downsample(pts, COARSE_VOXEL_M)
    up, d, _ = support_plane(pts, np.random.default_rng(0))
    return Scene(depth, K, pts, scene_normals, tree, coarse, cKDTree(coarse), up, d, (time.perf_counter() - t0) * 1000.0)


class SceneCache:
    """Prepared scenes by request id: bounded (LRU) and expiring."""

    def __init__(self, capacity: int = 16, ttl_s: float = 60.0):
        self.capacity = capacity
        self.ttl_s = ttl_s
        self._items: OrderedDict[str, Scene] = OrderedDict()
        self._lock = threading.Lock()

    def put(self, key: str, scene: Scene) -> None:
        with self._lock:
            self._items[key] = scene
            self._items.move_to_end(key)
            while len(self._items) > self.capacity:
                self._items.popitem(last=False)

    def get(self, key: str) -> Scene | None:
        now = time.monotonic()
        with self._lock:
            for k in [k for k, s in self._items.items() if now - s.created > self.ttl_s]:
                del self._items[k]
            s = self._items.get(key)
            if s is not None:
                self._items.move_to_end(key)
            return s

    def __len__(self) -> int:
        return len(self._items)
