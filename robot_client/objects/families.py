"""Object families: every object type is a parametric generator over the part grammar, with parameter ranges.

An object is a URDF whose robot name is the object ("blue mug") and whose link names are its parts
("body", "handle", "rim"). Frame: z up, metres; where the frame sits does not matter (objects are
placed by their lowest point, :meth:`anypart.robot.sim.SimWorld.add_object`).

``FAMILIES[type].default`` gives the shipped instance (``robot_client/objects/*.urdf``,
``python scripts/make_objects.py``); ``generate_variants(n, seed, out_dir)`` draws ``n`` instances
per type from the ranges (dimensions, proportions; density and friction from each part's material,
``anypart.robot.objects.parts.MATERIALS``; two colours from ``PALETTE``, the first in the name; a
simple texture on mesh parts for some), the same objects for the same seed. Shapes come from the
part kinds of ``anypart.robot.objects.parts`` (boxes and cylinders, revolved and swept meshes with
exact convex collision pieces); thin walls where real objects have them.
"""
from __future__ import annotations

import math
import pathlib
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from anypart.robot.objects.parts import (MATERIALS, PITCH, ROLL, bail_handle, bar, box, comb_teeth, cyl, disc,
                                         loop_handle, plate, ring, rod, side_handles, solid_body, spout, vessel,
                                         wire_loops)
from anypart.robot.objects.shapes import MeshGeom, write_collision_obj, write_obj

# The named palette: colour words go into object names and prompts ("red mug").
PALETTE = {"red": (0.8, 0.15, 0.15), "blue": (0.15, 0.3, 0.85), "green": (0.15, 0.65, 0.25),
           "yellow": (0.9, 0.8, 0.1), "black": (0.12, 0.12, 0.12), "white": (0.92, 0.92, 0.9),
           "orange": (0.95, 0.5, 0.1), "purple": (0.55, 0.2, 0.7), "grey": (0.5, 0.5, 0.52),
           "brown": (0.5, 0.32, 0.15), "pink": (0.95, 0.55, 0.7), "silver": (0.75, 0.75, 0.78)}
TEXTURES = ("stripes", "checker")  # simple textures drawn on mesh parts (``texture_png``)
TEXTURE_SHARE = 0.3  # of sampled variants carry a texture on their mesh parts

# ------------------------------------------------------------------------------------------ shapes: the first 16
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
    lh, t = p["lh"], p.get("t", 0.018)
    return [("handle", [box((lh, 0.022, t), (-lh / 2, 0, t / 2))], c1),
            ("head", [box((0.04, p["head_w"], t), (0.02, 0, t / 2))], c2)]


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


# ------------------------------------------------------------------------------------------ shapes: from the part grammar
def pot(p, c1, c2):
    R, h, w = p["R"], p["h"], p["wall"]
    return [("body", vessel([(0.97 * R, 0.0), (R, 0.02), (R, h)], w), c1),
            ("handle", side_handles(R, h - 0.022, p["reach"], 0.06, 0.007), c2),
            ("lid", disc(R + 0.004, 0.004, h), c1),
            ("knob", disc(0.014, 0.022, h + 0.004), c2)]


def saucepan(p, c1, c2):
    R, h, w = p["R"], p["h"], p["wall"]
    return [("body", vessel([(0.96 * R, 0.0), (R, 0.015), (R, h - 0.01)], w), c1),
            ("handle", rod(p["lh"], 0.011, x0=R - 0.004, z=h - 0.016, sign=1.0), c2),
            ("rim", ring(R, w, h - 0.01, 0.01, n=24), c1)]


def jug(p, c1, c2):
    R, h = p["R"], p["h"]
    return [("body", vessel([(0.9 * R, 0.0), (R, 0.35 * h), (0.85 * R, 0.8 * h), (0.8 * R, h)], p["wall"]), c1),
            ("handle", loop_handle(0.9 * R, 0.3 * h, 0.85 * h, p["reach"], 0.008), c2),
            ("spout", spout((-0.8 * R + 0.006, 0, h - 0.016), (-1, 0, 0.5), 0.04, 0.015, 0.010), c1)]


def pitcher(p, c1, c2):
    R, h = p["R"], p["h"]
    return [("body", vessel([(R, 0.0), (R, 0.9 * h), (1.05 * R, h)], p["wall"]), c1),
            ("handle", loop_handle(R, 0.4 * h, 0.9 * h, p["reach"], 0.007), c2),
            ("spout", spout((-R + 0.004, 0, h - 0.012), (-1, 0, 0.35), 0.035, 0.014, 0.009), c1)]


def kettle(p, c1, c2):
    R, h = p["R"], p["h"]
    return [("body", vessel([(R, 0.0), (1.02 * R, 0.4 * h), (0.7 * R, h)], p["wall"]), c1),
            ("handle", bail_handle(0.5 * R, h + 0.002, p["rise"], 0.01, plane="yz"), c2),
            ("spout", spout((-0.9 * R, 0, 0.35 * h), (-1, 0, 1), 0.075, 0.014, 0.007), c1),
            ("lid", disc(0.7 * R + 0.003, 0.006, h), c2)]


