"""Composite objects: random assemblies of the part grammar, for training the part head on shapes no type has.

The part head (``anypart.lite.partnet``) learns "handle" from the trained types, where every handle is one type's
handle at one place; on a type it never saw it has to recognise the shape of a handle on a body it never saw. A
composite is drawn by its own seeded generator from generic assembly rules, one geometry class per part, each
named by a trained part word that names that class: a body (a thin-walled vessel, a solid of revolution or a
box), with 0-2 attachments at generic places (a loop, a straight bar or an arc over the top named "handle", a
tapered tube "spout", a disc on top "lid" with a "knob", a narrow cylinder "neck" under a "cap", an open ring at
the top "rim", a wide disc under it "base"); or a tool: a bar or rod "handle" with an end piece (a block "head",
a thin plate "blade", prongs "tines", a tuft "bristles", a thin rod "shaft", a wide plate "flipper").

No rule names an object type, and a composite is never an object of the world: it is not in ``FAMILIES``, not in
the held-out split and never a trial's object. Its type is ``composite:<part>+<part>...`` (the object words
``anypart.lite.vocabulary.COMPOSITE_NAMES``; its parts readable from its type, so that a part the object lacks is
known without its geometry). Only the trained part words are used (``tests/test_composites.py`` checks it).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from anypart.robot.objects.parts import (MATERIALS, PITCH, annulus, bail_handle, bar, box, comb_teeth, cyl, disc,
                                         loop_handle, plate, rod, side_handles, solid_body, spout, vessel)

COMPOSITE = "composite"  # the token a scene's type list carries for "draw a composite here"
PREFIX = COMPOSITE + ":"

BODY_MATERIALS = ("plastic", "ceramic", "aluminium", "glass", "liquid", "housing")
PART_MATERIALS = ("plastic", "wood", "steel", "aluminium", "rubber")


def is_composite(type_: str) -> bool:
    return type_ == COMPOSITE or type_.startswith(PREFIX)


def composite_parts(type_: str) -> tuple[str, ...]:
    """The parts of a composite from its type ("composite:body+handle" -> ("body", "handle"))."""
    if not type_.startswith(PREFIX):
        raise ValueError(f"not a composite's type: {type_!r}")
    return tuple(type_[len(PREFIX):].split("+"))


def _u(rng, lo, hi) -> float:
    return float(rng.uniform(lo, hi))


def _profile(rng, R: float, h: float) -> list[tuple[float, float]]:
    """An outer profile [(r, z)] of a body of revolution: straight, tapered, bulging or necked."""
    kind = int(rng.integers(4))
    if kind == 0:
        return [(0.97 * R, 0.0), (R, 0.1 * h), (R, h)]
    if kind == 1:
        a, b = (1.0, _u(rng, 0.6, 0.9)) if rng.random() < 0.5 else (_u(rng, 0.6, 0.9), 1.0)
        return [(a * R, 0.0), (b * R, h)]
    if kind == 2:
        return [(0.8 * R, 0.0), (R, _u(rng, 0.3, 0.6) * h), (_u(rng, 0.6, 0.9) * R, h)]
    return [(R, 0.0), (R, _u(rng, 0.5, 0.75) * h), (_u(rng, 0.45, 0.7) * R, h)]


def _body(rng) -> tuple[str, list, float, float, float]:
    """(kind, geoms, radius or half-width at the top, half-width at mid height, height)."""
    kind = ("vessel", "solid", "box")[int(rng.choice(3, p=[0.45, 0.35, 0.2]))]
    if kind == "box":
        w, d, h = _u(rng, 0.04, 0.12), _u(rng, 0.04, 0.1), _u(rng, 0.06, 0.2)
        return kind, [box((w, d, h), (0, 0, h / 2))], w / 2, w / 2, h
    R, h = _u(rng, 0.03, 0.085), _u(rng, 0.06, 0.22)
    prof = _profile(rng, R, h)
    top = prof[-1][0]
    mid = float(np.interp(0.5 * h, [z for _, z in prof], [r for r, _ in prof]))
    if kind == "vessel":
        return kind, vessel(prof, _u(rng, 0.003, 0.005)), top, mid, h
    return kind, solid_body(prof), top, mid, h


def _tool(rng, c1, c2) -> list:
    """A bar or rod handle lying along -x from the origin, and one end piece along +x."""
    lh, w = _u(rng, 0.08, 0.2), _u(rng, 0.014, 0.03)
    handle = rod(lh, w / 2) if rng.random() < 0.5 else bar(lh, w, _u(rng, 0.7, 1.0) * w)
    z = w / 2
    end = ("head", "blade", "tines", "bristles", "shaft", "flipper")[int(rng.integers(6))]
    if end == "head":
        s = _u(rng, 0.025, 0.045)
        geoms = [box((s, _u(rng, 0.05, 0.12), s), (s / 2, 0, s / 2))] if rng.random() < 0.5 else \
            [cyl(s / 2, _u(rng, 0.05, 0.11), (s / 2, 0, s / 2), (math.pi / 2, 0, 0))]
    elif end == "blade":
        geoms = plate(_u(rng, 0.06, 0.14), _u(rng, 0.015, 0.035), _u(rng, 0.003, 0.008))
    elif end == "flipper":
        geoms = plate(_u(rng, 0.06, 0.1), _u(rng, 0.045, 0.08), _u(rng, 0.004, 0.012))
    elif end == "tines":
        geoms = comb_teeth(int(rng.integers(3, 6)), _u(rng, 0.03, 0.05), _u(rng, 0.02, 0.035), 0.003, 0.003)
    elif end == "bristles":
        geoms = [box((_u(rng, 0.03, 0.06), _u(rng, 0.02, 0.05), _u(rng, 0.012, 0.025)), (0.02, 0, 0.01))]
    else:
        ls = _u(rng, 0.06, 0.12)
        geoms = [cyl(_u(rng, 0.003, 0.006), ls, (ls / 2, 0, z), PITCH)]
    return [("handle", handle, c1), (end, geoms, c2)]


def _attachments(rng, kind: str, top: float, mid: float, h: float, c1, c2) -> list:
    """0-2 parts on a body (a knob or cap with its lid or neck), each at its own place: a side (+x, -x), the top or
    the bottom."""
    out: list = []
    used: set[str] = set()
    choices = ["loop", "bar", "arc", "spout", "lid", "neck", "rim", "base", "pair"]
    want = int(rng.choice(3, p=[0.05, 0.5, 0.45]))
    for _ in range(12):
        if len({p for p, _, _ in out} - {"knob", "cap"}) >= want:
            break
        a = choices[int(rng.integers(len(choices)))]
        if a == "loop" and not {"+x", "handle"} & used:
            z0, z1 = sorted(rng.uniform(0.15, 0.95, 2) * h)
            z1 = max(z1, z0 + 0.35 * h)
            out.append(("handle", loop_handle(mid, z0, min(z1, 0.97 * h), _u(rng, 0.025, 0.05),
                                              _u(rng, 0.005, 0.009)), c2))
            used |= {"+x", "handle"}
        elif a == "bar" and not {"+x", "handle"} & used:
            z = _u(rng, 0.3, 0.9) * h
            out.append(("handle", bar(_u(rng, 0.07, 0.16), _u(rng, 0.014, 0.026), _u(rng, 0.012, 0.022),
                                      x0=mid - 0.003, z=z, sign=1.0, tilt=_u(rng, 0.0, 0.5)), c2))
            used |= {"+x", "handle"}
        elif a == "arc" and kind != "box" and not {"top", "handle"} & used:
            out.append(("handle", bail_handle(0.9 * top, h, _u(rng, 0.04, 0.1), _u(rng, 0.004, 0.008),
                                              plane="xz" if rng.random() < 0.5 else "yz"), c2))
            used |= {"top", "handle"}
        elif a == "pair" and kind != "box" and "handle" not in used:
            out.append(("handle", side_handles(mid, _u(rng, 0.6, 0.9) * h, _u(rng, 0.015, 0.03), _u(rng, 0.04, 0.07),
                                               _u(rng, 0.005, 0.008)), c2))
            used |= {"handle"}
        elif a == "spout" and "-x" not in used and kind != "box":
            z = _u(rng, 0.3, 0.9) * h
            r0 = _u(rng, 0.008, 0.015)
            out.append(("spout", spout((-0.9 * mid, 0, z), (-1, 0, _u(rng, 0.3, 1.2)), _u(rng, 0.04, 0.1), r0,
                                       _u(rng, 0.45, 0.8) * r0), c1))
            used |= {"-x"}
        elif a == "lid" and "top" not in used and kind == "vessel":
            t = _u(rng, 0.004, 0.01)
            out.append(("lid", disc(top + 0.003, t, h), c2))
            if rng.random() < 0.6:
                out.append(("knob", disc(_u(rng, 0.008, 0.016), _u(rng, 0.012, 0.025), h + t), c1))
            used |= {"top"}
        elif a == "neck" and "top" not in used and kind != "vessel":
            rn, ln = _u(rng, 0.3, 0.6) * min(top, mid), _u(rng, 0.02, 0.07)
            out.append(("neck", [cyl(rn, ln, (0, 0, h + ln / 2))], c1))
            out.append(("cap", disc(rn + _u(rng, 0.0, 0.004), _u(rng, 0.01, 0.025), h + ln), c2))
            used |= {"top"}
        elif a == "rim" and "top" not in used and kind == "vessel":
            out.append(("rim", annulus(top + 0.002, _u(rng, 0.004, 0.007), h - 0.01, 0.012), c2))
            used |= {"top"}
        elif a == "base" and "base" not in used and kind != "box":
            out.append(("base", disc(mid * _u(rng, 1.05, 1.3), _u(rng, 0.006, 0.015), -0.001), c2))
            used |= {"base"}
    return out


@dataclass
class CompositeVariant:
    """A drawn composite, written and read as a family's ``Variant`` is (``write``, ``parts``, ``mass_kg``)."""
    name: str  # "red object": the colour word and the first object word
    type: str  # "composite:body+handle"
    built: list  # [(part, geoms, rgb)], the base link first
    colours: tuple[str, str]
    materials: dict  # part -> (density kg/m^3, lateral friction)
    texture: str | None = None
    path: str = ""
    params: dict = field(default_factory=dict)
    extra: dict = field(default_factory=dict)

    def parts(self):
        return self.built

    def write(self, path) -> str:
        from anypart.robot.objects.families import write_urdf

        self.path = write_urdf(path, self.name, self.parts(), self.materials, self.texture)
        return self.path

    def mass_kg(self) -> float:
        from anypart.robot.objects.families import _volume_centroid

        return sum(sum(_volume_centroid(g)[0] for g in geoms) * self.materials[p][0] for p, geoms, _ in self.built)


