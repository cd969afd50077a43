"""Generate the shipped object library: one URDF per object, one link per part (link name = part name).

    python scripts/make_objects.py            # rewrites robot_client/objects/*.urdf

The shapes and their parameter ranges live in ``anypart.robot.objects.families``; this script writes
each family's default instance (two mugs) with the colours below, mesh files beside them. Random instances:
``anypart sim trials --variants N --variant-seed S``.
"""
from __future__ import annotations

import pathlib

from anypart.robot.objects.families import FAMILIES, Variant, default_variant

OUT = pathlib.Path(__file__).resolve().parent.parent / "robot_client" / "objects"

# (name, type, colours, parameter overrides): every family's default and a second mug
LIBRARY = [(f"{f.colours[0]} {t}", t, f.colours, {}) for t, f in FAMILIES.items()] + [
    ("red mug", "mug", ("red", "white"), {"r": 0.03, "h": 0.09, "reach": 0.05}),
]
LIBRARY = [(n.replace("grey wrench", "silver wrench"), t, c, kw) for n, t, c, kw in LIBRARY]


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    for old in [*OUT.glob("*.urdf"), *OUT.glob("*__*.obj"), *OUT.glob("*__*.png")]:
        old.unlink()
    for name, t, colours, kw in LIBRARY:
        v = default_variant(t)
        v = Variant(name, t, {**v.params, **kw}, colours, v.materials)
        v.write(OUT / f"{name.replace(' ', '_')}.urdf")
    print(f"wrote {len(LIBRARY)} objects to {OUT}")


if __name__ == "__main__":
    main()
