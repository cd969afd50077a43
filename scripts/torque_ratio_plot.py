"""The picture behind MAX_TORQUE_RATIO: executed grasps' torque ratios by what the judge saw (development data).

    python scripts/torque_ratio_plot.py [RECORDS.jsonl] [OUT.png]

Defaults: docs/results/dev/seed0_trained_single_antipodal_gate_off_mass_law.jsonl (trained types, seed 0, the gate off,
the mass law of 9700f5f; the gate was first set on seed0_trained_single_antipodal_46c2b4f.jsonl, one density) and
docs/torque_ratio_dev.png.
"""
from __future__ import annotations

import json
import os
import sys


def main() -> None:
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    src = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "docs", "results", "dev",
                                                              "seed0_trained_single_antipodal_gate_off_mass_law.jsonl")
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(here, "docs", "torque_ratio_dev.png")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from anypart.robot.executor import MAX_TORQUE_RATIO

    recs = [json.loads(line) for line in open(src) if line.strip()]
    recs = [r for r in recs if "trial_id" in r and r.get("torque_ratio") is not None]
    held = [r["torque_ratio"] for r in recs if r["outcome"] == "success"]
    slipped = [r["torque_ratio"] for r in recs if r["outcome"] == "grippers slipped"]
    bins = np.logspace(-2, 1, 25)  # (ratios under 0.01 are counted in the first bin)
    fig, ax = plt.subplots(figsize=(7, 3.2), dpi=110)
    ax.hist([np.clip(held, 0.011, 9.9), np.clip(slipped, 0.011, 9.9)], bins=bins, stacked=True,
            label=[f"held ({len(held)})", f"slipped ({len(slipped)})"], color=["#4c9f70", "#d1495b"])
    ax.axvline(MAX_TORQUE_RATIO, color="k", ls="--", lw=1)
    ax.text(MAX_TORQUE_RATIO * 1.05, ax.get_ylim()[1] * 0.9, f"declined above {MAX_TORQUE_RATIO:g}", fontsize=8)
    ax.set_xscale("log")
    ax.set_xlabel("torque ratio of the executed grasp (weight's torque about the closing axis / capacity)", fontsize=9)
    ax.set_ylabel("trials")
    ax.set_title("development trials (trained types, seed 0, gate off): where the weight turns the object", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out)
    print(out)


if __name__ == "__main__":
    main()
