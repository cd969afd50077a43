"""The object world at a glance: every type's shipped instance, rendered as the wrist camera would see it.

    python scripts/object_gallery.py            # writes docs/objects.png

Each tile: the object in its first resting orientation (its file's own where it rests so) on the table, its name, its parts, and
"held out" for the types of ``anypart.robot.objects.split``.
"""
from __future__ import annotations

import pathlib

import numpy as np

OUT = pathlib.Path(__file__).resolve().parent.parent / "docs" / "objects.png"


def main() -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from anypart.geometry import Intrinsics, look_at
    from anypart.robot.objects import load_library
    from anypart.robot.objects.rest import rest_poses
    from anypart.robot.objects.split import HELD_OUT_TYPES
    from anypart.robot.sim import SimWorld

    lib = [o for o in load_library() if o.name != "red mug"]
    cols = 8
    rows = int(np.ceil(len(lib) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(2.4 * cols, 2.6 * rows))
    K = Intrinsics(300.0, 300.0, 159.5, 119.5)
    for ax, spec in zip(axes.flat, lib):
        w = SimWorld(robot=False)
        try:
            obj = w.add_object(spec, (0.5, 0.0), 0.4, rest_poses(spec)[0].quat_xyzw)
            w.settle_objects(480)
            lo, hi = np.array(w.p.getAABB(obj.body, -1, physicsClientId=w.cid))
            for j in range(w.p.getNumJoints(obj.body, physicsClientId=w.cid)):
                a, b = np.array(w.p.getAABB(obj.body, j, physicsClientId=w.cid))
                lo, hi = np.minimum(lo, a), np.maximum(hi, b)
            c = (lo + hi) / 2
            r = float(np.linalg.norm(hi - lo)) / 2
            eye = c + np.array([-1.4, -0.9, 1.1]) * r * 1.35
            f = w.render(look_at(tuple(eye), tuple(c)), K, 320, 240)
        finally:
            w.close()
        ax.imshow(f["rgb"])
        tag = "  (held out)" if spec.type in HELD_OUT_TYPES else ""
        ax.set_title(f"{spec.name}{tag}\n{', '.join(spec.parts)}", fontsize=8,
                     color="firebrick" if tag else "black")
        ax.axis("off")
    for ax in list(axes.flat)[len(lib):]:
        ax.axis("off")
    fig.tight_layout()
    OUT.parent.mkdir(exist_ok=True)
    fig.savefig(OUT, dpi=80)
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
