"""Prometheus metrics per RPC and per stage (one registry per process)."""
from __future__ import annotations

import time
from contextlib import contextmanager

from prometheus_client import Counter, Gauge, Histogram

_BUCKETS = (0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 5, 10, 30)

RPC_TOTAL = Counter("anypart_rpc_total", "RPCs handled", ["service", "method", "code"])
RPC_SECONDS = Histogram("anypart_rpc_seconds", "RPC handling time", ["service", "method"], buckets=_BUCKETS)
RPC_INFLIGHT = Gauge("anypart_rpc_inflight", "RPCs in flight", ["service"])
STAGE_SECONDS = Histogram("anypart_stage_seconds", "Pipeline stage time", ["stage"], buckets=_BUCKETS)


class StageClock:
    """The stage times of one call, kept once: milliseconds per stage for the response, each also observed in
    the Prometheus stage histogram (``observe=False``: the response's times only, as benchmarks want)."""

    def __init__(self, observe: bool = True):
        self.ms: dict[str, float] = {}
        self.observe = observe

    def add(self, stage: str, t0: float) -> float:
        """Add the time since ``t0`` (``time.perf_counter()``) to ``stage``; returns it, ms."""
        dt = time.perf_counter() - t0
        self.ms[stage] = self.ms.get(stage, 0.0) + dt * 1000.0
        if self.observe:
            STAGE_SECONDS.labels(stage).observe(dt)
        return dt * 1000.0

    @contextmanager
    def time(self, stage: str):
        t0 = time.perf_counter()
        try:
            yield self
        finally:
            self.add(stage, t0)


def start_metrics_server(port: int, host: str = "127.0.0.1") -> None:
    from prometheus_client import start_http_server

    start_http_server(port, addr=host)
