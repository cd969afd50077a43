"""Object families: every object type is a parametric URDF generator with parameter ranges.

An object is a URDF whose robot name is the object ("blue mug") and whose link names are its parts
("body", "handle", "rim"). Frame: origin at the footprint centre on the table, z up, metres.

``FAMILIES[type].default`` gives the shipped instance (``robot_client/objects/*.urdf``,
``python scripts/make_objects.py``); ``generate_variants(n, seed, out_dir)`` draws ``n`` instances
per type from the ranges (dimensions, proportions, density, friction, colours from ``PALETTE``),
the same objects for the same seed. Mugs and cups have real thin walls (a ring of boxes and a
bottom), so a rim grasp straddles the wall as on a real mug.
"""
from __future__ import annotations

import math
import pathlib
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

# The named palette: colour words go into object names and prompts ("red mug").
PALETTE = {"red": (0.8, 0.15, 0.15), "blue": (0.15, 0.3, 0.85), "green": (0.15, 0.65, 0.25),
           "yellow": (0.9, 0.8, 0.1), "black": (0.12, 0.12, 0.12), "white": (0.92, 0.92, 0.9),
           "orange": (0.95, 0.5, 0.1), "purple": (0.55, 0.2, 0.7), "grey": (0.5, 0.5, 0.52),
           "brown": (0.5, 0.32, 0.15), "pink": (0.95, 0.55, 0.7), "silver": (0.75, 0.75, 0.78)}

DENSITY_KG_M3 = (400.0, 900.0)  # range of the solid material's density (hollow parts are thin walls)
FRICTION = (0.6, 1.0)  # range of the lateral friction coefficient (pybullet multiplies it by the finger's 1.0)

ROLL = (math.pi / 2, 0, 0)  # a cylinder lying along y
PITCH = (0, math.pi / 2, 0)  # a cylinder lying along x


def box(size, xyz=(0, 0, 0), rpy=(0, 0, 0)):
    return ("box", tuple(size), tuple(xyz), tuple(rpy))


def cyl(r, length, xyz=(0, 0, 0), rpy=(0, 0, 0)):
    return ("cylinder", (r, length), tuple(xyz), tuple(rpy))


def ring(r_out, wall, z0, height, n=16):
    """A thin-walled ring (outer radius r_out, wall thickness wall) from z0 to z0 + height, as n boxes."""
    rc = r_out - wall / 2
    chord = 2 * r_out * math.tan(math.pi / n) + 0.0005
    return [box((wall, chord, height), (rc * math.cos(a), rc * math.sin(a), z0 + height / 2), (0, 0, a))
            for a in (2 * math.pi * k / n for k in range(n))]


# ------------------------------------------------------------------------------------------ shapes
def mug(p, c1, c2):
    r, h, reach, wall, th = p["r"], p["h"], p["reach"], p["wall"], p["handle_t"]
    hh = 0.8 * h
    zc = h / 2
    handle = [box((th, th, hh), (r + reach - th / 2, 0, zc)),
              box((reach + 0.004, th, th), (r + reach / 2 - 0.002, 0, zc + hh / 2 - th / 2)),
              box((reach + 0.004, th, th), (r + reach / 2 - 0.002, 0, zc - hh / 2 + th / 2))]
    body = ring(r, wall, 0.0, h - 0.01) + [cyl(r - 0.001, 0.006, (0, 0, 0.003))]
    return [("body", body, c1), ("handle", handle, c2), ("rim", ring(r, wall, h - 0.01, 0.01), c1)]


def cup(p, c1, c2):
    r, h, wall = p["r"], p["h"], p["wall"]
    body = ring(r, wall, 0.0, h - 0.01) + [cyl(r - 0.001, 0.006, (0, 0, 0.003))]
    return [("body", body, c1), ("rim", ring(r, wall, h - 0.01, 0.01), c2)]


def knife(p, c1, c2):
    lh, lb, w, t = p["lh"], p["lb"], p["w"], p["t"]
    return [("handle", [box((lh, w, w), (-lh / 2, 0, w / 2))], c1),
            ("blade", [box((lb, w * 1.15, t), (lb / 2, 0, t / 2))], c2)]


def hammer(p, c1, c2):
    lh, w, hl = p["lh"], p["w"], p["head_l"]
    return [("handle", [box((lh, w, w), (-lh / 2, 0, w / 2))], c1),
            ("head", [box((0.032, hl, 0.032), (0.016, 0, 0.016))], c2)]


