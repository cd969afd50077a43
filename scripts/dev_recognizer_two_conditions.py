"""Development: would a second condition help the type recogniser's gate? On calibration views (trained types only,
made by ``anypart train recognizer-calibrate``'s ``generate_views``), record for every detection it checks the
probability of the types the prompt may name and the best other type's, for the target's own name ("present") and an
absent trained type's (the benchmark's ``absent_prompts``). Then compare two refusal rules at equal shares of present
prompts refused: the gate alone (refuse when p(named) < a) and the gate with a second condition (... and another
type at least c sure). Prints and writes JSON.

    python scripts/dev_recognizer_two_conditions.py WEIGHTS_DIR DATASET [DATASET ...] --out FILE
    python scripts/dev_recognizer_two_conditions.py --from-records FILE --out FILE   # the comparison only
"""
from __future__ import annotations

import argparse
import json

import numpy as np

GATES = (0.005, 0.01, 0.02, 0.03, 0.05, 0.08, 0.1, 0.136, 0.2, 0.3, 0.4, 0.5)
SURE = (0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8)


def record(weights: str, datasets: list[str]) -> dict:
    from anypart.bench.vision import absent_prompts, read_dataset
    from anypart.detector.registry import DETECTOR_BACKENDS
    from anypart.robot.objects.families import FAMILIES
    from anypart.robot.objects.split import group_of
    from anypart.robot.trial_specs import object_type
    from anypart.train.recognizer import recognised_probabilities

    det = DETECTOR_BACKENDS.create("lite", local_dir=weights, recognizer="on")
    det.load()
    out: dict[str, list] = {"present": [], "absent": []}
    for root in datasets:
        for split, sid, rgb, _mask, meta in read_dataset(root):
            if group_of(object_type(meta["object"])) != "trained":
                continue
            absent = absent_prompts(meta, f"{split}/{sid}", list(FAMILIES)).get("absent trained type")
            for kind, prompt in (("present", meta["object"]), ("absent", absent)):
                got = None if prompt is None else recognised_probabilities(det, rgb, meta.get("depth_m"), prompt, 0.05)
                if got is not None:  # the best-scored detection it checked
                    p, types = got[0][0], got[1]
                    out[kind].append({"dataset": root, "sample": f"{split}/{sid}", "prompt": prompt,
                                      "p_named": float(p[types].sum()), "p_best_other": float(np.delete(p, types).max())})
    return out


def compare(records: dict) -> dict:
    P = np.array([(r["p_named"], r["p_best_other"]) for r in records["present"]])
    A = np.array([(r["p_named"], r["p_best_other"]) for r in records["absent"]])

    def refused(X, a, c):
        return float(np.mean((X[:, 0] < a) & (X[:, 1] >= c)))

    rules = [{"gate": a, "other_at_least": c, "present_refused": refused(P, a, c), "absent_refused": refused(A, a, c)}
             for a in GATES for c in SURE]
    # for each rule with the second condition: the gate alone refusing no more present prompts, at its best
    paired = []
    for r in rules:
        if r["other_at_least"] == 0.0:
            continue
        alone = max((q for q in rules if q["other_at_least"] == 0.0 and q["present_refused"] <= r["present_refused"]),
                    key=lambda q: q["absent_refused"], default=None)
        r["gate_alone"] = alone
        paired.append(r)
    return {"present_checked": len(P), "absent_checked": len(A), "rules": rules,
            "second_condition_wins": sum(1 for r in paired if r["gate_alone"] is not None
                                         and r["absent_refused"] > r["gate_alone"]["absent_refused"]),
            "compared": len(paired)}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("weights", nargs="?")
    ap.add_argument("datasets", nargs="*")
    ap.add_argument("--from-records")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    if a.from_records:
        with open(a.from_records) as f:
            records = json.load(f)["records"]
    else:
        records = record(a.weights, a.datasets)
    summary = {"command": "python scripts/dev_recognizer_two_conditions.py " +
               (f"--from-records {a.from_records}" if a.from_records else f"{a.weights} {' '.join(a.datasets)}") +
               f" --out {a.out}", **compare(records),
               **({"records_from": a.from_records} if a.from_records else {"records": records})}
    with open(a.out, "w") as f:
        json.dump(summary, f, indent=1)
    for r in summary["rules"]:
        if r["present_refused"] <= 0.03:
            print(f"gate {r['gate']:<5} other >= {r['other_at_least']:<3}: present refused {r['present_refused']:.3f}, "
                  f"absent refused {r['absent_refused']:.3f}")
    for r in summary["rules"]:
        alone = r.get("gate_alone")
        if alone and r["absent_refused"] > alone["absent_refused"]:
            print("wins:", {k: v for k, v in r.items() if k != "gate_alone"}, "against", alone)
    print(f"the second condition refuses more absent prompts than the gate alone at no more present refused in "
          f"{summary['second_condition_wins']} of {summary['compared']} rules")


if __name__ == "__main__":
    main()
