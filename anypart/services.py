"""The cluster's services by role, in one place: their gRPC names (from the generated descriptors, as grpc's
greeter_server_with_reflection example takes them), default ports, the environment variables that point the
orchestrator at each model service, each model service's Describe call, and one health check."""
from __future__ import annotations

import grpc
from grpc_health.v1 import health_pb2, health_pb2_grpc

from anypart.v1 import (anypart_pb2, detector_pb2, detector_pb2_grpc, grasp_pb2, grasp_pb2_grpc, segmenter_pb2,
                        segmenter_pb2_grpc)

_SERVICES = {
    "orchestrator": anypart_pb2.DESCRIPTOR.services_by_name["AnyPartService"],
    "detector": detector_pb2.DESCRIPTOR.services_by_name["DetectorService"],
    "segmenter": segmenter_pb2.DESCRIPTOR.services_by_name["PartSegmenterService"],
    "grasp": grasp_pb2.DESCRIPTOR.services_by_name["GraspService"],
}
SERVICE_NAMES = {role: s.full_name for role, s in _SERVICES.items()}
# the frames each request carries: received as views of the wire bytes, not copied into the message
# (anypart.wire; the servers' guard splits them off, handlers read them with anypart.wire.payload)
_LARGE = {("orchestrator", "GraspPart"): ("rgb.data", "depth.data", "provided_mask.counts"),
          ("detector", "Detect"): ("image.data", "depth.data"),
          ("segmenter", "Segment"): ("image.data", "depth.data"),
          ("grasp", "PrepareScene"): ("depth.data",),
          ("grasp", "PredictGrasps"): ("depth.data",)}


def _large_fields() -> dict:
    from google.protobuf import message_factory

    out = {}
    for (role, name), paths in _LARGE.items():
        m = _SERVICES[role].methods_by_name[name]
        out[f"/{_SERVICES[role].full_name}/{name}"] = (message_factory.GetMessageClass(m.input_type), paths)
    return out


LARGE_FIELDS = _large_fields()  # method path -> (request class, "field.subfield" paths)
DEFAULT_PORTS = {"orchestrator": 50051, "detector": 50052, "segmenter": 50053, "grasp": 50054}
ADDRESS_ENV = {"detector": "ANYPART_DETECTOR_ADDR", "segmenter": "ANYPART_SEGMENTER_ADDR", "grasp": "ANYPART_GRASP_ADDR"}
PARENT_PID_ENV = "ANYPART_PARENT_PID"  # set by the local launcher: a server it started ends when the launcher ends
# each model service's Describe: (stub class, request class); the stubs work on sync and asyncio channels
DESCRIBE = {
    "detector": (detector_pb2_grpc.DetectorServiceStub, detector_pb2.DetectorServiceDescribeRequest),
    "segmenter": (segmenter_pb2_grpc.PartSegmenterServiceStub, segmenter_pb2.PartSegmenterServiceDescribeRequest),
    "grasp": (grasp_pb2_grpc.GraspServiceStub, grasp_pb2.GraspServiceDescribeRequest),
}


def to_wire(request) -> bytes:
    """A request as it goes on the wire: already-serialized bytes (:func:`anypart.wire.serialize_with`) as they
    are, a message serialized."""
    return request if isinstance(request, bytes) else request.SerializeToString()


class WireStub:
    """A service's stub whose methods (one per RPC in the generated descriptor) take a message or its
    serialized bytes, so a caller can send a large frame serialized once, by hand (sync and asyncio channels)."""

    def __init__(self, channel, role: str):
        from google.protobuf import message_factory

        service = _SERVICES[role]
        for m in service.methods:
            setattr(self, m.name, channel.unary_unary(
                f"/{service.full_name}/{m.name}", request_serializer=to_wire,
                response_deserializer=message_factory.GetMessageClass(m.output_type).FromString))


def default_address(role: str, host: str = "127.0.0.1") -> str:
    return f"{host}:{DEFAULT_PORTS[role]}"


def health_status(channel: grpc.Channel, service: str = "", timeout: float = 2.0) -> str:
    """The gRPC health protocol's answer for ``service`` ("" = the server) as its name (SERVING, NOT_SERVING);
    raises grpc.RpcError when the server does not answer."""
    r = health_pb2_grpc.HealthStub(channel).Check(health_pb2.HealthCheckRequest(service=service), timeout=timeout)
    return health_pb2.HealthCheckResponse.ServingStatus.Name(r.status)


def check_address(address: str, service: str = "", timeout: float = 2.0, tls_root_cert: bytes | None = None,
                  server_name: str | None = None) -> str:
    """:func:`health_status` over a fresh channel (TLS with ``tls_root_cert``, the certificate checked for
    ``server_name``); the error code's name when the server does not answer."""
    if tls_root_cert is not None:
        opts = [("grpc.ssl_target_name_override", server_name)] if server_name else []
        channel = grpc.secure_channel(address, grpc.ssl_channel_credentials(root_certificates=tls_root_cert), opts)
    else:
        channel = grpc.insecure_channel(address)
    with channel as ch:
        try:
            return health_status(ch, service, timeout)
        except grpc.RpcError as e:
            return e.code().name


def describe(role: str, address: str, timeout: float = 2.0):
    """A model service's ``BackendInfo`` (sync)."""
    stub_cls, req_cls = DESCRIBE[role]
    with grpc.insecure_channel(address) as ch:
        return stub_cls(ch).Describe(req_cls(), timeout=timeout).backend
