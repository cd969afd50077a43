"""The serving kit over real gRPC on 127.0.0.1 port 0: validation, limits, health, auth, deadlines."""
from __future__ import annotations

import time

import grpc
import numpy as np
import pytest
from grpc_health.v1 import health_pb2, health_pb2_grpc

from anypart.client import AnyPartClient
from anypart.codec import encode_depth, encode_image, encode_intrinsics
from anypart.errors import (DeadlineExceeded, FailedPrecondition, InvalidArgument, ResourceExhausted, Unauthenticated,
                            from_rpc_error)
from anypart.orchestrator.stages import Deadline, Endpoints
from anypart.v1 import common_pb2, detector_pb2, detector_pb2_grpc, grasp_pb2, grasp_pb2_grpc
from anypart.detector.backends.synthetic import SyntheticDetector
from anypart.segmenter.backends.synthetic import SyntheticSegmenter
from tests.doubles import WeightlessDetector
from tests.helpers import ServerThread, config


def _health(addr, service=""):
    with grpc.insecure_channel(addr) as ch:
        r = health_pb2_grpc.HealthStub(ch).Check(health_pb2.HealthCheckRequest(service=service), timeout=2)
        return health_pb2.HealthCheckResponse.ServingStatus.Name(r.status)


def _request(s, **kw):
    return AnyPartClient.build_request(s.rgb, s.depth, s.K, "mug, handle", **kw)


def _call(addr, req, timeout=10.0):
    with AnyPartClient(addr) as c:
        return c.grasp_part_raw(req, timeout=timeout)


