"""`anypart grasp`: one GraspPart request from image files, as a remote robot would send it."""
from __future__ import annotations

import json
from typing import Optional

import typer
from rich.console import Console
from rich.table import Table

from anypart.cli._common import console
from anypart.services import default_address


def _load_depth(path: str, scale: Optional[float]):
    import cv2
    import numpy as np

    if path.endswith(".npy"):
        d = np.load(path).astype(np.float32)
        return d * (scale or 1.0)
    raw = cv2.imread(path, cv2.IMREAD_UNCHANGED)
    if raw is None or raw.dtype != np.uint16:
        raise typer.BadParameter("--depth must be a 16-bit PNG (millimetres) or a float32 .npy (metres)")
    return raw.astype(np.float32) * (scale or 0.001)


def grasp_cmd(
    instruction: Optional[str] = typer.Argument(None, help='what to grasp, as a person says it: "serve the juice '
                                                           'from the red jug" (or use --prompt)'),
    server: str = typer.Option(default_address("orchestrator"), help="orchestrator address"),
    rgb: str = typer.Option(..., help="RGB image (PNG/JPEG)"),
    depth: str = typer.Option(..., help="16-bit PNG in millimetres or float32 .npy in metres"),
    intrinsics: str = typer.Option(..., help="fx,fy,cx,cy in pixels"),
    prompt: Optional[str] = typer.Option(None, help='"object, part" ("mug, handle") or any instruction'),
    mask: Optional[str] = typer.Option(None, help="part mask PNG (non-zero = part): skips perception"),
    depth_scale: Optional[float] = typer.Option(None, help="metres per depth unit"),
    top_k: int = typer.Option(5),
    mode: str = typer.Option("mask", help="mask or post_filter"),
    token: Optional[str] = typer.Option(None, envvar="ANYPART_TOKEN"),
    timeout: float = typer.Option(30.0, help="deadline, seconds"),
    as_json: bool = typer.Option(False, "--json", help="print one JSON object"),
    out: Optional[str] = typer.Option(None, help="write an overlay PNG (box, mask, grasps)"),
    view: Optional[str] = typer.Option(None, help="write an interactive 3D view (one HTML file that opens offline)"),
):
    """Send one RGB-D frame and an instruction; print (or draw) the ranked grasps (camera frame) and how the
    cluster read the instruction."""
    import cv2

    prompt = instruction or prompt
    if not prompt:
        raise typer.BadParameter("say what to grasp: an INSTRUCTION argument or --prompt")

    from anypart.client import AnyPartClient
    from anypart.geometry import Intrinsics
    from anypart.errors import AnyPartError

    bgr = cv2.imread(rgb, cv2.IMREAD_COLOR)
    if bgr is None:
        raise typer.BadParameter(f"cannot read {rgb}")
    image = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
    d = _load_depth(depth, depth_scale)
    try:
        K = Intrinsics(*[float(v) for v in intrinsics.split(",")])
    except TypeError:
        raise typer.BadParameter("--intrinsics takes fx,fy,cx,cy") from None
    m = None
    if mask:
        mm = cv2.imread(mask, cv2.IMREAD_GRAYSCALE)
        if mm is None:
            raise typer.BadParameter(f"cannot read {mask}")
        m = mm > 0
    try:
        with AnyPartClient(server, token=token, timeout_s=timeout) as client:
            res = client.grasp_part(image, d, K, prompt, mask=m, top_k=top_k, mode=mode)
    except AnyPartError as e:
        console.print(f"[red]{e.code.name}[/]: {e.message}")
        raise typer.Exit(2)
    if out:
        from anypart.bench.overlay import draw_overlay, save_rgb

        save_rgb(out, draw_overlay(image, K, res.mask if res.mask.size else None, res.box, res.grasps,
                                   label=prompt))
    if view:
        try:
            from anypart.view3d import write_view
        except ImportError as e:
            raise typer.BadParameter(f"--view needs plotly (pip install 'anypart[view]'): {e}") from e
        write_view(view, image, d, K, mask=res.mask if res.mask.size else m, box=res.box, grasps=res.grasps,
                   title=prompt)
        console.print(f"3D view: {view}")
    if as_json:
        print(json.dumps(res.to_json()))
        return
    t = Table(title=f"{len(res.grasps)} grasps for {prompt!r} (camera frame, metres)")
    for c in ("rank", "position", "approach", "width", "score"):
        t.add_column(c)
    for i in range(len(res.grasps)):
        T = res.grasps.poses[i]
        t.add_row(str(i + 1), " ".join(f"{v:+.3f}" for v in T[:3, 3]), " ".join(f"{v:+.2f}" for v in T[:3, 2]),
                  f"{res.grasps.widths[i]:.3f}", f"{res.grasps.scores[i]:.3f}")
    Console().print(t)
    r = res.resolution
    if r:
        Console().print(f"resolved: object {r['object']!r}, part {r['part']!r}" + (f", task {r['task']}" if r["task"] else "")
                        + (f", qualifiers {', '.join(r['qualifiers'])}" if r["qualifiers"] else "")
                        + f" ({r['rule']}; confidence {r['confidence']:.2f})")
    Console().print("timings (ms): " + ", ".join(f"{k} {v:.1f}" for k, v in res.timings_ms.items()))


# ------------------------------------------------------------------------------------------ models