def teapot(p, c1, c2):
    R, h = p["R"], p["h"]
    return [("body", vessel([(0.75 * R, 0.0), (R, 0.45 * h), (0.65 * R, h)], p["wall"]), c1),
            ("handle", loop_handle(0.85 * R, 0.25 * h, 0.85 * h, p["reach"], 0.008), c1),
            ("spout", spout((-0.9 * R, 0, 0.35 * h), (-1, 0, 1.1), 0.07, 0.012, 0.006), c1),
            ("lid", disc(0.65 * R + 0.004, 0.006, h), c2),
            ("knob", disc(0.012, 0.016, h + 0.006), c2)]


def thermos(p, c1, c2):
    r, h = p["r"], p["h"]
    return [("body", solid_body([(r, 0.0), (r, h)]), c1),
            ("neck", solid_body([(0.8 * r, h), (0.72 * r, h + 0.02)]), c2),
            ("cap", solid_body([(0.78 * r, h + 0.02), (0.78 * r, h + 0.02 + p["cap_h"])]), c2)]


def milk_jug(p, c1, c2):
    r, h = p["r"], p["h"]
    return [("body", solid_body([(r, 0.0), (r, 0.75 * h), (0.45 * r, h)], sections=8), c1),
            ("handle", loop_handle(0.8 * r, 0.5 * h, 0.92 * h, p["reach"], 0.009), c1),
            ("neck", solid_body([(0.42 * r, h), (0.42 * r, h + 0.015)]), c1),
            ("cap", disc(0.46 * r, 0.016, h + 0.015), c2)]


def wine_bottle(p, c1, c2):
    r, h = p["r"], p["h"]
    return [("body", solid_body([(r, 0.0), (r, h), (0.4 * r, h + 0.04)]), c1),
            ("neck", solid_body([(0.4 * r, h + 0.04), (0.37 * r, h + 0.04 + p["neck_l"])]), c1),
            ("cork", disc(0.33 * r, 0.022, h + 0.04 + p["neck_l"]), c2)]


def axe(p, c1, c2):
    lh, hl = p["lh"], p["head_l"]
    return [("handle", bar(lh, 0.03, 0.028, x0=0.0, sign=-1.0), c1),
            ("head", [box((0.045, hl, 0.02), (0.022, hl * 0.18, 0.014))], c2)]


def fork(p, c1, c2):
    lh = p["lh"]
    return [("handle", bar(lh, 0.014, 0.005, x0=0.0, sign=-1.0), c1),
            ("tines", plate(0.014, p["tw"], 0.003) + comb_teeth(4, p["tl"], p["tw"], 0.0035, 0.003, x0=0.014), c2)]


def whisk(p, c1, c2):
    lh, r = p["lh"], p["r"]
    return [("handle", rod(lh, 0.012, x0=0.0, z=r, sign=-1.0), c1),
            ("wires", wire_loops(3, p["wl"], r, 0.0016, 0.0, r), c2)]


def peeler(p, c1, c2):
    lh, bw = p["lh"], p["bw"]
    return [("handle", bar(lh, 0.022, 0.012, x0=0.0, sign=-1.0), c1),
            ("blade", [box((0.05, 0.004, 0.008), (0.025, bw / 2, 0.004)), box((0.05, 0.004, 0.008), (0.025, -bw / 2, 0.004)),
                       box((0.005, bw + 0.004, 0.008), (0.0525, 0, 0.004)), box((0.045, 0.012, 0.002), (0.025, 0, 0.004))], c2)]


def comb(p, c1, c2):
    L, tl = p["L"], p["tl"]
    xs = np.linspace(-L / 2 + 0.004, L / 2 - 0.004, int(L / 0.006))
    return [("spine", [box((L, 0.012, 0.005), (0, 0, 0.0025))], c1),
            ("teeth", [box((0.0018, tl, 0.004), (float(x), 0.006 + tl / 2, 0.002)) for x in xs], c1)]


def rolling_pin(p, c1, c2):
    L, r, lh = p["L"], p["r"], p["lh"]
    return [("roller", [cyl(r, L, (0, 0, r), PITCH)], c1),
            ("handle", [cyl(0.012, lh, (s * (L / 2 + lh / 2), 0, r), PITCH) for s in (1, -1)], c2)]


def stapler(p, c1, c2):
    L = p["L"]
    return [("base", [box((L, 0.04, 0.012), (0, 0, 0.006)), box((0.025, 0.04, 0.02), (-L / 2 + 0.0125, 0, 0.022))], c1),
            ("arm", [box((0.95 * L, 0.032, p["arm_h"]), (0.025 * L, 0, 0.032 + p["arm_h"] / 2))], c2)]


