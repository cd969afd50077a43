"""Generate the shipped object library: one URDF per object, one link per part (link name = part name).

    python scripts/make_objects.py            # rewrites robot_client/objects/*.urdf

An object file is a URDF whose robot name is the object's name ("blue mug") and whose link names
are its parts ("body", "handle"). Frame: origin at the object's footprint centre on the table,
z up, metres. Every part is within the Panda's 8 cm opening somewhere. Add your own the same way
and run trials on them with ``anypart sim trials --objects DIR``.
"""
from __future__ import annotations

import math
import pathlib

OUT = pathlib.Path(__file__).resolve().parent.parent / "robot_client" / "objects"

COLOURS = {"red": (0.8, 0.15, 0.15), "blue": (0.15, 0.3, 0.85), "green": (0.15, 0.65, 0.25),
           "yellow": (0.9, 0.8, 0.1), "black": (0.12, 0.12, 0.12), "white": (0.92, 0.92, 0.9),
           "orange": (0.95, 0.5, 0.1), "purple": (0.55, 0.2, 0.7), "grey": (0.5, 0.5, 0.52),
           "brown": (0.5, 0.32, 0.15), "pink": (0.95, 0.55, 0.7), "silver": (0.75, 0.75, 0.78)}


def box(size, xyz=(0, 0, 0), rpy=(0, 0, 0)):
    return ("box", tuple(size), tuple(xyz), tuple(rpy))


def cyl(r, length, xyz=(0, 0, 0), rpy=(0, 0, 0)):
    return ("cylinder", (r, length), tuple(xyz), tuple(rpy))


def _geom_xml(g):
    kind, dims, xyz, rpy = g
    shape = f'<box size="{dims[0]:.4f} {dims[1]:.4f} {dims[2]:.4f}"/>' if kind == "box" else \
        f'<cylinder radius="{dims[0]:.4f}" length="{dims[1]:.4f}"/>'
    origin = f'<origin xyz="{xyz[0]:.4f} {xyz[1]:.4f} {xyz[2]:.4f}" rpy="{rpy[0]:.4f} {rpy[1]:.4f} {rpy[2]:.4f}"/>'
    return origin, shape


def _volume(g):
    kind, dims, _, _ = g
    return dims[0] * dims[1] * dims[2] if kind == "box" else math.pi * dims[0] ** 2 * dims[1]


def _centroid(geoms):
    vols = [_volume(g) for g in geoms]
    tot = sum(vols)
    return [sum(v * g[2][i] for v, g in zip(vols, geoms)) / tot for i in range(3)], tot


def link_xml(name, geoms, colour, density):
    com, vol = _centroid(geoms)
    mass = max(vol * density, 0.005)
    # a box inertia from the part's bounding extent keeps the simulation stable
    ext = [max(abs(g[2][i]) + (max(g[1]) if g[0] == "box" else g[1][1]) for g in geoms) for i in range(3)]
    ixx = mass * (ext[1] ** 2 + ext[2] ** 2) / 12
    iyy = mass * (ext[0] ** 2 + ext[2] ** 2) / 12
    izz = mass * (ext[0] ** 2 + ext[1] ** 2) / 12
    parts = [f'  <link name="{name}">',
             f'    <inertial><origin xyz="{com[0]:.4f} {com[1]:.4f} {com[2]:.4f}"/><mass value="{mass:.4f}"/>'
             f'<inertia ixx="{ixx:.6f}" ixy="0" ixz="0" iyy="{iyy:.6f}" iyz="0" izz="{izz:.6f}"/></inertial>']
    for g in geoms:
        origin, shape = _geom_xml(g)
        parts.append(f'    <visual>{origin}<geometry>{shape}</geometry>'
                     f'<material name="{name}_mat"><color rgba="{colour[0]:.3f} {colour[1]:.3f} {colour[2]:.3f} 1"/>'
                     f'</material></visual>')
        parts.append(f'    <collision>{origin}<geometry>{shape}</geometry></collision>')
    parts.append("  </link>")
    return "\n".join(parts)


def urdf(name, parts, density=600.0):
    """parts: list of (part_name, geoms, colour); the first is the base link."""
    lines = [f'<?xml version="1.0"?>', f'<robot name="{name}">']
    for pname, geoms, colour in parts:
        lines.append(link_xml(pname, geoms, colour, density))
    base = parts[0][0]
    for pname, _, _ in parts[1:]:
        lines.append(f'  <joint name="{base}_to_{pname}" type="fixed"><parent link="{base}"/>'
                     f'<child link="{pname}"/><origin xyz="0 0 0"/></joint>')
    lines.append("</robot>")
    return "\n".join(lines) + "\n"


ROLL = (math.pi / 2, 0, 0)  # a cylinder lying along y
PITCH = (0, math.pi / 2, 0)  # a cylinder lying along x


def mug(c1, c2, r=0.034, h=0.095, reach=0.045):
    th, hh = 0.012, 0.075
    zc = h / 2
    handle = [box((th, th, hh), (r + reach - th / 2, 0, zc)),
              box((reach + 0.004, th, th), (r + reach / 2 - 0.002, 0, zc + hh / 2 - th / 2)),
              box((reach + 0.004, th, th), (r + reach / 2 - 0.002, 0, zc - hh / 2 + th / 2))]
    return [("body", [cyl(r, h - 0.01, (0, 0, (h - 0.01) / 2))], c1),
            ("handle", handle, c2),
            ("rim", [cyl(r, 0.01, (0, 0, h - 0.005))], c1)]


