"""Latency benchmark: in-process vs the loopback cluster, PrepareScene overlap on and off.

Grasping runs the real antipodal backend on a synthetic 640x480 mug scene. Perception uses the
registered ``synthetic`` backends with a fixed delay (they return the scene's true box and part
mask) so that the orchestration, not a model, is what is measured; their delays are printed.
"""
from __future__ import annotations

import asyncio
import contextlib
import os
import time

import numpy as np

DETECT_DELAY_S = float(os.environ.get("ANYPART_BENCH_DETECT_S", "0.15"))
SEGMENT_DELAY_S = float(os.environ.get("ANYPART_BENCH_SEGMENT_S", "0.15"))
# the overhead is a few ms between two much larger times whose pair-to-pair spread is larger still: many interleaved
# pairs per run, 9n (90 at the default n); docs/benchmarks.md ("Cluster overhead") has the runs that set it
OVERHEAD_PAIRS_PER_N = 9


def synthetic_perception_args() -> dict[str, list[str]]:
    """LocalCluster ``extra_args``: the ``synthetic`` backends with this benchmark's delays."""
    return {"detector": ["--option", f"delay_s={DETECT_DELAY_S}"],
            "segmenter": ["--option", f"delay_s={SEGMENT_DELAY_S}"]}


def _stats(ts):
    a = np.asarray(ts)
    return {"median_ms": float(np.median(a)), "p95_ms": float(np.percentile(a, 95))}


def _local_stages():
    """The in-process stages of this benchmark: the delayed synthetic backends and the antipodal planner."""
    from anypart.bench.inprocess import InProcessStages
    from anypart.detector.backends.synthetic import SyntheticDetector
    from anypart.grasp.backends.antipodal import AntipodalBackend
    from anypart.segmenter.backends.synthetic import SyntheticSegmenter

    return InProcessStages(SyntheticDetector("synthetic", delay_s=DETECT_DELAY_S),
                           SyntheticSegmenter("synthetic", delay_s=SEGMENT_DELAY_S), AntipodalBackend())


def _time_requests(client, req, n: int) -> tuple[list[float], list[dict[str, float]]]:
    """One warm-up call, then ``n`` timed GraspPart round trips: their times (ms) and each response's stage times."""
    client.grasp_part_raw(req)
    ts, tim = [], []
    for _ in range(n):
        t = time.perf_counter()
        r = client.grasp_part_raw(req)
        ts.append((time.perf_counter() - t) * 1000)
        tim.append({x.stage: x.ms for x in r.timings})
    return ts, tim


def _timed_ms(f) -> float:
    t = time.perf_counter()
    f()
    return (time.perf_counter() - t) * 1000


WARMUP_ROUNDS = 3  # the first rounds after a cluster starts run slower on both sides (caches, lazy set-up): not timed


def _interleaved(a, b, n: int) -> tuple[list[float], list[float]]:
    """``WARMUP_ROUNDS`` of each, then ``n`` rounds of a then b: the times (ms) of each side."""
    for _ in range(WARMUP_ROUNDS):
        a(), b()
    ta, tb = [], []
    for _ in range(n):
        ta.append(_timed_ms(a))
        tb.append(_timed_ms(b))
    return ta, tb


def _bare_roundtrip_ms(payload: bytes, n: int) -> float:
    """One unary gRPC round trip of ``payload`` bytes to an echo server on loopback (median ms)."""
    from concurrent import futures

    import grpc

    from anypart.serving.config import DEFAULT_MAX_MESSAGE_BYTES, channel_options

    server = grpc.server(futures.ThreadPoolExecutor(2), options=[
        ("grpc.max_receive_message_length", DEFAULT_MAX_MESSAGE_BYTES),
        ("grpc.max_send_message_length", DEFAULT_MAX_MESSAGE_BYTES)])
    handler = grpc.method_handlers_generic_handler("bench.Echo", {
        "Echo": grpc.unary_unary_rpc_method_handler(lambda req, ctx: req)})
    server.add_generic_rpc_handlers((handler,))
    port = server.add_insecure_port("127.0.0.1:0")
    server.start()
    try:
        with grpc.insecure_channel(f"127.0.0.1:{port}", options=channel_options(round_robin=False,
                                                                                retry_unavailable=False)) as ch:
            echo = ch.unary_unary("/bench.Echo/Echo")
            echo(payload)
            ts = []
            for _ in range(n):
                t = time.perf_counter()
                echo(payload)
                ts.append((time.perf_counter() - t) * 1000)
        return float(np.median(ts))
    finally:
        server.stop(0)


