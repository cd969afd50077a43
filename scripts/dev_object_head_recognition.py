"""Development probe (issue 23): can the object head (docs/results/perception/objnet_candidate, not shipped) serve
as an open-set recogniser, i.e. tell which of its training types an object in view is, so that a prompt naming a
type it never read could be refused where the object in view is confidently one it knows?

For every unaugmented single-object image of a trained type in a ``bench vision --generate`` folder, the head
scores each of its card's training-type names on the proposal that covers the object best; the dense lite
network's map is the true type's (shared, one pass) or each name's own (``--per-name``, one pass a name). Printed:
the true name's rank, and how often some name reaches the head's gate (0.5).

    python scripts/dev_object_head_recognition.py DATASET [--per-name] [--json OUT]
"""
from __future__ import annotations

import argparse
import json
import os

import numpy as np


def main() -> None:
    import cv2

    from anypart.geometry import box_iou
    from anypart.lite import model as lite
    from anypart.lite.net import DETECTOR, prepare_input
    from anypart.lite.partnet import ObjectModel
    from anypart.lite.proposals import MAX_PROPOSALS, prompt_features, propose
    from anypart.robot.objects.split import group_of
    from anypart.robot.trial_specs import object_type

    ap = argparse.ArgumentParser()
    ap.add_argument("dataset")
    ap.add_argument("--per-name", action="store_true")
    ap.add_argument("--json")
    a = ap.parse_args()
    head = ObjectModel("docs/results/perception/objnet_candidate")
    dense = lite.shared_model()
    names = list(head.card["training_types"])
    rows = []
    root = os.path.join(a.dataset, "single")
    for sid in sorted(os.listdir(root)):
        if not sid.endswith("_f+0"):
            continue
        p = os.path.join(root, sid)
        with open(os.path.join(p, "meta.json")) as f:
            meta = json.load(f)
        t = object_type(meta["object"])
        if group_of(t) != "trained":  # development: trained types only
            continue
        rgb = cv2.cvtColor(cv2.imread(os.path.join(p, "rgb.png")), cv2.COLOR_BGR2RGB)
        depth = cv2.imread(os.path.join(p, "depth_mm.png"), cv2.IMREAD_UNCHANGED).astype(np.float32) / 1000.0
        props = propose(rgb, depth)
        if props.n == 0:
            continue
        x = prepare_input(rgb, depth, dense.config.det_size, dense.config.depth_clip_m)
        j = int(np.argmax([box_iou(tuple(b), meta["object_box"]) for b in props.boxes]))
        maps = (dense.predict(DETECTOR, np.repeat(x[None], len(names), 0), names) if a.per_name
                else [dense.predict(DETECTOR, x[None], [t])[0]] * len(names))
        sc = np.array([head.score(prompt_features(props, n, m), n, limit=MAX_PROPOSALS)[j]
                       for n, m in zip(names, maps)])
        order = np.argsort(-sc)
        rank = int(np.where(np.array(names)[order] == t)[0][0])
        rows.append({"sample": sid, "type": t, "rank": rank, "p_true": round(float(sc[names.index(t)]), 3),
                     "top": names[order[0]], "p_top": round(float(sc[order[0]]), 3),
                     "names_at_gate": int((sc >= head.min_score).sum())})
    r = np.array([x["rank"] for x in rows])
    out = {"dataset": a.dataset, "per_name": a.per_name, "n": len(rows), "names": len(names),
           "top1": float(np.mean(r == 0)), "top3": float(np.mean(r < 3)),
           "some_name_at_gate": float(np.mean([x["p_top"] >= head.min_score for x in rows])),
           "median_names_at_gate": float(np.median([x["names_at_gate"] for x in rows])), "rows": rows}
    print(json.dumps({k: v for k, v in out.items() if k != "rows"}))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
