"""Run real gRPC servers on 127.0.0.1 port 0 inside the test process (a loop in a thread)."""
from __future__ import annotations

import asyncio
import threading

from anypart.serving.config import ServerConfig


_LOOP: asyncio.AbstractEventLoop | None = None


def shared_loop() -> asyncio.AbstractEventLoop:
    """One event loop thread for every in-process server: grpc.aio objects belong to one loop."""
    global _LOOP
    if _LOOP is None:
        _LOOP = asyncio.new_event_loop()
        threading.Thread(target=_LOOP.run_forever, daemon=True, name="test-grpc-loop").start()
    return _LOOP


class ServerThread:
    def __init__(self, host, servicer=None, ready: bool = True):
        self.host = host
        self.servicer = servicer
        self.loop = shared_loop()
        self.run(self.host.start())
        if ready:
            self.load()

    def run(self, coro, timeout: float = 60.0):
        return asyncio.run_coroutine_threadsafe(coro, self.loop).result(timeout)

    def load(self):
        if self.servicer is not None and hasattr(self.servicer, "load"):
            self.run(self.servicer.load(self.host))
        else:
            self.run(self.host.set_serving(True))

    @property
    def address(self) -> str:
        return self.host.address

    def stop(self):
        self.run(self.host.stop(0.5))


def config(**kw) -> ServerConfig:
    return ServerConfig(host="127.0.0.1", port=0, **kw)
