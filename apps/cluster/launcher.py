"""Run the whole cluster on loopback as four local processes (the embedded default, no Docker)."""
from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field

import grpc

from anypart.serving.shm import SHM_DIR_ENV
from anypart.services import DEFAULT_PORTS, PARENT_PID_ENV, check_address, describe

_SHM_USERS = ("orchestrator", "grasp")  # the servers that hand depth frames through shared memory


_SHM_ROOT = "/dev/shm"
_SHM_PREFIX = "anypart-shm-"  # + the launcher's pid + "-" + mkdtemp's random part


def _private_shm_dir() -> str | None:
    """A new mode-0700 directory under /dev/shm (tmpfs) for this cluster's frames, after removing the ones of this
    user's launchers that died without stopping (SIGKILL); None where there is no /dev/shm."""
    if not (os.path.isdir(_SHM_ROOT) and os.access(_SHM_ROOT, os.W_OK)):
        return None
    remove_orphaned_shm_dirs()
    return tempfile.mkdtemp(prefix=f"{_SHM_PREFIX}{os.getpid()}-", dir=_SHM_ROOT)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process
        return True
    return True


def remove_orphaned_shm_dirs(root: str = _SHM_ROOT) -> list[str]:
    """Remove this user's launcher directories whose launcher process is gone; the paths removed."""
    removed = []
    for name in os.listdir(root):
        pid = name[len(_SHM_PREFIX):].split("-", 1)[0]
        path = os.path.join(root, name)
        if not (name.startswith(_SHM_PREFIX) and pid.isdigit()) or _alive(int(pid)):
            continue
        try:
            if os.lstat(path).st_uid != os.getuid() or os.path.islink(path):
                continue
        except FileNotFoundError:
            continue
        shutil.rmtree(path, ignore_errors=True)
        removed.append(path)
    return removed


def _peak_rss_mb(pid: int) -> float | None:
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        return None
    return None


def free_port(host: str = "127.0.0.1", outside_ephemeral: bool = False) -> int:
    """A port free now on ``host``. ``outside_ephemeral``: one below the kernel's ephemeral range
    (``/proc/sys/net/ipv4/ip_local_port_range``), which no other process's port-0 bind can take in the meantime,
    for a server that binds it later (a container, a restarted process): a port from the range was seen taken by a
    test server of another pytest worker before a compose deployment bound it."""
    if outside_ephemeral:
        import random

        try:
            with open("/proc/sys/net/ipv4/ip_local_port_range") as f:
                first = int(f.read().split()[0])
        except (OSError, ValueError, IndexError):
            first = 32768
        rng = random.Random()
        for _ in range(200):
            port = rng.randrange(max(1024, first - 16384), first)
            with socket.socket() as s:
                try:
                    s.bind((host, port))
                except OSError:
                    continue
                return port
    with socket.socket() as s:
        s.bind((host, 0))
        return s.getsockname()[1]


@dataclass
class Proc:
    service: str
    address: str
    popen: subprocess.Popen
    log_path: str
    status: str = "STARTING"
    message: str = ""
    args: list[str] = field(default_factory=list)  # the service's own arguments (for a restart)
    restarts: int = 0