def hair_dryer(p, c1, c2):
    L, r, hl = p["L"], p["r"], p["hl"]
    zb = hl + r - 0.01
    return [("body", [cyl(r, L, (0, 0, zb), PITCH)], c1),
            ("handle", [box((0.032, 0.034, hl), (-0.02, 0, hl / 2))], c1),
            ("nozzle", spout((L / 2, 0, zb), (1, 0, 0), 0.045, 0.8 * r, 0.55 * r), c2)]


def glue_gun(p, c1, c2):
    L, hl = p["L"], p["hl"]
    zb = hl + 0.01
    return [("body", [cyl(0.02, L, (0, 0, zb), PITCH)], c1),
            ("handle", [box((0.03, 0.026, hl), (-0.03, 0, hl / 2))], c1),
            ("trigger", [box((0.012, 0.012, 0.03), (-0.003, 0, hl - 0.02))], c2),
            ("nozzle", spout((L / 2, 0, zb), (1, 0, -0.25), 0.035, 0.009, 0.003), c2)]


def basket(p, c1, c2):
    R, h = p["R"], p["h"]
    return [("body", vessel([(0.88 * R, 0.0), (R, h)], 0.005, sections=4, rot_deg=45), c1),
            ("handle", bail_handle(0.66 * R, h - 0.01, p["rise"], 0.008), c2)]


def tote_bag(p, c1, c2):
    W, D, H, w = p["W"], p["D"], p["H"], 0.003
    body = [box((W, D, w), (0, 0, w / 2)), box((W, w, H), (0, D / 2 - w / 2, H / 2)), box((W, w, H), (0, -D / 2 + w / 2, H / 2)),
            box((w, D, H), (W / 2 - w / 2, 0, H / 2)), box((w, D, H), (-W / 2 + w / 2, 0, H / 2))]
    strap = []
    for s in (1, -1):
        (_, m, _, _), = bail_handle(0.06, H - 0.01, p["rise"], 0.006)
        strap.append(("mesh", m.transformed(None, (0, s * (D / 2 - 0.004), 0)), (0, 0, 0), (0, 0, 0)))
    return [("body", body, c1), ("strap", strap, c2)]


def bucket(p, c1, c2):
    R, h = p["R"], p["h"]
    return [("body", vessel([(0.8 * R, 0.0), (R, h - 0.012)], p["wall"]), c1),
            ("handle", bail_handle(R + 0.004, h - 0.02, 0.8 * R, 0.0045), c2),
            ("rim", ring(R + 0.004, 0.007, h - 0.012, 0.012, n=24), c1)]


def tongs(p, c1, c2):
    L = p["L"]
    half = L / 2
    arms = [box((half, 0.005, 0.016), (-half / 2, s * 0.011, 0.008)) for s in (1, -1)]
    arms.append(box((0.012, 0.027, 0.016), (-half + 0.006, 0, 0.008)))
    tips = [box((half, 0.005, 0.016), (half / 2, s * 0.018, 0.008)) for s in (1, -1)]
    return [("handle", arms, c1), ("tips", tips, c2)]


def scrub_brush(p, c1, c2):
    lh = p["lh"]
    return [("handle", bar(lh, 0.02, 0.012, x0=0.0, z=0.026, sign=-1.0), c1),
            ("head", [box((0.065, p["hw"], 0.014), (0.0325, 0, 0.019))], c1),
            ("bristles", [box((0.06, p["hw"] - 0.006, 0.012), (0.0325, 0, 0.006))], c2)]


def flashlight(p, c1, c2):
    L, r = p["L"], p["r"]
    rh = p["rh"]
    return [("barrel", [cyl(r, L, (0, 0, rh), PITCH)], c1),
            ("head", solid_body([(r, 0.0), (rh, 0.03), (rh, 0.045)], xyz=(L / 2, 0, rh), axis="x"), c2)]


def measuring_cup(p, c1, c2):
    R, h = p["R"], p["h"]
    return [("body", vessel([(0.9 * R, 0.0), (R, h)], 0.003), c1),
            ("handle", bar(p["lh"], 0.022, 0.008, x0=R - 0.004, z=h - 0.006, sign=1.0), c2),
            ("spout", spout((-R + 0.004, 0, h - 0.012), (-1, 0, 0.4), 0.022, 0.012, 0.008), c1)]


def bowl(p, c1, c2):
    R, h = p["R"], p["h"]
    return [("body", vessel([(0.5 * R, 0.008), (0.85 * R, 0.4 * h), (R, h - 0.01)], 0.004), c1),
            ("rim", ring(R, 0.004, h - 0.01, 0.01, n=24), c2),
            ("base", ring(0.46 * R, 0.006, 0.0, 0.0085, n=16), c1)]


def mallet(p, c1, c2):
    rh, hl = p["rh"], p["hl"]
    return [("handle", rod(p["lh"], 0.012, x0=-rh + 0.004, z=rh, sign=-1.0), c1),
            ("head", [cyl(rh, hl, (0, 0, rh), ROLL)], c2)]


