"""Class-agnostic part proposals on an object crop, from geometry and colour, and the features that describe them.

A part is proposed as a *region*: the crop's object pixels (those standing above the support plane fitted
to the crop's border ring) clustered by image position, depth and colour (k-means). Each region is
described by features that name no object type: where it lies along the object's own principal axes
(scale-free), how wide the object is there against its widest, how high it stands against the object's
depth range, how its colour and depth differ from the object's, how thin it is (distance to the object's
outline). A text-conditioned head (:mod:`anypart.lite.partnet`) scores every region against the part
prompt; the part's mask is the union of the regions it accepts. The idea: "handle" is learned as the
shape of a handle across many types, not per type.

Everything here works on a crop resized to ``WORK_SIZE``; depth in metres (0 = no reading).
"""
from __future__ import annotations

import threading
from dataclasses import dataclass

import numpy as np

WORK_SIZE = 96  # the crop is analysed at WORK_SIZE x WORK_SIZE pixels
PLANE_TOL_M = 0.006  # a pixel nearer than the border ring's plane by more than this belongs to the object
RING_PX = 4  # width of the crop's border ring whose depth the support plane is fitted to, pixels
N_REGIONS = 20  # k-means clusters per object (fewer for a small object: one per MIN_REGION_PX pixels)
MIN_REGION_PX = 24  # a region holds at least about this many pixels on average
# at most this many connected pieces are kept (the largest, in their order): a noisy or hostile crop falls apart
# into hundreds of pieces and each costs feature work; the development crops had at most 57
MAX_PIECES = 64
KMEANS_ITERS = 8
# k-means feature weights: image position (per crop side), depth (per metre), colour (Lab, per unit)
W_POS, W_DEPTH, W_COLOUR = 1.0, 6.0, 0.6
N_FEATURES = 40  # region features (see :func:`region_features`); a head reads the first ``n_features`` of its card
# names the regions and their features: a cache of computed features (``anypart train parts-folds --cache``) is
# read back only when written by the same version (change it with the proposals or the features)
REGIONS_VERSION = "3"  # 2: features 30-39 (1a1c625); 3: occluding edges without wrap-around, openings past shadows
FRONT_EDGE_M = 0.015  # a pixel whose neighbour 2 px away reads this much farther is on a front (occluding) edge
GEODESIC_MAX_STEPS = 300  # geodesic distances are grown at most this many pixel steps (farther: the maximum)


@dataclass
class Regions:
    """The object's regions on the WORK_SIZE crop."""
    labels: np.ndarray  # (S, S) int: region index, -1 for pixels not on the object
    features: np.ndarray  # (R, N_FEATURES) float32
    object_mask: np.ndarray  # (S, S) bool: the pixels taken for the object

    @property
    def n(self) -> int:
        return len(self.features)


def _resize(rgb: np.ndarray, depth: np.ndarray | None):
    import cv2

    s = WORK_SIZE
    r = cv2.resize(np.ascontiguousarray(rgb), (s, s), interpolation=cv2.INTER_AREA)
    d = (np.zeros((s, s), np.float32) if depth is None else
         cv2.resize(np.asarray(depth, np.float32), (s, s), interpolation=cv2.INTER_NEAREST))
    return r, d


