"""A servicer base that owns one backend through its lifecycle.

Loading and warm-up run in a worker thread after the port is open; health turns SERVING only
when both succeed. A backend that cannot load (missing weights, a missing library) keeps health
NOT_SERVING and answers every call with the error it raised (FAILED_PRECONDITION with how to fix).
Model calls run one at a time on a dedicated thread: models are not assumed thread-safe.

Work is counted while it exists, not while its RPC does: a call whose deadline expires or that is
cancelled while its work waits in the queue is dropped before it starts, and work already running
keeps counting against ``max_pending`` until it ends (a storm of expired calls cannot pile up work).
"""
from __future__ import annotations

import asyncio
import logging
import threading
from concurrent.futures import ThreadPoolExecutor
from typing import Any, Callable, TypeVar

from anypart.backend import Backend
from anypart.errors import AnyPartError, Cancelled, FailedPrecondition, ResourceExhausted, Unavailable
from anypart.serving.config import ServerConfig
from anypart.serving.host import ServiceHost, ServiceSpec
from anypart.v1 import common_pb2

log = logging.getLogger(__name__)
T = TypeVar("T")


MAX_PENDING_WORK = 8  # model calls queued or running at once by default (the server's max_concurrency)


class ModelServicer:
    def __init__(self, backend: Backend, max_pending: int = MAX_PENDING_WORK):
        self.backend = backend
        self.ready = False
        self.load_error: AnyPartError | None = None
        self.max_pending = max_pending
        self.pending = 0  # model calls queued or running (decremented by the model thread when one ends)
        self._pending_lock = threading.Lock()
        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix=f"{backend.stage}-model")

    async def load(self, host: ServiceHost | None = None) -> None:
        """Load and warm up the backend, then mark the host SERVING. Never raises."""
        try:
            await self.run(self.backend.load)
            await self.run(self.backend.warmup)
            self.ready = True  # the backend's own message (a degraded mode it runs in) stays
            log.info("backend %s (%s) ready on %s", self.backend.name, self.backend.model_id, self.backend.device)
            if host is not None:
                await host.set_serving(True)
        except AnyPartError as e:
            self.load_error = e
            self.backend.message = e.message
            log.error("backend %s not serving: %s", self.backend.name, e.message)
        except Exception as e:  # a library missing, a corrupt file: say so, keep answering
            self.load_error = FailedPrecondition(f"backend {self.backend.name!r} failed to load: "
                                                 f"{type(e).__name__}: {e}")
            self.backend.message = self.load_error.message
            log.exception("backend %s failed to load", self.backend.name)

    def require_ready(self) -> None:
        if self.ready:
            return
        if self.load_error is not None:
            raise self.load_error
        raise Unavailable(f"backend {self.backend.name!r} is still loading; retry shortly")

    async def run(self, fn: Callable[..., T], *args: Any, **kwargs: Any) -> T:
        """Run fn on the model thread; RESOURCE_EXHAUSTED when max_pending calls already exist."""
        with self._pending_lock:
            if self.pending >= self.max_pending:
                raise ResourceExhausted(f"{self.backend.stage} has {self.pending} model calls queued or running "
                                        f"(limit {self.max_pending}); retry later")
            self.pending += 1
        abandoned = threading.Event()

        def job():
            try:
                if abandoned.is_set():
                    raise Cancelled("the call ended before its model work started")
                return fn(*args, **kwargs)
            finally:
                with self._pending_lock:
                    self.pending -= 1

        loop = asyncio.get_running_loop()
        fut = loop.run_in_executor(self._pool, job)
        try:
            return await asyncio.shield(fut)
        except asyncio.CancelledError:
            abandoned.set()  # not started yet: it will not start; running: it counts until it ends
            raise

    def backend_info(self) -> common_pb2.BackendInfo:
        return common_pb2.BackendInfo(**self.backend.describe())

    def close(self) -> None:
        try:
            self.backend.unload()
        finally:
            self._pool.shutdown(wait=False)


def model_host(name: str, service: str, add_to_server, servicer_cls, registry, default_backend: str | Callable[[], str],
               backend_name: str | None = None, config: ServerConfig | None = None, backend: Backend | None = None,
               **backend_options: Any) -> tuple[ServiceHost, "ModelServicer"]:
    """A model server (not started): the named backend (or an instance) behind its servicer on one host."""
    if backend is None:
        chosen = backend_name or (default_backend() if callable(default_backend) else default_backend)
        backend = registry.create(chosen, **backend_options)
    config = config or ServerConfig()
    servicer = servicer_cls(backend)
    servicer.max_pending = config.max_concurrency  # model work queued or running, even after its call ended
    host = ServiceHost(name, config, [ServiceSpec(service, add_to_server, servicer)])
    return host, servicer