def watering_can(p, c1, c2):
    R, h = p["R"], p["h"]
    d = np.array([-1.0, 0.0, 1.2]) / np.linalg.norm([-1.0, 0.0, 1.2])
    s0 = np.array([-R + 0.006, 0.0, 0.2 * h])
    end = s0 + d * p["sl"]
    return [("body", vessel([(R, 0.0), (R, h)], 0.003), c1),
            ("handle", bail_handle(0.6 * R, h - 0.004, 0.05, 0.009), c2),
            ("spout", spout(s0, d, p["sl"], 0.012, 0.008), c1),
            ("nozzle", spout(end, d, 0.025, 0.012, 0.022), c2)]


def soap_dispenser(p, c1, c2):
    r, h = p["r"], p["h"]
    return [("body", solid_body([(r, 0.0), (r, 0.75 * h), (0.5 * r, h)]), c1),
            ("pump", [cyl(0.009, 0.03, (0, 0, h + 0.015)), cyl(0.016, 0.014, (0, 0, h + 0.037))], c2),
            ("nozzle", [box((0.04, 0.012, 0.01), (-0.028, 0, h + 0.039))], c2)]


def funnel(p, c1, c2):
    R, hc, ls, rs = p["R"], p["hc"], p["ls"], p["rs"]
    return [("body", vessel([(rs + 0.004, ls), (R, ls + hc)], 0.003), c1),
            ("stem", spout((0, 0, 0), (0, 0, 1), ls + 0.002, rs, rs + 0.002), c1)]


def drill(p, c1, c2):
    L, hl = p["L"], p["hl"]
    zb = 0.035 + hl
    return [("body", [box((L, 0.05, 0.06), (0.01, 0, zb + 0.03))], c1),
            ("handle", [box((0.038, 0.045, hl), (-0.02, 0, 0.035 + hl / 2))], c1),
            ("base", [box((0.09, 0.065, 0.035), (-0.02, 0, 0.0175))], c2),
            ("chuck", [cyl(0.016, 0.045, (L / 2 + 0.01 + 0.0225, 0, zb + 0.03), PITCH)], c2),
            ("trigger", [box((0.012, 0.014, 0.025), (0.005, 0, zb - 0.0125))], c2)]


@dataclass(frozen=True)
class Family:
    type: str  # "mug", "frying pan": the last words of every instance's name
    build: Callable  # (params, colour1, colour2) -> [(part, geoms, rgb)], base link first
    ranges: dict  # parameter -> (low, high), metres
    default: dict  # the shipped instance's parameters
    colours: tuple[str, str] = ("grey", "grey")  # the shipped instance's colours (palette names)
    materials: dict = field(default_factory=dict)  # part -> material name (MATERIALS); "*" for every other part

    @property
    def parts(self) -> tuple[str, ...]:
        return tuple(p for p, _, _ in self.build(self.default, (0, 0, 0), (0, 0, 0)))

    def material(self, part: str) -> str:
        return self.materials.get(part, self.materials.get("*", "plastic"))


def _f(type_, build, ranges, colours, materials, default=None):
    """A family whose shipped instance sits at the middle of every range unless ``default`` says otherwise."""
    mid = {k: round((lo + hi) / 2, 4) for k, (lo, hi) in ranges.items()}
    return Family(type_, build, ranges, {**mid, **(default or {})}, colours, materials)


