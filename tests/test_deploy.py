"""Deployment: compose and Kubernetes manifests validate; a real engine builds, runs, scales and fails over."""
from __future__ import annotations

import json
import os
import pathlib
import shutil
import subprocess
import time

import numpy as np
import pytest
import yaml

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEPLOY = ROOT / "deploy"
MODEL_SERVICES = ("detector", "segmenter", "grasp")


def _compose(*files):
    return ["docker-compose", *sum((["-f", str(DEPLOY / f)] for f in files), [])]


@pytest.mark.skipif(shutil.which("docker-compose") is None, reason="docker-compose is not installed")
@pytest.mark.parametrize("files", [("compose.yaml",), ("compose.yaml", "compose.gpu.yaml"), ("compose.hostnet.yaml",)])
def test_compose_config_validates(files):
    env = {**os.environ, **TOKENS}
    r = subprocess.run(_compose(*files) + ["config", "-q"], capture_output=True, text=True, timeout=60, env=env)
    assert r.returncode == 0, r.stderr


TOKENS = {"ANYPART_TOKEN": "t" * 48, "ANYPART_INTERNAL_TOKEN": "i" * 48}


@pytest.mark.skipif(shutil.which("docker-compose") is None, reason="docker-compose is not installed")
@pytest.mark.parametrize("files", [("compose.yaml",), ("compose.hostnet.yaml",)])
def test_compose_refuses_to_start_without_tokens(files, tmp_path):
    """Auth on by default: without ANYPART_TOKEN / ANYPART_INTERNAL_TOKEN compose stops, naming `anypart tokens`."""
    env = {k: v for k, v in os.environ.items() if k not in TOKENS}
    env["COMPOSE_PROJECT_NAME"] = "anypart-notokens"
    (tmp_path / "none.env").write_text("# no tokens (a deploy/.env of this checkout must not count)\n")
    r = subprocess.run(_compose(*files) + ["--env-file", str(tmp_path / "none.env"), "config", "-q"],
                       capture_output=True, text=True, timeout=60, env=env)
    assert r.returncode != 0 and "anypart tokens" in r.stderr, r.stderr


def test_every_compose_container_is_hardened_and_tokens_are_generated(tmp_path):
    from anypart.cli.tokens import write_env

    spec = yaml.safe_load((DEPLOY / "compose.yaml").read_text())["services"]
    for name, svc in spec.items():
        assert svc["read_only"] is True and svc["cap_drop"] == ["ALL"], name
        assert "no-new-privileges:true" in svc["security_opt"] and svc.get("mem_limit"), name
    env = tmp_path / ".env"
    env.write_text("ANYPART_BIND=0.0.0.0\n")  # the user's own settings stay
    a, done = write_env(env)
    assert done == "added" and oct(env.stat().st_mode & 0o777) == "0o600" and len(a["ANYPART_TOKEN"]) == 48
    assert write_env(env) == (a, "kept")
    b, done = write_env(env, force=True)
    assert done == "replaced" and b != a and "ANYPART_BIND=0.0.0.0" in env.read_text()
    assert env.read_text().count("ANYPART_TOKEN=") == 1 and a["ANYPART_TOKEN"] != a["ANYPART_INTERNAL_TOKEN"]


def test_every_health_check_names_a_module_that_exists():
    import importlib.util
    import re

    files = [*DEPLOY.glob("*.yaml"), *DEPLOY.glob("docker/*.Dockerfile"), *DEPLOY.glob("k8s/**/*.yaml")]
    named = {m for f in files for m in re.findall(r"-m\W+(anypart[\w.]*)", f.read_text())}
    assert "anypart.cluster.healthcheck" in named
    assert all(importlib.util.find_spec(m) is not None for m in named), named