@dataclass
class LocalCluster:
    """Four ``anypart serve`` processes; ``start()`` waits until each is SERVING or says why not."""

    detector: str | None = None
    segmenter: str | None = None
    grasp: str | None = None
    port: int = DEFAULT_PORTS["orchestrator"]
    host: str = "127.0.0.1"
    ephemeral: bool = False  # pick free ports for the internal services (tests, demo)
    grasp_replicas: int = 1  # grasp servers; more than one: the orchestrator round-robins over them (ipv4: target)
    env: dict[str, str] = field(default_factory=dict)
    extra_args: dict[str, list[str]] = field(default_factory=dict)
    procs: dict[str, Proc] = field(default_factory=dict)
    log_dir: str = field(default_factory=lambda: tempfile.mkdtemp(prefix="anypart-logs-"))
    # depth from the orchestrator to the grasp servers through a private /dev/shm directory (anypart.serving.shm),
    # removed at stop; False, or no /dev/shm: over the socket. An ANYPART_SHM_DIR in ``env`` is used as given.
    shared_memory: bool = True
    shm_dir: str | None = None  # the directory in use (set by start)

    def peak_rss_mb(self) -> dict[str, float | None]:
        """Each server process's peak resident memory so far (VmHWM), MB; None where it cannot be read."""
        return {name: _peak_rss_mb(p.popen.pid) for name, p in self.procs.items()}

    @property
    def address(self) -> str:
        return self.procs["orchestrator"].address

    def _spawn(self, service: str, port: int, args: list[str], name: str | None = None) -> Proc:
        """Start one server; ``port`` 0: the server binds a free port itself and writes it to a port file
        (:meth:`_bound_address` reads it), so no other process can take it between the choice and the bind."""
        stem = os.path.join(self.log_dir, (name or service).replace("#", "-"))
        log_path = stem + ".log"
        port_args = ["--port", str(port)] + (["--port-file", stem + ".port"] if port == 0 else [])
        cmd = [sys.executable, "-m", "anypart.cli", "serve", service, *port_args, "--host", self.host, *args,
               *self.extra_args.get(service, [])]
        env = {**os.environ, **self.env}
        env.pop("ANYPART_REUSE_PORT", None)  # never share a port with another cluster
        if SHM_DIR_ENV not in self.env:  # only this cluster's own directory, never one inherited from the shell
            env.pop(SHM_DIR_ENV, None)
            if self.shm_dir and service in _SHM_USERS:
                env[SHM_DIR_ENV] = self.shm_dir
        log = open(log_path, "a")
        # a session of its own (signals to the terminal's group do not reach it twice); no preexec_fn: Python code
        # between fork and exec, with this process's gRPC fork handlers active, crashed a child before its exec
        # (gRPC's poller restarted on an fd that close_fds had closed: grpc/grpc#43055). The server arranges to
        # end with this process itself (PARENT_PID_ENV, anypart.cluster.serve.die_with_parent).
        env[PARENT_PID_ENV] = str(os.getpid())
        if port == 0 and os.path.exists(stem + ".port"):
            os.unlink(stem + ".port")
        popen = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True)
        log.close()
        return Proc(service, f"{self.host}:{port}", popen, log_path, args=args)

    def _bound_address(self, name: str, t_end: float) -> str:
        """Wait for a server spawned with port 0 to write the port it bound; its address (host:port)."""
        p = self.procs[name]
        path = p.log_path[:-len(".log")] + ".port"
        while not os.path.exists(path):
            if p.popen.poll() is not None:
                raise RuntimeError(f"{name} exited with {p.popen.returncode} before binding; log {p.log_path}:\n"
                                   + open(p.log_path).read()[-3000:])
            if time.monotonic() > t_end:
                raise TimeoutError(f"{name} bound no port in time; log {p.log_path}")
            time.sleep(0.05)
        with open(path) as f:
            p.address = f"{self.host}:{int(f.read())}"
        return p.address

    def supervise(self) -> list[tuple[str, int]]:
        """Restart every server that exited, on its port; returns (service, exit code) of each restarted."""
        out = []
        for name, p in list(self.procs.items()):
            code = p.popen.poll()
            if code is None:
                continue
            port = int(p.address.rsplit(":", 1)[1])
            self.procs[name] = self._spawn(p.service, port, p.args, name)
            self.procs[name].restarts = p.restarts + 1
            out.append((name, code))
        return out

    def start(self, timeout_s: float = 180.0) -> "LocalCluster":
        if self.shared_memory and SHM_DIR_ENV not in self.env and self.shm_dir is None:
            self.shm_dir = _private_shm_dir()
        # ephemeral: every server binds port 0 itself and reports the port (no race with other processes)
        ports = {s: (0 if self.ephemeral else p) for s, p in DEFAULT_PORTS.items()}
        if self.port:
            ports["orchestrator"] = self.port
        t_end = time.monotonic() + timeout_s
        try:
            for service, backend in (("detector", self.detector), ("segmenter", self.segmenter), ("grasp", self.grasp)):
                args = ["--backend", backend] if backend else []
                self.procs[service] = self._spawn(service, ports[service], args)
            for k in range(2, self.grasp_replicas + 1):  # further replicas on their own free ports
                self.procs[f"grasp#{k}"] = self._spawn("grasp", 0, self.procs["grasp"].args, f"grasp#{k}")
            for name, p in self.procs.items():  # the model servers bind before they load: this is quick
                if p.address.endswith(":0"):
                    self._bound_address(name, t_end)
            grasp_addrs = [p.address for p in self.procs.values() if p.service == "grasp"]
            grasp_target = grasp_addrs[0] if len(grasp_addrs) == 1 else "ipv4:" + ",".join(grasp_addrs)
            self.procs["orchestrator"] = self._spawn("orchestrator", ports["orchestrator"], [
                "--detector-addr", self.procs["detector"].address, "--segmenter-addr", self.procs["segmenter"].address,
                "--grasp-addr", grasp_target])
            if ports["orchestrator"] == 0:
                self._bound_address("orchestrator", t_end)
            self._wait(max(1.0, t_end - time.monotonic()))
        except BaseException:
            self.stop()
            raise
        return self

    def _wait(self, timeout_s: float) -> None:
        t_end = time.monotonic() + timeout_s
        pending = set(self.procs)
        while pending:
            for name in list(pending):
                p = self.procs[name]
                if p.popen.poll() is not None:
                    raise RuntimeError(f"{name} exited with {p.popen.returncode}; log {p.log_path}:\n"
                                       + open(p.log_path).read()[-3000:])
                p.status = check_address(p.address, timeout=0.5)
                if p.status == "SERVING":
                    pending.discard(name)
                elif p.status == "NOT_SERVING" and p.service != "orchestrator":
                    try:
                        info = describe(p.service, p.address)
                    except grpc.RpcError:
                        continue
                    if info.message:  # it tried to load and cannot: serving stays off, say why
                        p.message = info.message
                        pending.discard(name)
            if pending and time.monotonic() > t_end:
                raise TimeoutError(f"not healthy after {timeout_s:.0f} s: {sorted(pending)}; logs in {self.log_dir}")
            if pending:
                time.sleep(0.2)

    def stop(self, grace_s: float = 5.0) -> None:
        for p in self.procs.values():
            if p.popen.poll() is None:
                p.popen.send_signal(signal.SIGTERM)
        t_end = time.monotonic() + grace_s
        for p in self.procs.values():
            try:
                p.popen.wait(max(0.1, t_end - time.monotonic()))
            except subprocess.TimeoutExpired:
                p.popen.kill()
                p.popen.wait()
        if self.shm_dir is not None:  # our own directory: frames of calls cut short go with it
            shutil.rmtree(self.shm_dir, ignore_errors=True)
            self.shm_dir = None

    def __enter__(self) -> "LocalCluster":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()