FAMILIES: dict[str, Family] = {f.type: f for f in [
    # the first 16 (their shapes as before; materials, and thinner knife blades and wrenches, as real ones)
    _f("mug", mug, {"r": (0.03, 0.039), "h": (0.08, 0.105), "reach": (0.035, 0.05), "wall": (0.003, 0.005),
                    "handle_t": (0.010, 0.014)}, ("blue", "yellow"), {"*": "ceramic"},
       {"r": 0.034, "h": 0.095, "reach": 0.045, "wall": 0.004, "handle_t": 0.012}),
    _f("cup", cup, {"r": (0.028, 0.038), "h": (0.075, 0.1), "wall": (0.0025, 0.004)}, ("white", "blue"),
       {"*": "plastic"}, {"r": 0.033, "h": 0.09, "wall": 0.003}),
    _f("knife", knife, {"lh": (0.09, 0.12), "lb": (0.11, 0.15), "w": (0.018, 0.024), "t": (0.003, 0.006)},
       ("black", "silver"), {"handle": "plastic", "blade": "steel"}, {"lh": 0.11, "lb": 0.13, "w": 0.022, "t": 0.004}),
    _f("hammer", hammer, {"lh": (0.18, 0.24), "w": (0.022, 0.03), "head_l": (0.09, 0.12)}, ("brown", "grey"),
       {"handle": "wood", "head": "steel"}, {"lh": 0.22, "w": 0.026, "head_l": 0.11}),
    _f("screwdriver", screwdriver, {"lh": (0.08, 0.12), "ls": (0.08, 0.12), "r": (0.012, 0.017)}, ("yellow", "silver"),
       {"handle": "plastic", "shaft": "steel"}, {"lh": 0.1, "ls": 0.1, "r": 0.015}),
    _f("spatula", spatula, {"lh": (0.13, 0.18), "fl": (0.07, 0.1), "fw": (0.055, 0.075), "t": (0.008, 0.014)},
       ("green", "black"), {"*": "plastic"}, {"lh": 0.16, "fl": 0.09, "fw": 0.07, "t": 0.012}),
    _f("frying pan", frying_pan, {"R": (0.07, 0.09), "wall": (0.005, 0.007), "hgt": (0.03, 0.04), "lh": (0.12, 0.16)},
       ("black", "brown"), {"bowl": "aluminium", "handle": "plastic"},
       {"R": 0.085, "wall": 0.006, "hgt": 0.035, "lh": 0.15}),
    _f("bottle", bottle, {"r": (0.026, 0.034), "h": (0.12, 0.17)}, ("green", "white"),
       {"body": "liquid", "cap": "plastic"}, {"r": 0.03, "h": 0.15}),
    _f("wrench", wrench, {"lh": (0.12, 0.17), "head_w": (0.04, 0.055), "t": (0.007, 0.011)}, ("grey", "silver"),
       {"*": "steel"}, {"lh": 0.15, "head_w": 0.05, "t": 0.009}),
    _f("spoon", spoon, {"lh": (0.11, 0.15), "bl": (0.045, 0.06), "bw": (0.032, 0.045)}, ("white", "white"),
       {"*": "wood"}, {"lh": 0.13, "bl": 0.055, "bw": 0.04}),
    _f("spray bottle", spray_bottle, {"h": (0.13, 0.17), "d": (0.04, 0.05)}, ("purple", "white"),
       {"body": "liquid", "trigger": "plastic"}, {"h": 0.15, "d": 0.045}),
    _f("scissors", scissors, {"hw": (0.045, 0.055), "bl": (0.07, 0.1)}, ("orange", "silver"),
       {"handle": "plastic", "blade": "steel"}, {"hw": 0.05, "bl": 0.09}),
    _f("toothbrush", toothbrush, {"lh": (0.12, 0.16), "hh": (0.02, 0.03)}, ("pink", "white"),
       {"handle": "plastic", "head": "bristle"}, {"lh": 0.14, "hh": 0.026}),
    _f("paint brush", paint_brush, {"lh": (0.12, 0.16), "bw": (0.03, 0.04)}, ("red", "brown"),
       {"handle": "wood", "bristles": "bristle"}, {"lh": 0.14, "bw": 0.035}),
    _f("ladle", ladle, {"lh": (0.15, 0.2), "r": (0.03, 0.04)}, ("grey", "grey"), {"*": "plastic"},
       {"lh": 0.18, "r": 0.035}),
    _f("pliers", pliers, {"lh": (0.09, 0.12), "jl": (0.04, 0.06)}, ("blue", "silver"),
       {"handle": "plastic", "jaws": "steel"}, {"lh": 0.1, "jl": 0.05}),
    # built from the part grammar
    _f("pot", pot, {"R": (0.075, 0.095), "h": (0.08, 0.11), "wall": (0.0025, 0.0035), "reach": (0.022, 0.03)},
       ("grey", "black"), {"body": "aluminium", "lid": "glass", "*": "plastic"}),
    _f("saucepan", saucepan, {"R": (0.06, 0.08), "h": (0.06, 0.085), "wall": (0.0025, 0.0035), "lh": (0.13, 0.18)},
       ("silver", "black"), {"body": "aluminium", "rim": "aluminium", "handle": "plastic"}),
    _f("jug", jug, {"R": (0.05, 0.062), "h": (0.14, 0.18), "wall": (0.003, 0.005), "reach": (0.035, 0.05)},
       ("white", "blue"), {"*": "ceramic"}),
    _f("pitcher", pitcher, {"R": (0.042, 0.052), "h": (0.17, 0.22), "wall": (0.0025, 0.004), "reach": (0.033, 0.045)},
       ("green", "white"), {"*": "plastic"}),
    _f("kettle", kettle, {"R": (0.07, 0.085), "h": (0.12, 0.16), "wall": (0.0015, 0.0025), "rise": (0.055, 0.075)},
       ("silver", "black"), {"body": "aluminium", "spout": "aluminium", "*": "plastic"}),
    _f("teapot", teapot, {"R": (0.06, 0.075), "h": (0.09, 0.12), "wall": (0.003, 0.005), "reach": (0.03, 0.04)},
       ("white", "brown"), {"*": "ceramic"}),
    _f("thermos", thermos, {"r": (0.032, 0.038), "h": (0.18, 0.25), "cap_h": (0.04, 0.06)}, ("silver", "black"),
       {"body": "foam", "*": "plastic"}),
    _f("milk jug", milk_jug, {"r": (0.036, 0.04), "h": (0.15, 0.19), "reach": (0.028, 0.036)}, ("white", "red"),
       {"body": "liquid", "*": "plastic"}),
    _f("wine bottle", wine_bottle, {"r": (0.034, 0.039), "h": (0.17, 0.21), "neck_l": (0.06, 0.08)},
       ("green", "brown"), {"body": "liquid", "neck": "glass", "cork": "wood"}),
    _f("axe", axe, {"lh": (0.28, 0.36), "head_l": (0.11, 0.15)}, ("brown", "grey"), {"handle": "wood", "head": "steel"}),
    _f("fork", fork, {"lh": (0.1, 0.13), "tw": (0.022, 0.028), "tl": (0.035, 0.045)}, ("silver", "silver"),
       {"*": "steel"}),
    _f("whisk", whisk, {"lh": (0.11, 0.14), "r": (0.024, 0.032), "wl": (0.11, 0.15)}, ("black", "silver"),
       {"handle": "plastic", "wires": "steel"}),
    _f("peeler", peeler, {"lh": (0.09, 0.11), "bw": (0.028, 0.036)}, ("orange", "silver"),
       {"handle": "plastic", "blade": "steel"}),
    _f("comb", comb, {"L": (0.13, 0.18), "tl": (0.02, 0.03)}, ("black", "black"), {"*": "plastic"}),
    _f("rolling pin", rolling_pin, {"L": (0.2, 0.26), "r": (0.024, 0.03), "lh": (0.07, 0.09)}, ("brown", "red"),
       {"*": "wood"}),
    _f("stapler", stapler, {"L": (0.13, 0.16), "arm_h": (0.014, 0.02)}, ("black", "grey"),
       {"base": "plastic", "arm": "aluminium"}),
    _f("hair dryer", hair_dryer, {"L": (0.14, 0.18), "r": (0.032, 0.038), "hl": (0.09, 0.11)}, ("pink", "white"),
       {"nozzle": "plastic", "*": "housing"}),
    _f("glue gun", glue_gun, {"L": (0.12, 0.15), "hl": (0.08, 0.1)}, ("blue", "silver"),
       {"nozzle": "aluminium", "trigger": "plastic", "*": "housing"}),
    _f("basket", basket, {"R": (0.12, 0.15), "h": (0.08, 0.12), "rise": (0.08, 0.11)}, ("brown", "brown"),
       {"*": "wood"}),
    _f("tote bag", tote_bag, {"W": (0.24, 0.3), "D": (0.07, 0.1), "H": (0.2, 0.26), "rise": (0.08, 0.11)},
       ("yellow", "black"), {"*": "fabric"}),
    _f("bucket", bucket, {"R": (0.085, 0.11), "h": (0.13, 0.18), "wall": (0.0025, 0.0035)}, ("red", "silver"),
       {"handle": "steel", "*": "plastic"}),
    _f("tongs", tongs, {"L": (0.22, 0.3)}, ("silver", "black"), {"handle": "steel", "tips": "plastic"}),
    _f("scrub brush", scrub_brush, {"lh": (0.12, 0.16), "hw": (0.04, 0.05)}, ("white", "blue"),
       {"bristles": "bristle", "*": "plastic"}),
    _f("flashlight", flashlight, {"L": (0.1, 0.14), "r": (0.014, 0.018), "rh": (0.022, 0.028)}, ("black", "yellow"),
       {"*": "housing"}),
    _f("measuring cup", measuring_cup, {"R": (0.045, 0.055), "h": (0.07, 0.09), "lh": (0.08, 0.1)}, ("white", "red"),
       {"*": "plastic"}),
    _f("bowl", bowl, {"R": (0.07, 0.09), "h": (0.05, 0.07)}, ("white", "blue"), {"*": "ceramic"}),
    _f("mallet", mallet, {"lh": (0.2, 0.25), "rh": (0.028, 0.034), "hl": (0.09, 0.12)}, ("brown", "black"),
       {"handle": "wood", "head": "rubber"}),
    _f("watering can", watering_can, {"R": (0.06, 0.075), "h": (0.14, 0.18), "sl": (0.16, 0.21)}, ("green", "yellow"),
       {"*": "plastic"}),
    _f("soap dispenser", soap_dispenser, {"r": (0.03, 0.036), "h": (0.1, 0.14)}, ("white", "silver"),
       {"body": "liquid", "*": "plastic"}),
    _f("funnel", funnel, {"R": (0.05, 0.07), "hc": (0.05, 0.07), "ls": (0.04, 0.06), "rs": (0.008, 0.011)},
       ("orange", "orange"), {"*": "plastic"}),
    _f("drill", drill, {"L": (0.15, 0.19), "hl": (0.09, 0.11)}, ("yellow", "black"),
       {"base": "liquid", "chuck": "steel", "trigger": "plastic", "*": "housing"}),
]}


