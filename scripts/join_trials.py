"""Join the trial records of one run split over processes (`anypart sim trials --only ...`) into one summary.

    python scripts/join_trials.py OUT.json A.jsonl[:A.log] B.jsonl[:B.log] [--note TEXT] [--command TEXT]

Each JSONL's first line is its run header ({"run": {...}}); the runs must agree on every option (the header holds
no ``--only``) but the code they ran (a run's code is its HEAD when its header was written). The summary is
`anypart.robot.trial_records.summarise` on all records (every figure from the records, none copied), with the
first header's run options and code. A part's log (the stdout of its ``--json`` run; its last line is its summary)
gives the weights' sha256 and the part's command; the parts' weights must agree.
"""
from __future__ import annotations

import json
import sys

from anypart.robot.trial_records import RUN_KEY, summarise

IGNORED = {"code"}  # what may differ between the parts of one split run (a part may start after a commit)


def load(path: str) -> tuple[dict, list[dict]]:
    with open(path) as f:
        lines = [json.loads(line) for line in f if line.strip()]
    if not lines or RUN_KEY not in lines[0]:
        raise SystemExit(f"{path}: no run header on its first line")
    return lines[0][RUN_KEY], lines[1:]


def last_json(path: str) -> dict:
    with open(path) as f:
        return json.loads(f.read().strip().splitlines()[-1])


def join(parts: list[str]) -> dict:
    runs, records, summaries, paths = [], [], [], []
    for part in parts:
        p, _, log = part.partition(":")
        run, recs = load(p)
        runs.append(run)
        records.extend(recs)
        paths.append(p)
        summaries.append(last_json(log) if log else {})
    first = runs[0]
    for p, run in zip(paths[1:], runs[1:]):
        diff = sorted(k for k in set(first) | set(run) if k not in IGNORED and first.get(k) != run.get(k))
        if diff:
            raise SystemExit(f"{p}: its run differs from {paths[0]}'s in {diff}")
    ids = [r["trial_id"] for r in records]
    if len(ids) != len(set(ids)):
        raise SystemExit("a trial is in more than one file")
    out = summarise(records)
    out["run"] = dict(first)
    out["code"] = first.get("code")
    out["codes"] = [run.get("code") for run in runs]
    out["records"] = paths
    weights = {json.dumps(s.get("weights_sha256"), sort_keys=True) for s in summaries if s}
    if len(weights) > 1:
        raise SystemExit(f"the parts ran different weights: {sorted(weights)}")
    for s in summaries:
        for k in ("weights_sha256", "lite_weights_sha256", "backends"):
            if k in s:
                out[k] = s[k]
    if any(s.get("command") for s in summaries):
        out["commands"] = [s.get("command") for s in summaries]
    return out


def main(argv: list[str]) -> None:
    note = command = None
    if "--note" in argv:
        i = argv.index("--note")
        note = argv[i + 1]
        del argv[i:i + 2]
    if "--command" in argv:
        i = argv.index("--command")
        command = argv[i + 1]
        del argv[i:i + 2]
    if len(argv) < 2:
        raise SystemExit(__doc__)
    out = join(argv[1:])
    if command:
        out["command"] = command
    if note:
        out["note"] = note
    with open(argv[0], "w") as f:
        json.dump(out, f, indent=1)
    g = out["by_group"]
    print(f"{argv[0]}: {out['trials']} trials, {100 * out['success_rate']:.1f} % "
          + ", ".join(f"{k} {100 * v['success_rate']:.1f} % of {v['trials']}" for k, v in g.items() if v.get("trials")))


if __name__ == "__main__":
    main(sys.argv[1:])
