"""``anypart bench robustness``: the long versions of the robustness tests against a local cluster on loopback.

- fuzz: ``n_fuzz`` GraspPart requests, each a valid request with one field mutated at random (or its wire
  bytes cut and garbled), counted by status code; INTERNAL / UNKNOWN must never occur;
- load: ``clients`` threads for ``seconds``, half sharing one request id, two different scenes: every
  answer is compared with the reference answer of its own scene;
- bombs: small requests that once bought large work (a 16-bit RGBA PNG, 8 MB of JPEG fill bytes, 2 million
  empty RLE runs): status, time and the orchestrator's memory rise beside the frame's decoded size;
- a storm of 16 heavy requests cancelled by a 50 ms deadline, then a valid request: its time against before;
- peak RSS (VmHWM) of each server process afterwards.
"""
from __future__ import annotations

import concurrent.futures as cf
import time

import grpc
import numpy as np

from anypart.client import AnyPartClient
from anypart.codec import encode_mask
from anypart.geometry import Intrinsics
from anypart.v1 import anypart_pb2


def plane_and_box(offset_x_m: float = 0.0, width: int = 640, height: int = 480, plane_m: float = 0.60,
                  box_m=(0.05, 0.08, 0.07)):
    """The frame that crashed the grasp server (issue 12): float32 depth, ray cast without noise, of a table plane
    at plane_m seen straight down and a box (x, y, height) on the optical axis, or ``offset_x_m`` beside it
    (fx = fy = 600, cx = 320, cy = 240); returns (rgb, depth, K, the box top's mask)."""
    K = Intrinsics(600.0, 600.0, 320.0, 240.0)
    cols, rows = np.meshgrid(np.arange(width), np.arange(height))
    x = (cols - K.cx) / K.fx  # ray directions with z = 1
    y = (rows - K.cy) / K.fy
    top_z = plane_m - box_m[2]
    depth = np.full((height, width), plane_m, np.float32)
    ox = offset_x_m
    on_top = (np.abs(x * top_z - ox) <= box_m[0] / 2) & (np.abs(y * top_z) <= box_m[1] / 2)
    depth[on_top] = top_z
    # the box's sides are vertical planes: a ray that misses the top may meet one before the table
    hw, hh = box_m[0] / 2, box_m[1] / 2
    side = np.full(depth.shape, np.inf)
    with np.errstate(divide="ignore", invalid="ignore"):
        for xp in (ox - hw, ox + hw):
            z = xp / x
            ok = (z >= top_z) & (z <= plane_m) & (np.abs(y * z) <= hh)
            side = np.where(ok, np.minimum(side, z), side)
        for yp in (-hh, hh):
            z = yp / y
            ok = (z >= top_z) & (z <= plane_m) & (np.abs(x * z - ox) <= hw)
            side = np.where(ok, np.minimum(side, z), side)
    hit = ~on_top & np.isfinite(side)
    depth[hit] = side[hit].astype(np.float32)
    return np.full((height, width, 3), 128, np.uint8), depth, K, on_top


def _mutate(base: anypart_pb2.GraspPartRequest, mask, rng: np.random.Generator) -> bytes:
    req = anypart_pb2.GraspPartRequest()
    req.CopyFrom(base)
    odd = [0.0, -1.0, 5e-324, 1e-310, 1e15, 1.7e308, float("nan"), float("inf"), -float("inf")]
    which = int(rng.integers(9))
    if which == 0:
        req.rgb.format = int(rng.integers(6))
        req.rgb.width, req.rgb.height = (int(v) for v in rng.integers(0, 30000, 2))
        if rng.random() < 0.5:
            req.rgb.data = rng.bytes(int(rng.integers(0, 64)))
    elif which == 1:
        req.depth.encoding = int(rng.integers(4))
        req.depth.scale = float(rng.choice(odd))
        req.depth.width = int(rng.integers(0, 10000))
    elif which == 2:
        req.intrinsics.fx, req.intrinsics.cx = float(rng.choice(odd)), float(rng.choice(odd))
    elif which == 3:
        req.prompt.text = "".join(chr(int(c)) for c in rng.integers(0, 0x3000, int(rng.integers(0, 400))))
    elif which == 4:
        req.provided_mask.CopyFrom(encode_mask(mask))
        req.provided_mask.encoding = int(rng.integers(5))
        req.provided_mask.width = int(rng.integers(0, 2000))
        del req.provided_mask.counts[int(rng.integers(0, 4)):]
    elif which == 5:
        req.request_id = "".join(chr(int(c)) for c in rng.integers(0, 300, int(rng.integers(0, 90))))
    elif which == 6:
        req.t_base_cam.matrix[:] = [float(rng.choice(odd + [1.0])) for _ in range(int(rng.integers(0, 20)))]
    elif which == 7:
        req.options.top_k = int(rng.integers(0, 2 ** 31 - 1))
        req.options.mode = int(rng.integers(6))
        req.options.box_fallbacks = int(rng.integers(0, 2 ** 31 - 1))
    raw = req.SerializeToString()
    if which == 8:
        raw = raw[:int(rng.integers(0, len(raw)))] + rng.bytes(int(rng.integers(0, 64)))
    return raw


