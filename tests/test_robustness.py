"""A service a remote robot cannot crash, stall or mislead (issue 12): bounded inputs, canonical errors, faults."""
from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import pytest

from tests.crash_scene import plane_and_box  # noqa: F401  (the frame that crashed the grasp server)


@pytest.mark.slow
def test_exact_plane_and_box_frame_does_not_crash_contact_graspnet():
    """The frame that killed the grasp server with SIGSEGV inside scipy's cKDTree (flush-to-zero mode set by the
    model's torch set-up). Run in a child process: a crash must not take the test runner with it."""
    code = textwrap.dedent("""
        import faulthandler; faulthandler.enable()
        from tests.crash_scene import plane_and_box
        from anypart.grasp.registry import GRASP_BACKENDS
        from anypart.grasp.scene import prepare_scene
        from anypart.grasp.stage import predict_grasps
        depth, K, top = plane_and_box()
        backend = GRASP_BACKENDS.create("contact-graspnet"); backend.load()
        grasps = predict_grasps(backend, prepare_scene(depth, K), top)
        print("grasps", len(grasps))
    """)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=240)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "grasps" in r.stdout


# ------------------------------------------------------------------------------------ helpers
import concurrent.futures as cf  # noqa: E402
import time  # noqa: E402

import cv2  # noqa: E402
import grpc  # noqa: E402
import numpy as np  # noqa: E402

from anypart.client import AnyPartClient  # noqa: E402
from anypart.codec import encode_mask  # noqa: E402
from anypart.geometry import Intrinsics  # noqa: E402,F401
from anypart.errors import AnyPartError, InvalidArgument  # noqa: E402
from anypart.v1 import anypart_pb2, common_pb2  # noqa: E402


def _frame(offset_x_m: float = 0.0):
    from anypart.bench.robustness import plane_and_box as frame

    return frame(offset_x_m)


def _code(fn):
    try:
        fn()
    except AnyPartError as e:
        return e.code
    return grpc.StatusCode.OK


def _jpeg_declaring(width: int, height: int) -> bytes:
    """A tiny valid JPEG whose frame header claims width x height (a decompression bomb's header)."""
    ok, buf = cv2.imencode(".jpg", np.zeros((8, 8, 3), np.uint8))
    b = bytearray(buf.tobytes())
    i = 2
    while b[i + 1] not in (0xC0, 0xC2):
        i += 2 + int.from_bytes(b[i + 2:i + 4], "big")
    b[i + 5:i + 7], b[i + 7:i + 9] = height.to_bytes(2, "big"), width.to_bytes(2, "big")
    return bytes(b)


def _png_declaring(width: int, height: int) -> bytes:
    ok, buf = cv2.imencode(".png", np.zeros((8, 8), np.uint8))
    b = bytearray(buf.tobytes())
    b[16:20], b[20:24] = width.to_bytes(4, "big"), height.to_bytes(4, "big")
    return bytes(b)


# ------------------------------------------------------------------------------------ codec bounds
def test_image_sizes_are_read_from_headers_before_decoding():
    from anypart.codec import decode_image, decode_mask, encoded_size

    assert encoded_size(_jpeg_declaring(20000, 20000)) == (20000, 20000)
    assert encoded_size(_png_declaring(20000, 20000)) == (20000, 20000)
    t0 = time.perf_counter()
    with pytest.raises(InvalidArgument, match="exceeds|pixels"):
        decode_image(common_pb2.Image(format=common_pb2.PIXEL_FORMAT_JPEG, data=_jpeg_declaring(20000, 20000)))
    with pytest.raises(InvalidArgument, match="pixels"):  # 5000 x 5000 is within MAX_SIDE but not MAX_PIXELS
        decode_image(common_pb2.Image(format=common_pb2.PIXEL_FORMAT_PNG, data=_png_declaring(5000, 5000)))
    with pytest.raises(InvalidArgument, match="exceeds"):
        decode_mask(common_pb2.Mask(encoding=common_pb2.MASK_ENCODING_PNG, data=_png_declaring(20000, 20000)))
    assert time.perf_counter() - t0 < 0.5  # nothing was decoded
    with pytest.raises(InvalidArgument, match="empty"):
        decode_mask(common_pb2.Mask(encoding=common_pb2.MASK_ENCODING_PNG, data=b""))
    with pytest.raises(InvalidArgument, match="header"):
        decode_image(common_pb2.Image(format=common_pb2.PIXEL_FORMAT_PNG, data=b"\x89PNG garbage"))