def knife(c1, c2, lh=0.11, lb=0.13):
    return [("handle", [box((lh, 0.022, 0.022), (-lh / 2, 0, 0.011))], c1),
            ("blade", [box((lb, 0.026, 0.018), (lb / 2, 0, 0.009))], c2)]


def hammer(c1, c2, lh=0.22):
    return [("handle", [box((lh, 0.026, 0.026), (-lh / 2, 0, 0.013))], c1),
            ("head", [box((0.032, 0.11, 0.032), (0.016, 0, 0.016))], c2)]


def screwdriver(c1, c2, lh=0.1, ls=0.1):
    return [("handle", [cyl(0.015, lh, (-lh / 2, 0, 0.015), PITCH)], c1),
            ("shaft", [cyl(0.006, ls, (ls / 2, 0, 0.015), PITCH)], c2)]


def spatula(c1, c2):
    return [("handle", [box((0.16, 0.022, 0.022), (-0.08, 0, 0.011))], c1),
            ("flipper", [box((0.09, 0.07, 0.012), (0.045, 0, 0.006))], c2)]


def frying_pan(c1, c2, R=0.085, wall=0.006, hgt=0.035):
    walls = []
    n = 12
    for k in range(n):
        a = 2 * math.pi * k / n
        walls.append(box((wall, 2 * R * math.tan(math.pi / n) + 0.002, hgt),
                         (R * math.cos(a), R * math.sin(a), hgt / 2), (0, 0, a)))
    walls.append(box((2 * R * 0.95, 2 * R * 0.95, 0.006), (0, 0, 0.003)))
    return [("bowl", walls, c1), ("handle", [box((0.15, 0.026, 0.022), (R + 0.075, 0, 0.02))], c2)]


def bottle(c1, c2, r=0.03, h=0.15):
    return [("body", [cyl(r, h, (0, 0, h / 2))], c1), ("cap", [cyl(0.016, 0.03, (0, 0, h + 0.015))], c2)]


def wrench(c1, c2):
    return [("handle", [box((0.15, 0.022, 0.018), (-0.075, 0, 0.009))], c1),
            ("head", [box((0.04, 0.05, 0.018), (0.02, 0, 0.009))], c2)]


def spoon(c1, c2):
    return [("handle", [box((0.13, 0.016, 0.016), (-0.065, 0, 0.008))], c1),
            ("bowl", [box((0.055, 0.04, 0.02), (0.0275, 0, 0.01))], c2)]


def spray_bottle(c1, c2):
    return [("body", [box((0.06, 0.045, 0.15), (0, 0, 0.075))], c1),
            ("trigger", [box((0.035, 0.02, 0.05), (0.0, 0, 0.175))], c2)]


def scissors(c1, c2):
    return [("handle", [box((0.06, 0.05, 0.016), (-0.03, 0, 0.008))], c1),
            ("blade", [box((0.09, 0.018, 0.012), (0.045, 0, 0.006))], c2)]


def toothbrush(c1, c2):
    return [("handle", [box((0.14, 0.016, 0.016), (-0.07, 0, 0.008))], c1),
            ("head", [box((0.035, 0.014, 0.026), (0.0175, 0, 0.013))], c2)]


def paint_brush(c1, c2):
    return [("handle", [cyl(0.011, 0.14, (-0.07, 0, 0.011), PITCH)], c1),
            ("bristles", [box((0.05, 0.035, 0.014), (0.025, 0, 0.011))], c2)]


def ladle(c1, c2):
    return [("handle", [box((0.18, 0.02, 0.018), (-0.09, 0, 0.009))], c1),
            ("bowl", [cyl(0.035, 0.04, (0.035, 0, 0.02))], c2)]


def cup(c1, c2, r=0.033, h=0.09):
    return [("body", [cyl(r, h - 0.01, (0, 0, (h - 0.01) / 2))], c1), ("rim", [cyl(r, 0.01, (0, 0, h - 0.005))], c2)]


def pliers(c1, c2):
    return [("handle", [box((0.1, 0.04, 0.016), (-0.05, 0, 0.008))], c1),
            ("jaws", [box((0.05, 0.02, 0.016), (0.025, 0, 0.008))], c2)]


LIBRARY = [
    ("blue mug", mug, "blue", "yellow", {}),
    ("red mug", mug, "red", "white", {"r": 0.03, "h": 0.09, "reach": 0.05}),
    ("black knife", knife, "black", "silver", {}),
    ("brown hammer", hammer, "brown", "grey", {}),
    ("yellow screwdriver", screwdriver, "yellow", "silver", {}),
    ("green spatula", spatula, "green", "black", {}),
    ("black frying pan", frying_pan, "black", "brown", {}),
    ("green bottle", bottle, "green", "white", {}),
    ("silver wrench", wrench, "grey", "silver", {}),
    ("white spoon", spoon, "white", "white", {}),
    ("purple spray bottle", spray_bottle, "purple", "white", {}),
    ("orange scissors", scissors, "orange", "silver", {}),
    ("pink toothbrush", toothbrush, "pink", "white", {}),
    ("red paint brush", paint_brush, "red", "brown", {}),
    ("grey ladle", ladle, "grey", "grey", {}),
    ("white cup", cup, "white", "blue", {}),
    ("blue pliers", pliers, "blue", "silver", {}),
]


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    for name, fn, a, b, kw in LIBRARY:
        parts = fn(COLOURS[a], COLOURS[b], **kw)
        (OUT / f"{name.replace(' ', '_')}.urdf").write_text(urdf(name, parts))
    print(f"wrote {len(LIBRARY)} objects to {OUT}")


if __name__ == "__main__":
    main()
