"""Grasp replicas with scene affinity: a scene's PrepareScene and its PredictGrasps land on the same replica.

PrepareScene leaves the prepared scene in one grasp server's memory; with plain round-robin the PredictGrasps
that follows lands on another replica about (n - 1) / n of the time and the scene is prepared again from the
depth sent inline. Here each replica gets its own channel and a scene key picks its replica by rendezvous
hashing (highest ``blake2b(key | address)`` first), so both calls of one request meet, replicas joining or
leaving move only the keys they own, and the next replica in a key's order is where a call goes when its first
choice is UNAVAILABLE.

Targets: an explicit list (``host:1,host:2``, ``ipv4:127.0.0.1:1,127.0.0.1:2``) is used as given; a DNS name
(``grasp:50054``, ``dns:///anypart-grasp:50054``: compose ``--scale``, a Kubernetes headless Service) is
resolved to its addresses, again every ``resolve_every_s``; anything else (``unix:``) is one channel.
"""
from __future__ import annotations

import asyncio
import hashlib
import ipaddress
import socket
import time
from typing import Any, Callable


def _split_host_port(hp: str) -> tuple[str, str] | None:
    if hp.startswith("["):  # [v6]:port
        host, _, rest = hp[1:].partition("]")
        return (host, rest[1:]) if rest.startswith(":") else None
    host, sep, port = hp.rpartition(":")
    return (host, port) if sep and host and port.isdigit() else None


def static_addresses(target: str) -> list[str] | None:
    """The replicas a target lists explicitly, or None when it names something to resolve (or one channel)."""
    for scheme in ("ipv4:", "ipv6:"):
        if target.startswith(scheme):
            return [a.strip() for a in target[len(scheme):].split(",") if a.strip()]
    if "," in target and "://" not in target:
        return [a.strip() for a in target.split(",") if a.strip()]
    if "://" not in target and not target.startswith(("dns:", "unix:")):
        hp = _split_host_port(target)
        if hp is not None:
            try:
                ipaddress.ip_address(hp[0])
                return [target]  # an address literal: one replica
            except ValueError:
                return None  # a name: resolve it
    return None if target.startswith("dns:") else [target]


def _dns_host_port(target: str) -> tuple[str, str] | None:
    t = target
    if t.startswith("dns:"):
        t = t[4:].lstrip("/")
        if "/" in t:  # dns://authority/host:port
            t = t.split("/", 1)[1]
    return _split_host_port(t)


def resolve(target: str) -> list[str]:
    """Every address a DNS target resolves to (``ip:port``, sorted); [] when it does not resolve."""
    hp = _dns_host_port(target)
    if hp is None:
        return []
    try:
        infos = socket.getaddrinfo(hp[0], int(hp[1]), type=socket.SOCK_STREAM)
    except OSError:
        return []
    v4 = [i for i in infos if i[0] == socket.AF_INET]
    # IPv4 when there is any: "localhost" gives 127.0.0.1 and ::1, one server, not two replicas
    addrs = {f"{i[4][0]}:{hp[1]}" for i in v4} or {f"[{i[4][0]}]:{hp[1]}" for i in infos}
    return sorted(addrs)


def rendezvous_order(key: str, addresses: list[str]) -> list[str]:
    """``addresses`` best first for ``key`` (highest random weight hashing)."""
    def weight(a: str) -> bytes:
        return hashlib.blake2b(f"{key}|{a}".encode(), digest_size=8).digest()

    return sorted(addresses, key=weight, reverse=True)


class ReplicaSet:
    """One stub per replica address of a target; ``order(key)`` the stubs best first for that key.

    ``make_stub(address) -> (stub, channel)``; when an address leaves the set its channel takes no new calls and
    is closed once the calls on it have ended (at most ``RETIRE_GRACE_S`` later: then they are cancelled)."""

    RETIRE_GRACE_S = 60.0  # longer than a request's default deadline (30 s)

    def __init__(self, target: str, make_stub: Callable[[str], tuple[Any, Any]], resolve_every_s: float = 30.0):
        self.target = target
        self._make = make_stub
        self._static = static_addresses(target)
        if self._static == []:
            raise ValueError(f"grasp target {target!r} lists no address")
        self.resolve_every_s = resolve_every_s
        self._stubs: dict[str, tuple[Any, Any]] = {}
        self._resolved_at = -1e18
        self._lock = asyncio.Lock()
        self._retiring: set[asyncio.Task] = set()  # closes of channels whose address left, waiting on their calls

    def _fresh(self) -> bool:
        return bool(self._stubs) and time.monotonic() - self._resolved_at < self.resolve_every_s

    async def _refresh(self) -> None:
        if self._static is not None:  # a list: its channels once
            if not self._stubs:
                self._stubs = {a: self._make(a) for a in self._static}
            return
        if self._fresh():
            return
        async with self._lock:  # one resolution at a time; the set changes only under the lock
            if self._fresh():
                return
            found = await asyncio.to_thread(resolve, self.target)
            self._resolved_at = time.monotonic()
            # unresolvable now: keep the replicas known so far (a DNS hiccup is not a scale-down), or at first
            # one channel on the name itself, which gRPC keeps resolving
            addrs = found or list(self._stubs) or [self.target]
            for a in addrs:
                if a not in self._stubs:
                    self._stubs[a] = self._make(a)
            for a in [a for a in self._stubs if a not in addrs]:
                _, ch = self._stubs.pop(a)  # no new call picks it; the ones in flight finish first
                task = asyncio.create_task(ch.close(grace=self.RETIRE_GRACE_S))
                self._retiring.add(task)
                task.add_done_callback(self._retiring.discard)

    async def order(self, key: str) -> list[tuple[str, Any]]:
        """(address, stub) pairs, the key's replica first."""
        await self._refresh()
        return [(a, self._stubs[a][0]) for a in rendezvous_order(key, list(self._stubs))]

    async def close(self) -> None:
        for task in list(self._retiring):  # shutting down: no grace for the retiring channels either
            task.cancel()
        await asyncio.gather(*self._retiring, return_exceptions=True)
        await asyncio.gather(*(ch.close() for _, ch in self._stubs.values()))
        self._stubs.clear()