@pytest.mark.parametrize("fx,fy,cx,cy,field", [
    (5e-324, 600, 320, 240, "intrinsics.fx"), (600, 600, 1.7e308, 240, "intrinsics.cx"),
    (1e15, 600, 320, 240, "intrinsics.fx"), (600, -1, 320, 240, "intrinsics.fy"), (600, 600, 320, 1e6, "intrinsics.cy")])
def test_degenerate_intrinsics_are_invalid_argument(cluster, fx, fy, cx, cy, field):
    rgb, depth, _, top = _frame()
    with AnyPartClient(cluster["orchestrator"].address) as c:
        with pytest.raises(InvalidArgument) as e:
            c.grasp_part(rgb, depth, (fx, fy, cx, cy), "box, top", mask=top, timeout=10)
    assert any(f == field for f, _ in e.value.violations)


def test_hostile_strings_are_invalid_argument_with_bounded_messages(cluster):
    rgb, depth, K, top = _frame()
    with AnyPartClient(cluster["orchestrator"].address) as c:
        for rid in ("line\nforged log", "caf\u00e9", "x" * 65):
            with pytest.raises(InvalidArgument) as e:
                c.grasp_part(rgb, depth, K, "box, top", mask=top, request_id=rid, timeout=10)
            assert e.value.violations[0][0] == "request_id"
        with pytest.raises(InvalidArgument) as e:
            c.grasp_part(rgb, depth, K, "box, " + "handle " * 1500, mask=top, timeout=10)
        assert len(e.value.message) < 700 and e.value.violations[0][0] == "prompt.text"
        few = np.zeros_like(depth)
        few[240, 320:322] = 0.6
        with pytest.raises(InvalidArgument, match="fewer than"):
            c.grasp_part(rgb, few, K, "box, top", mask=few > 0, timeout=10)


def test_malformed_wire_bytes_are_invalid_argument(cluster):
    with grpc.insecure_channel(cluster["orchestrator"].address) as ch:
        call = ch.unary_unary("/anypart.v1.AnyPartService/GraspPart", request_serializer=None,
                              response_deserializer=None)
        for raw in (b"\xff\xff\xff\xff", b"\x0a\x05abc", b"\x12\x02\xc3\x28", bytes(range(256))):
            with pytest.raises(grpc.RpcError) as e:
                call(raw, timeout=10)
            assert e.value.code() == grpc.StatusCode.INVALID_ARGUMENT, (raw, e.value.details())
        assert AnyPartClient(cluster["orchestrator"].address).health() == "SERVING"


# ------------------------------------------------------------------------------------ isolation, load
def test_clients_sharing_a_request_id_get_their_own_answers(cluster):
    """8 clients, one request id, two different scenes: every answer is the one computed for its own scene."""
    frames = {k: _frame(ox) for k, ox in (("a", 0.0), ("b", 0.03))}
    addr = cluster["orchestrator"].address

    def ask(key, rid):
        rgb, depth, K, top = frames[key]
        with AnyPartClient(addr) as c:
            return c.grasp_part(rgb, depth, K, "box, top", mask=top, request_id=rid, seed=1, timeout=30).grasps

    ref = {k: ask(k, f"ref-{k}") for k in frames}
    assert len(ref["a"]) and not np.allclose(ref["a"].poses[0][:3, 3], ref["b"].poses[0][:3, 3], atol=5e-3)
    jobs = [("a" if i % 2 else "b") for i in range(32)]
    with cf.ThreadPoolExecutor(8) as pool:
        answers = list(pool.map(lambda k: (k, ask(k, "shared-id")), jobs))
    wrong = sum(not np.allclose(g.poses[:, :3, 3], ref[k].poses[:, :3, 3], atol=1e-6) for k, g in answers)
    assert wrong == 0, f"{wrong} of {len(answers)} answers were computed on another client's scene"


