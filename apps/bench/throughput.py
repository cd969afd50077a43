"""Throughput: GraspPart requests per second at a fixed concurrency, with 1 and more grasp replicas behind the
orchestrator, on the synthetic mug.

Two workloads: provided-mask requests (the default: one PredictGrasps with the depth inline per request, so the
grasp stage is what is scaled) and ``perception=True`` (the registered ``synthetic`` detector and segmenter with
no delay: each request runs PrepareScene beside detection and segmentation, then PredictGrasps on the prepared
scene, which is what the orchestrator's scene affinity keeps on one replica)."""
from __future__ import annotations

import threading
import time

import numpy as np


def run(replicas: tuple[int, ...] = (1, 2), concurrency: int = 4, seconds: float = 15.0,
        grasp: str = "antipodal", perception: bool = False, env: dict[str, str] | None = None) -> dict:
    """``env``: extra environment for the cluster's servers (e.g. PYTHONPATH to measure another build)."""
    from anypart.client import AnyPartClient
    from anypart.synthetic import default_scene
    from anypart.cluster.launcher import LocalCluster

    s = default_scene("mug", yaw=0.3)
    req = AnyPartClient.build_request(s.rgb, s.depth, s.K, "mug, handle", top_k=5,
                                      mask=None if perception else s.mask("handle"))
    out: dict = {"grasp_backend": grasp, "concurrency": concurrency, "seconds": seconds,
                 "requests": "synthetic perception" if perception else "provided mask", "configs": {}}
    for r in replicas:
        with LocalCluster("synthetic", "synthetic", grasp, port=0, ephemeral=True, grasp_replicas=r,
                          env={"HF_HUB_OFFLINE": "1", **(env or {})}) as cluster:
            lat: list[float] = []
            errors: list[str] = []
            lock = threading.Lock()
            t_end = time.monotonic() + seconds

            def client():
                with AnyPartClient(cluster.address, timeout_s=60) as c:
                    c.grasp_part_raw(req)  # warm-up, not counted
                    while time.monotonic() < t_end:
                        t = time.perf_counter()
                        try:
                            c.grasp_part_raw(req)
                        except Exception as e:  # counted, not hidden
                            with lock:
                                errors.append(type(e).__name__)
                            continue
                        with lock:
                            lat.append((time.perf_counter() - t) * 1000)

            t0 = time.monotonic()
            threads = [threading.Thread(target=client) for _ in range(concurrency)]
            for th in threads:
                th.start()
            for th in threads:
                th.join()
            wall = time.monotonic() - t0
            out["configs"][f"{r} grasp replica{'s' if r > 1 else ''}"] = {
                "requests": len(lat), "errors": len(errors), "rps": len(lat) / wall,
                "p50_ms": float(np.percentile(lat, 50)) if lat else None,
                "p99_ms": float(np.percentile(lat, 99)) if lat else None, "peak_rss_mb": cluster.peak_rss_mb()}
    return out
