"""The trial report: one ``report.html`` beside a run's JSONL.

Summary tables (by scene type, outcome, object/part), the multi-stage outcome flow as the paper draws it
(perception ok / failed -> grasp found / none -> executed / kinematics -> held / slipped / wrong part), a
thumbnail of every failed trial linking to its 3D view, and timing histograms. Drawn with plotly; its
JavaScript is written once beside the report (``plotly.min.js``), so the folder opens offline.
"""
from __future__ import annotations

import html
import os

import numpy as np

from anypart.robot import outcomes
from anypart.robot.trial_records import FEASIBILITY_COLUMNS, feasibility_rows, summarise
from anypart.robot.trial_specs import object_type

FLOW_NODES = ("trials", "perception ok", "perception failed", "grasp found", "no grasp", "executed",
              "kinematics issue", "cannot hold (declined)", "held (success)", "slipped", "wrong part / object", "misaligned / depth")


def outcome_flow(records: list[dict]) -> dict[tuple[str, str], int]:
    """The multi-stage flow: (from, to) -> number of trials."""
    f: dict[tuple[str, str], int] = {}

    def add(a, b):
        f[(a, b)] = f.get((a, b), 0) + 1

    for r in records:
        if r.get("stage") == "perception":
            add("trials", "perception failed")
            continue
        add("trials", "perception ok")
        if r["outcome"] == outcomes.NO_GRASP:
            add("perception ok", "no grasp")
            continue
        add("perception ok", "grasp found")
        if r["outcome"] == outcomes.KINEMATICS:
            add("grasp found", "kinematics issue")
            continue
        if r["outcome"] == outcomes.CANNOT_HOLD:
            add("grasp found", "cannot hold (declined)")
            continue
        add("grasp found", "executed")
        end = {outcomes.SUCCESS: "held (success)", outcomes.SLIPPED: "slipped",
               outcomes.WRONG_PART: "wrong part / object", outcomes.WRONG_OBJECT: "wrong part / object"}
        add("executed", end.get(r["outcome"], "misaligned / depth"))
    return f