def test_deadline_storm_then_a_valid_call_in_normal_time(cluster):
    rgb, depth, K, top = _frame()
    addr = cluster["orchestrator"].address
    with AnyPartClient(addr) as c:
        t0 = time.perf_counter()
        c.grasp_part(rgb, depth, K, "box, top", mask=top, timeout=30)
        normal = time.perf_counter() - t0

    def expire(_):
        with AnyPartClient(addr) as c:
            return _code(lambda: c.grasp_part(rgb, depth, K, "box, top", mask=top, timeout=0.02))

    with cf.ThreadPoolExecutor(16) as pool:
        codes = list(pool.map(expire, range(16)))
    assert set(codes) <= {grpc.StatusCode.DEADLINE_EXCEEDED, grpc.StatusCode.RESOURCE_EXHAUSTED,
                          grpc.StatusCode.OK, grpc.StatusCode.CANCELLED}, codes
    time.sleep(0.5)
    with AnyPartClient(addr) as c:
        t0 = time.perf_counter()
        assert len(c.grasp_part(rgb, depth, K, "box, top", mask=top, timeout=30).grasps)
        assert time.perf_counter() - t0 < max(2.0, 4 * normal)


# ------------------------------------------------------------------------------------ fuzz
def test_fuzzed_requests_never_get_internal_or_unknown(cluster):
    """Property: whatever the fields hold, the answer is a canonical code other than INTERNAL / UNKNOWN."""
    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st

    rgb, depth, K, top = _frame()
    base = AnyPartClient.build_request(rgb, depth, K, "box, top", mask=top)
    addr = cluster["orchestrator"].address
    seen = []

    # subnormals listed explicitly: an in-process model backend may have set flush-to-zero on this thread
    floats = st.floats(allow_nan=True, allow_infinity=True, allow_subnormal=False, width=64) | \
        st.sampled_from([5e-324, -5e-324, 1e-310, 1.7e308])
    small_bytes = st.binary(max_size=64)

    @st.composite
    def mutated(draw):
        req = anypart_pb2.GraspPartRequest()
        req.CopyFrom(base)
        which = draw(st.sampled_from(["rgb", "depth", "intrinsics", "prompt", "mask", "id", "t", "options", "wire"]))
        if which == "rgb":
            req.rgb.format = draw(st.integers(0, 5))
            req.rgb.width, req.rgb.height = draw(st.integers(0, 30000)), draw(st.integers(0, 30000))
            if draw(st.booleans()):
                req.rgb.data = draw(small_bytes)
        elif which == "depth":
            req.depth.encoding = draw(st.integers(0, 3))
            req.depth.scale = draw(floats)
            req.depth.width = draw(st.integers(0, 10000))
        elif which == "intrinsics":
            req.intrinsics.fx, req.intrinsics.cx = draw(floats), draw(floats)
        elif which == "prompt":
            req.prompt.text = draw(st.text(max_size=300))
            req.prompt.object, req.prompt.part = draw(st.text(max_size=20)), draw(st.text(max_size=20))
        elif which == "mask":
            req.provided_mask.CopyFrom(encode_mask(top))
            req.provided_mask.encoding = draw(st.integers(0, 4))
            req.provided_mask.width = draw(st.integers(0, 2000))
            del req.provided_mask.counts[draw(st.integers(0, 3)):]
        elif which == "id":
            req.request_id = draw(st.text(max_size=80))
        elif which == "t":
            req.t_base_cam.matrix[:] = draw(st.lists(floats, max_size=20))
        elif which == "options":
            req.options.top_k = draw(st.integers(0, 2 ** 31 - 1))
            req.options.mode = draw(st.integers(0, 5))
            req.options.box_fallbacks = draw(st.integers(0, 2 ** 31 - 1))
        raw = req.SerializeToString()
        if which == "wire":
            cut = draw(st.integers(0, len(raw)))
            raw = raw[:cut] + draw(small_bytes)
        return raw

    with grpc.insecure_channel(addr, options=[("grpc.max_send_message_length", 32 << 20)]) as ch:
        call = ch.unary_unary("/anypart.v1.AnyPartService/GraspPart", request_serializer=None,
                              response_deserializer=None)

        @settings(max_examples=150, deadline=None, derandomize=True,
                  suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
        @given(mutated())
        def prop(raw):
            try:
                call(raw, timeout=20)
                seen.append(grpc.StatusCode.OK)
            except grpc.RpcError as e:
                seen.append(e.code())
                assert e.code() not in (grpc.StatusCode.INTERNAL, grpc.StatusCode.UNKNOWN), e.details()

        prop()
    assert len(seen) >= 100 and grpc.StatusCode.INVALID_ARGUMENT in seen
    assert AnyPartClient(addr).health() == "SERVING"


# ------------------------------------------------------------------------------------ ports, processes
def test_a_second_server_cannot_bind_a_port_in_use():
    """gRPC's default SO_REUSEPORT let two clusters share ports silently; ours is off unless asked for."""
    from anypart.orchestrator.server import create
    from anypart.serving.config import ServerConfig
    from tests.helpers import ServerThread, config

    first = ServerThread(*create(config()))
    try:
        port = int(first.address.rsplit(":", 1)[1])
        host, _ = create(ServerConfig(host="127.0.0.1", port=port))
        with pytest.raises(RuntimeError, match="could not bind"):
            first.run(host.start())
        shared, _ = create(ServerConfig(host="127.0.0.1", port=port, reuse_port=True))
        with pytest.raises(RuntimeError, match="could not bind"):  # the first did not opt in: still refused
            first.run(shared.start())
    finally:
        first.stop()


def test_a_token_in_plaintext_beyond_loopback_is_refused():
    from anypart.serving.config import ServerConfig

    with pytest.raises(ValueError, match="needs TLS"):
        ServerConfig(host="0.0.0.0", token="s3cret").validate()
    ServerConfig(host="0.0.0.0", token="s3cret", allow_insecure_token=True).validate()
    ServerConfig(host="127.0.0.1", token="s3cret").validate()


def _children(pid: int) -> dict[int, str]:
    out = {}
    import os

    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open(f"/proc/{d}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            if ppid == pid:
                with open(f"/proc/{d}/cmdline", "rb") as f:
                    out[int(d)] = f.read().replace(b"\0", b" ").decode()
        except (OSError, ValueError, IndexError):
            continue
    return out


@pytest.mark.slow
def test_anypart_up_restarts_a_dead_server_and_stops_everything_on_sigterm(tmp_path):
    import os
    import signal

    from anypart.cluster.launcher import free_port

    port = free_port(outside_ephemeral=True)  # no other test server can take it between the restarts
    env = {**os.environ, "HF_HUB_OFFLINE": "1"}
    # the mock perception (registered like the models): what is restarted and stopped is the point, not what loads
    up = subprocess.Popen([sys.executable, "-m", "anypart.cli", "up", "--detector", "synthetic", "--segmenter",
                           "synthetic", "--grasp", "antipodal", "--port", str(port)],
                          stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, env=env)
    try:
        line = ""
        t_end = time.monotonic() + 120
        while f":{port}" not in line and time.monotonic() < t_end:
            line = up.stdout.readline()
        assert f":{port}" in line, "anypart up did not come up"
        rgb, depth, K, top = _frame()
        with AnyPartClient(f"127.0.0.1:{port}") as c:
            assert len(c.grasp_part(rgb, depth, K, "box, top", mask=top, timeout=60).grasps)
        kids = _children(up.pid)
        assert len(kids) == 4, kids
        grasp_pid = next(p for p, cmd in kids.items() if "serve grasp" in cmd)
        os.kill(grasp_pid, signal.SIGKILL)
        t_end = time.monotonic() + 60
        ok = False
        while time.monotonic() < t_end and not ok:
            time.sleep(0.5)
            with AnyPartClient(f"127.0.0.1:{port}") as c:
                ok = _code(lambda: c.grasp_part(rgb, depth, K, "box, top", mask=top, timeout=10)) == grpc.StatusCode.OK
        assert ok, "the grasp server was not restarted"
        kids = _children(up.pid)
        assert grasp_pid not in kids and len(kids) == 4
        up.send_signal(signal.SIGTERM)
        up.wait(30)
        time.sleep(0.5)
        for pid in kids:
            assert not os.path.exists(f"/proc/{pid}") or "zombie" in open(f"/proc/{pid}/status").read().lower()
    finally:
        if up.poll() is None:
            up.kill()


def test_internal_services_accept_only_the_orchestrators_token():
    """Model servers with a token: the orchestrator (holding the internal token) gets answers, other callers
    are UNAUTHENTICATED, so no one but the orchestrator can prepare or read scenes."""
    from anypart.grasp.server import create as gr
    from anypart.orchestrator.server import create as orch
    from anypart.orchestrator.stages import Endpoints, GrpcStages
    from anypart.v1 import grasp_pb2, grasp_pb2_grpc
    from tests.helpers import ServerThread, config

    g = ServerThread(*gr("antipodal", config(token="internal-s3cret")))
    stages = GrpcStages(Endpoints("127.0.0.1:1", "127.0.0.1:1", g.address), internal_token="internal-s3cret")
    o = ServerThread(*orch(config(), stages=stages))
    try:
        rgb, depth, K, top = _frame()
        with AnyPartClient(o.address) as c:
            assert len(c.grasp_part(rgb, depth, K, "box, top", mask=top, timeout=30).grasps)
        with grpc.insecure_channel(g.address) as ch:
            with pytest.raises(grpc.RpcError) as e:
                grasp_pb2_grpc.GraspServiceStub(ch).PredictGrasps(grasp_pb2.PredictGraspsRequest(scene_key="x"),
                                                                  timeout=10)
        assert e.value.code() == grpc.StatusCode.UNAUTHENTICATED
    finally:
        o.stop()
        g.stop()


def test_manifests_admit_only_the_orchestrator_to_the_model_services():
    import pathlib

    import yaml

    base = pathlib.Path(__file__).resolve().parent.parent / "deploy" / "k8s" / "base"
    pol = next(d for d in yaml.safe_load_all((base / "network-policy.yaml").read_text())
               if d["metadata"]["name"] == "anypart-models-from-orchestrator-only")
    sel = pol["spec"]["podSelector"]["matchExpressions"][0]
    assert set(sel["values"]) == {"detector", "segmenter", "grasp"}
    (rule,) = pol["spec"]["ingress"]
    assert rule["from"][0]["podSelector"]["matchLabels"]["app.kubernetes.io/component"] == "orchestrator"
    assert "network-policy.yaml" in (base / "kustomization.yaml").read_text()
    for svc in ("detector", "segmenter", "grasp"):
        docs = list(yaml.safe_load_all((base / f"{svc}.yaml").read_text()))
        env = docs[0]["spec"]["template"]["spec"]["containers"][0]["env"]
        tok = next(e for e in env if e["name"] == "ANYPART_TOKEN")
        assert tok["valueFrom"]["secretKeyRef"]["name"] == "anypart-internal"
    orch_env = list(yaml.safe_load_all((base / "orchestrator.yaml").read_text()))[0]["spec"]["template"]["spec"]["containers"][0]["env"]
    assert any(e["name"] == "ANYPART_INTERNAL_TOKEN" for e in orch_env)


def test_a_grasp_replica_stopped_under_load_fails_no_request():
    """Two grasp replicas behind one orchestrator (round robin, retry on UNAVAILABLE); one stops mid-load."""
    from anypart.grasp.server import create as gr
    from anypart.orchestrator.server import create as orch
    from anypart.orchestrator.stages import Endpoints
    from tests.helpers import ServerThread, config

    a, b = ServerThread(*gr("antipodal", config())), ServerThread(*gr("antipodal", config()))
    both = f"ipv4:{a.address},{b.address}"
    o = ServerThread(*orch(config(), endpoints=Endpoints("127.0.0.1:1", "127.0.0.1:1", both)))
    rgb, depth, K, top = _frame()
    failures, done = [], []

    def client(i):
        with AnyPartClient(o.address) as c:
            for _ in range(6):
                try:
                    assert len(c.grasp_part(rgb, depth, K, "box, top", mask=top, timeout=30).grasps)
                    done.append(i)
                except Exception as e:  # noqa: BLE001 - every failure counts
                    failures.append(repr(e)[:200])

    try:
        with cf.ThreadPoolExecutor(6) as pool:
            futs = [pool.submit(client, i) for i in range(6)]
            time.sleep(0.8)
            a.run(a.host.stop(5.0))  # one replica goes away (graceful, as in a rolling update) under load
            for f in futs:
                f.result()
        assert not failures, failures[:3]
        assert len(done) == 36
    finally:
        o.stop()
        b.stop()


GRPCURL = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), ".tools", "grpcurl")


