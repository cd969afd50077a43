"""Development check of the lite detector's colour check, TRAINED TYPES ONLY (held-out types are skipped: tuning
never looks at them). Usage: python scripts/dev_colour_check.py DATASET [SHARE ...] (default 0 and 0.2;
DATASET: `anypart bench vision --generate DIR --variants 1 --variant-seed 5 --n-single 40 --n-multi 12`).

For every second image of the dataset whose object is of a trained type: the present prompt's top detection
(found; the right box: IoU >= 0.5 with the object's)
and whether the image's wrong-colour prompt (``anypart.bench.vision.absent_prompts``) is answered with a box."""
import sys

import numpy as np

from anypart.bench.vision import absent_prompts, box_iou, read_dataset
from anypart.detector.registry import DETECTOR_BACKENDS
from anypart.robot.objects.families import FAMILIES
from anypart.robot.objects.split import group_of
from anypart.robot.trial_specs import object_type

root = sys.argv[1]
shares = [float(v) for v in sys.argv[2:]] or [0.0, 0.2]
det = DETECTOR_BACKENDS.create("lite", threads=1)
det.load()
stats = {s: {"found": [], "right": [], "wrong": []} for s in shares}
for k, (split, sid, rgb, gt, meta) in enumerate(read_dataset(root)):
    if group_of(object_type(meta["object"])) != "trained" or k % 2:
        continue
    wrong = absent_prompts(meta, f"{split}/{sid}", list(FAMILIES))["wrong colour"]
    for s in shares:
        det.options["colour_min_share"] = s
        got = [d for d in det.detect(rgb, [meta["object"]], meta.get("depth_m")) if d.score >= 0.05]
        top = max(got, key=lambda d: d.score) if got else None
        stats[s]["found"].append(top is not None)
        stats[s]["right"].append(top is not None and box_iou(top.box, meta["object_box"]) >= 0.5)
        stats[s]["wrong"].append(any(d.score >= 0.05 for d in det.detect(rgb, [wrong], meta.get("depth_m"))))
for s, v in stats.items():
    print(f"colour_min_share {s}: {len(v['found'])} images, present found {np.mean(v['found']):.3f}, right box "
          f"{np.mean(v['right']):.3f}, wrong colour accepted {np.mean(v['wrong']):.3f}")
