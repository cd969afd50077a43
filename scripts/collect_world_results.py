"""Copy `anypart sim trials --json` summaries of out/report11 into docs/results/world, each with its run's options.

    python scripts/collect_world_results.py out/report11/run_paper.log:docs/results/world/seed11_antipodal_gt_paper.json ...

The summary is the log's last line; the run's options (every option that changes a trial, the code it ran)
come from the first line of the trial JSONL the log names.
"""
from __future__ import annotations

import json
import re
import sys


def collect(log: str, out: str) -> dict:
    text = open(log).read()
    summary = json.loads(text.strip().splitlines()[-1])
    m = re.search(r"records: (\S+\.jsonl)", text.replace("\n", ""))
    if m:
        with open(m.group(1)) as f:
            summary["run"] = json.loads(f.readline())["run"]
        summary["code"] = summary["run"]["code"]
    with open(out, "w") as f:
        f.write(json.dumps(summary) + "\n")
    return summary


if __name__ == "__main__":
    for pair in sys.argv[1:]:
        log, out = pair.split(":")
        s = collect(log, out)
        print(out, s["trials"], round(s["success_rate"], 3))
