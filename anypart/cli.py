"""The ``anypart`` command line (typer + rich)."""
from __future__ import annotations

import json
import os
import sys
import time
from typing import Optional

import typer
from rich.console import Console
from rich.table import Table

app = typer.Typer(add_completion=False, no_args_is_help=True,
                  help="AnyPart: open-vocabulary part-based grasping as a gRPC cluster.")
models_app = typer.Typer(no_args_is_help=True, help="Model backends and their weights.")
bench_app = typer.Typer(no_args_is_help=True, help="Benchmarks.")
sim_app = typer.Typer(no_args_is_help=True, help="The simulated Panda.")
app.add_typer(models_app, name="models")
app.add_typer(bench_app, name="bench")
app.add_typer(sim_app, name="sim")
train_app = typer.Typer(no_args_is_help=True, help="Train the models that run here.")
app.add_typer(train_app, name="train")
console = Console(stderr=True)


# ------------------------------------------------------------------------------------------ serve / up
@app.command()
def serve(
    service: str = typer.Argument(..., help="detector, segmenter, grasp or orchestrator"),
    port: int = typer.Option(0, help="0 picks a free port (printed, and written to --port-file)"),
    host: str = typer.Option("127.0.0.1", help="bind address; internal services stay on loopback"),
    backend: Optional[str] = typer.Option(None, help="backend name (see `anypart models list`) or module:Class"),
    model_dir: Optional[str] = typer.Option(None, help="a local model directory instead of the HF cache"),
    device: Optional[str] = typer.Option(None, help="cpu or cuda (default: cuda when present)"),
    threads: Optional[int] = typer.Option(None, help="torch CPU threads for this server"),
    token: Optional[str] = typer.Option(None, envvar="ANYPART_TOKEN", help="require this bearer token"),
    tls_cert: Optional[str] = typer.Option(None, envvar="ANYPART_TLS_CERT"),
    tls_key: Optional[str] = typer.Option(None, envvar="ANYPART_TLS_KEY"),
    max_concurrency: int = typer.Option(8, envvar="ANYPART_MAX_CONCURRENCY"),
    max_message_mb: float = typer.Option(16.0, help="gRPC message size limit, MiB"),
    metrics_port: Optional[int] = typer.Option(None, envvar="ANYPART_METRICS_PORT", help="Prometheus /metrics"),
    port_file: Optional[str] = typer.Option(None, help="write the bound port here"),
    detector_addr: Optional[str] = typer.Option(None, envvar="ANYPART_DETECTOR_ADDR"),
    segmenter_addr: Optional[str] = typer.Option(None, envvar="ANYPART_SEGMENTER_ADDR"),
    grasp_addr: Optional[str] = typer.Option(None, envvar="ANYPART_GRASP_ADDR"),
    reflection: bool = typer.Option(True, "--reflection/--no-reflection", help="gRPC server reflection"),
    log_level: str = typer.Option("INFO"),
):
    """Run one server of the cluster in the foreground (ANYPART_REUSE_PORT=1 lets replicas share a port)."""
    from anypart.serve import main
    from anypart.serving.config import ServerConfig

    cfg = ServerConfig.from_env(host=host, port=port, max_message_bytes=int(max_message_mb * 1024 * 1024),
                                max_concurrency=max_concurrency, token=token, tls_cert=tls_cert, tls_key=tls_key,
                                metrics_port=metrics_port, reflection=reflection)
    endpoints = None
    if service == "orchestrator":
        from anypart.orchestrator.server import endpoints_from_env

        endpoints = endpoints_from_env(detector_addr, segmenter_addr, grasp_addr)
    main(service, cfg, log_level, backend=backend,
         backend_options={"local_dir": model_dir, "device": device, "threads": threads}
         if service != "orchestrator" else None, endpoints=endpoints, port_file=port_file)


def _cluster_table(cluster) -> Table:
    t = Table(title="AnyPart cluster")
    for c in ("service", "address", "status", "note"):
        t.add_column(c)
    for p in cluster.procs.values():
        t.add_row(p.service, p.address, p.status, p.message[:90])
    return t