def test_compose_is_scalable_and_healthy_by_construction():
    spec = yaml.safe_load((DEPLOY / "compose.yaml").read_text())
    services = spec["services"]
    assert set(services) == {"orchestrator", *MODEL_SERVICES}
    for name in MODEL_SERVICES:
        s = services[name]
        assert "ports" not in s and "container_name" not in s, f"{name} must scale: no fixed host ports or names"
        assert "anypart.cluster.healthcheck" in " ".join(s["healthcheck"]["test"])
        assert any(v.endswith(":/models:ro") for v in s["volumes"]), "weights are mounted, read-only"
    orch = services["orchestrator"]
    assert len(orch["ports"]) == 1
    assert {k: v["condition"] for k, v in orch["depends_on"].items()} == {s: "service_healthy" for s in MODEL_SERVICES}
    assert all(orch["environment"][f"ANYPART_{s.upper()}_ADDR"].startswith("dns:///") for s in MODEL_SERVICES)
    gpu = yaml.safe_load((DEPLOY / "compose.gpu.yaml").read_text())["services"]
    for name in MODEL_SERVICES:
        assert gpu[name]["deploy"]["resources"]["reservations"]["devices"][0]["capabilities"] == ["gpu"]


def test_each_image_installs_only_its_extra():
    for svc in ("orchestrator", *MODEL_SERVICES):
        text = (DEPLOY / "docker" / f"{svc}.Dockerfile").read_text()
        assert "USER anypart" in text and "HEALTHCHECK" in text and "--no-index" in text
        if svc == "orchestrator":
            assert "ARG BASE=anypart/base:latest" in text and "anypart[" not in text  # no torch
        else:
            assert f'"anypart[{svc}]"' in text and "base-torch" in text
    assert "torch" not in (DEPLOY / "docker" / "base.Dockerfile").read_text().split("pip install", 1)[1]
    for f in (DEPLOY / "docker").glob("*.Dockerfile"):  # the wheelhouse stays in build stages, out of images
        final_stage = f.read_text().rsplit("\nFROM ", 1)[-1]
        assert "wheelhouse" not in final_stage, f.name