def fuzz(address: str, n: int, seed: int = 0, progress=None) -> dict:
    rgb, depth, K, top = plane_and_box()
    base = AnyPartClient.build_request(rgb, depth, K, "box, top", mask=top)
    rng = np.random.default_rng(seed)
    by_code: dict[str, int] = {}
    with grpc.insecure_channel(address, options=[("grpc.max_send_message_length", 32 << 20)]) as ch:
        call = ch.unary_unary("/anypart.v1.AnyPartService/GraspPart", request_serializer=None,
                              response_deserializer=None)
        for i in range(n):
            try:
                call(_mutate(base, top, rng), timeout=30)
                code = "OK"
            except grpc.RpcError as e:
                code = e.code().name
            by_code[code] = by_code.get(code, 0) + 1
            if progress:
                progress(i + 1)
    return {"sent": n, "by_code": by_code, "internal_or_unknown": by_code.get("INTERNAL", 0) + by_code.get("UNKNOWN", 0)}


def load(address: str, clients: int = 8, seconds: float = 60.0) -> dict:
    frames = {k: plane_and_box(ox) for k, ox in (("a", 0.0), ("b", 0.03))}

    def ask(c, key, rid):
        rgb, depth, K, top = frames[key]
        return c.grasp_part(rgb, depth, K, "box, top", mask=top, request_id=rid, seed=1, timeout=30).grasps

    with AnyPartClient(address) as c:
        ref = {k: ask(c, k, f"ref-{k}") for k in frames}
    t_end = time.monotonic() + seconds

    def worker(i):
        stats = {"sent": 0, "ok": 0, "wrong": 0, "lost": 0, "ms": []}
        with AnyPartClient(address) as c:
            while time.monotonic() < t_end:
                key = "ab"[stats["sent"] % 2 ^ i % 2]
                rid = "shared-id" if i % 2 else f"client-{i}-{stats['sent']}"
                t0 = time.perf_counter()
                stats["sent"] += 1
                try:
                    g = ask(c, key, rid)
                except Exception:  # noqa: BLE001 - a lost answer, whatever the cause
                    stats["lost"] += 1
                    continue
                stats["ms"].append((time.perf_counter() - t0) * 1000)
                same = len(g) == len(ref[key]) and np.allclose(g.poses[:, :3, 3], ref[key].poses[:, :3, 3], atol=1e-6)
                stats["ok" if same else "wrong"] += 1
        return stats

    with cf.ThreadPoolExecutor(clients) as pool:
        parts = list(pool.map(worker, range(clients)))
    ms = [m for p in parts for m in p["ms"]]
    return {"clients": clients, "seconds": seconds, "sent": sum(p["sent"] for p in parts),
            "ok": sum(p["ok"] for p in parts), "wrong": sum(p["wrong"] for p in parts),
            "lost": sum(p["lost"] for p in parts),
            "p50_ms": float(np.percentile(ms, 50)) if ms else None, "p99_ms": float(np.percentile(ms, 99)) if ms else None}


def _rss_mb(pid: int) -> tuple[float, float]:
    """(VmRSS, VmHWM) of a process, MB."""
    vals = {}
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith(("VmRSS", "VmHWM")):
                vals[line.split(":")[0]] = int(line.split()[1]) / 1024.0
    return vals.get("VmRSS", 0.0), vals.get("VmHWM", 0.0)


