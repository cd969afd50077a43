"""How well the grasp-quality model's object estimate (anypart.grasp.quality.estimate_object) finds a centre of mass
and a mass from one observed view, against the simulator's truth (judging the estimator only; nothing decides on it).

    python scripts/mass_estimate.py --seed 0 --group trained --fit --json   # development: the mass law was fitted here

For each object of the group (one generated instance per type, the trials' placement and resting pose of its first
part, the view with most of that part), the estimate from the part's points and the prepared scene against the
links' masses and centres of mass. Prints one JSON summary (per-object rows with --rows; with --fit also the mass law
``GripModel.mass_1l_kg`` x (V / 1 litre) ^ ``mass_exponent`` fitted to these objects by least squares on log mass).
"""
from __future__ import annotations

import argparse
import json
import tempfile
import zlib

import numpy as np


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=0, help="trial and variant seed (0 and 1 are the development seeds)")
    ap.add_argument("--group", default="trained", choices=("trained", "held-out"))
    ap.add_argument("--rows", action="store_true", help="include one row per object")
    ap.add_argument("--fit", action="store_true", help="fit the mass law to these objects (development seeds only)")
    ap.add_argument("--orientations", type=int, default=1, help="the trials' orientations (1: the first)")
    ap.add_argument("--all-parts", action="store_true", help="every trial (each part's view), not one per object")
    ap.add_argument("--option", action="append", default=[], metavar="FIELD=VALUE",
                    help="a GripModel field for the estimate (e.g. column_cell_m=0.004); repeatable")
    ap.add_argument("--json", action="store_true", help="(the output is always JSON)")
    args = ap.parse_args()

    import pybullet as pb

    from anypart.geometry import backproject
    from anypart.grasp.quality import GripModel, estimate_object
    from anypart.grasp.scene import prepare_scene
    from anypart.robot.objects import load_library
    from anypart.robot.objects.families import generate_variants
    from anypart.robot.sim import CameraSpec, SimWorld
    from anypart.robot.trials import TrialConfig, TrialRunner
    from anypart.robot.trial_specs import place_objects, single_object_trials

    import dataclasses

    fields = {f.name: f for f in dataclasses.fields(GripModel)}
    overrides = {}
    for o in args.option:
        k, _, v = o.partition("=")
        if k not in fields:
            ap.error(f"--option {o!r}: GripModel has no field {k!r}")
        overrides[k] = float(v)
    model = GripModel(**overrides)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        generate_variants(1, args.seed, tmp)
        lib = [o for o in load_library(tmp) if o.group == args.group]
        runner = TrialRunner(None, lib, "gt", "", None, save_images=False, config=TrialConfig(view_motion="reset"))
        done = set()
        for spec in single_object_trials(lib, args.seed, orientations=args.orientations):
            if spec.target in done and not args.all_parts:
                continue
            done.add(spec.target)
            world = SimWorld(seed=spec.seed, camera=CameraSpec())
            try:
                placed, _ = place_objects(world, spec, runner.library)
                t = placed[spec.target]
                frames = runner.capture_views(world, np.random.default_rng([spec.seed, zlib.crc32(spec.trial_id.encode())]))
                masks = [world.part_mask(f, t, spec.part) & (f["depth"] > 0) for f in frames]
                v = int(np.argmax([m.sum() for m in masks]))
                f, m = frames[v], masks[v]
                mass, com = 0.0, np.zeros(3)
                for link in range(-1, pb.getNumJoints(t.body, physicsClientId=world.cid)):
                    kg = pb.getDynamicsInfo(t.body, link, physicsClientId=world.cid)[0]
                    pos = pb.getBasePositionAndOrientation(t.body, physicsClientId=world.cid)[0] if link == -1 else \
                        pb.getLinkState(t.body, link, physicsClientId=world.cid)[0]
                    mass, com = mass + kg, com + kg * np.asarray(pos)
                com /= mass
                scene = prepare_scene(f["depth"], f["K"])
                est = estimate_object(scene, backproject(f["depth"], f["K"], m)[0], model)
                T = f["T_base_cam"]
                c = T[:3, :3] @ est.com_m + T[:3, 3]
                rows.append({"object": spec.target, "trial": spec.trial_id, "mass_kg": round(mass, 4), "estimated_kg": round(est.mass_kg, 4),
                             "volume_m3": round(est.volume_m3, 7),
                             "com_error_across_mm": round(float(np.linalg.norm((c - com)[:2])) * 1000, 1),
                             "com_error_up_mm": round(float(c[2] - com[2]) * 1000, 1)})
            finally:
                world.close()
    ratio = np.array([r["mass_kg"] / max(r["estimated_kg"], 1e-6) for r in rows])
    across = np.array([r["com_error_across_mm"] for r in rows])
    from anypart.cli.sim import _code_version

    code = _code_version()

    def spread(r):
        return {"median": round(float(np.median(r)), 3), "p10": round(float(np.percentile(r, 10)), 3),
                "p90": round(float(np.percentile(r, 90)), 3), "log_sd": round(float(np.log(r).std()), 3)}

    out = {"seed": args.seed, "group": args.group, "objects": len(rows), "code": code, "options": overrides,
           "orientations": args.orientations, "all_parts": args.all_parts,
           "mass_1l_kg": model.mass_1l_kg, "mass_exponent": model.mass_exponent,
           "true_over_estimated_mass": spread(ratio),
           "com_error_across_mm": {"median": round(float(np.median(across)), 1),
                                   "p75": round(float(np.percentile(across, 75)), 1),
                                   "p90": round(float(np.percentile(across, 90)), 1),
                                   "mean": round(float(np.mean(across)), 1)}}
    if args.fit:
        m = np.array([r["mass_kg"] for r in rows])
        v = np.array([max(r["volume_m3"], 1e-9) for r in rows]) / 1e-3
        b, a = np.polyfit(np.log(v), np.log(m), 1)
        one_density = np.median(m / (v * 1e-3))  # the one bulk density it replaced, for comparison
        out["fit"] = {"mass_1l_kg": round(float(np.exp(a)), 3), "mass_exponent": round(float(b), 3),
                      "true_over_fitted": spread(m / (np.exp(a) * v ** b)),
                      "one_density_kg_m3": round(float(one_density), 1),
                      "true_over_one_density": spread(m / (one_density * v * 1e-3))}
    if args.rows:
        out["rows"] = rows
    print(json.dumps(out))


if __name__ == "__main__":
    main()
