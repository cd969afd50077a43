"""Synthetic RGB-D scenes of known geometry, ray-cast exactly (no renderer needed).

A table plane at z = 0 (world frame, metres) with boxes and upright cylinders on it; every
primitive carries a part label, so part masks are exact. Used by the tests and the benchmarks.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from anypart.geometry import Intrinsics
from anypart.geometry import look_at  # noqa: F401  (the scenes and tests use it)

D435_640 = Intrinsics(fx=615.0, fy=615.0, cx=319.5, cy=239.5)

# The scenes' colours (RGB): the `synthetic` detector and segmenter backends key on them.
TABLE_RGB = (170, 150, 120)
PART_RGB = {"handle": (220, 180, 40), "body": (40, 90, 200), "box": (200, 60, 60)}
OBJECTS = ("mug", "box", "cup")  # the object names the synthetic detector answers to


def delay_option(options: dict) -> float:
    """The synthetic backends' ``delay_s`` option (seconds slept per call): a finite number >= 0."""
    try:
        d = float(options.get("delay_s", 0.0))
    except (TypeError, ValueError):
        d = float("nan")
    if not (d >= 0.0 and d < float("inf")):
        raise ValueError(f"delay_s must be a number of seconds >= 0 (got {options.get('delay_s')!r})")
    return d


@dataclass
class Box:
    center: tuple[float, float, float]  # world, m
    size: tuple[float, float, float]  # full extents along its local axes, m
    yaw: float = 0.0  # rad about world z
    label: str = "box"
    color: tuple[int, int, int] = PART_RGB["box"]


@dataclass
class Cylinder:
    center: tuple[float, float, float]  # centre of the axis, world, m (axis along world z)
    radius: float
    height: float
    label: str = "body"
    color: tuple[int, int, int] = (60, 60, 200)


@dataclass
class SyntheticScene:
    depth: np.ndarray  # H x W metres, camera frame z
    rgb: np.ndarray  # H x W x 3
    labels: np.ndarray  # H x W int: 0 table, -1 nothing, i+1 for primitive i
    names: list[str]
    K: Intrinsics
    T_world_cam: np.ndarray
    primitives: list = field(default_factory=list)

    def mask(self, label: str) -> np.ndarray:
        ids = [i + 1 for i, n in enumerate(self.names) if n == label]
        return np.isin(self.labels, ids)


def _ray_box(o, d, box: Box):
    c, s = np.cos(box.yaw), np.sin(box.yaw)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    ol = (o - np.asarray(box.center)) @ R
    dl = d @ R
    half = np.asarray(box.size) / 2
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (-half - ol) / dl
        t2 = (half - ol) / dl
    tmin = np.nanmax(np.minimum(t1, t2), axis=1)
    tmax = np.nanmin(np.maximum(t1, t2), axis=1)
    hit = (tmax >= tmin) & (tmax > 0)
    return np.where(hit, np.where(tmin > 0, tmin, np.inf), np.inf)


def _ray_cylinder(o, d, cyl: Cylinder):
    c = np.asarray(cyl.center)
    ol = o - c
    a = d[:, 0] ** 2 + d[:, 1] ** 2
    b = 2 * (ol[:, 0] * d[:, 0] + ol[:, 1] * d[:, 1])
    cc = ol[:, 0] ** 2 + ol[:, 1] ** 2 - cyl.radius ** 2
    disc = b * b - 4 * a * cc
    t = np.full(len(d), np.inf)
    with np.errstate(invalid="ignore", divide="ignore"):
        ts = (-b - np.sqrt(disc)) / (2 * a)
    zs = ol[:, 2] + ts * d[:, 2]
    side = (disc >= 0) & (ts > 0) & (np.abs(zs) <= cyl.height / 2)
    t[side] = ts[side]
    for zc in (cyl.height / 2, -cyl.height / 2):
        with np.errstate(divide="ignore", invalid="ignore"):
            tc = (zc - ol[:, 2]) / d[:, 2]
        px, py = ol[:, 0] + tc * d[:, 0], ol[:, 1] + tc * d[:, 1]
        cap = (tc > 0) & (px ** 2 + py ** 2 <= cyl.radius ** 2)
        t = np.where(cap & (tc < t), tc, t)
    return t


def render(primitives: list, T_world_cam: np.ndarray, K: Intrinsics = D435_640, width: int = 640,
           height: int = 480, table: bool = True) -> SyntheticScene:
    cols, rows = np.meshgrid(np.arange(width), np.arange(height))
    dirs_cam = np.stack([(cols - K.cx) / K.fx, (rows - K.cy) / K.fy, np.ones_like(cols, dtype=float)], -1).reshape(-1, 3)
    R, o = T_world_cam[:3, :3], T_world_cam[:3, 3]
    d = dirs_cam @ R.T
    O = np.broadcast_to(o, d.shape)
    best = np.full(len(d), np.inf)
    label = np.full(len(d), -1)
    if table:
        with np.errstate(divide="ignore", invalid="ignore"):
            tt = -o[2] / d[:, 2]
        ok = tt > 0
        best[ok], label[ok] = tt[ok], 0
    for i, p in enumerate(primitives):
        t = _ray_box(O, d, p) if isinstance(p, Box) else _ray_cylinder(O, d, p)
        closer = t < best
        best[closer], label[closer] = t[closer], i + 1
    depth = np.where(np.isfinite(best), best, 0.0)  # t along a ray with z_cam = 1 is the z depth
    depth = depth.reshape(height, width).astype(np.float32)
    labels = label.reshape(height, width)
    rgb = np.zeros((height, width, 3), np.uint8)
    rgb[labels == 0] = TABLE_RGB
    for i, p in enumerate(primitives):
        rgb[labels == i + 1] = p.color
    return SyntheticScene(depth, rgb, labels, [p.label for p in primitives], K, T_world_cam, list(primitives))


def mug(x: float = 0.0, y: float = 0.0, yaw: float = 0.0, radius: float = 0.034, height: float = 0.10,
        handle_reach: float = 0.045, color=PART_RGB["body"]) -> list:
    """A mug: a cylinder body and a C-shaped handle of three boxes (1.2 cm thick, 8 cm tall) on its +x side."""
    c, s = np.cos(yaw), np.sin(yaw)

    def at(dx, dz):
        return (x + c * dx, y + s * dx, dz)

    th = 0.012  # handle bar thickness, m
    out_x = radius + handle_reach
    prims = [Cylinder((x, y, height / 2), radius, height, "body", color)]
    hh = 0.08  # handle height, m
    prims.append(Box(at(out_x - th / 2, height / 2), (th, th, hh), yaw, "handle", PART_RGB["handle"]))
    for z in (height / 2 + hh / 2 - th / 2, height / 2 - hh / 2 + th / 2):
        prims.append(Box(at(radius + handle_reach / 2 - 0.002, z), (handle_reach + 0.004, th, th), yaw, "handle",
                         PART_RGB["handle"]))
    return prims


def default_scene(kind: str = "mug", yaw: float = 0.0, eye=(0.0, -0.35, 0.45)) -> SyntheticScene:
    """A mug (parts body, handle) or a box (part box) on the table, seen from above at an angle."""
    prims = mug(yaw=yaw) if kind == "mug" else [Box((0.0, 0.0, 0.03), (0.05, 0.12, 0.06), yaw, "box")]
    return render(prims, look_at(eye, (0.0, 0.0, 0.04)))
