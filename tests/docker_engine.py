"""A real Docker engine for the deployment test, on loopback only, cleaned up afterwards.

No Docker Hub here: the base image is a Debian bookworm rootfs from debootstrap, imported with
``docker import``; images are built offline (``--network none``) from a wheelhouse prepared on the host.
The rootfs, the wheelhouse and the engine's data root are cached under $ANYPART_DOCKER_CACHE (default
/tmp/anypart-docker-cache/<hash of pyproject.toml>), so a second run only rebuilds what changed.
"""
from __future__ import annotations

import hashlib
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
BASE_TAG = "anypart/debian-python:bookworm"


def why_not() -> str | None:
    """None when an engine can be started here, else the reason."""
    for tool in ("dockerd", "docker", "docker-compose", "debootstrap"):
        if shutil.which(tool) is None:
            return f"{tool} is not installed (apt-get install docker.io docker-compose debootstrap)"
    if os.geteuid() != 0:
        return "dockerd needs root here"
    return None


def cache_dir() -> pathlib.Path:
    key = hashlib.sha256((ROOT / "pyproject.toml").read_bytes()).hexdigest()[:12]
    d = pathlib.Path(os.environ.get("ANYPART_DOCKER_CACHE", f"/tmp/anypart-docker-cache/{key}"))
    d.mkdir(parents=True, exist_ok=True)
    return d


def run(cmd, env=None, timeout=1800, check=True, **kw):
    r = subprocess.run(cmd, env=env, timeout=timeout, capture_output=True, text=True, **kw)
    if check and r.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, cmd))} failed ({r.returncode}):\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}")
    return r


class Engine:
    def __init__(self):
        self.cache = cache_dir()
        self.exec_root = pathlib.Path(tempfile.mkdtemp(prefix="anypart-dexec-"))
        self.sock = self.exec_root / "docker.sock"
        self.env = {**os.environ, "DOCKER_HOST": f"unix://{self.sock}", "DOCKER_BUILDKIT": "0",
                    "COMPOSE_DOCKER_CLI_BUILD": "0"}
        self.proc: subprocess.Popen | None = None

    def start(self, timeout_s: float = 60) -> "Engine":
        data = self.cache / "data"
        data.mkdir(exist_ok=True)
        log = open(self.exec_root / "dockerd.log", "w")
        self.proc = subprocess.Popen(
            ["dockerd", "--storage-driver=vfs", "--bridge=none", "--iptables=false", f"--data-root={data}",
             f"--exec-root={self.exec_root}", f"--pidfile={self.exec_root / 'docker.pid'}", "-H", f"unix://{self.sock}"],
            stdout=log, stderr=subprocess.STDOUT)
        t_end = time.monotonic() + timeout_s
        while time.monotonic() < t_end:
            if run(["docker", "info"], env=self.env, check=False, timeout=20).returncode == 0:
                return self
            if self.proc.poll() is not None:
                raise RuntimeError("dockerd exited:\n" + (self.exec_root / "dockerd.log").read_text()[-3000:])
            time.sleep(0.5)
        raise TimeoutError("dockerd did not answer")

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        # dockerd leaves its network namespace bind-mounted under the exec root: unmount, then remove
        netns = self.exec_root / "netns"
        for ns in netns.glob("*") if netns.is_dir() else []:
            subprocess.run(["umount", str(ns)], capture_output=True, timeout=30)
        shutil.rmtree(self.exec_root, ignore_errors=True)

    def docker(self, *args, timeout=1800, check=True):
        return run(["docker", *args], env=self.env, timeout=timeout, check=check)

    def has_image(self, tag: str) -> bool:
        return self.docker("image", "inspect", tag, check=False, timeout=60).returncode == 0

    # ---------------------------------------------------------------- images
    def base_image(self) -> None:
        if self.has_image(BASE_TAG):
            return
        rootfs = self.cache / "rootfs"
        if not (rootfs / "usr" / "bin" / "python3").exists():
            shutil.rmtree(rootfs, ignore_errors=True)
            run(["debootstrap", "--variant=minbase", "--include=python3,python3-venv,ca-certificates", "bookworm",
                 str(rootfs), "http://deb.debian.org/debian"], timeout=900)
        tar = subprocess.Popen(["tar", "-C", str(rootfs), "-c", "."], stdout=subprocess.PIPE)
        r = subprocess.run(["docker", "import", "-", BASE_TAG], stdin=tar.stdout, env=self.env, capture_output=True,
                           text=True, timeout=900)
        tar.wait()
        if r.returncode != 0:
            raise RuntimeError(f"docker import failed: {r.stderr}")

    def wheelhouse(self) -> pathlib.Path:
        """Our wheel (with the generated protocol code) and every dependency of the service extras."""
        wh = self.cache / "wheelhouse"
        dist = self.cache / "dist"
        shutil.rmtree(dist, ignore_errors=True)
        # a reproducible wheel (fixed timestamps): unchanged sources keep the image layers cached
        run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", str(dist),
             str(ROOT)], env={**os.environ, "SOURCE_DATE_EPOCH": "315532800"}, timeout=600)
        stamp = wh / ".complete"
        if not stamp.exists():
            wh.mkdir(exist_ok=True)
            run([sys.executable, "-m", "pip", "download", "-q", "-d", str(wh), "--find-links", str(dist),
                 "anypart[detector,segmenter,grasp]"], timeout=1800)
            stamp.touch()
        return wh

    def build_all(self) -> None:
        self.base_image()
        wh = self.wheelhouse()
        ctx = pathlib.Path(tempfile.mkdtemp(prefix="anypart-ctx-"))
        try:
            shutil.copytree(ROOT / "deploy", ctx / "deploy")
            for name, src in (("wheelhouse", wh), ("dist", self.cache / "dist")):
                (ctx / name).mkdir()
                for f in src.glob("*.whl"):
                    os.link(f, ctx / name / f.name)
            builds = [("anypart/base:latest", "base.Dockerfile", {"PYTHON_IMAGE": BASE_TAG}),
                      ("anypart/base-torch:latest", "base-torch.Dockerfile", {})]
            builds += [(f"anypart/{s}:latest", f"{s}.Dockerfile", {}) for s in
                       ("orchestrator", "detector", "segmenter", "grasp")]
            for tag, dockerfile, args in builds:
                cmd = ["build", "--network", "none", "-q", "-t", tag, "-f", str(ctx / "deploy" / "docker" / dockerfile)]
                for k, v in args.items():
                    cmd += ["--build-arg", f"{k}={v}"]
                self.docker(*cmd, str(ctx), timeout=1800)
        finally:
            shutil.rmtree(ctx, ignore_errors=True)