def object_and_plane(d: np.ndarray, rng: np.random.Generator | None = None,
                     iters: int = 40) -> tuple[np.ndarray, np.ndarray | None]:
    """The object's pixels and the support plane's depth at every pixel, metres (None when no plane fits).

    The object: pixels standing above the plane fitted (RANSAC on 1/depth, linear in pixel coordinates for any
    plane) to the crop's border ring: every component overlapping the crop's middle half (at least 8 pixels), else
    the largest; all valid pixels when no plane fits (the object fills the crop); none when a plane fits and
    nothing stands above it."""
    import cv2

    s = d.shape[0]
    valid = d > 0
    z_plane = None
    if valid.sum() < 20:
        return np.ones_like(valid), None
    ring = np.zeros_like(valid)
    ring[:RING_PX], ring[-RING_PX:], ring[:, :RING_PX], ring[:, -RING_PX:] = True, True, True, True
    rows, cols = np.nonzero(ring & valid)
    fg = valid.copy()
    if len(rows) >= 12:
        from anypart.lite.proposals import fit_inverse_depth_plane

        best, best_n = fit_inverse_depth_plane(d, rows, cols, PLANE_TOL_M, rng or np.random.default_rng(0), iters)
        if best is not None and best_n >= 0.4 * len(rows):
            cc, rr = np.meshgrid(np.arange(s), np.arange(s))
            z_plane = 1.0 / np.maximum(best[0] * cc + best[1] * rr + best[2], 1e-6)
            fg = valid & (d < z_plane - PLANE_TOL_M)
    n, lab, stats, _ = cv2.connectedComponentsWithStats(fg.astype(np.uint8), connectivity=8)
    if n <= 1:
        return fg, z_plane  # a plane and nothing on it: no object (no regions, the part is not found)
    q0, q1 = s // 4, s - s // 4
    mid = set(np.unique(lab[q0:q1, q0:q1])) - {0}
    keep = [k for k in mid if stats[k][4] >= 8] or [1 + int(np.argmax(stats[1:, 4]))]
    return np.isin(lab, keep), z_plane


_KMEANS_LOCK = threading.Lock()  # OpenCV's k-means draws from its process-wide RNG: seeded per call, under a lock


def _kmeans(X: np.ndarray, k: int, iters: int, seed: int) -> np.ndarray:
    """Labels of a k-means (k-means++ seeding, OpenCV) of the rows of X, deterministic for a seed."""
    import cv2

    crit = (cv2.TERM_CRITERIA_MAX_ITER + cv2.TERM_CRITERIA_EPS, iters, 1e-3)
    with _KMEANS_LOCK:
        cv2.setRNGSeed(seed)
        _, lab, _ = cv2.kmeans(np.ascontiguousarray(X, np.float32), k, None, crit, 1, cv2.KMEANS_PP_CENTERS)
    return lab.ravel()