def _raw_call(address: str, raw: bytes, timeout: float) -> str:
    with grpc.insecure_channel(address, options=[("grpc.max_send_message_length", 32 << 20)]) as ch:
        call = ch.unary_unary("/anypart.v1.AnyPartService/GraspPart", request_serializer=None,
                              response_deserializer=None)
        try:
            call(raw, timeout=timeout)
            return "OK"
        except grpc.RpcError as e:
            return e.code().name


def bombs(address: str, pids: dict[str, int]) -> dict:
    """Small requests that once bought large work (issue "Hardening, second round"): each one's status, time and
    every server's resident-memory rise (its peak, VmHWM, against its resident memory before; MB; ``pids``:
    server name -> process id) beside the frame's decoded size (RGB + float32 depth, MB). ``max_rise_ratio``:
    the largest rise over the larger of the decoded frame and the bytes sent (target: at most 4); gRPC's
    transport alone holds a received message several times over before any handler runs (measured in docs/api.md),
    so a request larger than its frame is measured against its bytes.
    Before them ``first_call``, an ordinary request on the fresh cluster (each server's one-time allocations:
    imports, caches, first buffers; reported, not a case), then ``valid_640x480``, the same request again: the
    yardstick. ``worst_ratio``: the largest ``max_rise_ratio`` of the cases."""
    import cv2

    from anypart.codec import encode_depth
    from anypart.v1 import common_pb2 as pb

    rgb, depth, K, top = plane_and_box()
    base = AnyPartClient.build_request(rgb, depth, K, "box, top", mask=top)
    cases = {"valid_640x480": (base.SerializeToString(), (rgb.nbytes + depth.nbytes) / 1e6)}
    # 1. a 16-bit RGBA PNG of 1600 x 1200 (a few hundred KB) with a matching depth: decoded within 4x the frame
    big = np.zeros((1200, 1600, 4), np.uint16)
    big[::7, ::5] = 40000
    png = cv2.imencode(".png", big)[1].tobytes()
    r = anypart_pb2.GraspPartRequest()
    r.CopyFrom(base)
    r.rgb.CopyFrom(pb.Image(format=pb.PIXEL_FORMAT_PNG, data=png))
    encode_depth(np.full((1200, 1600), 0.6, np.float32), pb.DEPTH_ENCODING_UINT16, out=r.depth)
    r.intrinsics.cx, r.intrinsics.cy = 800.0, 600.0
    r.ClearField("provided_mask")
    cases["png16_rgba_1600x1200"] = (r.SerializeToString(), (1200 * 1600 * (3 + 4)) / 1e6)
    # ... and at the codec's pixel limit (4096 x 3072): refused from its header
    huge = np.zeros((3072, 4096, 4), np.uint16)
    r2 = anypart_pb2.GraspPartRequest()
    r2.CopyFrom(r)
    r2.rgb.data = cv2.imencode(".png", huge)[1].tobytes()
    cases["png16_rgba_4096x3072"] = (r2.SerializeToString(), (3072 * 4096 * (3 + 4)) / 1e6)
    # 2. a JPEG whose header is 8 MB of fill bytes
    jpg = cv2.imencode(".jpg", rgb)[1].tobytes()
    r = anypart_pb2.GraspPartRequest()
    r.CopyFrom(base)
    r.rgb.CopyFrom(pb.Image(format=pb.PIXEL_FORMAT_JPEG, data=jpg[:2] + b"\xff" * (8 << 20) + jpg[2:]))
    cases["jpeg_8mb_fill"] = (r.SerializeToString(), rgb.nbytes / 1e6 + depth.nbytes / 1e6)
    # 3. an RLE mask of 2 million zero runs
    r = anypart_pb2.GraspPartRequest()
    r.CopyFrom(base)
    del r.provided_mask.counts[:]
    r.provided_mask.counts.extend([480 * 640] + [0] * 2_000_000)
    cases["rle_2m_zero_runs"] = (r.SerializeToString(), rgb.nbytes / 1e6 + depth.nbytes / 1e6)
    out = {}

    def measure(name, raw, frame_mb):
        rss0 = {}
        for server, pid in pids.items():
            try:  # reset the peak (VmHWM) to the current resident size, so the peak below is this request's
                with open(f"/proc/{pid}/clear_refs", "w") as f:
                    f.write("5")
            except OSError:
                pass
            rss0[server] = _rss_mb(pid)[0]
        t0 = time.perf_counter()
        code = _raw_call(address, raw, 60.0)
        ms = (time.perf_counter() - t0) * 1000.0
        rise = {server: round(max(0.0, _rss_mb(pid)[1] - rss0[server]), 1) for server, pid in pids.items()}
        out[name] = {"code": code, "ms": round(ms, 1), "sent_kb": round(len(raw) / 1024, 1),
                     "decoded_frame_mb": round(frame_mb, 1), "rss_rise_mb": rise,
                     "max_rise_over_frame": round(max(rise.values()) / frame_mb, 2),
                     "max_rise_ratio": round(max(rise.values()) / max(frame_mb, len(raw) / 1e6), 2)}

    measure("first_call", *cases["valid_640x480"])
    first = out.pop("first_call")
    for name, (raw, frame_mb) in cases.items():
        measure(name, raw, frame_mb)
    return {"first_call": first, "cases": out, "worst_ratio": max(v["max_rise_ratio"] for v in out.values())}