def _table(header: list[str], rows: list[list]) -> str:
    th = "".join(f"<th>{html.escape(str(h))}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in row) + "</tr>" for row in rows)
    return f"<table><thead><tr>{th}</tr></thead><tbody>{body}</tbody></table>"


def _pct(v) -> str:
    return "" if v is None else f"{100 * v:.1f} %"


def write_report(records: list[dict], out_dir: str, title: str = "AnyPart trials") -> str:
    """Write ``out_dir/report.html`` for these records; returns its path. Links are relative to ``out_dir``."""
    import plotly.graph_objects as go

    os.makedirs(out_dir, exist_ok=True)
    s = summarise(records)
    parts = [f"<h1>{html.escape(title)}</h1>",
             f"<p>{s['trials']} trials, <b>{_pct(s['success_rate'])}</b> success; protocol {html.escape(str(s['protocol']))}, "
             f"perception {html.escape(str(s['perception']))}, grasp backend {html.escape(str(s['grasp_backend']))}, "
             f"depth noise {html.escape(str(s['depth_noise']))}.</p>"]
    # the multi-stage flow
    flow = outcome_flow(records)
    idx = {n: i for i, n in enumerate(FLOW_NODES)}
    sankey = go.Figure(go.Sankey(node=dict(label=[f"{n} ({sum(v for (a, b), v in flow.items() if b == n) or s['trials']})"
                                                  if n != "trials" else f"trials ({s['trials']})" for n in FLOW_NODES],
                                           pad=18),
                                 link=dict(source=[idx[a] for a, _ in flow], target=[idx[b] for _, b in flow],
                                           value=list(flow.values()))))
    sankey.update_layout(title="outcome flow", height=420, margin=dict(l=10, r=10, t=40, b=10))
    parts.append("<h2>Outcome flow</h2>" + sankey.to_html(full_html=False, include_plotlyjs=False))
    parts.append("<h2>By scene type</h2>" + _table(
        ["scene", "trials", "success"] + list(outcomes.CATEGORIES[1:]),
        [[k, v["trials"], _pct(v["success_rate"])] + [v["outcomes"][c] for c in outcomes.CATEGORIES[1:]]
         for k, v in s["by_scene"].items()]))
    parts.append("<h2>Outcomes</h2>" + _table(["outcome", "trials", "share"], [
        [c, n, _pct(n / max(1, s["trials"]))] for c, n in s["outcomes"].items()]))
    if "feasibility" in s:  # the judge's verdict on each request (anypart.robot.feasibility), per group
        fz = s["feasibility"]
        rows = [row for row in feasibility_rows(fz) if row[2]]
        parts.append("<h2>What the requests allow</h2><p>The judge's verdict from the simulator's truth (docs/simulation.md): "
                     f"on the graspable requests <b>{_pct(fz['success_rate_graspable'] or 0.0)}</b> success; a refusal of "
                     "a request no grasp can meet is the right answer.</p>"
                     + _table(list(FEASIBILITY_COLUMNS), rows))
    parts.append("<h2>By object / part</h2>" + _table(["object / part", "trials", "success"], [
        [k, v["trials"], _pct(v["success_rate"])] for k, v in s["by_part"].items()]))
    # timings
    for key, label in (("client_roundtrip", "GraspPart round trip"), ("motion_planning", "motion planning")):
        v = [r["timings_ms"][key] for r in records if key in r.get("timings_ms", {})]
        if v:
            h = go.Figure(go.Histogram(x=v, nbinsx=30))
            h.update_layout(title=f"{label}: median {np.median(v):.0f} ms", xaxis_title="ms", height=300,
                            margin=dict(l=10, r=10, t=40, b=10))
            parts.append(h.to_html(full_html=False, include_plotlyjs=False))
    # failed trials: thumbnails linking to their 3D views
    cells = []
    for r in records:
        if r["outcome"] == outcomes.SUCCESS:
            continue
        img, view = r.get("images", {}).get("overlay"), r.get("images", {}).get("view3d")
        rel = (lambda p: os.path.relpath(p, out_dir) if p and os.path.exists(p) else None)
        img_r, view_r = rel(img), rel(view)
        verdict = (r.get("feasibility") or {}).get("verdict")
        label = html.escape(f"{r['trial_id']}: {r['outcome']} ({object_type(r['target'])}, {r['part']})"
                            + (f"; judge: {verdict}" if verdict else ""))
        thumb = f'<img src="{html.escape(img_r)}" width="240">' if img_r else "<div class='noimg'>no image</div>"
        linked = f'<a href="{html.escape(view_r)}">{thumb}</a>' if view_r else thumb
        cells.append(f'<div class="cell">{linked}<br>{label}</div>')
    parts.append(f"<h2>Failed trials ({len(cells)})</h2><div class='grid'>{''.join(cells) or 'none'}</div>")
    # plotly.js once, beside the report
    js = os.path.join(out_dir, "plotly.min.js")
    if not os.path.exists(js):
        from plotly.offline import get_plotlyjs

        with open(js, "w") as f:
            f.write(get_plotlyjs())
    style = ("body{font-family:sans-serif;margin:20px} table{border-collapse:collapse;margin:8px 0}"
             "td,th{border:1px solid #ccc;padding:3px 8px;text-align:right} td:first-child{text-align:left}"
             ".grid{display:flex;flex-wrap:wrap;gap:10px}.cell{width:250px;font-size:12px}")
    page = (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
            f"<script src='plotly.min.js'></script><style>{style}</style></head><body>{''.join(parts)}</body></html>")
    path = os.path.join(out_dir, "report.html")
    with open(path, "w") as f:
        f.write(page)
    return path


def sankey_png(records_by_backend: dict[str, list[dict]], path: str) -> None:
    """A Sankey diagram of trial outcomes per grasp backend (matplotlib)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.sankey import Sankey

    n = max(1, len(records_by_backend))
    fig, axes = plt.subplots(1, n, figsize=(7 * n, 5), squeeze=False)
    for ax, (backend, recs) in zip(axes[0], records_by_backend.items()):
        s = summarise(recs)
        cats = [(c, v) for c, v in s["outcomes"].items() if v]
        total = max(1, s["trials"])
        flows = [1.0] + [-v / total for _, v in cats]
        labels = [f"{s['trials']} trials"] + [f"{c} ({v})" for c, v in cats]
        orient = [0] + [(-1 if i % 2 else 1) if c != outcomes.SUCCESS else 0 for i, (c, _) in enumerate(cats)]
        # stagger the branch lengths so that the labels of small neighbouring flows do not overlap
        lengths = [0.4] + [0.25 + 0.3 * (i // 2) for i in range(len(cats))]
        Sankey(ax=ax, scale=1.0, offset=0.3, head_angle=120, format="", unit="").add(
            flows=flows, labels=labels, orientations=orient, pathlengths=lengths, facecolor="#4C72B0").finish()
        ax.set_title(f"{backend}: {100 * s['success_rate']:.1f}% success")
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