@pytest.mark.skipif(not os.path.exists(GRPCURL), reason="grpcurl not fetched (make .tools/grpcurl)")
def test_a_client_nobody_here_wrote_grpcurl(cluster, tmp_path):
    """grpcurl lists the services by reflection and calls GraspPart from JSON: both refused without the token,
    answered with it."""
    import json as _json

    from google.protobuf.json_format import MessageToJson

    from anypart.orchestrator.server import create as orch
    from anypart.orchestrator.stages import Endpoints
    from tests.helpers import ServerThread, config

    ep = Endpoints(cluster["detector"].address, cluster["segmenter"].address, cluster["grasp"].address)
    o = ServerThread(*orch(config(token="s3cret"), endpoints=ep))
    try:
        hidden = subprocess.run([GRPCURL, "-plaintext", o.address, "list"], capture_output=True, text=True, timeout=30)
        assert hidden.returncode != 0 and "Unauthenticated" in hidden.stderr  # reflection needs the token too
        listed = subprocess.run([GRPCURL, "-plaintext", "-H", "authorization: Bearer s3cret", o.address, "list"],
                                capture_output=True, text=True, timeout=30)
        assert listed.returncode == 0, listed.stderr
        assert {"anypart.v1.AnyPartService", "grpc.health.v1.Health"} <= set(listed.stdout.split())
        rgb, depth, K, top = _frame()
        body = tmp_path / "req.json"
        body.write_text(MessageToJson(AnyPartClient.build_request(rgb, depth, K, "box, top", mask=top)))
        call = [GRPCURL, "-plaintext", "-max-msg-sz", str(32 << 20), "-d", "@", o.address,
                "anypart.v1.AnyPartService/GraspPart"]
        denied = subprocess.run(call, stdin=body.open(), capture_output=True, text=True, timeout=60)
        assert denied.returncode != 0 and "Unauthenticated" in denied.stdout + denied.stderr
        ok = subprocess.run(call[:1] + ["-H", "authorization: Bearer s3cret"] + call[1:], stdin=body.open(),
                            capture_output=True, text=True, timeout=60)
        assert ok.returncode == 0, ok.stderr[-500:]
        assert _json.loads(ok.stdout)["grasps"]
        bad = subprocess.run(call[:1] + ["-H", "authorization: Bearer s3cret"] + call[1:],
                             input='{"prompt": {"text": "box, top"}}', capture_output=True, text=True, timeout=60)
        assert "InvalidArgument" in bad.stdout + bad.stderr
    finally:
        o.stop()