def run(n: int = 10, shared_memory: bool = True) -> dict:
    from anypart.client import AnyPartClient
    from anypart.synthetic import default_scene
    from anypart.cluster.launcher import LocalCluster
    from anypart.orchestrator.pipeline import grasp_part
    from anypart.orchestrator.stages import Deadline

    s = default_scene("mug", yaw=0.3)
    mask = s.mask("handle")
    req_mask = AnyPartClient.build_request(s.rgb, s.depth, s.K, "mug, handle", mask=mask, top_k=5)
    req_perc = AnyPartClient.build_request(s.rgb, s.depth, s.K, "mug, handle", top_k=5)
    out: dict = {"configs": {}, "synthetic_perception_ms": {"detect": DETECT_DELAY_S * 1000,
                                                            "segment": SEGMENT_DELAY_S * 1000}}
    local = _local_stages()
    # one event loop for every in-process call, as in a program that runs the pipeline (a fresh loop per call,
    # asyncio.run, would add its set-up and new worker threads to every in-process time)
    loop = asyncio.new_event_loop()

    def inproc_once(req):
        return loop.run_until_complete(grasp_part(req, local, Deadline(60)))

    def inproc(req):
        inproc_once(req)  # warm-up
        return [_timed_ms(lambda: inproc_once(req)) for _ in range(n)]

    out["configs"]["in-process, perception, overlap"] = _stats(inproc(req_perc))
    for overlap in (True, False):
        env = {"HF_HUB_OFFLINE": "1", "ANYPART_OVERLAP": "1" if overlap else "0"}
        with LocalCluster("synthetic", "synthetic", "antipodal", port=0, ephemeral=True, env=env,
                          extra_args=synthetic_perception_args(), shared_memory=shared_memory) as cluster:
            out["shared_memory"] = cluster.shm_dir is not None  # depth to the grasp server through /dev/shm
            with AnyPartClient(cluster.address) as c:
                if overlap:  # the overhead pair, interleaved so that both sides see the same machine
                    pairs = OVERHEAD_PAIRS_PER_N * n
                    t_in, t_cl = _interleaved(lambda: inproc_once(req_mask), lambda: c.grasp_part_raw(req_mask), pairs)
                    out["overhead_pairs"] = pairs
                    out["configs"]["in-process, provided mask"] = _stats(t_in)
                    out["configs"]["cluster, provided mask"] = _stats(t_cl)
                    out["overhead_samples_ms"] = {"in_process": t_in, "cluster": t_cl}
                ts, tim = _time_requests(c, req_perc, n)
            key = "cluster, perception, " + ("overlap" if overlap else "serial")
            out["configs"][key] = _stats(ts)
            if overlap:
                stages = {k: float(np.median([t.get(k, 0.0) for t in tim])) for k in tim[0]}
                out["stages_ms"] = stages
                perception = stages.get("detect", 0) + stages.get("segment", 0)
                slowest = max(perception, stages.get("prepare_scene", 0)) + stages.get("predict_grasps", 0)
                out["overlap_ratio"] = out["configs"][key]["median_ms"] / slowest
            if overlap:
                out["peak_rss_mb"] = cluster.peak_rss_mb()
    loop.run_until_complete(loop.shutdown_default_executor())
    loop.close()
    out["bare_roundtrip_ms"] = _bare_roundtrip_ms(req_mask.SerializeToString(), n * 2)
    out["payload_bytes"] = req_mask.ByteSize()
    out["overhead_ms"] = out["configs"]["cluster, provided mask"]["median_ms"] - \
        out["configs"]["in-process, provided mask"]["median_ms"]
    out["overhead_ratio_to_bare"] = out["overhead_ms"] / out["bare_roundtrip_ms"]
    pairs = out["overhead_samples_ms"]
    # the same pairs, each cluster call against the in-process call beside it: a burst of the machine's own load
    # that slows one round moves both of its sides, where a difference of two medians carries the spread of both
    out["overhead_paired_ms"] = float(np.median(np.subtract(pairs["cluster"], pairs["in_process"])))
    return out