@pytest.mark.skipif(shutil.which("kubectl") is None, reason="kubectl is not installed")
@pytest.mark.parametrize("overlay", ["cpu", "gpu"])
def test_kubernetes_overlays_render_and_are_consistent(overlay):
    r = subprocess.run(["kubectl", "kustomize", str(DEPLOY / "k8s" / "overlays" / overlay)], capture_output=True,
                       text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    docs = [d for d in yaml.safe_load_all(r.stdout) if d]
    by = {(d["kind"], d["metadata"]["name"]) for d in docs}
    for svc in MODEL_SERVICES:
        assert {("Deployment", f"anypart-{svc}"), ("Service", f"anypart-{svc}"),
                ("HorizontalPodAutoscaler", f"anypart-{svc}")} <= by
    assert ("Service", "anypart") in by and ("Deployment", "anypart-orchestrator") in by
    for d in docs:
        if d["kind"] == "Deployment":
            c = d["spec"]["template"]["spec"]["containers"][0]
            port = c["ports"][0]["containerPort"]
            pod = d["spec"]["template"]["spec"]
            assert pod["securityContext"]["runAsNonRoot"] and pod["securityContext"]["seccompProfile"]["type"] == "RuntimeDefault"
            sc = c["securityContext"]
            assert sc["readOnlyRootFilesystem"] and not sc["allowPrivilegeEscalation"] and sc["capabilities"]["drop"] == ["ALL"]
            assert not c["image"].endswith(":latest") and ":" in c["image"]
            assert c["resources"]["limits"]["memory"]
            env = {e["name"]: e for e in c["env"]}
            assert "optional" not in str(env["ANYPART_TOKEN"]), "the token secret is required"
            if d["metadata"]["name"] == "anypart-orchestrator":  # TLS, probed on its loopback port inside the pod
                assert env["ANYPART_TLS_CERT"]["value"] and env["ANYPART_TLS_KEY"]["value"]
                lo = env["ANYPART_LOOPBACK_PORT"]["value"]
                for probe in (c["readinessProbe"], c["livenessProbe"]):
                    assert probe["exec"]["command"][-1] == f"127.0.0.1:{lo}"
            else:
                assert c["readinessProbe"]["grpc"]["port"] == port and c["livenessProbe"]["grpc"]["port"] == port
            gpu = c["resources"].get("limits", {}).get("nvidia.com/gpu")
            model = d["metadata"]["name"] != "anypart-orchestrator"
            assert (gpu == 1) == (overlay == "gpu" and model)
        if d["kind"] == "Service" and d["metadata"]["name"] != "anypart":
            assert d["spec"]["clusterIP"] == "None"  # headless: clients balance across pods
        if d["kind"] == "HorizontalPodAutoscaler":
            assert (("Deployment", d["spec"]["scaleTargetRef"]["name"]) in by)
    assert not [d for d in docs if d["kind"] == "Secret"], "no token ships in the manifests"
    components = {d["metadata"]["labels"]["app.kubernetes.io/component"] for d in docs if d["kind"] == "Deployment"}
    pdbs = {d["spec"]["selector"]["matchLabels"]["app.kubernetes.io/component"] for d in docs
            if d["kind"] == "PodDisruptionBudget"}
    assert pdbs == components
    covered = set()
    for d in docs:
        if d["kind"] == "NetworkPolicy" and "Ingress" in d["spec"]["policyTypes"]:
            sel = d["spec"]["podSelector"]
            covered |= {sel["matchLabels"]["app.kubernetes.io/component"]} if "matchLabels" in sel else \
                set(sel["matchExpressions"][0]["values"])
    assert covered == components


# ------------------------------------------------------------------------------------------ real engine
def _wait(pred, timeout_s, what):
    t_end = time.monotonic() + timeout_s
    while time.monotonic() < t_end:
        try:
            if pred():
                return
        except Exception:
            pass
        time.sleep(1)
    raise TimeoutError(what)


@pytest.mark.docker
@pytest.mark.slow
@pytest.mark.timeout(3000)
def test_compose_up_scale_and_failover_on_a_real_engine(tmp_path, mug_scene):
    from tests import docker_engine, hf_tiny

    reason = docker_engine.why_not()
    if reason:
        pytest.skip(reason)
    from anypart.client import AnyPartClient
    from anypart.errors import Unauthenticated
    from anypart.grasp.backends.contact_graspnet.backend import checkpoint_path
    from anypart.cluster.launcher import free_port

    t0 = time.monotonic()
    eng, built = docker_engine.attach()  # the engine and images make test started building with the session
    owned = eng is None
    if owned:
        eng = docker_engine.Engine()
        why = eng.start_or_why()
        if why:
            pytest.skip(why)
    elif built["state"] == "skip":
        pytest.skip(built["why"])
    elif built["state"] == "failed":
        pytest.fail(f"the session's image build failed: {built['why']}")
    project = ["-p", "anypartit"]
    files = _compose("compose.hostnet.yaml")
    models = tmp_path / "models"
    try:
        if owned:
            eng.build_all()
        built_s = time.monotonic() - t0 if owned else built["build_s"]
        waited_s = time.monotonic() - t0
        hf_tiny.owl(str(models / "owlv2-b16-ensemble"), "owlv2")  # tiny random weights, the real loading path
        hf_tiny.clipseg(str(models / "clipseg"))
        (models / "contact-graspnet").mkdir(parents=True)
        shutil.copy(checkpoint_path(), models / "contact-graspnet" / "current.pth")
        subprocess.run(["chmod", "-R", "a+rX", str(tmp_path)], check=True)
        port = free_port(outside_ephemeral=True)  # no other test server can take it before compose binds it
        env = {**eng.env, **TOKENS, "ANYPART_MODELS": str(models), "ANYPART_PORT": str(port)}
        compose = files + project

        def dc(*args, timeout=600):
            return docker_engine.run(compose + list(args), env=env, timeout=timeout, cwd=str(ROOT))

        dc("up", "-d", "--no-build")
        addr = f"127.0.0.1:{port}"
        _wait(lambda: AnyPartClient(addr).health() == "SERVING", 600, "orchestrator healthy")
        s = mug_scene
        mask = s.mask("handle")
        with AnyPartClient(addr, timeout_s=120) as c:  # no token: refused
            with pytest.raises(Unauthenticated):
                c.grasp_part(s.rgb, s.depth, s.K, "mug, handle", mask=mask)
        with AnyPartClient(addr, timeout_s=120, token=TOKENS["ANYPART_TOKEN"]) as c:
            infos = {b.stage: b for b in c.list_backends()}
            assert all(infos[st].loaded for st in MODEL_SERVICES), infos
            assert infos["grasp"].name == "contact-graspnet"
            assert len(c.grasp_part(s.rgb, s.depth, s.K, "mug, handle", mask=mask).grasps) >= 1
        dc("up", "-d", "--no-build", "--no-recreate", "--scale", "grasp=2")

        def grasp_containers():
            out = eng.docker("ps", "--filter", "label=com.docker.compose.project=anypartit", "--filter",
                             "label=com.docker.compose.service=grasp", "--format", "{{.ID}} {{.Status}}").stdout
            return [l.split()[0] for l in out.splitlines() if "(healthy)" in l]

        _wait(lambda: len(grasp_containers()) == 2, 600, "two healthy grasp replicas")
        with AnyPartClient(addr, timeout_s=120, token=TOKENS["ANYPART_TOKEN"]) as c:
            for _ in range(3):
                assert len(c.grasp_part(s.rgb, s.depth, s.K, "mug, handle", mask=mask).grasps) >= 1
            eng.docker("stop", "-t", "5", grasp_containers()[0])
            res = c.grasp_part(s.rgb, s.depth, s.K, "mug, handle", mask=mask)  # the other replica answers
            assert len(res.grasps) >= 1
        print(json.dumps({"driver": eng.driver, "build_s": round(built_s, 1), "session_build": not owned,
                          "waited_for_build_s": round(waited_s, 1), "total_s": round(time.monotonic() - t0, 1),
                          "data_root_gib": round(docker_engine.du_bytes(eng.data_root(eng.driver)) / (1 << 30), 2)}))
    finally:
        docker_engine.run(files + project + ["down", "-v", "--remove-orphans"],
                          env={**eng.env, **TOKENS, "ANYPART_MODELS": str(models)}, check=False, timeout=300,
                          cwd=str(ROOT))
        eng.docker("container", "prune", "-f", check=False, timeout=120)
        if owned:  # else the session stops its engine (tests/conftest.py)
            eng.stop()
            eng.trim_cache()


def test_engine_says_how_much_disk_it_needs(monkeypatch, tmp_path):
    """Short of disk (and nothing of ours to drop), the real-engine test is skipped with the figures."""
    from collections import namedtuple

    from tests import docker_engine

    monkeypatch.setenv("ANYPART_DOCKER_CACHE", str(tmp_path / "cache"))
    eng = docker_engine.Engine()
    eng.driver = "vfs"
    usage = namedtuple("usage", "total used free")
    monkeypatch.setattr(docker_engine.shutil, "disk_usage", lambda p: usage(100 << 30, 95 << 30, 5 << 30))
    why = eng.disk_shortfall()
    assert why and "40.0 GiB" in why and "5.0 GiB is free" in why
    eng.driver = "overlay2"
    monkeypatch.setattr(docker_engine.shutil, "disk_usage", lambda p: usage(100 << 30, 80 << 30, 20 << 30))
    assert eng.disk_shortfall() is None
    eng.stop()


def test_image_builds_start_when_their_parent_is_built_and_stop_at_a_failure():
    """The real-engine test's build order (docker_engine.run_builds): siblings at once, children after parents."""
    import threading

    from tests import docker_engine

    log, lock, both = [], threading.Lock(), threading.Barrier(2, timeout=10)

    def build(tag, dockerfile, args, context):
        with lock:
            log.append(("start", tag))
        if tag in ("torch", "orch"):
            both.wait()  # returns only when the two siblings run at the same time
        if tag == "bad":
            raise RuntimeError("bad failed")
        with lock:
            log.append(("end", tag))

    tree = [("base", "", {}, "", None), ("torch", "", {}, "", "base"), ("orch", "", {}, "", "base"),
            ("det", "", {}, "", "torch"), ("seg", "", {}, "", "torch")]
    docker_engine.run_builds(tree, build)
    for child, parent in (("torch", "base"), ("orch", "base"), ("det", "torch"), ("seg", "torch")):
        assert log.index(("end", parent)) < log.index(("start", child))
    log.clear()
    with pytest.raises(RuntimeError, match="bad failed"):
        docker_engine.run_builds([("bad", "", {}, "", None), ("after", "", {}, "", "bad")], build)
    assert ("start", "after") not in log


def test_the_deployment_test_waits_for_the_sessions_image_build_and_takes_its_engine(monkeypatch, tmp_path):
    """make test builds the images from the session's start (docker_engine.SessionBuild); the test attaches to that
    engine once the build's state is no longer `building`, and without a session build it starts its own."""
    import json
    import threading

    from tests import docker_engine

    monkeypatch.delenv(docker_engine.SESSION_ENGINE_ENV, raising=False)
    assert docker_engine.attach() == (None, {})
    monkeypatch.setenv("ANYPART_DOCKER_CACHE", str(tmp_path / "cache"))
    monkeypatch.setenv(docker_engine.SESSION_ENGINE_ENV, str(tmp_path))
    state = tmp_path / "build.json"
    state.write_text(json.dumps({"state": "building", "why": "", "driver": None}))
    done = {"state": "built", "why": "", "driver": "overlay2", "build_s": 12.5}
    later = threading.Timer(1.5, lambda: state.write_text(json.dumps(done)))
    later.start()
    t0 = time.monotonic()
    eng, built = docker_engine.attach(timeout_s=30)
    assert time.monotonic() - t0 >= 1.0 and built == done
    assert eng.exec_root == tmp_path and eng.driver == "overlay2" and str(tmp_path / "docker.sock") in eng.env["DOCKER_HOST"]
    state.write_text(json.dumps({"state": "building", "why": "", "driver": None}))
    with pytest.raises(TimeoutError):
        docker_engine.attach(timeout_s=1.5)


def test_an_image_is_built_again_exactly_when_what_it_is_built_from_changed(tmp_path):
    """The session's build skips an image whose label holds the digest of its inputs: the digest moves with a
    context file's content, a wheelhouse wheel's size or time, the Dockerfile, an argument and the parent's id, and
    with nothing else."""
    import os

    from tests.docker_engine import build_inputs_digest

    (tmp_path / "deploy").mkdir()
    (tmp_path / "wheelhouse").mkdir()
    (tmp_path / "deploy" / "x.Dockerfile").write_text("FROM a\n")
    (tmp_path / "wheelhouse" / "torch-2.whl").write_bytes(b"w" * 10)

    def d(**k):
        return build_inputs_digest(tmp_path, k.get("df", "x.Dockerfile"), k.get("args", {}), k.get("parent", "sha:1"))

    first = d()
    assert d() == first  # nothing changed
    assert len({first, d(df="y.Dockerfile"), d(args={"A": "1"}), d(parent="sha:2")}) == 4
    (tmp_path / "deploy" / "x.Dockerfile").write_text("FROM b\n")
    changed = d()
    assert changed != first
    whl = tmp_path / "wheelhouse" / "torch-2.whl"
    os.utime(whl, ns=(1, 1))
    assert d() != changed
    whl.write_bytes(b"w" * 11)
    assert len({first, changed, d()}) == 3