@pytest.mark.parametrize("breaker,field", [
    (lambda r: setattr(r.rgb, "data", r.rgb.data[:-1]), "rgb.data"),
    (lambda r: setattr(r.depth, "data", np.full(len(r.depth.data) // 4, np.nan, "<f4").tobytes()), "depth.data"),
    (lambda r: setattr(r.depth, "data", np.full(len(r.depth.data) // 4, -1.0, "<f4").tobytes()), "depth.data"),
    (lambda r: r.intrinsics.CopyFrom(common_pb2.CameraIntrinsics()), "intrinsics.fx"),
    (lambda r: r.prompt.CopyFrom(type(r.prompt)(text="")), "prompt.text"),
    (lambda r: setattr(r.depth, "width", r.depth.width - 1), "depth"),  # its size against rgb, before any decode
])
def test_invalid_requests_name_the_field(cluster, mug_scene, breaker, field):
    req = _request(mug_scene, mask=mug_scene.mask("handle"))
    breaker(req)
    with pytest.raises(InvalidArgument) as e:
        _call(cluster["orchestrator"].address, req)
    assert field in [f for f, _ in e.value.violations]
    assert _health(cluster["orchestrator"].address) == "SERVING"  # bad input never crashes a server


def test_message_one_byte_over_the_limit_is_rejected(mug_scene):
    from anypart.orchestrator.server import create as orch

    req = _request(mug_scene, mask=mug_scene.mask("handle"))
    limit = req.ByteSize() - 1
    o = ServerThread(*orch(config(max_message_bytes=limit), endpoints=Endpoints("127.0.0.1:1", "127.0.0.1:1",
                                                                                 "127.0.0.1:1")))
    try:
        with pytest.raises(ResourceExhausted):
            _call(o.address, req)
    finally:
        o.stop()


def test_health_goes_serving_after_load_and_missing_weights_stay_not_serving():
    from anypart.detector.server import create as det

    host, servicer = det(config=config(), backend=SyntheticDetector("synthetic"))
    t = ServerThread(host, servicer, ready=False)
    try:
        assert _health(t.address) == "NOT_SERVING"
        t.load()
        assert _health(t.address) == "SERVING"
        assert _health(t.address, "anypart.v1.DetectorService") == "SERVING"
    finally:
        t.stop()
    w = ServerThread(*det(config=config(), backend=WeightlessDetector("weightless")))
    try:
        assert _health(w.address) == "NOT_SERVING"
        with grpc.insecure_channel(w.address) as ch:
            stub = detector_pb2_grpc.DetectorServiceStub(ch)
            with pytest.raises(grpc.RpcError) as e:
                stub.Detect(detector_pb2.DetectRequest(image=encode_image(np.zeros((4, 4, 3), np.uint8)),
                                                       prompts=["mug"]), timeout=5)
            err = from_rpc_error(e.value)
            assert isinstance(err, FailedPrecondition) and "anypart models download" in err.message
            info = stub.Describe(detector_pb2.DetectorServiceDescribeRequest(), timeout=5).backend
            assert not info.weights_present and not info.loaded and "not-here" in info.message
    finally:
        w.stop()


def test_concurrency_limit_answers_resource_exhausted(mug_scene):
    from anypart.segmenter.server import create as seg
    from anypart.segmenter.server import segmenter_pb2, segmenter_pb2_grpc

    t = ServerThread(*seg(config=config(max_concurrency=1), backend=SyntheticSegmenter("slow", delay_s=1.0)))
    try:
        with grpc.insecure_channel(t.address) as ch:
            stub = segmenter_pb2_grpc.PartSegmenterServiceStub(ch)
            req = segmenter_pb2.SegmentRequest(image=encode_image(mug_scene.rgb[:50, :50]), part_prompt="handle")
            first = stub.Segment.future(req, timeout=10)
            time.sleep(0.3)
            with pytest.raises(grpc.RpcError) as e:
                stub.Segment(req, timeout=10)
            assert e.value.code() == grpc.StatusCode.RESOURCE_EXHAUSTED
            assert first.result().mask.height == 50
    finally:
        t.stop()


def test_deadline_is_honoured_end_to_end(mug_scene):
    from anypart.detector.server import create as det
    from anypart.grasp.server import create as gr
    from anypart.orchestrator.server import create as orch
    from anypart.segmenter.server import create as seg

    d = ServerThread(*det(config=config(), backend=SyntheticDetector("synthetic")))
    s = ServerThread(*seg(config=config(), backend=SyntheticSegmenter("slow", delay_s=3.0)))
    g = ServerThread(*gr("antipodal", config()))
    o = ServerThread(*orch(config(), endpoints=Endpoints(d.address, s.address, g.address)))
    try:
        t0 = time.perf_counter()
        with pytest.raises(DeadlineExceeded):
            _call(o.address, _request(mug_scene), timeout=1.0)
        assert time.perf_counter() - t0 < 2.0
    finally:
        for t in (o, d, s, g):
            t.stop()


def test_each_downstream_call_gets_at_most_the_time_left(mug_scene):
    """A recording Stages: every timeout passed down is <= what the caller had left at that moment."""
    import asyncio

    from anypart.detection import Detection
    from anypart.grasps import GraspSet
    from anypart.orchestrator.pipeline import grasp_part

    seen = []

    class Recording:
        async def prepare_scene(self, rid, depth, K, timeout):
            seen.append(("prepare", timeout, dl.t_end - time.monotonic()))

        async def detect(self, rid, image, prompts, timeout, depth=None):
            seen.append(("detect", timeout, dl.t_end - time.monotonic()))
            await asyncio.sleep(0.2)
            return [Detection((100, 100, 400, 400), 0.9, prompts[0])]

        async def segment(self, rid, crop, part, obj, timeout, depth=None):
            seen.append(("segment", timeout, dl.t_end - time.monotonic()))
            return np.ones(crop.shape[:2], bool), 1.0

        async def predict(self, key, mask, request, timeout, depth=None, K=None):
            seen.append(("predict", timeout, dl.t_end - time.monotonic()))
            return GraspSet()

    dl = Deadline(1.5)
    asyncio.run(grasp_part(_request(mug_scene), Recording(), dl))
    assert sorted(s[0] for s in seen) == ["detect", "predict", "prepare", "segment"]
    assert seen[-1][0] == "predict"
    for _, timeout, left in seen:
        assert timeout <= left + 1e-3 and timeout <= 1.5
    assert seen[-1][1] < 1.3  # the detector's 0.2 s were taken off


def test_bearer_token_required_on_the_public_port(cluster, mug_scene):
    from anypart.orchestrator.server import create as orch

    d, s, g = cluster["detector"], cluster["segmenter"], cluster["grasp"]
    o = ServerThread(*orch(config(token="s3cret"), endpoints=Endpoints(d.address, s.address, g.address)))
    try:
        req = _request(mug_scene, mask=mug_scene.mask("handle"))
        with pytest.raises(Unauthenticated):
            _call(o.address, req)
        with AnyPartClient(o.address, token="wrong") as c, pytest.raises(Unauthenticated):
            c.grasp_part_raw(req)
        with AnyPartClient(o.address, token="s3cret") as c:
            assert len(c.grasp_part_raw(req).grasps) >= 1
            assert c.health() == "SERVING"  # health stays open for probes
    finally:
        o.stop()


def test_predict_without_a_prepared_scene_is_not_found_then_inline_works(cluster, mug_scene):
    s = mug_scene
    with grpc.insecure_channel(cluster["grasp"].address) as ch:
        stub = grasp_pb2_grpc.GraspServiceStub(ch)
        from anypart.codec import encode_mask

        req = grasp_pb2.PredictGraspsRequest(scene_key="nope", part_mask=encode_mask(s.mask("handle")))
        with pytest.raises(grpc.RpcError) as e:
            stub.PredictGrasps(req, timeout=10)
        assert e.value.code() == grpc.StatusCode.NOT_FOUND
        req.depth.CopyFrom(encode_depth(s.depth))
        req.intrinsics.CopyFrom(encode_intrinsics(s.K))
        assert len(stub.PredictGrasps(req, timeout=30).grasps) >= 1
        req.options.top_k = 10**6  # the grasp service bounds its own work: the options' limits, before decoding
        with pytest.raises(grpc.RpcError) as e:
            stub.PredictGrasps(req, timeout=10)
        assert e.value.code() == grpc.StatusCode.INVALID_ARGUMENT and "options.top_k" in e.value.details()


def test_metrics_count_rpcs(cluster, mug_scene):
    from prometheus_client import REGISTRY

    before = REGISTRY.get_sample_value("anypart_rpc_total", {"service": "orchestrator", "method": "GraspPart",
                                                              "code": "OK"}) or 0
    _call(cluster["orchestrator"].address, _request(mug_scene, mask=mug_scene.mask("handle")))
    after = REGISTRY.get_sample_value("anypart_rpc_total", {"service": "orchestrator", "method": "GraspPart",
                                                             "code": "OK"})
    assert after == before + 1
    assert REGISTRY.get_sample_value("anypart_stage_seconds_count", {"stage": "predict_grasps"}) >= 1


@pytest.mark.skipif(__import__("shutil").which("openssl") is None, reason="openssl is not installed")
def test_tls_and_token_on_the_public_port(cluster, mug_scene, tmp_path):
    import subprocess

    from anypart.orchestrator.server import create as orch

    key, cert = tmp_path / "key.pem", tmp_path / "cert.pem"
    subprocess.run(["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", str(key), "-out", str(cert),
                    "-days", "1", "-subj", "/CN=localhost", "-addext", "subjectAltName=DNS:localhost,IP:127.0.0.1"],
                   check=True, capture_output=True, timeout=60)
    d, s, g = cluster["detector"], cluster["segmenter"], cluster["grasp"]
    o = ServerThread(*orch(config(token="t0ken", tls_cert=str(cert), tls_key=str(key)),
                           endpoints=Endpoints(d.address, s.address, g.address)))
    try:
        req = _request(mug_scene, mask=mug_scene.mask("handle"))
        with AnyPartClient(o.address, token="t0ken", tls_root_cert=cert.read_bytes()) as c:
            assert len(c.grasp_part_raw(req, timeout=30).grasps) >= 1
        with AnyPartClient(o.address, token="wrong", tls_root_cert=cert.read_bytes()) as c, \
                pytest.raises(Unauthenticated):
            c.grasp_part_raw(req, timeout=30)
        with AnyPartClient(o.address, token="t0ken") as c, pytest.raises(Exception):  # plaintext to a TLS port
            c.grasp_part_raw(req, timeout=5)
    finally:
        o.stop()
