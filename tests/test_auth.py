"""Auth and errors at the door: the token is checked from metadata before the message is parsed, reflection
needs it, health does not; a server refuses to serve beyond loopback without one; a bug's text stays in the
server's log (the caller gets a reference)."""
from __future__ import annotations

import grpc
import numpy as np
import pytest

from anypart.codec import encode_image
from anypart.serving.config import ServerConfig
from anypart.v1 import detector_pb2
from tests.helpers import ServerThread, config

DETECT = "/anypart.v1.DetectorService/Detect"


def _raw(address: str, payload: bytes, token: str | None = None):
    with grpc.insecure_channel(address) as ch:
        call = ch.unary_unary(DETECT, request_serializer=lambda b: b, response_deserializer=lambda b: b)
        md = (("authorization", f"Bearer {token}"),) if token else ()
        try:
            call(payload, timeout=10, metadata=md)
        except grpc.RpcError as e:
            return e.code(), e.details()
    return grpc.StatusCode.OK, ""


@pytest.fixture(scope="module")
def guarded_detector():
    from anypart.detector.server import create

    t = ServerThread(*create("synthetic", config(token="s3cret")))
    yield t
    t.stop()


def test_a_missing_token_is_refused_before_the_message_is_parsed(guarded_detector):
    garbage = b"\xff" * 4096  # not a DetectRequest: parsing it would be INVALID_ARGUMENT
    assert _raw(guarded_detector.address, garbage)[0] == grpc.StatusCode.UNAUTHENTICATED
    assert _raw(guarded_detector.address, garbage, token="wrong")[0] == grpc.StatusCode.UNAUTHENTICATED
    assert _raw(guarded_detector.address, garbage, token="s3cret")[0] == grpc.StatusCode.INVALID_ARGUMENT


def test_reflection_needs_the_token_and_health_does_not(guarded_detector):
    from grpc_reflection.v1alpha import reflection_pb2, reflection_pb2_grpc

    from anypart.services import check_address

    assert check_address(guarded_detector.address) == "SERVING"
    with grpc.insecure_channel(guarded_detector.address) as ch:
        stub = reflection_pb2_grpc.ServerReflectionStub(ch)
        req = reflection_pb2.ServerReflectionRequest(list_services="")
        with pytest.raises(grpc.RpcError) as e:
            list(stub.ServerReflectionInfo(iter([req]), timeout=10))
        assert e.value.code() == grpc.StatusCode.UNAUTHENTICATED
        ok = list(stub.ServerReflectionInfo(iter([req]), timeout=10, metadata=(("authorization", "Bearer s3cret"),)))
        assert any(s.name == "anypart.v1.DetectorService" for s in ok[0].list_services_response.service)


def test_serving_beyond_loopback_needs_a_token_or_an_explicit_opt_out():
    with pytest.raises(ValueError, match="without a token"):
        ServerConfig(host="0.0.0.0").validate()
    ServerConfig(host="0.0.0.0", allow_no_auth=True).validate()
    ServerConfig(host="0.0.0.0", token="t", allow_insecure_token=True).validate()
    ServerConfig(host="127.0.0.1").validate()  # loopback: the local cluster, tests


def test_a_bug_answers_internal_with_a_reference_and_no_text_of_it(cluster, mug_scene):
    from anypart.detector.server import create
    from anypart.errors import Internal
    from anypart.orchestrator.server import create as orch
    from anypart.orchestrator.stages import Endpoints

    d = ServerThread(*create("tests.doubles:CrashingDetector", config()))
    try:
        req = detector_pb2.DetectRequest(image=encode_image(np.zeros((32, 32, 3), np.uint8)), prompts=["mug"])
        with grpc.insecure_channel(d.address) as ch:
            with pytest.raises(grpc.RpcError) as e:
                ch.unary_unary(DETECT, request_serializer=lambda m: m.SerializeToString(),
                               response_deserializer=lambda b: b)(req, timeout=10, metadata=(("x-request-id", "ref-42"),))
        assert e.value.code() == grpc.StatusCode.INTERNAL
        assert "ref-42" in e.value.details() and "secret" not in e.value.details() and "0x7f" not in e.value.details()
        # relayed by the orchestrator: the model server's text does not reach the public caller either
        from anypart.client import AnyPartClient

        s = mug_scene
        ep = Endpoints(d.address, cluster["segmenter"].address, cluster["grasp"].address)
        o = ServerThread(*orch(config(), endpoints=ep))
        try:
            with AnyPartClient(o.address) as c, pytest.raises(Internal) as e2:
                c.grasp_part(s.rgb, s.depth, s.K, "mug, handle", timeout=20)
            assert "secret" not in e2.value.message and "reference" in e2.value.message
        finally:
            o.stop()
    finally:
        d.stop()


def test_tls_port_with_a_plaintext_loopback_port_for_probes(tmp_path):
    """With TLS on the public port, ANYPART_LOOPBACK_PORT serves plaintext on 127.0.0.1 for in-pod health probes;
    the healthcheck speaks TLS with --tls-ca."""
    import shutil

    if shutil.which("openssl") is None:
        pytest.skip("openssl is not installed")
    from anypart.cli.tokens import write_tls
    from anypart.detector.server import create
    from anypart.cluster.healthcheck import main as healthcheck
    from anypart.cluster.launcher import free_port

    crt, key = write_tls(tmp_path)
    lo = free_port()
    t = ServerThread(*create("synthetic", config(token="t", tls_cert=str(crt), tls_key=str(key), loopback_port=lo)))
    try:
        assert healthcheck(["hc", f"127.0.0.1:{lo}"]) == 0
        assert healthcheck(["hc", "--tls-ca", str(crt), t.address]) == 0
        assert healthcheck(["hc", t.address]) == 1  # plaintext against the TLS port
    finally:
        t.stop()
