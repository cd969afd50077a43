"""The Python SDK for robots: ``AnyPartClient`` talks to the public orchestrator (no torch needed).

    from anypart.client import AnyPartClient
    with AnyPartClient("127.0.0.1:50051") as client:
        result = client.grasp_part(rgb, depth_m, (fx, fy, cx, cy), "red mug, handle", T_base_cam=T)
        best = result.grasps.poses[0]          # 4x4 TCP pose in the camera frame
        best_base = result.grasps_base.poses[0]  # ... and in the robot base frame

Errors arrive as the typed exceptions of :mod:`anypart.errors` (NotFound, InvalidArgument, ...).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import grpc
import numpy as np

from anypart.codec import decode_mask, encode_depth, encode_image, encode_intrinsics, encode_mask, encode_transform
from anypart.geometry import Intrinsics
from anypart.errors import from_rpc_error
from anypart.grasps import GraspSet, from_proto
from anypart.options import DEFAULT_TOP_K, GraspOptions
from anypart.serving.config import DEFAULT_MAX_MESSAGE_BYTES, channel_options
from anypart.services import SERVICE_NAMES, health_status
from anypart.v1 import anypart_pb2, anypart_pb2_grpc, common_pb2

MODES = {"mask": common_pb2.CONDITIONING_MODE_MASK, "post_filter": common_pb2.CONDITIONING_MODE_POST_FILTER}


@dataclass
class GraspResult:
    request_id: str
    grasps: GraspSet  # camera frame, best first
    grasps_base: GraspSet | None  # base frame, when T_base_cam was sent
    box: tuple[float, float, float, float] | None
    box_score: float | None
    mask: np.ndarray  # H x W bool, the part mask used
    timings_ms: dict[str, float] = field(default_factory=dict)
    response: anypart_pb2.GraspPartResponse | None = None
    resolution: dict = field(default_factory=dict)  # how the cluster read the prompt: object, part, task, why

    def to_json(self) -> dict:
        from anypart.grasps import quat_from_matrix

        return {
            "request_id": self.request_id,
            "grasps": [{
                "position": [float(v) for v in T[:3, 3]],
                "quaternion": [float(v) for v in quat_from_matrix(T[:3, :3])],
                "width": float(w), "score": float(s), "approach": [float(v) for v in T[:3, 2]],
            } for T, w, s in zip(self.grasps.poses, self.grasps.widths, self.grasps.scores)],
            "box": list(self.box) if self.box is not None else None,
            "resolution": self.resolution,
            "timings_ms": {k: round(v, 3) for k, v in self.timings_ms.items()},
        }


class _TokenAuth(grpc.AuthMetadataPlugin):
    def __init__(self, token: str):
        self.token = token

    def __call__(self, context, callback):
        callback((("authorization", f"Bearer {self.token}"),), None)


class AnyPartClient:
    def __init__(self, address: str, *, token: str | None = None, tls_root_cert: bytes | None = None,
                 tls: bool = False, timeout_s: float = 30.0, max_message_bytes: int = DEFAULT_MAX_MESSAGE_BYTES):
        opts = channel_options(max_message_bytes, round_robin=False, service=SERVICE_NAMES["orchestrator"])
        if tls or tls_root_cert is not None:
            creds = grpc.ssl_channel_credentials(root_certificates=tls_root_cert)
            if token:
                creds = grpc.composite_channel_credentials(creds, grpc.metadata_call_credentials(_TokenAuth(token)))
            self._channel = grpc.secure_channel(address, creds, options=opts)
            self._metadata: tuple = ()
        else:
            self._channel = grpc.insecure_channel(address, options=opts)
            self._metadata = (("authorization", f"Bearer {token}"),) if token else ()
        self._stub = anypart_pb2_grpc.AnyPartServiceStub(self._channel)
        self.timeout_s = timeout_s

    def __enter__(self) -> "AnyPartClient":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        self._channel.close()

    def _call(self, method, request, timeout):
        try:
            return method(request, timeout=timeout or self.timeout_s, metadata=self._metadata)
        except grpc.RpcError as e:
            raise from_rpc_error(e) from None

    @staticmethod
    def build_request(rgb: np.ndarray, depth_m: np.ndarray, intrinsics: Intrinsics | Sequence[float],
                      prompt: str | tuple[str, str], *, T_base_cam: np.ndarray | None = None,
                      mask: np.ndarray | None = None, box: Sequence[float] | None = None, top_k: int = DEFAULT_TOP_K,
                      mode: str = "mask", request_id: str = "", box_fallbacks: int = 0, seed: int = 0,
                      rgb_format: int = common_pb2.PIXEL_FORMAT_RGB8,
                      depth_encoding: int = common_pb2.DEPTH_ENCODING_FLOAT32) -> anypart_pb2.GraspPartRequest:
        K = intrinsics if isinstance(intrinsics, Intrinsics) else Intrinsics(*map(float, intrinsics))
        if isinstance(prompt, tuple):
            p = anypart_pb2.Prompt(object=prompt[0], part=prompt[1])
        else:
            p = anypart_pb2.Prompt(text=prompt)
        req = anypart_pb2.GraspPartRequest(
            request_id=request_id, rgb=encode_image(rgb, rgb_format), depth=encode_depth(depth_m, depth_encoding),
            intrinsics=encode_intrinsics(K), prompt=p,
            options=GraspOptions(top_k=top_k, mode=MODES[mode], box_fallbacks=box_fallbacks, seed=seed).part_proto())
        if T_base_cam is not None:
            req.t_base_cam.CopyFrom(encode_transform(T_base_cam))
        if mask is not None:
            req.provided_mask.CopyFrom(encode_mask(mask))
        if box is not None:
            req.provided_box.CopyFrom(common_pb2.Box(x0=box[0], y0=box[1], x1=box[2], y1=box[3], score=1.0))
        return req

    def grasp_part_raw(self, request: anypart_pb2.GraspPartRequest, timeout: float | None = None):
        return self._call(self._stub.GraspPart, request, timeout)

    def grasp_part(self, rgb, depth_m, intrinsics, prompt, *, timeout: float | None = None, **kwargs) -> GraspResult:
        resp = self.grasp_part_raw(self.build_request(rgb, depth_m, intrinsics, prompt, **kwargs), timeout)
        return result_from_response(resp)

    def list_backends(self, timeout: float | None = None) -> list[common_pb2.BackendInfo]:
        return list(self._call(self._stub.ListBackends, anypart_pb2.ListBackendsRequest(), timeout).backends)

    def health(self, service: str = "", timeout: float = 2.0) -> str:
        try:
            return health_status(self._channel, service, timeout)
        except grpc.RpcError as e:
            raise from_rpc_error(e) from None


def result_from_response(resp: anypart_pb2.GraspPartResponse) -> GraspResult:
    grasps = from_proto(list(resp.grasps))
    base = from_proto(list(resp.grasps), "base") if resp.grasps and resp.grasps[0].has_pose_base else None
    box = (resp.box.x0, resp.box.y0, resp.box.x1, resp.box.y1) if resp.has_box else None
    return GraspResult(
        request_id=resp.request_id, grasps=grasps, grasps_base=base, box=box,
        box_score=resp.box.score if resp.has_box else None,
        mask=decode_mask(resp.mask) if (resp.mask.counts or resp.mask.data) else np.zeros((0, 0), bool),
        timings_ms={t.stage: t.ms for t in resp.timings}, response=resp, resolution=_resolution(resp))


def _resolution(resp: anypart_pb2.GraspPartResponse) -> dict:
    if not resp.HasField("resolution"):
        return {}
    r = resp.resolution
    return {"object": r.object, "part": r.part, "task": r.task, "qualifiers": list(r.qualifiers),
            "part_candidates": list(r.part_candidates), "rule": r.rule, "confidence": round(float(r.confidence), 3),
            "chosen_detection": int(r.chosen_detection)}
