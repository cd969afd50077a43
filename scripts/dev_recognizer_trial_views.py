"""Development: what the type recogniser says of a trial's target from the robot's own first view (the trials' fixed
``DEFAULT_VIEWS[0]``, the D435-like sensor), trained types only, development variants (seed 0): the probability of
the target's own name on the lite detector's best detection, and of an absent trained type's name. Prints quantiles
and the share each gate keeps / accepts, as JSON.

    python scripts/dev_recognizer_trial_views.py WEIGHTS_DIR --seed 0 --out FILE
"""
from __future__ import annotations

import argparse
import json
import os
import tempfile

import numpy as np


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("weights")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--orientations", type=int, default=1)
    ap.add_argument("--out")
    a = ap.parse_args()

    from anypart.bench.vision import absent_prompts
    from anypart.robot.depth_sensor import DepthNoise
    from anypart.robot.errors import RobotError
    from anypart.robot.objects import load_library
    from anypart.robot.objects.families import FAMILIES, generate_variants
    from anypart.robot.panda import PandaKinematics
    from anypart.robot.sim import SimWorld
    from anypart.robot.trial_specs import place_objects, single_object_trials
    from anypart.robot.trials import DEFAULT_VIEWS, view_q
    from anypart.train.lite import training_types

    from anypart.detector.registry import DETECTOR_BACKENDS
    from anypart.train.recognizer import recognised_probability

    det = DETECTOR_BACKENDS.create("lite", local_dir=a.weights, recognizer="on")
    det.load()
    kin = PandaKinematics()
    out = {"present": [], "absent": []}
    with tempfile.TemporaryDirectory() as tmp:
        generate_variants(1, a.seed, tmp, types=training_types())
        lib = load_library(tmp)
        specs = single_object_trials(lib, a.seed, orientations=a.orientations)
        seen_objects = set()
        for spec in specs:
            if spec.target in seen_objects:  # one trial per object (its first part)
                continue
            seen_objects.add(spec.target)
            w = SimWorld(seed=spec.seed)
            try:
                try:
                    place_objects(w, spec, {o.name: o for o in lib})
                    w.reset_arm(view_q(kin, w.camera.T_hand_cam, *DEFAULT_VIEWS[0]))
                except RobotError:
                    continue
                f = w.capture()
                depth = DepthNoise().apply(f["depth"], f["K"].fx, f["K"].fy, np.random.default_rng(spec.seed))
            finally:
                w.close()
            meta = {"object": spec.target, "scene_objects": [spec.target], "part": spec.part}
            absent = absent_prompts(meta, spec.trial_id, list(FAMILIES)).get("absent trained type")
            for kind, prompt in (("present", spec.target), ("absent", absent)):
                out[kind].append(recognised_probability(det, f["rgb"], depth, prompt))
    summary = {"weights": a.weights, "seed": a.seed, "n": len(out["present"])}
    for kind, v in out.items():
        p = np.array([x for x in v if x is not None])
        summary[kind] = {"checked": int(len(p)), "quantiles_2_5_10_25_50": np.quantile(p, [0.02, 0.05, 0.1, 0.25, 0.5]).round(4).tolist() if len(p) else None,
                         "share_at_or_above": {str(g): float(np.mean(p >= g)) for g in (0.005, 0.01, 0.02, 0.05, 0.1, 0.2)} if len(p) else None}
    print(json.dumps(summary, indent=1))
    if a.out:
        with open(a.out, "w") as f:
            json.dump({**summary, "raw": out}, f)


if __name__ == "__main__":
    main()