@contextlib.contextmanager
def busy_core_spinner():
    """A second process spinning on CPU 0 while the block runs (a robot's other work); killed and reaped on the way
    out, whatever the block raised. Yields its Popen."""
    import subprocess
    import sys

    spinner = subprocess.Popen([sys.executable, "-c", "import os\nos.sched_setaffinity(0, {0})\nwhile True: pass"])
    try:
        yield spinner
    finally:
        spinner.kill()
        spinner.wait()


def run_repeated(n: int = 10, runs: int = 1, busy_core: bool = False, shared_memory: bool = True) -> dict:
    """``runs`` consecutive :func:`run` s (the last one's figures, plus every run's overhead); with ``busy_core``
    a second process spins on CPU 0 throughout (a robot's other work), and the result says so."""
    from anypart.serving.memory import tune_allocator
    from anypart.serving.threads import ThreadBudget, apply

    # the in-process side runs under the grasp server's thread budget and allocator settings
    apply(ThreadBudget.for_service("grasp"))
    tune_allocator()
    with busy_core_spinner() if busy_core else contextlib.nullcontext():
        results = [run(n, shared_memory) for _ in range(runs)]
    out = results[-1]
    # every run's pairs, so each run's figures can be recomputed from the JSON (overhead_samples_ms: the last run's)
    out["overhead_samples_runs_ms"] = [r["overhead_samples_ms"] for r in results]
    out.update(runs=runs, busy_core=busy_core, n=n, overhead_runs_ms=[r["overhead_ms"] for r in results],
               overhead_max_ms=max(r["overhead_ms"] for r in results),
               overhead_paired_runs_ms=[r["overhead_paired_ms"] for r in results],
               overhead_paired_max_ms=max(r["overhead_paired_ms"] for r in results))
    return out


def _simulated_frame():
    """A pybullet frame of the shipped blue mug from the trials' first fixed view, with the D435-like noise."""
    from anypart.robot.depth_sensor import DepthNoise
    from anypart.robot.objects import load_library
    from anypart.robot.panda import PandaKinematics
    from anypart.robot.sim import SimWorld
    from anypart.robot.trials import DEFAULT_VIEWS, view_q

    lib = {o.name: o for o in load_library()}
    w = SimWorld()
    try:
        w.add_object(lib["blue mug"], (0.5, 0.0), 0.5)
        w.settle(240)
        w.reset_arm(view_q(PandaKinematics(), w.camera.T_hand_cam, *DEFAULT_VIEWS[0]))
        f = w.capture()
    finally:
        w.close()
    f["depth"] = DepthNoise.named("d435").apply(f["depth"], f["K"].fx, f["K"].fy, np.random.default_rng(0))
    return f


def run_perception(n: int = 10, perception: str = "lite", grasps: tuple[str, ...] = ("antipodal", "contact-graspnet")) -> dict:
    """The whole GraspPart round trip with real trained perception (``lite`` detector and segmenter) on a simulated
    frame ("blue mug, handle"), per grasp backend: median / p95 ms, the per-stage medians and each server's peak
    memory."""
    from anypart.client import AnyPartClient
    from anypart.cluster.launcher import LocalCluster

    f = _simulated_frame()
    req = AnyPartClient.build_request(f["rgb"], f["depth"], f["K"], "blue mug, handle", top_k=5)
    out: dict = {"perception": perception, "frame": "pybullet blue mug, D435-like depth, 640x480", "configs": {}}
    for grasp in grasps:
        with LocalCluster(perception, perception, grasp, port=0, ephemeral=True, env={"HF_HUB_OFFLINE": "1"}) as cluster:
            with AnyPartClient(cluster.address, timeout_s=120) as c:
                ts, tim = _time_requests(c, req, n)
            row = _stats(ts)
            row["stages_ms"] = {k: float(np.median([t.get(k, 0.0) for t in tim])) for k in tim[0]}
            row["peak_rss_mb"] = cluster.peak_rss_mb()
            out["configs"][f"{perception} perception + {grasp}"] = row
    return out
