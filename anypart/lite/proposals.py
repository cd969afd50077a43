"""Class-agnostic object proposals on an RGB-D frame and the features a text-conditioned head scores them by.

A proposal is a connected group of pixels standing above the support plane (RANSAC on 1/depth, which is
linear in the pixel coordinates for any plane): what a tabletop robot can find without knowing any type.
Which proposal a prompt names is the head's question (:class:`anypart.lite.partnet.PartNet` over these
features, trained by :mod:`anypart.train.objects`): its colour against the prompt's colour words (a
colour-name table, not the simulator's palette), its colour statistics, its image shape and its size in
metres where depth gives it. No feature names an object type.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

PLANE_TOL_M = 0.008  # pixels nearer than the fitted plane by more than this stand above it
FG_SIZE = (120, 160)  # (H, W) resolution of the above-plane analysis
MIN_PROPOSAL_PX = 12  # components smaller than this (at FG_SIZE) are noise
MAX_PROPOSALS = 16  # the largest kept
N_BASE_FEATURES = 31  # per proposal, whatever the prompt (see :func:`_base_features`)
N_OBJECT_FEATURES = 37  # per proposal and prompt (see :func:`prompt_features`)

# Colour names and a typical sRGB of each (focal colours of the names, rounded; not the simulator's palette):
# the words a prompt may carry.
COLOUR_RGB = {"red": (210, 30, 30), "blue": (30, 60, 200), "green": (30, 150, 50), "yellow": (240, 220, 30),
              "black": (20, 20, 20), "white": (240, 240, 240), "orange": (245, 130, 20), "purple": (130, 40, 160),
              "grey": (128, 128, 128), "gray": (128, 128, 128), "brown": (130, 80, 40), "pink": (240, 150, 180),
              "silver": (192, 192, 195), "gold": (212, 175, 55), "beige": (225, 210, 170), "cyan": (0, 200, 220),
              "magenta": (220, 0, 170), "teal": (0, 128, 128), "navy": (20, 30, 110), "maroon": (120, 20, 30),
              "olive": (120, 120, 20)}


def _lab(rgb: np.ndarray) -> np.ndarray:
    """OpenCV's 8-bit Lab of uint8 RGB pixels (..., 3), as float in [0, 1]."""
    import cv2

    a = np.asarray(rgb, np.uint8).reshape(-1, 1, 3)
    return cv2.cvtColor(a, cv2.COLOR_RGB2LAB).reshape(np.shape(rgb)).astype(np.float32) / 255.0


_NAMES = sorted(set(COLOUR_RGB) - {"gray"})
_NAME_LAB = _lab(np.array([COLOUR_RGB[n] for n in _NAMES], np.uint8))


def _canonical(word: str) -> str:
    return "grey" if word == "gray" else word


def colour_words(prompt: str) -> list[str]:
    return [_canonical(w) for w in prompt.lower().split() if w in COLOUR_RGB]


def nearest_colour_share(lab_pixels: np.ndarray, words: list[str]) -> float:
    """The share of pixels (Lab from :func:`_lab`, (N, 3)) whose nearest named colour is one of ``words`` (the
    best word's); the object head's feature 32. 0.0 without pixels or words."""
    col = np.asarray(lab_pixels, np.float32).reshape(-1, 3)
    if not len(col) or not words:
        return 0.0
    nearest = np.argmin(np.linalg.norm(col[:, None, :] - _NAME_LAB[None], axis=2), 1)
    return max(float((nearest == _NAMES.index(_canonical(w))).mean()) for w in words)


# The colour check's rule is free of lightness: shading and exposure darken a colour, they do not turn its hue (a
# rendered yellow's nearest name is "gold" or "olive", a white's "grey" or "silver"). Lab as :func:`_lab` gives it.
NEUTRAL_AB = 128.0 / 255.0  # OpenCV's 8-bit Lab puts a and b's neutral at 128
HUE_TOL_DEG = 20.0  # a chromatic word matches pixels within this hue angle of its focal colour ...
MIN_CHROMA = 0.05  # ... that have at least this chroma (distance of (a, b) from the neutral)
ACHROMATIC_CHROMA = 0.06  # a word whose focal colour has less (black, white, grey, silver) matches pixels under it:
BLACK_LIGHTNESS = 0.25  # black's below this lightness, the others' at or above it (white, grey, silver: one family)


