"""Start one server of the cluster in this process (what ``anypart serve`` runs)."""
from __future__ import annotations

import asyncio
import logging
from typing import Any

from anypart.serving.config import ServerConfig
from anypart.services import PARENT_PID_ENV
from anypart.serving.host import run_forever
from anypart.serving.logs import setup_logging
from anypart.serving.memory import allocator_for
from anypart.serving.threads import ThreadBudget, set_blas_environment
from anypart.serving.threads import apply as apply_threads

SERVICES = ("detector", "segmenter", "grasp", "orchestrator")


def build(service: str, config: ServerConfig, backend: str | None = None, backend_options: dict[str, Any] | None = None,
          endpoints=None):
    """(host, servicer) for a service name; model servers create their backend (heavy imports happen here)."""
    opts = {k: v for k, v in (backend_options or {}).items() if v is not None}
    if service == "orchestrator":
        from anypart.orchestrator.server import create

        return create(config, endpoints=endpoints)
    if service == "detector":
        from anypart.detector.server import create
    elif service == "segmenter":
        from anypart.segmenter.server import create
    elif service == "grasp":
        from anypart.grasp.server import create
    else:
        raise ValueError(f"unknown service {service!r}; one of {', '.join(SERVICES)}")
    return create(backend, config, **opts)


async def serve(service: str, config: ServerConfig, backend: str | None = None,
                backend_options: dict[str, Any] | None = None, endpoints=None, port_file: str | None = None) -> None:
    set_blas_environment()  # before build: no thread may read the environment while it changes
    allocator = allocator_for(service)  # before the model loads: its arrays come from the tuned heap
    host, servicer = build(service, config, backend, backend_options, endpoints)
    model = getattr(servicer, "backend", None)
    budget = ThreadBudget.for_service(service, (backend_options or {}).get("threads"),
                                      getattr(model, "preferred_threads", None))
    if model is not None:
        model.threads = budget.compute  # torch's pool is sized at load, from the backend's threads
    apply_threads(budget)  # after the service's imports: their BLAS pools exist now
    logging.getLogger("anypart").info("thread budget: %d compute, %d BLAS", budget.compute, budget.blas)
    logging.getLogger("anypart").info("allocator: %s", allocator.reason)

    async def on_started():
        if service == "orchestrator":
            await host.set_serving(True)
        else:
            await servicer.load(host)

    try:
        await run_forever(host, on_started, port_file)
    finally:
        if hasattr(servicer, "close"):
            servicer.close()


def die_with_parent() -> None:
    """When the local launcher started this server (``PARENT_PID_ENV``): SIGTERM when the launcher dies, however
    it dies (Linux PR_SET_PDEATHSIG), and an exit now if it is already gone (it died before this call)."""
    import os
    import signal
    import sys

    parent = os.environ.get(PARENT_PID_ENV, "")
    if not parent.isdigit() or not sys.platform.startswith("linux"):
        return
    import ctypes

    PR_SET_PDEATHSIG = 1
    ctypes.CDLL("libc.so.6", use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGTERM)
    if os.getppid() != int(parent):
        sys.exit(f"the launcher (pid {parent}) is gone")


def main(service: str, config: ServerConfig, log_level: str = "INFO", **kw) -> None:
    die_with_parent()
    setup_logging(service, log_level)
    logging.getLogger("anypart").setLevel(log_level)
    asyncio.run(serve(service, config, **kw))
