"""The part grammar: object types are built from parts of a few kinds, each a function of its dimensions.

A geometry element is a box, a cylinder (URDF primitives) or a :class:`~anypart.robot.objects.shapes.MeshGeom`
(revolved bodies, bowls, bottles, swept handles). Part kinds, by shape (the names the types give them
are their own: a "handle" may be any of the handle kinds):

- bodies of revolution: solid (``solid_body``) or thin-walled vessels (``vessel``), open rings (``annulus``);
- handles: loop (``loop_handle``, a D-shaped tube on a side), side (``side_handles``, two small loops),
  bail (``bail_handle``, an arc over the top), straight (``bar`` along x, or ``rod``);
- knobs, lids and caps (``disc``), spouts and nozzles (``spout``, a tapered tube), blades and flat
  plates (``plate``), tines, teeth and bristle blocks (``comb_teeth``), wire loops (``wire_loops``).

Materials carry the density and friction ranges that real objects of that material have.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from anypart.robot.objects.shapes import MeshGeom, revolve, tube

ROLL = (math.pi / 2, 0, 0)  # a cylinder lying along y
PITCH = (0, math.pi / 2, 0)  # a cylinder lying along x


@dataclass(frozen=True)
class Material:
    density_kg_m3: tuple[float, float]  # of the solid material (thin walls are solid material)
    friction: tuple[float, float]  # lateral friction coefficient against the rubber pads (pybullet multiplies by the pad's 1.0)


MATERIALS = {
    "plastic": Material((900.0, 1250.0), (0.4, 0.7)),
    "wood": Material((500.0, 800.0), (0.5, 0.8)),
    "steel": Material((7700.0, 8000.0), (0.4, 0.6)),
    "aluminium": Material((2650.0, 2750.0), (0.4, 0.6)),
    "ceramic": Material((2000.0, 2400.0), (0.5, 0.8)),
    "glass": Material((2400.0, 2600.0), (0.4, 0.6)),
    "rubber": Material((1100.0, 1300.0), (0.8, 1.0)),
    "fabric": Material((300.0, 600.0), (0.6, 0.9)),
    "bristle": Material((250.0, 450.0), (0.5, 0.8)),  # a block of bristles: mostly air
    "liquid": Material((950.0, 1050.0), (0.4, 0.6)),  # a filled container as one solid (bottles)
    "foam": Material((80.0, 200.0), (0.6, 0.9)),  # insulated, mostly hollow bodies as one solid
    "housing": Material((250.0, 450.0), (0.4, 0.7)),  # hollow plastic or metal housings (tools, dryers) as one solid
}


def box(size, xyz=(0, 0, 0), rpy=(0, 0, 0)):
    return ("box", tuple(size), tuple(xyz), tuple(rpy))


def cyl(r, length, xyz=(0, 0, 0), rpy=(0, 0, 0)):
    return ("cylinder", (r, length), tuple(xyz), tuple(rpy))


def mesh(m: MeshGeom):
    return ("mesh", m, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))


def ring(r_out, wall, z0, height, n=16):
    """A thin-walled ring (outer radius r_out, wall thickness wall) from z0 to z0 + height, as n boxes."""
    rc = r_out - wall / 2
    chord = 2 * r_out * math.tan(math.pi / n) + 0.0005
    return [box((wall, chord, height), (rc * math.cos(a), rc * math.sin(a), z0 + height / 2), (0, 0, a))
            for a in (2 * math.pi * k / n for k in range(n))]


# ------------------------------------------------------------------------------------------ bodies
def vessel(profile, wall: float, sections: int = 32, bottom: float | None = None, rot_deg: float = 0.0):
    """A thin-walled open vessel from its outer profile [(r, z)]; ``sections`` 4 makes a square one."""
    m = revolve(profile, sections, wall_m=wall, bottom_m=bottom)
    if rot_deg:
        a = math.radians(rot_deg)
        m = m.transformed(np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]]))
    return [mesh(m)]


def solid_body(profile, sections: int = 32, xyz=(0, 0, 0), axis: str = "z"):
    """A solid of revolution from its profile [(r, z)], standing on z or turned to lie along x."""
    m = revolve(profile, sections)
    if axis == "x":
        m = m.transformed(np.array([[0, 0, 1.0], [0, 1.0, 0], [-1.0, 0, 0]]))
    return [mesh(m.transformed(None, xyz))]


def annulus(r_out: float, wall: float, z0: float, height: float, sections: int = 32):
    """An open ring of revolution (a rim, a foot ring): a ``vessel`` wall without its bottom, as boxes."""
    return ring(r_out, wall, z0, height, n=max(12, sections // 2))


# ------------------------------------------------------------------------------------------ handles
def loop_handle(x0: float, z_lo: float, z_hi: float, reach: float, r: float, sign: float = 1.0, n: int = 14):
    """A D-shaped loop (a mug's or jug's handle) from the body side at x0 out by ``reach`` in the xz plane."""
    zc, hz = (z_lo + z_hi) / 2, (z_hi - z_lo) / 2
    a = np.radians(np.linspace(90, -90, n))
    pts = np.c_[sign * (x0 - 0.004 + (reach + 0.004) * np.cos(a)), np.zeros(n), zc + hz * np.sin(a)]
    return [mesh(tube(pts, r))]


def side_handles(R: float, z: float, reach: float, span: float, r: float, n: int = 9):
    """Two small horizontal loops on opposite sides (+y and -y) of a body of radius R (a pot's handles)."""
    out = []
    a = np.radians(np.linspace(-90, 90, n))
    for s in (1.0, -1.0):
        pts = np.c_[(span / 2) * np.sin(a), s * (R - 0.004 + (reach + 0.004) * np.cos(a)), np.full(n, z)]
        out.append(mesh(tube(pts, r)))
    return out


def bail_handle(half_span: float, z0: float, rise: float, r: float, plane: str = "xz", n: int = 16):
    """An arc over the top (a bucket's, basket's or kettle's carrying handle) from -half_span to +half_span."""
    a = np.radians(np.linspace(180, 0, n))
    u, w = half_span * np.cos(a), z0 + rise * np.sin(a)
    pts = np.c_[u, np.zeros(n), w] if plane == "xz" else np.c_[np.zeros(n), u, w]
    return [mesh(tube(pts, r))]


def bar(length: float, w: float, h: float, x0: float = 0.0, z: float | None = None, sign: float = -1.0, tilt: float = 0.0):
    """A straight bar of square-ish section from x0 along sign*x (a tool's handle), bottom on the table by default."""
    zc = h / 2 if z is None else z
    return [box((length, w, h), (x0 + sign * length / 2 * math.cos(tilt), 0, zc + length / 2 * math.sin(tilt)),
                (0, -sign * tilt, 0))]


def rod(length: float, r: float, x0: float = 0.0, z: float | None = None, sign: float = -1.0):
    """A round straight handle from x0 along sign*x, resting on the table by default."""
    return [cyl(r, length, (x0 + sign * length / 2, 0, r if z is None else z), PITCH)]


# ------------------------------------------------------------------------------------------ small parts
def disc(r: float, t: float, z0: float, xyz=(0.0, 0.0)):
    """A flat disc from z0 up (lids, caps, knobs, bases)."""
    return [cyl(r, t, (xyz[0], xyz[1], z0 + t / 2))]


def spout(start, direction, length: float, r0: float, r1: float, n: int = 6):
    """A tapered tube from ``start`` along ``direction`` (spouts, nozzles, funnel stems)."""
    d = np.asarray(direction, float)
    d /= np.linalg.norm(d)
    s = np.linspace(0.0, 1.0, n)
    pts = np.asarray(start, float) + np.outer(s * length, d)
    return [mesh(tube(pts, r0 + (r1 - r0) * s))]


def plate(length: float, w: float, t: float, x0: float = 0.0, z0: float = 0.0, sign: float = 1.0):
    """A flat plate from x0 along sign*x (blades, flippers, paddles), bottom at z0."""
    return [box((length, w, t), (x0 + sign * length / 2, 0, z0 + t / 2))]


def comb_teeth(n: int, length: float, w_total: float, t: float, h: float, x0: float = 0.0, z0: float = 0.0,
               sign: float = 1.0):
    """n parallel thin prongs across y (tines, teeth), from x0 along sign*x."""
    ys = np.linspace(-w_total / 2 + t / 2, w_total / 2 - t / 2, n)
    return [box((length, t, h), (x0 + sign * length / 2, float(y), z0 + h / 2)) for y in ys]


def wire_loops(n: int, length: float, radius: float, r_wire: float, x0: float, z: float):
    """n wire loops sharing the x axis, turned about it (a whisk's head), from x0 to x0 + length."""
    out = []
    s = np.linspace(0.0, 1.0, 13)
    bulge = radius * np.sin(np.pi * np.sqrt(s))  # widest past the middle, closed at both ends
    for k in range(n):
        a = math.pi * k / n
        for sgn in (1.0, -1.0):
            pts = np.c_[x0 + length * s, sgn * bulge * math.cos(a), z + sgn * bulge * math.sin(a)]
            out.append(mesh(tube(pts, r_wire, sides=6)))
    return out