def propose(rgb: np.ndarray, depth: np.ndarray | None, seed: int = 0, n_features: int = N_FEATURES) -> Regions:
    """The object's regions and their features on a crop (uint8 RGB, depth in metres or None). ``n_features``: the
    columns a reader needs (a head reads its card's first ones): the shape-class features (30-39) are computed only
    when it needs them, and are 0 otherwise."""
    import cv2

    rgb_s, d = _resize(rgb, depth)
    rng = np.random.default_rng(seed)
    obj, z_plane = object_and_plane(d, rng)
    s = WORK_SIZE
    rows, cols = np.nonzero(obj)
    lab_img = cv2.cvtColor(rgb_s, cv2.COLOR_RGB2LAB).astype(np.float32) / 255.0
    dv = d[rows, cols]
    has_d = dv > 0
    med = float(np.median(dv[has_d])) if has_d.any() else 0.0
    drel = np.where(has_d, dv - med, 0.0)
    X = np.concatenate([np.stack([cols / s, rows / s], 1) * W_POS, (drel * W_DEPTH)[:, None],
                        lab_img[rows, cols] * W_COLOUR], 1).astype(np.float32)
    k = int(max(1, min(N_REGIONS, len(rows) // MIN_REGION_PX)))
    lab = _kmeans(X, k, KMEANS_ITERS, seed) if k > 1 else np.zeros(len(rows), int)
    # split clusters that fall apart in the image into connected pieces (a cluster spanning both handles);
    # pieces under 3 pixels stay unlabelled (-1: never pasted)
    labels = -np.ones((s, s), int)
    nxt = 0
    for j in range(k):
        m = np.zeros((s, s), np.uint8)
        sel = lab == j
        if not sel.any():
            continue
        m[rows[sel], cols[sel]] = 1
        nc, cl = cv2.connectedComponents(m, connectivity=8)
        for c in range(1, nc):
            piece = cl == c
            if piece.sum() >= 3:
                labels[piece] = nxt
                nxt += 1
    if nxt > MAX_PIECES:  # the largest pieces keep their order; the rest are unlabelled
        sizes = np.bincount(labels[labels >= 0], minlength=nxt)
        keep = np.zeros(nxt, bool)
        keep[np.argsort(-sizes, kind="stable")[:MAX_PIECES]] = True
        new = np.where(keep, np.cumsum(keep) - 1, -1)
        labels = np.where(labels >= 0, new[np.maximum(labels, 0)], -1)
        nxt = MAX_PIECES
    feats = region_features(labels, obj, d, lab_img, nxt, z_plane, shape_classes=n_features > 30)
    return Regions(labels, feats, obj)


def geodesic(obj: np.ndarray, seed: tuple[int, int], max_steps: int = GEODESIC_MAX_STEPS) -> np.ndarray:
    """Steps (8-connected) from ``seed`` (row, col) to every pixel of ``obj`` inside it; pixels not reached within
    ``max_steps`` (or in another piece) get the largest distance reached + 1."""
    import cv2

    dist = np.full(obj.shape, -1, np.int32)
    front = np.zeros(obj.shape, np.uint8)
    front[seed] = 1
    reached = front.astype(bool) & obj
    dist[reached] = 0
    m = obj.astype(np.uint8)
    k = np.ones((3, 3), np.uint8)
    for step in range(1, max_steps + 1):
        grown = cv2.dilate(reached.astype(np.uint8), k) & m
        new = grown.astype(bool) & ~reached
        if not new.any():
            break
        dist[new] = step
        reached |= new
    top = int(dist.max()) if (dist >= 0).any() else 0
    dist[obj & (dist < 0)] = top + 1
    return dist


def _holes(obj: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Pixels seen through the object: the valid-depth pixels (at least 4) of pieces of everything that is not the
    object (missing readings included, so a shadow does not cut the background off the border) that do not touch
    the crop's border (a loop's opening)."""
    import cv2

    n, lab, stats, _ = cv2.connectedComponentsWithStats((~obj).astype(np.uint8), connectivity=4)
    out = np.zeros(obj.shape, bool)
    hh, ww = obj.shape
    for k in range(1, n):
        x, y, w, h, _ = stats[k]
        if x > 0 and y > 0 and x + w < ww and y + h < hh:
            seen = (lab == k) & (d > 0)
            if seen.sum() >= 4:
                out |= seen
    return out


def _front_edges(d: np.ndarray) -> np.ndarray:
    """Pixels with depth whose neighbour two pixels away (either axis, either side; none beyond the crop's edge)
    has depth and reads FRONT_EDGE_M farther: the near side of an occluding edge."""
    out = np.zeros(d.shape, bool)
    here, there = d[:, :-2], d[:, 2:]
    out[:, :-2] |= (here > 0) & (there > 0) & (there - here > FRONT_EDGE_M)
    out[:, 2:] |= (there > 0) & (here > 0) & (here - there > FRONT_EDGE_M)
    here, there = d[:-2], d[2:]
    out[:-2] |= (here > 0) & (there > 0) & (there - here > FRONT_EDGE_M)
    out[2:] |= (there > 0) & (here > 0) & (here - there > FRONT_EDGE_M)
    return out


def region_features(labels: np.ndarray, obj: np.ndarray, d: np.ndarray, lab_img: np.ndarray, n: int,
                    z_plane: np.ndarray | None = None, shape_classes: bool = True) -> np.ndarray:
    """(n, N_FEATURES) per region, each scale-free or in metres relative to the object:

    0-1 centroid along the object's major / minor principal axis (image plane), in units of the object's
    half extent there, the major axis signed towards the object's heavier (more pixels) end; 2-3 their
    absolute values; 4 the region's share of the object's pixels; 5 the object's width across the major axis
    at the region's centroid over the object's largest width; 6 the region's spread along / 7 across the
    major axis over the object's; 8 mean distance to the object's outline over its largest such distance;
    9 depth relative to the object's median, metres (clipped to +-0.3); 10 the same over the object's depth
    spread; 11 depth spread inside the region, metres; 12 share of its pixels without depth; 13-15 Lab colour
    minus the object's mean; 16 colour distance to the object's mean; 17 share of the object with a colour
    near this region's; 18 distance of the centroid to the object's centre, in half major extents; 19 the
    object's elongation (minor over major extent); 20 the object's share of the crop; 21 share of the region's
    pixels on the object's outline; 22 fraction of the object's pixels nearer the camera than the region's
    mean; 23-24 the region's mean depth gradient across x / y, metres per pixel x 100 (raw depth: holes and
    edges included); 25 share of the region's pixels near the object's convex-hull deficit; 26-29 against
    its neighbours (regions it shares an outline with, weighted by the length shared): depth minus theirs,
    metres (clipped to +-0.1), colour distance to theirs, its pixel count over theirs (log), the number of
    neighbours over 8.

    Shape classes, scale-free (a handle, a loop, a rim or a flat plate reads the same on any object):
    30-31 height above the support plane along the ray (its mean, its range inside the region) over the object's
    largest (0 without a plane); 32-33 geodesic distance (inside the object, from its thickest pixel) of the
    region's mean, and its range, over the object's largest (the far end of a thin arm scores 1); 34 the
    object's largest inner distance inside the region over the object's largest (how thick the object is
    here); 35 the region's own elongation (minor over major spread) and 36 |cos| between its axis and the
    object's major axis; 37 share of its pixels beside an opening seen through the object (a loop); 38 share of
    its pixels on the near side of an occluding edge; 39 its depth's residual to a plane fitted over it (u, v ->
    depth) over the object's depth spread (flat plate 0, curved wall more)."""
    import cv2

    s = labels.shape[0]
    out = np.zeros((n, N_FEATURES), np.float32)
    rows, cols = np.nonzero(obj)
    if n == 0 or len(rows) < 3:
        return out
    P = np.stack([cols, rows], 1).astype(np.float64)
    c = P.mean(0)
    cov = np.cov((P - c).T) + 1e-6 * np.eye(2)
    w, V = np.linalg.eigh(cov)
    major, minor = V[:, 1], V[:, 0]
    a = (P - c) @ major
    b = (P - c) @ minor
    if (a > 0).sum() < (a < 0).sum():  # the heavier end on +major
        major, a = -major, -a
    ha, hb = max(np.abs(a).max(), 1.0), max(np.abs(b).max(), 1.0)
    # width profile across the major axis
    nb = 16
    bins = np.clip(((a / ha + 1) / 2 * nb).astype(int), 0, nb - 1)
    wid = np.zeros(nb)
    for k in range(nb):
        m = bins == k
        if m.any():
            wid[k] = b[m].max() - b[m].min() + 1
    wmax = max(wid.max(), 1.0)
    dist = cv2.distanceTransform(np.pad(obj, 1).astype(np.uint8), cv2.DIST_L2, 3)[1:-1, 1:-1]
    dmax = max(float(dist.max()), 1.0)
    dv = d[obj]
    has = dv > 0
    med = float(np.median(dv[has])) if has.any() else 0.0
    spread = float(np.percentile(dv[has], 90) - np.percentile(dv[has], 10)) if has.sum() > 4 else 0.0
    col = lab_img[obj]
    cmean = col.mean(0)
    edge = obj & ~cv2.erode(obj.astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool)
    gx = cv2.Sobel(d, cv2.CV_32F, 1, 0, ksize=3) / 8.0
    gy = cv2.Sobel(d, cv2.CV_32F, 0, 1, ksize=3) / 8.0
    hull = cv2.convexHull(np.stack([cols, rows], 1).astype(np.int32))
    hull_m = np.zeros((s, s), np.uint8)
    cv2.fillConvexPoly(hull_m, hull, 1)
    deficit = hull_m.astype(bool) & ~obj
    deficit_near = cv2.dilate(deficit.astype(np.uint8), np.ones((7, 7), np.uint8)).astype(bool)
    lab_obj = labels[obj]
    # adjacency: 4-neighbour pixel pairs with two different regions
    adj = np.zeros((n, n), np.float64)
    for u, v in ((labels[:, :-1], labels[:, 1:]), (labels[:-1, :], labels[1:, :])):
        m = (u >= 0) & (v >= 0) & (u != v)
        np.add.at(adj, (u[m], v[m]), 1.0)
    adj = adj + adj.T
    means = np.zeros((n, 5))
    for j in range(n):
        mj = labels == j
        if mj.any():
            dj = d[mj]
            means[j] = [float(dj[dj > 0].mean()) if (dj > 0).any() else med, *lab_img[mj].mean(0), mj.sum()]
    for j in range(n):
        mj = labels == j
        sel = lab_obj == j
        if not sel.any():
            continue
        aj, bj = a[sel], b[sel]
        ca, cb = aj.mean(), bj.mean()
        dj = d[mj]
        hj = dj > 0
        mdj = float(dj[hj].mean()) if hj.any() else med
        cj = lab_img[mj].mean(0)
        k = int(np.clip((ca / ha + 1) / 2 * nb, 0, nb - 1))
        out[j] = [ca / ha, cb / hb, abs(ca) / ha, abs(cb) / hb, sel.mean(), wid[k] / wmax,
                  (aj.max() - aj.min() + 1) / (2 * ha), (bj.max() - bj.min() + 1) / (2 * hb),
                  float(dist[mj].mean()) / dmax,
                  np.clip(mdj - med, -0.3, 0.3), (mdj - med) / max(spread, 1e-3) if spread > 0 else 0.0,
                  float(dj[hj].std()) if hj.sum() > 1 else 0.0, 1.0 - hj.mean(),
                  *(cj - cmean), float(np.linalg.norm(cj - cmean)),
                  float((np.linalg.norm(col - cj, axis=1) < 0.06).mean()),
                  float(np.hypot(ca / ha, cb / ha)), hb / ha, obj.mean(),
                  float(edge[mj].mean()) if mj.any() else 0.0,
                  float((dv[has] < mdj).mean()) if has.any() else 0.5,
                  float(gx[mj].mean()) * 100.0, float(gy[mj].mean()) * 100.0,
                  float(deficit_near[mj].mean()), 0.0, 0.0, 0.0, 0.0, *([0.0] * 10)]
        wn = adj[j]
        if wn.sum() > 0:
            wn = wn / wn.sum()
            out[j, 26] = np.clip(means[j, 0] - float(wn @ means[:, 0]), -0.1, 0.1)
            out[j, 27] = float(np.linalg.norm(means[j, 1:4] - wn @ means[:, 1:4]))
            out[j, 28] = float(np.log(max(means[j, 4], 1.0) / max(float(wn @ means[:, 4]), 1.0)))
            out[j, 29] = float((adj[j] > 0).sum()) / 8.0
    out[:, 10] = np.clip(out[:, 10], -3, 3)
    if shape_classes:
        # height above the plane, geodesic distance from the thickest pixel, openings, front edges
        h_m = np.where(obj & (d > 0), np.maximum(z_plane - d, 0.0), 0.0) if z_plane is not None else np.zeros_like(d)
        hmax = max(float(h_m.max()), 1e-3)
        r0, c0 = np.unravel_index(int(np.argmax(np.where(obj, dist, -1.0))), dist.shape)
        geo = geodesic(obj, (int(r0), int(c0))).astype(np.float64)
        gmax = max(float(geo[obj].max()), 1.0)
        near_hole = cv2.dilate(_holes(obj, d).astype(np.uint8), np.ones((5, 5), np.uint8)).astype(bool)
        out[:, 30:40] = _shape_class(labels, n, d, h_m, hmax, geo, gmax, dist, dmax, major, near_hole,
                                     _front_edges(d), spread)
    return out


def _shape_class(labels, n, d, h_m, hmax, geo, gmax, dist, dmax, major, near_hole, front, spread) -> np.ndarray:
    """Features 30-39 of every region (see :func:`region_features`), from per-region sums (one pass each)."""
    out = np.zeros((n, 10), np.float64)
    on = labels >= 0
    lab = labels[on]
    rows, cols = np.nonzero(on)
    u, v = cols.astype(np.float64), rows.astype(np.float64)
    z = d[on].astype(np.float64)
    has = z > 0

    def count(w=None, m=None):
        sel = np.ones(len(lab), bool) if m is None else m
        return np.bincount(lab[sel], weights=None if w is None else w[sel], minlength=n)[:n]

    def extrema(x, m):
        hi, lo = np.full(n, -np.inf), np.full(n, np.inf)
        np.maximum.at(hi, lab[m], x[m]), np.minimum.at(lo, lab[m], x[m])
        return hi, lo

    npx, nd = count(), count(m=has)
    hv = h_m[on]
    hi, lo = extrema(hv, has)
    ok = nd > 0
    out[ok, 0] = count(hv, has)[ok] / nd[ok] / hmax
    out[ok, 1] = (hi - lo)[ok] / hmax
    gv = geo[on]
    hi, lo = extrema(gv, np.ones(len(lab), bool))
    big = npx > 0
    out[big, 2] = count(gv)[big] / npx[big] / gmax
    out[big, 3] = (hi - lo)[big] / gmax
    hi, _ = extrema(dist[on].astype(np.float64), np.ones(len(lab), bool))
    out[big, 4] = hi[big] / dmax
    # each region's own axes: its pixel covariance in closed form
    m1 = np.maximum(npx, 1)
    mu, mv = count(u) / m1, count(v) / m1
    cuu, cvv, cuv = count(u * u) / m1 - mu ** 2, count(v * v) / m1 - mv ** 2, count(u * v) / m1 - mu * mv
    tr, det = cuu + cvv, cuu * cvv - cuv ** 2
    disc = np.sqrt(np.maximum(tr ** 2 / 4 - det, 0.0))
    l1, l2 = tr / 2 + disc, np.maximum(tr / 2 - disc, 0.0)
    ax = np.stack([l1 - cvv, cuv], 1)  # eigenvector of the larger eigenvalue
    ax = np.where((np.abs(ax).sum(1) > 1e-12)[:, None], ax, np.stack([cuv, l1 - cuu], 1))
    norm = np.linalg.norm(ax, axis=1)
    three = npx >= 3
    out[:, 5] = np.where(three, np.sqrt(l2 / np.maximum(l1, 1e-9)), 1.0)
    out[:, 6] = np.where(three & (norm > 1e-12), np.abs(ax @ major) / np.maximum(norm, 1e-12), 0.0)
    out[big, 7] = count(near_hole[on].astype(np.float64))[big] / npx[big]
    out[big, 8] = count(front[on].astype(np.float64))[big] / npx[big]
    # plate residual: least squares depth = a u + b v + c over each region's pixels with depth
    if spread > 0:
        w = has.astype(np.float64)
        S = {k: count(x * w) for k, x in (("1", np.ones_like(u)), ("u", u), ("v", v), ("z", z), ("uu", u * u),
                                           ("uv", u * v), ("vv", v * v), ("uz", u * z), ("vz", v * z), ("zz", z * z))}
        A = np.stack([np.stack([S["uu"], S["uv"], S["u"]], -1), np.stack([S["uv"], S["vv"], S["v"]], -1),
                      np.stack([S["u"], S["v"], S["1"]], -1)], 1)
        b = np.stack([S["uz"], S["vz"], S["z"]], -1)
        fit = S["1"] >= 6
        if fit.any():
            c = np.linalg.solve(A[fit] + 1e-9 * np.eye(3), b[fit][..., None])[..., 0]
            sse = S["zz"][fit] - 2 * (c * b[fit]).sum(1) + np.einsum("ri,rij,rj->r", c, A[fit], c)
            out[fit, 9] = np.clip(np.sqrt(np.maximum(sse, 0.0) / S["1"][fit]) / max(spread, 1e-3), 0.0, 3.0)
    return out.astype(np.float32)


def paste(regions: Regions, accept: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """The union of the accepted regions as a boolean mask at the crop's own (H, W)."""
    import cv2

    idx = np.nonzero(accept)[0]
    m = np.isin(regions.labels, idx) & (regions.labels >= 0)
    return cv2.resize(m.astype(np.uint8), (shape[1], shape[0]), interpolation=cv2.INTER_NEAREST) > 0