def colour_match(lab_pixels: np.ndarray, words: list[str]) -> float:
    """The share of pixels (Lab from :func:`_lab`, (N, 3)) the best of ``words`` names, by hue and chroma (the
    rule above); 1.0 without words (nothing to check), 0.0 without pixels."""
    if not words:
        return 1.0
    col = np.asarray(lab_pixels, np.float32).reshape(-1, 3)
    if not len(col):
        return 0.0
    a, b = col[:, 1] - NEUTRAL_AB, col[:, 2] - NEUTRAL_AB
    chroma, hue = np.hypot(a, b), np.arctan2(b, a)
    best = 0.0
    for w in words:
        ref = _NAME_LAB[_NAMES.index(_canonical(w))]
        ra, rb = float(ref[1]) - NEUTRAL_AB, float(ref[2]) - NEUTRAL_AB
        if np.hypot(ra, rb) >= ACHROMATIC_CHROMA:
            dh = np.abs((hue - np.arctan2(rb, ra) + np.pi) % (2 * np.pi) - np.pi)
            on = (chroma >= MIN_CHROMA) & (dh <= np.radians(HUE_TOL_DEG))
        else:
            dark = col[:, 0] < BLACK_LIGHTNESS
            on = (chroma < ACHROMATIC_CHROMA) & (dark if ref[0] < BLACK_LIGHTNESS else ~dark)
        best = max(best, float(on.mean()))
    return best


def fit_inverse_depth_plane(d: np.ndarray, rows: np.ndarray, cols: np.ndarray, tol_m: float,
                            rng: np.random.Generator, iters: int):
    """RANSAC of a plane to the depth at (rows, cols): 1/depth is linear in the pixel coordinates for any plane,
    so no intrinsics are needed. Returns (coefficients of 1/z = a col + b row + c, inliers within tol_m / 2) or
    (None, -1)."""
    inv = 1.0 / d[rows, cols]
    A = np.stack([cols, rows, np.ones_like(cols)], 1).astype(np.float64)
    best, best_n = None, -1
    for _ in range(iters):
        pick = rng.choice(len(inv), 3, replace=False)
        try:
            coef = np.linalg.solve(A[pick], inv[pick])
        except np.linalg.LinAlgError:
            continue
        z_pred = 1.0 / np.maximum(A @ coef, 1e-6)
        n = int((np.abs(z_pred - d[rows, cols]) < tol_m / 2).sum())
        if n > best_n:
            best, best_n = coef, n
    return best, best_n


def above_plane(depth: np.ndarray, rng: np.random.Generator | None = None, iters: int = 60) -> np.ndarray | None:
    """FG_SIZE boolean map of pixels standing above the dominant plane of the depth image (None: no plane)."""
    import cv2

    d = cv2.resize(np.asarray(depth, np.float32), FG_SIZE[::-1], interpolation=cv2.INTER_NEAREST)
    valid = d > 0
    if valid.sum() < 50:
        return None
    rows, cols = np.nonzero(valid)
    best, best_n = fit_inverse_depth_plane(d, rows, cols, PLANE_TOL_M, rng or np.random.default_rng(0), iters)
    if best is None or best_n < 0.2 * len(rows):
        return None
    cc, rr = np.meshgrid(np.arange(FG_SIZE[1]), np.arange(FG_SIZE[0]))
    z_plane = 1.0 / np.maximum(best[0] * cc + best[1] * rr + best[2], 1e-6)
    return valid & (d < z_plane - PLANE_TOL_M)


@dataclass
class Proposals:
    labels: np.ndarray  # FG_SIZE int: proposal index, -1 elsewhere
    base: np.ndarray  # (P, N_BASE_FEATURES) prompt-independent features
    boxes: np.ndarray  # (P, 4) x0, y0, x1, y1 in the frame's pixels
    rgb_small: np.ndarray  # the frame at FG_SIZE (colour matching per prompt)
    depth_small: np.ndarray

    @property
    def n(self) -> int:
        return len(self.base)


def propose(rgb: np.ndarray, depth: np.ndarray) -> Proposals:
    """Above-plane components of the frame (the largest MAX_PROPOSALS, each at least MIN_PROPOSAL_PX)."""
    import cv2

    H, W = rgb.shape[:2]
    small = cv2.resize(np.ascontiguousarray(rgb), FG_SIZE[::-1], interpolation=cv2.INTER_AREA)
    d = cv2.resize(np.asarray(depth, np.float32), FG_SIZE[::-1], interpolation=cv2.INTER_NEAREST)
    fg = above_plane(depth)
    labels = -np.ones(FG_SIZE, int)
    if fg is None:
        return Proposals(labels, np.zeros((0, N_BASE_FEATURES), np.float32), np.zeros((0, 4)), small, d)
    n, lab, stats, _ = cv2.connectedComponentsWithStats(fg.astype(np.uint8), connectivity=8)
    keep = [k for k in range(1, n) if stats[k][4] >= MIN_PROPOSAL_PX]
    keep = sorted(keep, key=lambda k: -stats[k][4])[:MAX_PROPOSALS]
    sy, sx = H / FG_SIZE[0], W / FG_SIZE[1]
    boxes, base = [], []
    lab_img = _lab(small)
    for i, k in enumerate(keep):
        m = lab == k
        labels[m] = i
        x0, y0, bw, bh = stats[k][:4]
        boxes.append((x0 * sx, y0 * sy, (x0 + bw) * sx, (y0 + bh) * sy))
        base.append(_base_features(m, lab_img, d))
    return Proposals(labels, np.array(base, np.float32).reshape(-1, N_BASE_FEATURES),
                     np.array(boxes, np.float64).reshape(-1, 4), small, d)