def family_of(name: str) -> Family | None:
    """The family an object name belongs to ("red milk jug" -> milk jug), the longest type name that ends it."""
    best = None
    for t, f in FAMILIES.items():
        if (name == t or name.endswith(" " + t)) and (best is None or len(t) > len(best.type)):
            best = f
    return best


# ------------------------------------------------------------------------------------------ URDF
def _geom_xml(g, mesh_files=None):
    kind, dims, xyz, rpy = g
    if kind == "mesh":
        shape_v = f'<mesh filename="{mesh_files[0]}"/>'
        shape_c = f'<mesh filename="{mesh_files[1]}"/>'
    else:
        shape_v = shape_c = f'<box size="{dims[0]:.4f} {dims[1]:.4f} {dims[2]:.4f}"/>' if kind == "box" else \
            f'<cylinder radius="{dims[0]:.4f}" length="{dims[1]:.4f}"/>'
    origin = f'<origin xyz="{xyz[0]:.4f} {xyz[1]:.4f} {xyz[2]:.4f}" rpy="{rpy[0]:.4f} {rpy[1]:.4f} {rpy[2]:.4f}"/>'
    return origin, shape_v, shape_c


def rpy_matrix(rpy) -> np.ndarray:
    """The rotation of a URDF origin's roll, pitch, yaw (fixed axes x, y, z)."""
    r, p, y = rpy
    Rx = np.array([[1, 0, 0], [0, math.cos(r), -math.sin(r)], [0, math.sin(r), math.cos(r)]])
    Ry = np.array([[math.cos(p), 0, math.sin(p)], [0, 1, 0], [-math.sin(p), 0, math.cos(p)]])
    Rz = np.array([[math.cos(y), -math.sin(y), 0], [math.sin(y), math.cos(y), 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def geom_points(g, sides: int = 16) -> np.ndarray:
    """Corner / surface points of one geometry element in its link frame (for extents and hulls; a cylinder's
    rims as ``sides``-gons), m."""
    kind, dims, xyz, rpy = g
    if kind == "mesh":
        return np.concatenate([np.asarray(h) for h in dims.hulls])
    if kind == "box":
        s = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * np.asarray(dims) / 2
    else:
        r, L = dims
        a = np.linspace(0, 2 * np.pi, sides, endpoint=False)
        ring_ = np.c_[r * np.cos(a), r * np.sin(a)]
        s = np.concatenate([np.c_[ring_, np.full(sides, -L / 2)], np.c_[ring_, np.full(sides, L / 2)]])
    return s @ rpy_matrix(rpy).T + np.asarray(xyz)


def _volume_centroid(g) -> tuple[float, np.ndarray]:
    kind, dims, xyz, _ = g
    if kind == "mesh":
        return dims.volume_m3, dims.centroid_m
    v = dims[0] * dims[1] * dims[2] if kind == "box" else math.pi * dims[0] ** 2 * dims[1]
    return v, np.asarray(xyz, float)


def _link_xml(name, geoms, colour, density, friction, mesh_files, texture: str | None = None):
    vc = [_volume_centroid(g) for g in geoms]
    vols = np.array([v for v, _ in vc])
    vol = float(vols.sum())
    com = (np.array([c for _, c in vc]) * vols[:, None]).sum(axis=0) / vol
    mass = max(vol * density, 0.005)
    # a box inertia from the part's extent about its centre of mass, for simulators that read it (pybullet,
    # loaded without URDF_USE_INERTIA_FROM_FILE as here, computes its own from the collision shapes)
    pts = np.concatenate([geom_points(g) for g in geoms]) - com
    ext = 2 * np.abs(pts).max(axis=0)
    ixx = mass * (ext[1] ** 2 + ext[2] ** 2) / 12
    iyy = mass * (ext[0] ** 2 + ext[2] ** 2) / 12
    izz = mass * (ext[0] ** 2 + ext[1] ** 2) / 12
    out = [f'  <link name="{name}">',
           f'    <contact><lateral_friction value="{friction:.3f}"/><spinning_friction value="0.001"/>'
           f'<rolling_friction value="0.0001"/></contact>',
           f'    <inertial><origin xyz="{com[0]:.5f} {com[1]:.5f} {com[2]:.5f}"/><mass value="{mass:.4f}"/>'
           f'<inertia ixx="{ixx:.7f}" ixy="0" ixz="0" iyy="{iyy:.7f}" iyz="0" izz="{izz:.7f}"/></inertial>']
    k_mesh = 0
    for g in geoms:
        files = None
        if g[0] == "mesh":
            files = mesh_files[k_mesh]
            k_mesh += 1
        origin, shape_v, shape_c = _geom_xml(g, files)
        tex = f'<texture filename="{texture}"/>' if texture and g[0] == "mesh" else ""
        out.append(f'    <visual>{origin}<geometry>{shape_v}</geometry>'
                   f'<material name="{name}_mat"><color rgba="{colour[0]:.3f} {colour[1]:.3f} {colour[2]:.3f} 1"/>'
                   f'{tex}</material></visual>')
        out.append(f'    <collision>{origin}<geometry>{shape_c}</geometry></collision>')
    out.append("  </link>")
    return "\n".join(out)


def texture_png(path: str | pathlib.Path, kind: str, colour_a, colour_b) -> None:
    """A simple texture: stripes or a checker of two palette colours (64 x 64 PNG)."""
    import cv2

    img = np.zeros((64, 64, 3), np.uint8)
    a = (np.asarray(colour_a) * 255).astype(np.uint8)[::-1]
    b = (np.asarray(colour_b) * 255).astype(np.uint8)[::-1]
    yy, xx = np.mgrid[0:64, 0:64]
    sel = ((yy // 8) % 2 == 0) if kind == "stripes" else (((yy // 16) + (xx // 16)) % 2 == 0)
    img[sel], img[~sel] = a, b
    cv2.imwrite(str(path), img)


def write_urdf(path: str | pathlib.Path, name: str, parts, materials: dict, texture: str | None = None) -> str:
    """Write an object: ``parts`` [(part_name, geoms, rgb)] (the first is the base link, fixed joints join the
    others), ``materials`` part -> (density kg/m^3, friction); mesh files go beside the URDF. Returns the path."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    stem = path.stem
    tex_file = None
    if texture:
        tex_file = f"{stem}__texture.png"
        c_a, c_b = parts[0][2], parts[-1][2]
        texture_png(path.parent / tex_file, texture, c_a, c_b if tuple(c_b) != tuple(c_a) else (1, 1, 1))
    lines = ['<?xml version="1.0"?>', f'<robot name="{name}">']
    for pname, geoms, rgb in parts:
        files = []
        for k, g in enumerate(x for x in geoms if x[0] == "mesh"):
            vis = f"{stem}__{pname.replace(' ', '_')}_{k}.obj"
            col = f"{stem}__{pname.replace(' ', '_')}_{k}_collision.obj"
            write_obj(path.parent / vis, g[1].vertices, g[1].faces)
            write_collision_obj(path.parent / col, g[1].hulls)
            files.append((vis, col))
        density, friction = materials[pname]
        lines.append(_link_xml(pname, geoms, rgb, density, friction, files, tex_file))
    base = parts[0][0]
    for pname, _, _ in parts[1:]:
        lines.append(f'  <joint name="{base}_to_{pname}" type="fixed"><parent link="{base}"/>'
                     f'<child link="{pname}"/><origin xyz="0 0 0"/></joint>')
    lines.append("</robot>")
    path.write_text("\n".join(lines) + "\n")
    return str(path)


@dataclass
class Variant:
    name: str  # "red mug"
    type: str
    params: dict
    colours: tuple[str, str]
    materials: dict  # part -> (density kg/m^3, lateral friction)
    texture: str | None = None  # one of TEXTURES on the mesh parts, or none
    path: str = ""
    extra: dict = field(default_factory=dict)

    def parts(self):
        f = FAMILIES[self.type]
        return f.build(self.params, PALETTE[self.colours[0]], PALETTE[self.colours[1]])

    def write(self, path: str | pathlib.Path) -> str:
        """Write the URDF (and its mesh files beside it); returns the path."""
        self.path = write_urdf(path, self.name, self.parts(), self.materials, self.texture)
        return self.path

    def mass_kg(self) -> float:
        total = 0.0
        for pname, geoms, _ in self.parts():
            total += sum(_volume_centroid(g)[0] for g in geoms) * self.materials[pname][0]
        return total


def _mid(r):
    return (r[0] + r[1]) / 2


def default_variant(type_: str) -> Variant:
    f = FAMILIES[type_]
    mats = {p: (_mid(MATERIALS[f.material(p)].density_kg_m3), _mid(MATERIALS[f.material(p)].friction)) for p in f.parts}
    return Variant(f"{f.colours[0]} {f.type}", f.type, dict(f.default), f.colours, mats)


def sample_variant(type_: str, rng: np.random.Generator) -> Variant:
    """A fresh instance of the family ``type_`` drawn by ``rng`` (a composite too: ``kinds.sample_variant``)."""
    f = FAMILIES[type_]
    params = {k: float(rng.uniform(lo, hi)) for k, (lo, hi) in f.ranges.items()}
    names = list(PALETTE)
    c1, c2 = (names[i] for i in rng.choice(len(names), size=2, replace=False))
    mats = {}
    for part in f.parts:
        m = MATERIALS[f.material(part)]
        mats[part] = (float(rng.uniform(*m.density_kg_m3)), float(rng.uniform(*m.friction)))
    texture = str(rng.choice(TEXTURES)) if rng.random() < TEXTURE_SHARE else None
    return Variant(f"{c1} {f.type}", f.type, params, (c1, c2), mats, texture)


def generate_variants(n: int, seed: int, out_dir: str | pathlib.Path, types: list[str] | None = None) -> list[Variant]:
    """Write n instances of every type (or of ``types``) to out_dir as URDFs; the same seed gives the same files."""
    if not 1 <= n <= len(PALETTE):
        raise ValueError(f"the number of variants per type must be 1 to {len(PALETTE)} (one palette colour each: "
                         f"names are prompts and must differ), got {n}")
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
            v.write(out / f"{v.name.replace(' ', '_')}_{k}.urdf")
            variants.append(v)
    return variants
