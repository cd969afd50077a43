"""Markdown rows from `anypart sim trials --json` summaries: python scripts/trial_table.py [SUMMARY.json ...]

Without arguments: docs/simulation.md's table, the summaries of docs/results/world/ in the order of its table_order.txt
(``--previous``: the previous world's table, docs/results/previous_world/, its 16 families only).
"""
from __future__ import annotations

import json
import os
import sys

HEAD = ("| code | backend | perception | protocol | objects | trials | success | trained types | held-out types "
        "| single | clutter | no grasp | slipped | wrong part/object | misaligned/depth | kinematics | cannot hold | round trip (median) |")


def row(s: dict) -> str:
    o = s["outcomes"]
    sc = s["by_scene"]
    g = s.get("by_group", {})
    pct = lambda v: f"{100 * v:.1f} %"  # noqa: E731
    grp = lambda k: f"{pct(g[k]['success_rate'])} ({g[k]['trials']})" if g.get(k, {}).get("trials") else ""  # noqa: E731
    said = " (instructions)" if s.get("run", {}).get("instructions") else ""
    said += " + re-grasp" if s.get("run", {}).get("regrasp") else ""
    sha = s.get("lite_weights_sha256", "")
    seg = s.get("backends", {}).get("segmenter", "")
    if s.get("perception") == "models" and seg and seg != "lite":  # a segmenter other than the dense lite: named
        said += f" `{sha[:8]}` + {seg} `{s.get('weights_sha256', {}).get('segmenter', '')[:8]}`"
    else:
        said += f" `{sha[:8]}`" if sha and s.get("perception") == "models" else ""
    return (f"| {s.get('code', '')} | {s['grasp_backend']} | {s['perception']}{said} | {s['protocol']} | "
            f"{s['objects']} | {s['trials']} | **{pct(s['success_rate'])}**"
            f"{(' (first try ' + pct(s['success_rate_first_try']) + ')') if 'success_rate_first_try' in s else ''} | {grp('trained')} | {grp('held-out')} | "
            f"{pct(sc['single']['success_rate']) if 'single' in sc else ''} | "
            f"{pct(sc['multi']['success_rate']) if 'multi' in sc else ''} | {o['could not produce a grasp']} | "
            f"{o['grippers slipped']} | {o['grasped wrong part'] + o['grasped wrong object']} | "
            f"{o['grasp misaligned'] + o['grasp depth issue']} | {o['kinematics issue']} | {o.get('cannot hold', '')} | "
            f"{s['roundtrip_ms']['median'] / 1000:.2f} s |")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--previous"]
    here = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "docs", "results",
                        "previous_world" if "--previous" in sys.argv else "world")
    print(HEAD)
    print("|" + "---|" * (HEAD.count("|") - 1))
    paths = args or [os.path.join(here, n.strip()) for n in open(os.path.join(here, "table_order.txt")) if n.strip()]
    for path in paths:
        with open(path) as f:
            text = f.read().strip()
        try:  # a summary file (one JSON object, indented or not) ...
            summary = json.loads(text)
        except json.JSONDecodeError:  # ... or a captured `--json` output: its last line
            summary = json.loads(text.splitlines()[-1])
        print(row(summary))