def _base_features(m: np.ndarray, lab_img: np.ndarray, d: np.ndarray) -> list[float]:
    """0-2 Lab mean, 3-5 Lab spread; 6-13 hue histogram (8 bins, chroma-weighted); 14 mean chroma; 15 share of
    dark, 16 of bright low-chroma pixels; 17-18 the two dominant colours' lightness, 19 the second's share;
    20 area share of the frame; 21 bounding-box aspect (short over long side); 22 fill of its box; 23 elongation
    (minor over major spread); 24 solidity (area over convex hull); 25 median depth, metres; 26 depth spread
    (p90 - p10), metres; 27-28 major / minor extent x median depth over the frame width (a size in metres up to
    the camera's focal length over its width); 29-30 the centroid in the frame (x, y over width, height)."""
    import cv2

    rows, cols = np.nonzero(m)
    col = lab_img[m]
    L, A, B = col[:, 0], col[:, 1] - 128 / 255, col[:, 2] - 128 / 255
    chroma = np.hypot(A, B)
    hue = (np.arctan2(B, A) + np.pi) / (2 * np.pi)
    hist = np.bincount(np.clip((hue * 8).astype(int), 0, 7), weights=chroma, minlength=8)
    hist = hist / max(hist.sum(), 1e-6)
    order = np.argsort(L)
    lo, hi = L[order[: len(L) // 2]].mean(), L[order[len(L) // 2:]].mean()
    second = float((np.abs(L - hi) < np.abs(L - lo)).mean())
    P = np.stack([cols, rows], 1).astype(np.float64)
    if len(P) > 2:
        ev = np.linalg.eigvalsh(np.cov(P.T) + 1e-6 * np.eye(2))
        elong = float(np.sqrt(ev[0] / ev[1]))
        V = np.linalg.eigh(np.cov(P.T) + 1e-6 * np.eye(2))[1]
        a, b = (P - P.mean(0)) @ V[:, 1], (P - P.mean(0)) @ V[:, 0]
        ext_a, ext_b = a.max() - a.min() + 1, b.max() - b.min() + 1
    else:
        elong, ext_a, ext_b = 1.0, 1.0, 1.0
    hull = cv2.convexHull(P.astype(np.int32))
    solidity = float(len(P) / max(cv2.contourArea(hull), 1.0))
    bw, bh = cols.max() - cols.min() + 1, rows.max() - rows.min() + 1
    dv = d[m]
    dv = dv[dv > 0]
    med = float(np.median(dv)) if len(dv) else 0.0
    spread = float(np.percentile(dv, 90) - np.percentile(dv, 10)) if len(dv) > 4 else 0.0
    H, W = m.shape
    return [*col.mean(0), *col.std(0), *hist, float(chroma.mean()), float((L < 0.25).mean()),
            float(((L > 0.75) & (chroma < 0.06)).mean()), float(lo), float(hi), second,
            float(m.mean()), float(min(bw, bh) / max(bw, bh)), float(len(P) / (bw * bh)), elong,
            min(solidity, 1.0), med, spread, float(ext_a * med / W), float(ext_b * med / W),
            float(cols.mean() / W), float(rows.mean() / H)]


def prompt_features(p: Proposals, prompt: str, dense: np.ndarray | None = None) -> np.ndarray:
    """(P, N_OBJECT_FEATURES): the base features and, per proposal, how well its pixels match the prompt's colour
    words: 31 whether the prompt has one, 32 the share of its pixels whose nearest named colour is the prompt's
    (the best of its colour words), 33 the Lab distance of its closest quarter of pixels to that colour; and what
    the dense lite network says of the prompt there (``dense``: its probability map for the prompt, any size;
    None: zeros): 34 its mean probability on the proposal, 35 its 90th percentile, 36 the share of the map's
    confident pixels (> 0.5) that lie on the proposal."""
    import cv2

    if not p.n:
        return np.zeros((0, N_OBJECT_FEATURES), np.float32)
    words = colour_words(prompt)
    extra = np.zeros((p.n, 6), np.float32)
    lab_img = _lab(p.rgb_small) if words else None
    if dense is not None:
        dm = cv2.resize(np.asarray(dense, np.float32), FG_SIZE[::-1], interpolation=cv2.INTER_LINEAR)
        conf = dm > 0.5
        n_conf = max(int(conf.sum()), 1)
    for i in range(p.n):
        m = p.labels == i
        if words:
            col = lab_img[m]
            dist = np.linalg.norm(col[:, None, :] - _NAME_LAB[None], axis=2)
            close = min(float(np.percentile(dist[:, _NAMES.index(w)], 25)) for w in words)
            extra[i, :3] = (1.0, nearest_colour_share(col, words), close)
        if dense is not None:
            v = dm[m]
            extra[i, 3:] = (float(v.mean()), float(np.percentile(v, 90)), float(conf[m].sum()) / n_conf)
    return np.concatenate([p.base, extra], 1)
