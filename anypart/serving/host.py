"""A ``grpc.aio`` server with health checking, reflection, limits, TLS and graceful shutdown."""
from __future__ import annotations

import asyncio
import logging
import os
import signal
from dataclasses import dataclass
from typing import Any, Awaitable, Callable

import grpc
from grpc_health.v1 import health, health_pb2, health_pb2_grpc
from grpc_reflection.v1alpha import reflection

from anypart.serving.config import ServerConfig
from anypart.serving.guard import GuardInterceptor
from anypart.serving.metrics import start_metrics_server

log = logging.getLogger(__name__)

SERVING = health_pb2.HealthCheckResponse.SERVING
NOT_SERVING = health_pb2.HealthCheckResponse.NOT_SERVING


@dataclass
class ServiceSpec:
    """One gRPC service on the host: its full name, the generated ``add_..._to_server`` and the servicer."""

    full_name: str
    add_to_server: Callable[[Any, grpc.aio.Server], None]
    servicer: Any


class ServiceHost:
    """Hosts services on one port. Health starts NOT_SERVING; call :meth:`set_serving` when ready."""

    def __init__(self, name: str, config: ServerConfig, services: list[ServiceSpec]):
        self.name = name
        self.config = config
        self.services = services
        self.health = health.aio.HealthServicer()
        self.guard = GuardInterceptor(name, config.max_concurrency, config.token)
        self.server: grpc.aio.Server | None = None
        self.port: int | None = None
        self._stopped = asyncio.Event()

    @property
    def address(self) -> str:
        return f"{self.config.host}:{self.port}"

    async def start(self) -> int:
        self.config.validate()
        server = grpc.aio.server(interceptors=[self.guard], options=self.config.grpc_options())
        for s in self.services:
            s.add_to_server(s.servicer, server)
        health_pb2_grpc.add_HealthServicer_to_server(self.health, server)
        if self.config.reflection:
            names = [s.full_name for s in self.services] + [health.SERVICE_NAME, reflection.SERVICE_NAME]
            reflection.enable_server_reflection(names, server)
        addr = f"{self.config.host}:{self.config.port}"
        try:
            if self.config.tls_cert and self.config.tls_key:
                with open(self.config.tls_key, "rb") as f:
                    key = f.read()
                with open(self.config.tls_cert, "rb") as f:
                    cert = f.read()
                port = server.add_secure_port(addr, grpc.ssl_server_credentials([(key, cert)]))
            else:
                port = server.add_insecure_port(addr)
        except RuntimeError:
            port = 0
        if port == 0:
            raise RuntimeError(f"could not bind {addr} (in use by another server?)")
        if self.config.loopback_port:  # plaintext on loopback only: health probes from inside the pod when the
            # public port is TLS (every other method still needs the token)
            lo = f"127.0.0.1:{self.config.loopback_port}"
            if server.add_insecure_port(lo) == 0:
                raise RuntimeError(f"could not bind {lo}")
        self.port = port
        await self.set_serving(False)
        await server.start()
        self.server = server
        if self.config.metrics_port is not None:
            start_metrics_server(self.config.metrics_port)
        log.info("%s listening on %s", self.name, self.address)
        return port

    async def set_serving(self, serving: bool) -> None:
        status = SERVING if serving else NOT_SERVING
        await self.health.set("", status)
        for s in self.services:
            await self.health.set(s.full_name, status)

    async def stop(self, grace: float | None = None) -> None:
        if self.server is None:
            return
        await self.set_serving(False)
        await self.server.stop(self.config.grace_s if grace is None else grace)
        self.server = None
        self._stopped.set()

    async def wait(self) -> None:
        await self._stopped.wait()

    def install_signal_handlers(self) -> None:
        loop = asyncio.get_running_loop()
        for sig in (signal.SIGTERM, signal.SIGINT):
            loop.add_signal_handler(sig, lambda: asyncio.ensure_future(self.stop()))


async def run_forever(host: ServiceHost, on_started: Callable[[], Awaitable[None]] | None = None,
                      port_file: str | None = None) -> None:
    """Start, run ``on_started`` (loading, warm-up), serve until SIGTERM/SIGINT, stop gracefully."""
    await host.start()
    if port_file:  # written whole or not at all: a reader polling for it never sees a part of the number
        with open(port_file + ".tmp", "w") as f:
            f.write(str(host.port))
        os.replace(port_file + ".tmp", port_file)
    host.install_signal_handlers()
    if on_started is not None:
        await on_started()
    await host.wait()