@app.command()
def up(
    detector: Optional[str] = typer.Option(None, help="detector backend (default owlv2-b16-ensemble when its weights are here, else lite)"),
    segmenter: Optional[str] = typer.Option(None, help="part segmenter backend (default clipseg when its weights are here, else lite)"),
    grasp: Optional[str] = typer.Option(None, help="grasp backend (default antipodal, the measured best)"),
    port: int = typer.Option(50051, help="public orchestrator port"),
):
    """Start the four servers on loopback, wait until healthy, stay in the foreground; Ctrl-C stops them."""
    from anypart.launcher import LocalCluster

    import signal

    cluster = LocalCluster(detector, segmenter, grasp, port=port, ephemeral=True)

    def _terminate(signum, frame):
        raise KeyboardInterrupt  # SIGTERM stops the servers as Ctrl-C does

    signal.signal(signal.SIGTERM, _terminate)
    try:
        with console.status("starting detector, segmenter, grasp and orchestrator ..."):
            cluster.start()
        console.print(_cluster_table(cluster))
        console.print(f"[bold green]AnyPart is up at {cluster.address}[/]  (logs: {cluster.log_dir}; Ctrl-C stops)")
        print(cluster.address, flush=True)
        while True:  # a server that dies is restarted on its port; callers see UNAVAILABLE meanwhile
            for name, code in cluster.supervise():
                console.print(f"[red]{name} exited with {code}; restarted[/] (log {cluster.procs[name].log_path})")
            time.sleep(0.5)
    except KeyboardInterrupt:
        pass
    finally:
        cluster.stop()


# ------------------------------------------------------------------------------------------ grasp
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


@app.command("grasp")
def grasp_cmd(
    server: str = typer.Option("127.0.0.1:50051", help="orchestrator address"),
    rgb: str = typer.Option(..., help="RGB image (PNG/JPEG)"),
    depth: str = typer.Option(..., help="16-bit PNG in millimetres or float32 .npy in metres"),
    intrinsics: str = typer.Option(..., help="fx,fy,cx,cy in pixels"),
    prompt: str = typer.Option(..., help='"object, part", e.g. "mug, handle"'),
    mask: Optional[str] = typer.Option(None, help="part mask PNG (non-zero = part): skips perception"),
    depth_scale: Optional[float] = typer.Option(None, help="metres per depth unit"),
    top_k: int = typer.Option(5),
    mode: str = typer.Option("mask", help="mask or post_filter"),
    token: Optional[str] = typer.Option(None, envvar="ANYPART_TOKEN"),
    timeout: float = typer.Option(30.0, help="deadline, seconds"),
    as_json: bool = typer.Option(False, "--json", help="print one JSON object"),
    out: Optional[str] = typer.Option(None, help="write an overlay PNG (box, mask, grasps)"),
):
    """Send one RGB-D frame and a prompt; print (or draw) the ranked grasps (camera frame)."""
    import cv2

    from anypart.client import AnyPartClient
    from anypart.codec import Intrinsics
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
        from anypart.overlay import draw_overlay, save_rgb

        save_rgb(out, draw_overlay(image, K, res.mask if res.mask.size else None, res.box, res.grasps,
                                   label=prompt))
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
    Console().print("timings (ms): " + ", ".join(f"{k} {v:.1f}" for k, v in res.timings_ms.items()))


# ------------------------------------------------------------------------------------------ models
@models_app.command("list")
def models_list(as_json: bool = typer.Option(False, "--json")):
    """Every backend, its model id, and whether its weights are present here."""
    from anypart.models import catalogue

    rows = catalogue()
    if as_json:
        print(json.dumps(rows))
        return
    t = Table(title="AnyPart backends")
    for c in ("stage", "name", "model id", "weights", "note"):
        t.add_column(c)
    for r in rows:
        t.add_row(r["stage"], r["name"], r["model_id"], "[green]present[/]" if r["weights_present"] else
                  "[yellow]missing[/]", r["summary"])
    Console().print(t)


@models_app.command("download")
def models_download(name: str, local_dir: Optional[str] = typer.Option(None)):
    """Fetch a backend's weights from its public source (needs internet)."""
    from anypart.models import download

    try:
        print(download(name, local_dir))
    except Exception as e:  # no internet here, an unknown name: say it plainly
        console.print(f"[red]download failed[/]: {type(e).__name__}: {e}")
        raise typer.Exit(1)


def main() -> None:
    # subcommands registered by their modules (bench, demo, sim) stay importable without torch
    from anypart import cli_extra  # noqa: F401

    app()


if __name__ == "__main__":  # python -m anypart.cli: run the importable module so cli_extra registers on it
    from anypart.cli import main as _main

    _main()
