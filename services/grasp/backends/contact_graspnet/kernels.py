"""Compiled loops for Contact-GraspNet's graph operations on the CPU (numba), with the pure numpy / scipy
versions as the fallback where numba is not installed or cannot compile.

Why loops: the ball query asks, for each centre, for the *first* k source points by index within r
(torch-cluster's semantics, which the checkpoint was trained with). A loop over the sources that stops at the
k-th hit reads only the prefix it needs (about 5,000 of 20,000 points for the 2 cm ball of a dense frame, a
few hundred for the 8 cm one); a KD-tree has to return every point of the ball, or be queried once per index
range (measured on a 640x480 frame's local region: the three first-level radii 100 ms through scipy's
cKDTree, 20 ms in one compiled loop, 11 ms on two threads). Farthest-point sampling is a loop of tiny vector
steps whose cost in numpy is the per-call overhead.

Both kernels compute exactly what the numpy versions do (float64 squared distances <= r^2 for the ball;
((dx^2 + dy^2) + dz^2) in float32 and the lowest index among equal maxima for FPS): ``tests/test_cgn_kernels.py``
checks each against the other on random and real clouds.

Both kernels are compiled at the first ``available()`` in each process (about a second in all; Contact-GraspNet's
load asks), so nothing is cached on disk; a numba that cannot compile here leaves the numpy / scipy path on.
"""
from __future__ import annotations

import functools
import logging
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np

log = logging.getLogger(__name__)
_pool: ThreadPoolExecutor | None = None
_pool_workers = 0
_pool_lock = threading.Lock()


@functools.lru_cache(maxsize=1)
def _numba_kernels():
    """(ball_query, fps) compiled with numba, or None where numba is not installed or cannot compile here (the
    numpy / scipy path then runs; the reason is logged)."""
    try:
        from numba import njit
    except ImportError:
        return None
    try:
        return _compile(njit)
    except Exception as e:  # a numba / llvmlite build that cannot compile on this machine
        log.warning("numba could not compile the graph kernels (%s: %s); using the scipy / numpy path",
                    type(e).__name__, str(e)[:300])
        return None


def _compile(njit):
    """Both kernels, compiled now (one call each on tiny inputs of the served types) rather than at first use."""

    @njit(nogil=True, cache=False)
    def first_k_within(S, C, r2, k, idx, count):  # pragma: no cover - compiled
        N = S.shape[0]
        for m in range(C.shape[0]):
            cx, cy, cz = C[m, 0], C[m, 1], C[m, 2]
            n = 0
            for j in range(N):
                dx = S[j, 0] - cx
                dy = S[j, 1] - cy
                dz = S[j, 2] - cz
                if dx * dx + dy * dy + dz * dz <= r2:
                    idx[m, n] = j
                    n += 1
                    if n == k:
                        break
            count[m] = n

    @njit(nogil=True, cache=False)
    def fps(x, y, z, n, start, idx):  # pragma: no cover - compiled
        N = x.shape[0]
        dist = np.full(N, np.inf, dtype=np.float32)
        far = start
        for i in range(n):
            idx[i] = far
            fx, fy, fz = x[far], y[far], z[far]
            best, best_j = np.float32(-1.0), 0
            for j in range(N):
                dx = x[j] - fx
                dy = y[j] - fy
                dz = z[j] - fz
                d = (dx * dx + dy * dy) + dz * dz
                if d < dist[j]:
                    dist[j] = d
                if dist[j] > best:  # strict: the lowest index among equal maxima (numpy's argmax)
                    best, best_j = dist[j], j
            far = best_j

    S = np.zeros((2, 3))
    first_k_within(S, S, 1.0, 1, np.zeros((2, 1), np.int64), np.zeros(2, np.int64))
    x = np.zeros(2, np.float32)
    fps(x, x, x, 1, 0, np.zeros(1, np.int64))
    return first_k_within, fps


def available() -> bool:
    """Whether the compiled kernels can be used (numba installed, and it compiled them here)."""
    return _numba_kernels() is not None


def _executor(workers: int) -> ThreadPoolExecutor:
    """One pool per process for the ball query's threads, grown when a caller asks for more workers."""
    global _pool, _pool_workers
    with _pool_lock:
        if _pool is None or _pool_workers < workers:
            _pool, _pool_workers = ThreadPoolExecutor(max_workers=workers, thread_name_prefix="anypart-kernel"), workers
        return _pool


def ball_query(S: np.ndarray, C: np.ndarray, radius: float, k: int, workers: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """For each centre (row of C), the first ``k`` row indices of S (by index) within ``radius``, as (M, k) int64
    (unused slots 0) and the count found per centre. ``workers`` threads split the centres (the kernel releases
    the GIL)."""
    first_k_within = _numba_kernels()[0]
    S = np.ascontiguousarray(S, dtype=np.float64)
    C = np.ascontiguousarray(C, dtype=np.float64)
    M = len(C)
    idx = np.zeros((M, k), dtype=np.int64)
    count = np.zeros(M, dtype=np.int64)
    r2 = float(radius) * float(radius)
    workers = max(1, min(int(workers), M // 64 or 1))
    if workers == 1:
        first_k_within(S, C, r2, k, idx, count)
    else:
        bounds = np.linspace(0, M, workers + 1).astype(int)
        futures = [_executor(workers).submit(first_k_within, S, C[a:b], r2, k, idx[a:b], count[a:b])
                   for a, b in zip(bounds[:-1], bounds[1:])]
        for f in futures:
            f.result()
    return idx, count


def farthest_point_sample(pos: np.ndarray, n: int, start: int = 0) -> np.ndarray:
    """Greedy FPS from ``start`` (float32 arithmetic, ties to the lowest index): indices (n,) int64."""
    fps = _numba_kernels()[1]
    pos = np.asarray(pos, dtype=np.float32)
    x, y, z = (np.ascontiguousarray(pos[:, j]) for j in range(3))
    n = min(int(n), len(pos))
    idx = np.empty(n, dtype=np.int64)
    if n:
        fps(x, y, z, n, int(start), idx)
    return idx
