"""The performance tables of docs/benchmarks.md, printed from the benchmarks' saved JSON: python scripts/bench_tables.py

Each file in docs/results/bench/ is exactly what its command printed (the commands are listed in COMMANDS and
above each table); re-run a command, save its output there, and run this script to regenerate the tables.
"""
from __future__ import annotations

import json
import os
import sys

HERE = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "docs", "results", "bench")
COMMANDS = {
    "grasp.json": "anypart bench grasp --json",
    "latency.json": "anypart bench latency --runs 5 --json",
    "latency_busy.json": "anypart bench latency --runs 2 --busy-core --json",
    "throughput.json": "anypart bench throughput --json",
    "throughput_perception.json": "anypart bench throughput --perception --json",
    "latency_lite.json": "anypart bench latency --perception lite --json",
}


def load(name: str) -> dict | None:
    path = os.path.join(HERE, name)
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.loads(f.read().strip().splitlines()[-1])


def rss(d: dict) -> str:
    return " / ".join(f"{k} {v:.0f}" for k, v in d.items() if v is not None)


def grasp_tables(d: dict) -> list[str]:
    out = ["| backend | median ms | p95 ms | grasps / call |", "|---|---|---|---|"]
    for name, v in d["backends"].items():
        if "median_ms" in v:
            out.append(f"| {name} | {v['median_ms']:.0f} | {v['p95_ms']:.0f} | {v['grasps_per_call']:.1f} |")
    ref = d.get("reference") or {}
    if "median_ms" in ref:
        out.append(f"| reference: {ref['what']}, same points, same run | {ref['median_ms']:.0f} | {ref['p95_ms']:.0f} | 2048 |")
        out.append("")
        out.append(f"Reference / served network: **{d['ratio_reference_over_ours']:.1f}x**; "
                   f"threads {d['threads']}; peak RSS of the process {d['peak_rss_mb']:.0f} MB.")
    ol = d.get("open_loop")
    if ol:
        out += ["", "| backend | cases | success@1 | executed | success of executed | unreachable | no grasp | stage ms (median) |",
                "|---|---|---|---|---|---|---|---|"]
        for name, v in ol["backends"].items():
            out.append(f"| {name} | {v['cases']} | **{100 * v['success_at_1']:.1f} %** | {v['executed']} | "
                       f"{100 * v['success_executed']:.1f} % | {v['unreachable']} | {v['no_grasp_cases']} | "
                       f"{v['stage_ms_median']:.0f} |")
    return out


def latency_tables(d: dict, busy: dict | None) -> list[str]:
    out = ["| configuration | median ms | p95 ms |", "|---|---|---|"]
    for k, v in d["configs"].items():
        out.append(f"| {k} | {v['median_ms']:.1f} | {v['p95_ms']:.1f} |")
    st = d["stages_ms"]
    paired = d.get("overhead_paired_runs_ms")
    out += ["", f"Cluster overhead on the same provided-mask request ({d['overhead_pairs']} interleaved in-process / "
                f"cluster pairs per run) in {d['runs']} consecutive runs: "
            + (("median of the pairs' differences (`overhead_paired_ms`) " + ", ".join(f"{x:.1f}" for x in paired)
                + f" ms (max {d['overhead_paired_max_ms']:.1f}); difference of the two medians (`overhead_ms`) ")
               if paired else "")
            + ", ".join(f"{x:.1f}" for x in d["overhead_runs_ms"]) +
            f" ms (max {d['overhead_max_ms']:.1f}); a bare loopback round trip of the same "
            f"{d['payload_bytes'] / 1e6:.2f} MB payload {d['bare_roundtrip_ms']:.1f} ms. Overlap ratio "
            f"{d['overlap_ratio']:.2f} (stages: prepare_scene {st['prepare_scene']:.0f} ms beside detect "
            f"{st['detect']:.0f} + segment {st['segment']:.0f} ms, then predict_grasps {st['predict_grasps']:.0f} ms). "
            f"Peak RSS MB: {rss(d['peak_rss_mb'])}."]
    if busy:
        bp = busy.get("overhead_paired_runs_ms")
        out += ["", f"With a second process spinning on CPU 0 (`--busy-core`, {busy['runs']} runs): overhead "
                    + (("paired " + ", ".join(f"{x:.1f}" for x in bp) + " ms, difference of medians ") if bp else "")
                    + ", ".join(f"{x:.1f}" for x in busy["overhead_runs_ms"]) + " ms; cluster, provided mask "
                    f"{busy['configs']['cluster, provided mask']['median_ms']:.0f} ms (in-process "
                    f"{busy['configs']['in-process, provided mask']['median_ms']:.0f}); cluster, perception, overlap "
                    f"{busy['configs']['cluster, perception, overlap']['median_ms']:.0f} ms; predict_grasps "
                    f"{busy['stages_ms']['predict_grasps']:.0f} ms."]
    return out


def throughput_table(d: dict) -> list[str]:
    out = ["| configuration | requests / s | p50 ms | p99 ms | errors | peak RSS MB |", "|---|---|---|---|---|---|"]
    for k, v in d["configs"].items():
        out.append(f"| {k} | {v['rps']:.2f} | {v['p50_ms']:.0f} | {v['p99_ms']:.0f} | {v['errors']} | {rss(v['peak_rss_mb'])} |")
    return out


def lite_table(d: dict) -> list[str]:
    out = ["| configuration | median ms | p95 ms | stages (median ms) | peak RSS MB |", "|---|---|---|---|---|"]
    for k, v in d["configs"].items():
        stages = ", ".join(f"{s} {x:.0f}" for s, x in v["stages_ms"].items() if s not in ("validate", "wait_prepare"))
        out.append(f"| {k} | {v['median_ms']:.0f} | {v['p95_ms']:.0f} | {stages} | {rss(v.get('peak_rss_mb', {}))} |")
    return out


def main(which: list[str]) -> None:
    blocks = {"grasp.json": lambda d: grasp_tables(d), "latency.json": lambda d: latency_tables(d, load("latency_busy.json")),
              "throughput.json": throughput_table, "throughput_perception.json": throughput_table,
              "latency_lite.json": lite_table}
    for name, render in blocks.items():
        if which and name not in which:
            continue
        d = load(name)
        if d is None:
            print(f"<!-- {name}: not measured -->\n")
            continue
        print(f"`{COMMANDS[name]}`" + (f" and `{COMMANDS['latency_busy.json']}`" if name == "latency.json" else "") + ":\n")
        print("\n".join(render(d)) + "\n")


if __name__ == "__main__":
    main(sys.argv[1:])