def screwdriver(p, c1, c2):
    lh, ls, r = p["lh"], p["ls"], p["r"]
    return [("handle", [cyl(r, lh, (-lh / 2, 0, r), PITCH)], c1),
            ("shaft", [cyl(0.006, ls, (ls / 2, 0, r), PITCH)], c2)]


def spatula(p, c1, c2):
    lh, fl, fw, t = p["lh"], p["fl"], p["fw"], p["t"]
    return [("handle", [box((lh, 0.022, 0.022), (-lh / 2, 0, 0.011))], c1),
            ("flipper", [box((fl, fw, t), (fl / 2, 0, t / 2))], c2)]


def frying_pan(p, c1, c2):
    R, wall, hgt, lh = p["R"], p["wall"], p["hgt"], p["lh"]
    walls = ring(R + wall / 2, wall, 0.0, hgt, n=12) + [box((2 * R * 0.95, 2 * R * 0.95, 0.006), (0, 0, 0.003))]
    return [("bowl", walls, c1), ("handle", [box((lh, 0.026, 0.022), (R + lh / 2, 0, 0.02))], c2)]


def bottle(p, c1, c2):
    r, h = p["r"], p["h"]
    return [("body", [cyl(r, h, (0, 0, h / 2))], c1), ("cap", [cyl(0.016, 0.03, (0, 0, h + 0.015))], c2)]


def wrench(p, c1, c2):
    lh = p["lh"]
    return [("handle", [box((lh, 0.022, 0.018), (-lh / 2, 0, 0.009))], c1),
            ("head", [box((0.04, p["head_w"], 0.018), (0.02, 0, 0.009))], c2)]


def spoon(p, c1, c2):
    lh = p["lh"]
    return [("handle", [box((lh, 0.016, 0.016), (-lh / 2, 0, 0.008))], c1),
            ("bowl", [box((p["bl"], p["bw"], 0.02), (p["bl"] / 2, 0, 0.01))], c2)]


def spray_bottle(p, c1, c2):
    h = p["h"]
    return [("body", [box((0.06, p["d"], h), (0, 0, h / 2))], c1),
            ("trigger", [box((0.035, 0.02, 0.05), (0.0, 0, h + 0.025))], c2)]


def scissors(p, c1, c2):
    return [("handle", [box((0.06, p["hw"], 0.016), (-0.03, 0, 0.008))], c1),
            ("blade", [box((p["bl"], 0.018, 0.012), (p["bl"] / 2, 0, 0.006))], c2)]


def toothbrush(p, c1, c2):
    lh = p["lh"]
    return [("handle", [box((lh, 0.016, 0.016), (-lh / 2, 0, 0.008))], c1),
            ("head", [box((0.035, 0.014, p["hh"]), (0.0175, 0, p["hh"] / 2))], c2)]


def paint_brush(p, c1, c2):
    lh = p["lh"]
    return [("handle", [cyl(0.011, lh, (-lh / 2, 0, 0.011), PITCH)], c1),
            ("bristles", [box((0.05, p["bw"], 0.014), (0.025, 0, 0.011))], c2)]


def ladle(p, c1, c2):
    lh, r = p["lh"], p["r"]
    return [("handle", [box((lh, 0.02, 0.018), (-lh / 2, 0, 0.009))], c1),
            ("bowl", [cyl(r, 0.04, (r, 0, 0.02))], c2)]


def pliers(p, c1, c2):
    lh = p["lh"]
    return [("handle", [box((lh, 0.04, 0.016), (-lh / 2, 0, 0.008))], c1),
            ("jaws", [box((p["jl"], 0.02, 0.016), (p["jl"] / 2, 0, 0.008))], c2)]


@dataclass(frozen=True)
class Family:
    type: str  # "mug", "frying pan": the last words of every instance's name
    build: Callable  # (params, colour1, colour2) -> [(part, geoms, rgb)], base link first
    ranges: dict  # parameter -> (low, high), metres
    default: dict  # the shipped instance's parameters
    colours: tuple[str, str] = ("grey", "grey")  # the shipped instance's colours (palette names)
    hollow: bool = False  # thin-walled: density applies to the walls

    @property
    def parts(self) -> tuple[str, ...]:
        return tuple(p for p, _, _ in self.build(self.default, (0, 0, 0), (0, 0, 0)))


