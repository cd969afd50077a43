"""A real Docker engine for the deployment test, on loopback only, cleaned up afterwards.

No Docker Hub here: the base image is a Debian bookworm rootfs from debootstrap, imported with
``docker import``; images are built offline (``--network none``) from a wheelhouse prepared on the host.
The rootfs, the wheelhouse and the engine's data root are cached under $ANYPART_DOCKER_CACHE (default
/tmp/anypart-docker-cache/<hash of the images' requirements>), so a second run only rebuilds what changed.

Disk: the engine uses overlay2 where the kernel allows it (layers shared, ~4 GB for the whole test) and
falls back to vfs (every layer and every container a full copy of its image: tens of GB). Caches of other
lock-file hashes are removed, a data root over ``CACHE_LIMIT_BYTES`` is dropped after the run, and the
test skips, saying how much it needs, when the disk cannot hold it.
"""
from __future__ import annotations

import hashlib
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import threading
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
BASE_TAG = "anypart/debian-python:bookworm"
CACHE_ROOT = pathlib.Path(os.environ.get("ANYPART_DOCKER_CACHE_ROOT", "/tmp/anypart-docker-cache"))
NEED_BYTES = {"overlay2": 10 << 30, "vfs": 40 << 30}  # free space one run needs (overlay2: 5.6 GiB measured)
CACHE_LIMIT_BYTES = 12 << 30  # a cached data root larger than this is dropped after the run
SESSION_ENGINE_ENV = "ANYPART_TEST_ENGINE"  # the exec root of the engine a test session started (SessionBuild)


def why_not() -> str | None:
    """None when an engine can be started here, else the reason."""
    for tool in ("dockerd", "docker", "docker-compose", "debootstrap"):
        if shutil.which(tool) is None:
            return f"{tool} is not installed (apt-get install docker.io docker-compose debootstrap)"
    if os.geteuid() != 0:
        return "dockerd needs root here"
    return None


def cache_dir() -> pathlib.Path:
    # keyed by what the images install (the base dependencies and the service extras), so an edit elsewhere
    # in pyproject.toml (a robot-side extra) does not throw the built layers away
    key = hashlib.sha256(_service_requirements().encode()).hexdigest()[:12]
    d = pathlib.Path(os.environ.get("ANYPART_DOCKER_CACHE", str(CACHE_ROOT / key)))
    if "ANYPART_DOCKER_CACHE" not in os.environ and CACHE_ROOT.is_dir():
        for old in CACHE_ROOT.iterdir():  # caches of an older lock file: never used again
            if old.name != key:
                shutil.rmtree(old, ignore_errors=True)
    d.mkdir(parents=True, exist_ok=True)
    return d


def du_bytes(path: pathlib.Path) -> int:
    """Bytes a tree occupies on disk (``du``: hard links and overlay layers counted once)."""
    r = subprocess.run(["du", "-sxb", str(path)], capture_output=True, text=True, timeout=600)
    return int(r.stdout.split()[0]) if r.returncode == 0 and r.stdout else 0


def gib(n: int) -> str:
    return f"{n / (1 << 30):.1f} GiB"


def run(cmd, env=None, timeout=1800, check=True, **kw):
    r = subprocess.run(cmd, env=env, timeout=timeout, capture_output=True, text=True, **kw)
    if check and r.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, cmd))} failed ({r.returncode}):\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}")
    return r



def _service_requirements() -> str:
    """The base dependencies and the service extras, as pyproject.toml lists them (one per line)."""
    import tomllib

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    extras = project["optional-dependencies"]
    return "\n".join([*project["dependencies"], *(r for e in ("detector", "segmenter", "grasp") for r in extras[e])])

def _every_cpu() -> None:
    """The engine (and so its builds and containers) may run on every CPU of the machine, not only the CPUs the
    test's pytest-xdist worker was given (tests/conftest.py): it waits on them much of the time."""
    try:
        os.sched_setaffinity(0, range(os.cpu_count() or 1))
    except (AttributeError, OSError):  # not Linux, or a cpuset that refuses: the worker's CPUs it is
        pass