def cancelled_storm(address: str, n: int = 16, deadline_s: float = 0.05) -> dict:
    """``n`` heavy requests (1280 x 960 PNG frames) each cancelled by a 50 ms deadline, then a valid request: the
    time from the storm's end to its answer (waiting out slots still held by the storm's threads included)
    against the same request's median before the storm (target: within 4x)."""
    import cv2

    from anypart.v1 import common_pb2 as pb

    rgb, depth, K, top = plane_and_box()
    with AnyPartClient(address) as c:
        def one():
            t0 = time.perf_counter()
            c.grasp_part(rgb, depth, K, "box, top", mask=top, seed=1, timeout=30)
            return (time.perf_counter() - t0) * 1000.0

        before = float(np.median([one() for _ in range(3)]))
        hr, hd, hK, htop = plane_and_box(width=1280, height=960)
        heavy = AnyPartClient.build_request(hr, hd, Intrinsics(1200.0, 1200.0, 640.0, 480.0), "box, top", mask=htop)
        heavy.rgb.CopyFrom(pb.Image(format=pb.PIXEL_FORMAT_PNG, data=cv2.imencode(".png", hr)[1].tobytes()))
        raw = heavy.SerializeToString()
        with cf.ThreadPoolExecutor(n) as pool:
            codes = list(pool.map(lambda _: _raw_call(address, raw, deadline_s), range(n)))
        t_storm_end = time.perf_counter()
        from anypart.errors import ResourceExhausted

        while True:  # cancelled calls hold their slots until their threads end: wait for a free one
            try:
                after = one()
                break
            except ResourceExhausted:
                if time.perf_counter() - t_storm_end > 30:
                    raise
                time.sleep(0.05)
        after = (time.perf_counter() - t_storm_end) * 1000.0  # from the storm's end to the valid answer
    return {"storm": n, "storm_codes": {k: codes.count(k) for k in sorted(set(codes))}, "before_ms": round(before, 1),
            "after_ms": round(after, 1), "ratio": round(after / before, 2)}


def run(n_fuzz: int = 10000, clients: int = 8, seconds: float = 60.0, grasp: str = "antipodal", progress=None) -> dict:
    from anypart.cluster.launcher import LocalCluster

    cluster = LocalCluster(grasp=grasp, port=0, ephemeral=True, env={"HF_HUB_OFFLINE": "1"}).start()
    try:
        out = {"grasp_backend": grasp, "bombs": bombs(cluster.address, {name: p.popen.pid for name, p in cluster.procs.items()}),
               "cancelled_storm": cancelled_storm(cluster.address),
               "fuzz": fuzz(cluster.address, n_fuzz, progress=progress),
               "load": load(cluster.address, clients, seconds)}
        alive = {name: p.popen.poll() is None for name, p in cluster.procs.items()}
        out["servers_alive"] = alive
        out["peak_rss_mb"] = cluster.peak_rss_mb()
        return out
    finally:
        cluster.stop()