FAMILIES: dict[str, Family] = {f.type: f for f in [
    Family("mug", mug, {"r": (0.03, 0.039), "h": (0.08, 0.105), "reach": (0.035, 0.05), "wall": (0.003, 0.005),
                        "handle_t": (0.010, 0.014)},
           {"r": 0.034, "h": 0.095, "reach": 0.045, "wall": 0.004, "handle_t": 0.012}, ("blue", "yellow"), True),
    Family("cup", cup, {"r": (0.028, 0.038), "h": (0.075, 0.1), "wall": (0.0025, 0.004)},
           {"r": 0.033, "h": 0.09, "wall": 0.003}, ("white", "blue"), True),
    Family("knife", knife, {"lh": (0.09, 0.12), "lb": (0.11, 0.15), "w": (0.018, 0.024), "t": (0.012, 0.02)},
           {"lh": 0.11, "lb": 0.13, "w": 0.022, "t": 0.018}, ("black", "silver")),
    Family("hammer", hammer, {"lh": (0.18, 0.24), "w": (0.022, 0.03), "head_l": (0.09, 0.12)},
           {"lh": 0.22, "w": 0.026, "head_l": 0.11}, ("brown", "grey")),
    Family("screwdriver", screwdriver, {"lh": (0.08, 0.12), "ls": (0.08, 0.12), "r": (0.012, 0.017)},
           {"lh": 0.1, "ls": 0.1, "r": 0.015}, ("yellow", "silver")),
    Family("spatula", spatula, {"lh": (0.13, 0.18), "fl": (0.07, 0.1), "fw": (0.055, 0.075), "t": (0.008, 0.014)},
           {"lh": 0.16, "fl": 0.09, "fw": 0.07, "t": 0.012}, ("green", "black")),
    Family("frying pan", frying_pan, {"R": (0.07, 0.09), "wall": (0.005, 0.007), "hgt": (0.03, 0.04),
                                      "lh": (0.12, 0.16)},
           {"R": 0.085, "wall": 0.006, "hgt": 0.035, "lh": 0.15}, ("black", "brown")),
    Family("bottle", bottle, {"r": (0.026, 0.034), "h": (0.12, 0.17)}, {"r": 0.03, "h": 0.15}, ("green", "white")),
    Family("wrench", wrench, {"lh": (0.12, 0.17), "head_w": (0.04, 0.055)}, {"lh": 0.15, "head_w": 0.05},
           ("grey", "silver")),
    Family("spoon", spoon, {"lh": (0.11, 0.15), "bl": (0.045, 0.06), "bw": (0.032, 0.045)},
           {"lh": 0.13, "bl": 0.055, "bw": 0.04}, ("white", "white")),
    Family("spray bottle", spray_bottle, {"h": (0.13, 0.17), "d": (0.04, 0.05)}, {"h": 0.15, "d": 0.045},
           ("purple", "white")),
    Family("scissors", scissors, {"hw": (0.045, 0.055), "bl": (0.07, 0.1)}, {"hw": 0.05, "bl": 0.09},
           ("orange", "silver")),
    Family("toothbrush", toothbrush, {"lh": (0.12, 0.16), "hh": (0.02, 0.03)}, {"lh": 0.14, "hh": 0.026},
           ("pink", "white")),
    Family("paint brush", paint_brush, {"lh": (0.12, 0.16), "bw": (0.03, 0.04)}, {"lh": 0.14, "bw": 0.035},
           ("red", "brown")),
    Family("ladle", ladle, {"lh": (0.15, 0.2), "r": (0.03, 0.04)}, {"lh": 0.18, "r": 0.035}, ("grey", "grey")),
    Family("pliers", pliers, {"lh": (0.09, 0.12), "jl": (0.04, 0.06)}, {"lh": 0.1, "jl": 0.05}, ("blue", "silver")),
]}


# ------------------------------------------------------------------------------------------ URDF
def _geom_xml(g):
    kind, dims, xyz, rpy = g
    shape = f'<box size="{dims[0]:.4f} {dims[1]:.4f} {dims[2]:.4f}"/>' if kind == "box" else \
        f'<cylinder radius="{dims[0]:.4f}" length="{dims[1]:.4f}"/>'
    origin = f'<origin xyz="{xyz[0]:.4f} {xyz[1]:.4f} {xyz[2]:.4f}" rpy="{rpy[0]:.4f} {rpy[1]:.4f} {rpy[2]:.4f}"/>'
    return origin, shape


def _volume(g):
    kind, dims, _, _ = g
    return dims[0] * dims[1] * dims[2] if kind == "box" else math.pi * dims[0] ** 2 * dims[1]


