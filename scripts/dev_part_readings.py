"""Development check of lite-regions' prompt readings on ground-truth boxes (+5 %), TRAINED TYPES ONLY (held-out types
are skipped: tuning never looks at them). Usage: python scripts/dev_part_readings.py DATASET object-part part both
(DATASET: `anypart bench vision --generate DIR --variants 1 --variant-seed 5 --n-single 40 --n-multi 12`)."""
import sys, time, numpy as np
from anypart.bench.vision import read_dataset, absent_prompts
from anypart.robot.objects.split import group_of
from anypart.robot.trial_specs import object_type
from anypart.robot.objects.families import FAMILIES
from anypart.lite.partnet import PartModel, shared_head
from anypart.lite.text import without_colours

root, modes = sys.argv[1], sys.argv[2:]
m = shared_head(PartModel)
def prompts(obj, part, mode):
    o = without_colours(obj)
    return {"object-part": [f"{o} {part}"], "part": [part], "both": [f"{o} {part}", part]}[mode]
stats = {k: {"iou": [], "found": [], "absent": [], "notpart": []} for k in modes}
for split, sid, rgb, gt, meta in read_dataset(root):
    t = object_type(meta["object"])
    if group_of(t) != "trained":
        continue
    x0, y0, x1, y1 = meta["object_box"]; w, h = x1 - x0, y1 - y0
    x0, y0 = max(0, int(x0 - .025 * w)), max(0, int(y0 - .025 * h)); x1, y1 = min(rgb.shape[1], int(x1 + .025 * w) + 1), min(rgb.shape[0], int(y1 + .025 * h) + 1)
    crop, dep, g = rgb[y0:y1, x0:x1], meta["depth_m"][y0:y1, x0:x1], gt[y0:y1, x0:x1]
    ab = absent_prompts(meta, f"{split}/{sid}", list(FAMILIES))
    for mode in modes:
        mk, s, ok = m.segment(crop, dep, prompts(meta["object"], meta["part"], mode))
        inter, uni = (mk & g).sum(), (mk | g).sum()
        full_u = uni + (gt.sum() - g.sum())
        stats[mode]["iou"].append(inter / max(full_u, 1)); stats[mode]["found"].append(ok)
        mk2, _, ok2 = m.segment(crop, dep, prompts(meta["object"], ab["absent part"], mode)); stats[mode]["absent"].append(ok2)
        mk3, _, ok3 = m.segment(crop, dep, prompts(meta["object"], ab["not a part"], mode)); stats[mode]["notpart"].append(ok3)
for mode, s in stats.items():
    print(f"{mode:12s} n={len(s['iou'])} miou={np.mean(s['iou']):.3f} found={np.mean(s['found']):.3f} "
          f"absent_part_acc={np.mean(s['absent']):.3f} notpart_acc={np.mean(s['notpart']):.3f}")
