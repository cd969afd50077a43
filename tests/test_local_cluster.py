"""`anypart up`'s launcher: four real server processes on loopback, then `anypart grasp --json` on a real depth image."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import cv2
import numpy as np
import pytest

from anypart.cluster.launcher import LocalCluster


@pytest.fixture(scope="module")
def local_cluster():
    c = LocalCluster("synthetic", "synthetic", None, port=0,
                     ephemeral=True, env={"HF_HUB_OFFLINE": "1"})
    c.start(timeout_s=120)
    yield c
    c.stop()


def test_all_four_processes_serve(local_cluster):
    assert {p.status for p in local_cluster.procs.values()} == {"SERVING"}


def test_each_server_binds_its_own_free_port(local_cluster):
    """Ports are not chosen by the launcher and bound later (another process could take one in between): each
    server binds port 0 and reports the port it got, which is the address the cluster uses."""
    for name, p in local_cluster.procs.items():
        with open(f"/proc/{p.popen.pid}/cmdline", "rb") as f:
            argv = f.read().split(b"\0")
        assert argv[argv.index(b"--port") + 1] == b"0", name
        port = int(p.address.rsplit(":", 1)[1])
        with open(p.log_path[:-len(".log")] + ".port") as f:
            assert port > 0 and int(f.read()) == port, name


def test_each_server_sets_its_thread_budget_and_allocator(local_cluster):
    from anypart.serving.threads import available_cpus

    logs = {name: open(p.log_path).read() for name, p in local_cluster.procs.items()}
    assert "thread budget: 1 compute, 1 BLAS" in logs["orchestrator"]
    for name in ("detector", "segmenter", "grasp"):  # the synthetic mocks name no preference: every CPU
        assert f"thread budget: {available_cpus()} compute, 1 BLAS" in logs[name], logs[name][-500:]
    for name, log in logs.items():  # and its allocator settings (anypart.serving.memory): the orchestrator
        # returns frames to the kernel, the model servers keep their arrays
        want = ("glibc mmap threshold 128 KiB, trim threshold 128 KiB" if name == "orchestrator"
                else "glibc mmap threshold 32 MiB, trim threshold 256 MiB")
        assert f"allocator: {want}" in log, (name, log[-500:])


def test_depth_reaches_the_grasp_server_through_the_clusters_private_shared_memory(local_cluster, mug_scene):
    from anypart.client import AnyPartClient
    from anypart.serving.shm import SHM_DIR_ENV

    d = local_cluster.shm_dir
    assert d and d.startswith("/dev/shm/") and os.stat(d).st_mode & 0o777 == 0o700
    for name, p in local_cluster.procs.items():  # only the two servers that hand frames over get it
        with open(f"/proc/{p.popen.pid}/environ", "rb") as f:
            env = dict(e.split(b"=", 1) for e in f.read().split(b"\0") if b"=" in e)
        assert env.get(SHM_DIR_ENV.encode()) == (d.encode() if name in ("orchestrator", "grasp") else None), name
    s = mug_scene
    with AnyPartClient(local_cluster.address) as c:
        for mask in (s.mask("handle"), None):  # one inline PredictGrasps; PrepareScene then PredictGrasps
            assert len(c.grasp_part_raw(AnyPartClient.build_request(s.rgb, s.depth, s.K, "mug, handle", mask=mask,
                                                                    top_k=3)).grasps) == 3
    assert os.listdir(d) == []  # each frame removed when its call returned
    assert "shared memory" not in open(local_cluster.procs["orchestrator"].log_path).read()  # no fallback


def test_cli_grasp_json_on_a_real_depth_png(local_cluster, mug_scene, tmp_path):
    s = mug_scene
    rgb, depth, mask = tmp_path / "rgb.png", tmp_path / "depth.png", tmp_path / "mask.png"
    cv2.imwrite(str(rgb), cv2.cvtColor(s.rgb, cv2.COLOR_RGB2BGR))
    cv2.imwrite(str(depth), np.round(s.depth * 1000).astype(np.uint16))  # 16-bit millimetres
    cv2.imwrite(str(mask), s.mask("handle").astype(np.uint8) * 255)
    out = tmp_path / "overlay.png"
    cmd = [sys.executable, "-m", "anypart.cli", "grasp", "--server", local_cluster.address, "--rgb", str(rgb),
           "--depth", str(depth), "--intrinsics", f"{s.K.fx},{s.K.fy},{s.K.cx},{s.K.cy}", "--prompt", "mug, handle",
           "--mask", str(mask), "--json", "--out", str(out)]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    res = json.loads(r.stdout.strip().splitlines()[-1])
    assert res["grasps"] and res["box"] is None and "predict_grasps" in res["timings_ms"]
    from anypart.grasps import GraspSet, matrix_from_quat
    from tests.true_geometry import check_grasps

    for g in res["grasps"]:
        assert 0 < g["width"] <= 0.08
        assert abs(np.linalg.norm(g["quaternion"]) - 1) < 1e-6
    poses = np.stack([np.eye(4)] * len(res["grasps"]))
    for T, g in zip(poses, res["grasps"]):
        T[:3, :3], T[:3, 3] = matrix_from_quat(g["quaternion"]), g["position"]
    # the hand out of every true body, the handle between the fingers (the printed JSON, camera frame)
    check_grasps(s, GraspSet(poses, np.array([g["width"] for g in res["grasps"]]), np.ones(len(poses)),
                             np.zeros((len(poses), 2, 3))), "handle")
    assert out.exists() and cv2.imread(str(out)).shape == s.rgb.shape


def test_cli_grasp_with_perception_and_not_found(local_cluster, mug_scene, tmp_path):
    s = mug_scene
    rgb, depth = tmp_path / "rgb.png", tmp_path / "depth.npy"
    cv2.imwrite(str(rgb), cv2.cvtColor(s.rgb, cv2.COLOR_RGB2BGR))
    np.save(depth, s.depth)
    base = [sys.executable, "-m", "anypart.cli", "grasp", "--server", local_cluster.address, "--rgb", str(rgb),
            "--depth", str(depth), "--intrinsics", f"{s.K.fx},{s.K.fy},{s.K.cx},{s.K.cy}", "--json"]
    r = subprocess.run(base + ["--prompt", "mug, handle"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout.strip().splitlines()[-1])["box"] is not None
    r = subprocess.run(base + ["--prompt", "banana, peel"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "NOT_FOUND" in r.stderr


def test_models_list_runs_without_weights():
    r = subprocess.run([sys.executable, "-m", "anypart.cli", "models", "list", "--json"], capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    rows = {x["name"]: x for x in json.loads(r.stdout)}
    assert rows["antipodal"]["weights_present"] and not rows["owlv2-b16-ensemble"]["weights_present"]


def test_models_list_never_cuts_a_name_in_a_narrow_pipe():
    env = {**os.environ, "COLUMNS": "50"}
    r = subprocess.run([sys.executable, "-m", "anypart", "models", "list"], capture_output=True, text=True,
                       timeout=120, env=env)
    assert r.returncode == 0, r.stderr
    rows = json.loads(subprocess.run([sys.executable, "-m", "anypart", "models", "list", "--json"],
                                     capture_output=True, text=True, timeout=120).stdout)
    cells = {c.strip() for line in r.stdout.splitlines() for c in line.split("│")}
    assert "…" not in r.stdout
    assert all(row["name"] in cells for row in rows), [row["name"] for row in rows if row["name"] not in cells]


def test_orchestrator_never_imports_torch():
    code = ("import sys; import anypart.orchestrator.server, anypart.client, anypart.cluster.launcher, anypart.cli; "
            "assert 'torch' not in sys.modules, 'torch imported'; print('ok')")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and "ok" in r.stdout, r.stderr


def test_listing_the_models_loads_no_torch():
    """`anypart models list` reads which weights are here from the files (anypart.lite.head_files), loading none."""
    code = ("import sys; from anypart.cli.catalogue import catalogue; rows = catalogue(); "
            "assert any(r['name'] == 'lite-regions' and r['weights_present'] for r in rows), rows; "
            "assert 'torch' not in sys.modules, 'torch imported'; print('ok')")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and "ok" in r.stdout, r.stderr


def test_peak_memory_per_server_is_read(local_cluster):
    rss = local_cluster.peak_rss_mb()
    assert set(rss) == {"detector", "segmenter", "grasp", "orchestrator"}
    assert all(v is not None and 20 < v < 4000 for v in rss.values()), rss  # MB, from /proc/<pid>/status VmHWM


@pytest.mark.slow
def test_throughput_with_two_grasp_replicas_serves_every_request():
    from anypart.bench.throughput import run

    res = run(replicas=(1, 2), concurrency=2, seconds=2.0)
    one, two = res["configs"]["1 grasp replica"], res["configs"]["2 grasp replicas"]
    for row in (one, two):
        assert row["requests"] > 0 and row["errors"] == 0 and row["rps"] > 0 and row["p99_ms"] >= row["p50_ms"]
    assert {"grasp", "grasp#2"} <= set(two["peak_rss_mb"]) and "grasp#2" not in one["peak_rss_mb"]
    # PrepareScene + PredictGrasps; 2 s each: 1 s ended with no request done while a cold run built the images
    perc = run(replicas=(2,), concurrency=2, seconds=2.0, perception=True)
    row = perc["configs"]["2 grasp replicas"]
    assert perc["requests"] == "synthetic perception" and row["requests"] > 0 and row["errors"] == 0


def test_backend_options_reach_the_server_and_the_mock_needs_no_download(mug_scene):
    """`anypart serve -o delay_s=0.25`: the synthetic detector sleeps that long (the response's detect timing)."""
    import typer

    from anypart.cli.cluster import parse_options
    from anypart.client import AnyPartClient
    from anypart.cli.catalogue import download

    assert parse_options(["delay_s=0.25", "name=x", "flag=true"]) == {"delay_s": 0.25, "name": "x", "flag": True}
    with pytest.raises(typer.BadParameter):
        parse_options(["delay_s"])
    assert "mock" in download("synthetic") and "ship inside" in download("lite")  # no network attempted
    from anypart.detector.registry import DETECTOR_BACKENDS

    for bad in ("soon", -1, float("nan")):
        with pytest.raises(ValueError, match="delay_s"):
            DETECTOR_BACKENDS.create("synthetic", delay_s=bad)
    s = mug_scene
    with LocalCluster("synthetic", "synthetic", None, port=0, ephemeral=True, env={"HF_HUB_OFFLINE": "1"},
                      extra_args={"detector": ["-o", "delay_s=0.25"]}) as cluster:
        with AnyPartClient(cluster.address) as c:
            resp = c.grasp_part_raw(AnyPartClient.build_request(s.rgb, s.depth, s.K, "mug, handle", top_k=3))
        shm_dir = cluster.shm_dir
    assert shm_dir and not os.path.exists(shm_dir)  # the cluster's shared-memory directory goes at stop
    detect_ms = {t.stage: t.ms for t in resp.timings}["detect"]
    assert 250 <= detect_ms < 2000, detect_ms


def test_servers_end_when_their_launcher_is_killed():
    """SIGKILL leaves the launcher no time to stop its servers: each server ends itself (PR_SET_PDEATHSIG set by
    the server at start; the launcher spawns without a preexec_fn, see anypart.cluster.launcher)."""
    import signal
    import time

    from anypart.cluster.launcher import remove_orphaned_shm_dirs

    code = ("import json, time\nfrom anypart.cluster.launcher import LocalCluster\n"
            "c = LocalCluster('synthetic', 'synthetic', None, port=0, ephemeral=True).start(timeout_s=120)\n"
            "print(json.dumps([p.popen.pid for p in c.procs.values()] + [c.shm_dir]), flush=True)\n"
            "time.sleep(600)\n")
    launcher = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True,
                                env={**os.environ, "HF_HUB_OFFLINE": "1"})
    try:
        *pids, shm_dir = json.loads(launcher.stdout.readline())
        assert len(pids) == 4 and all(os.path.exists(f"/proc/{p}") for p in pids)
        launcher.send_signal(signal.SIGKILL)
        launcher.wait(10)
        def running(pid: int) -> bool:
            try:
                with open(f"/proc/{pid}/status") as f:
                    return "zombie" not in f.read().lower()
            except FileNotFoundError:  # gone (and reaped)
                return False

        t_end = time.monotonic() + 30
        alive = pids
        while alive and time.monotonic() < t_end:
            time.sleep(0.2)
            alive = [p for p in pids if running(p)]
        assert not alive, f"servers outlived their launcher: {alive}"
        # its shared-memory directory outlives it, until the next launcher's start removes it
        assert os.path.isdir(shm_dir) and str(launcher.pid) in os.path.basename(shm_dir)
        assert shm_dir in remove_orphaned_shm_dirs() and not os.path.exists(shm_dir)
    finally:
        if launcher.poll() is None:
            launcher.kill()


def test_a_port_for_a_later_bind_lies_below_the_ephemeral_range_and_is_free():
    import socket

    from anypart.cluster.launcher import free_port

    with open("/proc/sys/net/ipv4/ip_local_port_range") as f:
        first = int(f.read().split()[0])
    ports = {free_port(outside_ephemeral=True) for _ in range(5)}
    assert all(1024 <= p < first for p in ports)  # a port-0 bind elsewhere cannot take it meanwhile
    for p in ports:
        with socket.socket() as s:
            s.bind(("127.0.0.1", p))  # free: binds