def _link_xml(name, geoms, colour, density, friction):
    vols = [_volume(g) for g in geoms]
    vol = sum(vols)
    com = [sum(v * g[2][i] for v, g in zip(vols, geoms)) / vol for i in range(3)]
    mass = max(vol * density, 0.005)
    # a box inertia from the part's bounding extent keeps the simulation stable
    ext = [max(abs(g[2][i]) + (max(g[1]) if g[0] == "box" else g[1][1]) for g in geoms) for i in range(3)]
    ixx = mass * (ext[1] ** 2 + ext[2] ** 2) / 12
    iyy = mass * (ext[0] ** 2 + ext[2] ** 2) / 12
    izz = mass * (ext[0] ** 2 + ext[1] ** 2) / 12
    out = [f'  <link name="{name}">',
           f'    <contact><lateral_friction value="{friction:.3f}"/><spinning_friction value="0.001"/>'
           f'<rolling_friction value="0.0001"/></contact>',
           f'    <inertial><origin xyz="{com[0]:.4f} {com[1]:.4f} {com[2]:.4f}"/><mass value="{mass:.4f}"/>'
           f'<inertia ixx="{ixx:.6f}" ixy="0" ixz="0" iyy="{iyy:.6f}" iyz="0" izz="{izz:.6f}"/></inertial>']
    for g in geoms:
        origin, shape = _geom_xml(g)
        out.append(f'    <visual>{origin}<geometry>{shape}</geometry>'
                   f'<material name="{name}_mat"><color rgba="{colour[0]:.3f} {colour[1]:.3f} {colour[2]:.3f} 1"/>'
                   f'</material></visual>')
        out.append(f'    <collision>{origin}<geometry>{shape}</geometry></collision>')
    out.append("  </link>")
    return "\n".join(out)


def urdf(name: str, parts, density: float = 600.0, friction: float = 1.0) -> str:
    """parts: [(part_name, geoms, rgb)], the first is the base link; fixed joints join the others to it."""
    lines = ['<?xml version="1.0"?>', f'<robot name="{name}">']
    lines += [_link_xml(p, g, c, density, friction) for p, g, c in parts]
    base = parts[0][0]
    for pname, _, _ in parts[1:]:
        lines.append(f'  <joint name="{base}_to_{pname}" type="fixed"><parent link="{base}"/>'
                     f'<child link="{pname}"/><origin xyz="0 0 0"/></joint>')
    lines.append("</robot>")
    return "\n".join(lines) + "\n"


@dataclass
class Variant:
    name: str  # "red mug"
    type: str
    params: dict
    colours: tuple[str, str]
    density_kg_m3: float
    friction: float
    path: str = ""
    extra: dict = field(default_factory=dict)

    def urdf(self) -> str:
        f = FAMILIES[self.type]
        parts = f.build(self.params, PALETTE[self.colours[0]], PALETTE[self.colours[1]])
        return urdf(self.name, parts, self.density_kg_m3, self.friction)


def default_variant(type_: str) -> Variant:
    f = FAMILIES[type_]
    return Variant(f"{f.colours[0]} {f.type}", f.type, dict(f.default), f.colours, 600.0, 1.0)


def sample_variant(type_: str, rng: np.random.Generator) -> Variant:
    f = FAMILIES[type_]
    params = {k: float(rng.uniform(lo, hi)) for k, (lo, hi) in f.ranges.items()}
    names = list(PALETTE)
    c1, c2 = (names[i] for i in rng.choice(len(names), size=2, replace=False))
    return Variant(f"{c1} {f.type}", f.type, params, (c1, c2), float(rng.uniform(*DENSITY_KG_M3)),
                   float(rng.uniform(*FRICTION)))


def generate_variants(n: int, seed: int, out_dir: str | pathlib.Path, types: list[str] | None = None) -> list[Variant]:
    """Write n instances of every type (or of ``types``) to out_dir as URDFs; the same seed gives the same files."""
    if n < 1:
        raise ValueError("the number of variants per type must be at least 1")
    unknown = sorted(set(types or []) - set(FAMILIES))
    if unknown:
        raise ValueError(f"unknown object types {unknown}; known: {sorted(FAMILIES)}")
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(seed)
    variants: list[Variant] = []
    for t in types or list(FAMILIES):
        for k in range(n):
            v = sample_variant(t, rng)
            while v.name in {u.name for u in variants}:  # names are prompts: unique within a set
                c1 = list(PALETTE)[int(rng.integers(len(PALETTE)))]
                v.name, v.colours = f"{c1} {v.type}", (c1, v.colours[1])
            v.path = str(out / f"{v.name.replace(' ', '_')}_{k}.urdf")
            pathlib.Path(v.path).write_text(v.urdf())
            variants.append(v)
    return variants