class Engine:
    def __init__(self, exec_root: pathlib.Path | None = None):
        self.cache = cache_dir()
        self.exec_root = exec_root or pathlib.Path(tempfile.mkdtemp(prefix="anypart-dexec-"))
        self.sock = self.exec_root / "docker.sock"
        self.env = {**os.environ, "DOCKER_HOST": f"unix://{self.sock}", "DOCKER_BUILDKIT": "0",
                    "COMPOSE_DOCKER_CLI_BUILD": "0"}
        self.proc: subprocess.Popen | None = None
        self.driver: str | None = None

    def data_root(self, driver: str) -> pathlib.Path:
        return self.cache / f"data-{driver}"

    def start(self, timeout_s: float = 60) -> "Engine":
        """Start dockerd: overlay2 when the kernel allows it, else vfs; raise when neither starts."""
        errors = []
        for driver in ("overlay2", "vfs"):
            try:
                self._start(driver, timeout_s)
            except Exception as e:  # this driver cannot run here: try the next
                errors.append(f"{driver}: {e}")
                self._terminate()
                continue
            info = self.docker("info", "--format", "{{.Driver}}", timeout=30).stdout.strip()
            if info == driver:
                self.driver = driver
                return self
            errors.append(f"{driver}: the engine reports {info!r}")
            self._terminate()
        raise RuntimeError("; ".join(errors))

    def start_or_why(self) -> str | None:
        """Start the engine with room for one run: None, or why it cannot run here (it is then stopped)."""
        try:
            self.start()
        except Exception as e:  # no privileges, no kernel support: the engine cannot run here
            self.stop()
            return f"dockerd could not start: {e}"
        short = self.disk_shortfall()
        if short:
            self.stop()
        return short

    def _start(self, driver: str, timeout_s: float) -> None:
        data = self.data_root(driver)
        data.mkdir(exist_ok=True)
        log = open(self.exec_root / "dockerd.log", "w")
        self.proc = subprocess.Popen(
            ["dockerd", f"--storage-driver={driver}", "--bridge=none", "--iptables=false", f"--data-root={data}",
             f"--exec-root={self.exec_root}", f"--pidfile={self.exec_root / 'docker.pid'}", "-H", f"unix://{self.sock}"],
            stdout=log, stderr=subprocess.STDOUT, preexec_fn=_every_cpu)
        t_end = time.monotonic() + timeout_s
        while time.monotonic() < t_end:
            if run(["docker", "info"], env=self.env, check=False, timeout=20).returncode == 0:
                return
            if self.proc.poll() is not None:
                raise RuntimeError("dockerd exited:\n" + (self.exec_root / "dockerd.log").read_text()[-3000:])
            time.sleep(0.5)
        raise TimeoutError("dockerd did not answer")

    def disk_shortfall(self) -> str | None:
        """None when the disk can hold one run with this driver, else why not (after dropping our own cache)."""
        need = NEED_BYTES[self.driver]
        free = shutil.disk_usage(self.cache).free
        if free >= need:
            return None
        data = self.data_root(self.driver)
        cached = du_bytes(data)
        if free + cached >= need and cached:
            self._terminate()  # the cache cannot stay: drop it, then start afresh on an empty data root
            self._unmount_and_remove(data)
            self._start(self.driver, 60)
            return None
        return (f"the {self.driver} engine needs about {gib(need)} free under {self.cache}; "
                f"{gib(free)} is free (our cache holds {gib(cached)})")

    def trim_cache(self) -> None:
        """Keep the cached data root only while it stays small (call after stop())."""
        data = self.data_root(self.driver) if self.driver else None
        if data is not None and data.exists() and du_bytes(data) > CACHE_LIMIT_BYTES:
            self._unmount_and_remove(data)

    @staticmethod
    def _unmount_and_remove(path: pathlib.Path) -> None:
        mounts = [l.split()[1] for l in pathlib.Path("/proc/mounts").read_text().splitlines()
                  if len(l.split()) > 1 and l.split()[1].startswith(str(path))]
        for m in sorted(mounts, key=len, reverse=True):
            subprocess.run(["umount", m], capture_output=True, timeout=30)
        shutil.rmtree(path, ignore_errors=True)

    def _terminate(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.proc = None

    def stop(self) -> None:
        self._terminate()
        # dockerd leaves its network namespace bind-mounted under the exec root: unmount, then remove
        self._unmount_and_remove(self.exec_root)

    def docker(self, *args, timeout=1800, check=True):
        return run(["docker", *args], env=self.env, timeout=timeout, check=check)

    def has_image(self, tag: str) -> bool:
        return self.docker("image", "inspect", tag, check=False, timeout=60).returncode == 0

    def _image_id(self, tag: str) -> str:
        r = self.docker("image", "inspect", "-f", "{{.Id}}", tag, check=False, timeout=60)
        return r.stdout.strip() if r.returncode == 0 else ""

    def _label(self, tag: str, key: str) -> str:
        r = self.docker("image", "inspect", "-f", f'{{{{ index .Config.Labels "{key}" }}}}', tag, check=False,
                        timeout=60)
        return r.stdout.strip() if r.returncode == 0 else ""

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
        # complete for these requirements: a changed dependency list downloads again (into the same directory)
        stamp, wanted = wh / ".complete", _service_requirements()
        if not stamp.exists() or stamp.read_text() != wanted:
            wh.mkdir(exist_ok=True)
            run([sys.executable, "-m", "pip", "download", "-q", "-d", str(wh), "--find-links", str(dist),
                 "anypart[detector,segmenter,grasp]"], timeout=1800)
            stamp.write_text(wanted)
        return wh

    def build_all(self) -> None:
        """Build the six images; the base images get the wheelhouse as context, the services only our wheel."""
        self.base_image()
        wh = self.wheelhouse()
        ctx = pathlib.Path(tempfile.mkdtemp(prefix="anypart-ctx-"))
        try:
            for name, dirs in (("full", {"wheelhouse": wh, "dist": self.cache / "dist"}),
                               ("slim", {"dist": self.cache / "dist"})):
                shutil.copytree(ROOT / "deploy", ctx / name / "deploy")
                for sub, src in dirs.items():
                    (ctx / name / sub).mkdir()
                    for f in src.glob("*.whl"):
                        os.link(f, ctx / name / sub / f.name)
            # (tag, Dockerfile, build args, context, the image it starts FROM); each build starts as soon as its
            # parent is built, so the orchestrator builds beside base-torch and the three model services together
            builds = [("anypart/base:latest", "base.Dockerfile", {"PYTHON_IMAGE": BASE_TAG}, "full", None),
                      ("anypart/base-torch:latest", "base-torch.Dockerfile", {}, "full", "anypart/base:latest"),
                      ("anypart/orchestrator:latest", "orchestrator.Dockerfile", {}, "slim", "anypart/base:latest")]
            builds += [(f"anypart/{s}:latest", f"{s}.Dockerfile", {}, "slim", "anypart/base-torch:latest")
                       for s in ("detector", "segmenter", "grasp")]

            def build(tag, dockerfile, args, context):
                # an image whose inputs are unchanged is not built again: a cached build still sends its whole
                # context (the wheelhouse, 503 MB, twice) to the engine, which cost it about 2 CPU-minutes a session
                digest = build_inputs_digest(ctx / context, dockerfile, args, self._image_id(parent_of[tag]))
                if self._label(tag, INPUTS_LABEL) == digest:
                    return
                cmd = ["build", "--network", "none", "-q", "-t", tag, "--label", f"{INPUTS_LABEL}={digest}",
                       "-f", str(ctx / context / "deploy" / "docker" / dockerfile)]
                for k, v in args.items():
                    cmd += ["--build-arg", f"{k}={v}"]
                self.docker(*cmd, str(ctx / context), timeout=1800)

            parent_of = {b[0]: b[4] or BASE_TAG for b in builds}

            run_builds(builds, build)
            # each rebuild leaves the images it replaced behind, untagged (322 image configs in one warm cache after
            # a few dozen runs): drop them, so the cache holds what the tags use and stays that size
            self.docker("image", "prune", "-f", timeout=600)
        finally:
            shutil.rmtree(ctx, ignore_errors=True)


INPUTS_LABEL = "org.anypart.build-inputs"  # an image's label: the digest of what it was built from


def build_inputs_digest(context: pathlib.Path, dockerfile: str, args: dict, parent_id: str) -> str:
    """What an image is built from: every file of its context (by path and content; a wheelhouse wheel, whose name
    carries its version and is never rewritten, by path, size and modification time), the Dockerfile, the build
    arguments and the parent image's id. Equal digests: the build would produce what the tag already holds."""
    h = hashlib.sha256()
    h.update(json.dumps({"dockerfile": dockerfile, "args": args, "parent": parent_id}, sort_keys=True).encode())
    for f in sorted(p for p in context.rglob("*") if p.is_file()):
        rel = f.relative_to(context).as_posix()
        h.update(rel.encode() + b"\0")
        if rel.startswith("wheelhouse/"):
            st = f.stat()
            h.update(f"{st.st_size}:{st.st_mtime_ns}".encode())
        else:
            h.update(hashlib.sha256(f.read_bytes()).digest())
    return h.hexdigest()


def run_builds(builds, build) -> None:
    """Run ``build(tag, dockerfile, args, context)`` for every ``(tag, dockerfile, args, context, parent)``, each
    once its parent (None or an earlier tag) is built, independent ones concurrently; the first failure is raised
    once the builds under way have ended, and nothing that depends on a failed build starts."""
    from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait

    waiting, running, done = list(builds), {}, set()
    with ThreadPoolExecutor(max_workers=len(builds) or 1) as pool:
        while waiting or running:
            for b in [b for b in waiting if b[4] is None or b[4] in done]:
                waiting.remove(b)
                running[pool.submit(build, *b[:4])] = b[0]
            if not running:
                raise RuntimeError(f"builds whose parent is never built: {[b[0] for b in waiting]}")
            finished, _ = wait(running, return_when=FIRST_COMPLETED)
            for f in finished:
                tag = running.pop(f)
                if f.exception() is not None:
                    wait(running)
                    raise f.exception()
                done.add(tag)


class SessionBuild:
    """The engine and the six images, started when a test session starts (`pytest --prebuild-images`, as make test
    runs it; the controller's hook under pytest-xdist) in a background thread: the builds overlap the other tests,
    and the deployment test attaches (:func:`attach`) and waits only for what is left of them. Its state is a JSON
    file in the engine's exec root, which the workers find through $ANYPART_TEST_ENGINE."""

    def __init__(self):
        self.engine = Engine()
        self.state_file = self.engine.exec_root / "build.json"
        self.thread = threading.Thread(target=self._run, name="anypart-image-build", daemon=True)

    def start(self) -> "SessionBuild":
        os.environ[SESSION_ENGINE_ENV] = str(self.engine.exec_root)  # before the workers start: they inherit it
        self._write("building")
        self.thread.start()
        return self

    def _run(self) -> None:
        eng, t0 = self.engine, time.monotonic()
        why = eng.start_or_why()
        if why:
            return self._write("skip", why)
        try:
            eng.build_all()
        except Exception as e:
            return self._write("failed", f"{type(e).__name__}: {e}")
        self._write("built", build_s=round(time.monotonic() - t0, 1))

    def _write(self, state: str, why: str = "", **extra) -> None:
        tmp = self.state_file.with_suffix(".tmp")
        tmp.write_text(json.dumps({"state": state, "why": why, "driver": self.engine.driver, **extra}))
        tmp.replace(self.state_file)

    def finish(self) -> None:
        """At the session's end: a build nobody waited for is cut short (its engine stops), then the engine stops
        and its cache is trimmed."""
        if self.thread.is_alive():
            self.engine._terminate()
            self.thread.join(120)
        os.environ.pop(SESSION_ENGINE_ENV, None)
        self.engine.stop()
        self.engine.trim_cache()


def attach(timeout_s: float = 2400) -> tuple[Engine | None, dict]:
    """The engine this session's SessionBuild started, once its build has ended, and the build's state
    ({"state": built | skip | failed, "why", "driver", "build_s"}); (None, {}) when the session started none."""
    root = os.environ.get(SESSION_ENGINE_ENV)
    if not root:
        return None, {}
    state_file, t_end = pathlib.Path(root) / "build.json", time.monotonic() + timeout_s
    state = {"state": "building"}
    while time.monotonic() < t_end:
        state = json.loads(state_file.read_text()) if state_file.exists() else {"state": "building"}
        if state["state"] != "building":
            break
        time.sleep(1)
    else:
        raise TimeoutError(f"the session's image build did not end in {timeout_s:.0f} s")
    eng = Engine(exec_root=pathlib.Path(root))
    eng.driver = state.get("driver")
    return eng, state

