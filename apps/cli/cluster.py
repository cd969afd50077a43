"""`anypart serve` (one service) and `anypart up` (the whole cluster on this machine)."""
from __future__ import annotations

import time
from typing import Optional

import typer
from rich.table import Table

from anypart.cli._common import console
from anypart.services import DEFAULT_PORTS


def serve(
    service: str = typer.Argument(..., help="detector, segmenter, grasp or orchestrator"),
    port: int = typer.Option(0, help="0 picks a free port (printed, and written to --port-file)"),
    host: str = typer.Option("127.0.0.1", help="bind address; internal services stay on loopback"),
    backend: Optional[str] = typer.Option(None, help="backend name (see `anypart models list`) or module:Class"),
    model_dir: Optional[str] = typer.Option(None, help="a local model directory instead of the HF cache"),
    device: Optional[str] = typer.Option(None, help="cpu or cuda (default: cuda when present)"),
    threads: Optional[int] = typer.Option(None, help="this server's compute threads (torch, KD-tree queries); "
                                                     "default: ANYPART_THREADS, else the backend's preference, else "
                                                     "every CPU for a model server, 1 for the orchestrator"),
    option: list[str] = typer.Option([], "--option", "-o",
                                     help="a backend option KEY=VALUE (repeatable; VALUE read as JSON when it parses, "
                                          "e.g. -o delay_s=0.15 for the synthetic backends)"),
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
    from anypart.cluster.serve import main
    from anypart.serving.config import ServerConfig

    cfg = ServerConfig.from_env(host=host, port=port, max_message_bytes=int(max_message_mb * 1024 * 1024),
                                max_concurrency=max_concurrency, token=token, tls_cert=tls_cert, tls_key=tls_key,
                                metrics_port=metrics_port, reflection=reflection)
    endpoints = None
    if service == "orchestrator":
        from anypart.orchestrator.server import endpoints_from_env

        endpoints = endpoints_from_env(detector_addr, segmenter_addr, grasp_addr)
    options = {"local_dir": model_dir, "device": device, "threads": threads, **parse_options(option)}
    main(service, cfg, log_level, backend=backend, backend_options=options if service != "orchestrator" else None,
         endpoints=endpoints, port_file=port_file)


def parse_options(pairs: list[str], hint: str = "--option") -> dict:
    """``["delay_s=0.15", "name=x"]`` -> ``{"delay_s": 0.15, "name": "x"}`` (a value is JSON when it parses);
    ``hint``: the flag a malformed pair is reported under."""
    import json

    out = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or not key.strip():
            raise typer.BadParameter(f"{pair!r} is not KEY=VALUE", param_hint=hint)
        try:
            out[key.strip()] = json.loads(value)
        except ValueError:
            out[key.strip()] = value
    return out


def _cluster_table(cluster) -> Table:
    t = Table(title="AnyPart cluster")
    for c in ("service", "address", "status", "note"):
        t.add_column(c)
    for p in cluster.procs.values():
        t.add_row(p.service, p.address, p.status, p.message[:90])
    return t


def up(
    detector: Optional[str] = typer.Option(None, help="detector backend (default owlv2-b16-ensemble when its weights are here, else lite)"),
    segmenter: Optional[str] = typer.Option(None, help="part segmenter backend (default clipseg when its weights are here, else lite)"),
    grasp: Optional[str] = typer.Option(None, help="grasp backend (default cascade: antipodal, Contact-GraspNet where it has none; the measured best)"),
    port: int = typer.Option(DEFAULT_PORTS["orchestrator"], help="public orchestrator port"),
):
    """Start the four servers on loopback, wait until healthy, stay in the foreground; Ctrl-C stops them."""
    from anypart.cluster.launcher import LocalCluster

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