def sample_composite(rng: np.random.Generator) -> CompositeVariant:
    """One composite drawn by ``rng``: a body with attachments (80 %) or a tool (20 %)."""
    from anypart.robot.objects.families import PALETTE, TEXTURE_SHARE, TEXTURES

    names = list(PALETTE)
    n1, n2 = (names[i] for i in rng.choice(len(names), size=2, replace=False))
    c1, c2 = PALETTE[n1], PALETTE[n2]
    if rng.random() < 0.2:
        built = _tool(rng, c1, c2)
    else:
        kind, geoms, top, mid, h = _body(rng)
        built = [("body", geoms, c1)] + _attachments(rng, kind, top, mid, h, c1, c2)
    mats = {}
    for i, (part, _, _) in enumerate(built):
        m = MATERIALS[str(rng.choice(BODY_MATERIALS if i == 0 else PART_MATERIALS))]
        mats[part] = (_u(rng, *m.density_kg_m3), _u(rng, *m.friction))
    texture = str(rng.choice(TEXTURES)) if rng.random() < TEXTURE_SHARE else None
    from anypart.lite.vocabulary import COMPOSITE_NAMES

    return CompositeVariant(f"{n1} {COMPOSITE_NAMES[0]}", PREFIX + "+".join(p for p, _, _ in built), built,
                            (n1, n2), mats, texture)
