"""The orchestrator's view of the model services: detect, segment, prepare, predict.

:class:`GrpcStages` calls the model servers over gRPC (detector and segmenter: round-robin over replicas,
UNAVAILABLE retried on another one; grasp: a scene's two calls on one replica, :mod:`.replicas`; each call
given at most the time the caller has left). Tests and the
latency benchmark can pass any other object with the same coroutines.
"""
from __future__ import annotations

import asyncio
import logging
import time
from collections import OrderedDict
from dataclasses import dataclass
from typing import Protocol

import grpc
import numpy as np

from anypart.codec import decode_mask, depth_header, encode_intrinsics, encode_mask, image_header
from anypart.geometry import Intrinsics
from anypart.detection import Detection
from anypart.errors import Internal, DeadlineExceeded, FailedPrecondition, NotFound, Unavailable, from_rpc_error
from anypart.grasps import GraspSet, from_proto
from anypart.options import GraspOptions
from anypart.serving.threads import to_thread_to_end
from anypart.serving.config import DEFAULT_MAX_MESSAGE_BYTES, channel_options
from anypart.serving.shm import SharedFrames
from anypart.services import DESCRIBE, SERVICE_NAMES, WireStub
from anypart.wire import serialize_with
from anypart.orchestrator.replicas import ReplicaSet
from anypart.v1 import common_pb2, detector_pb2, grasp_pb2, segmenter_pb2

log = logging.getLogger(__name__)
_SHM_UNREADABLE = ("SHM_NOT_FOUND", "SHM_DISABLED")  # a grasp server that cannot read our frames
# Frames larger than this are copied into requests (and into shared memory) in a worker thread, not on the event
# loop every request shares: a 640x480 frame's copy is shorter than a thread hop, the largest frames' copies take
# tens of milliseconds that would hold every other caller's request on this loop.
LOOP_COPY_MAX_BYTES = 4 << 20


async def _copy(nbytes: int, fn, *args, cleanup=None, **kwargs):
    """``fn(*args, **kwargs)``: on the loop for a small frame, in a worker thread above LOOP_COPY_MAX_BYTES (a
    cancelled call waits for it to end, and ``cleanup`` gets what it made: :func:`to_thread_to_end`)."""
    if nbytes > LOOP_COPY_MAX_BYTES:
        return await to_thread_to_end(fn, *args, cleanup=cleanup, **kwargs)
    return fn(*args, **kwargs)


async def _image_request(cls, image: np.ndarray, depth: np.ndarray | None, **fields) -> bytes:
    """A Detect / Segment request, serialized: ``fields``, the image and, when given, the depth, each frame
    copied once, into the wire bytes (:func:`~anypart.wire.serialize_with`; built off the loop when large,
    :func:`_copy`)."""
    def build():
        req = cls(image=image_header(image), **fields)
        payloads = [("image.data", image)]
        if depth is not None:
            header, arr = depth_header(depth)
            req.depth.CopyFrom(header)
            payloads.append(("depth.data", arr))
        return serialize_with(req, payloads)

    return await _copy(image.nbytes + (depth.nbytes if depth is not None else 0), build)


# codes that say a model server failed on its side, not that the request was wrong: their text is not relayed
_SERVER_SIDE = (grpc.StatusCode.INTERNAL, grpc.StatusCode.UNKNOWN, grpc.StatusCode.FAILED_PRECONDITION,
                grpc.StatusCode.DATA_LOSS, grpc.StatusCode.UNIMPLEMENTED, grpc.StatusCode.UNAUTHENTICATED,
                grpc.StatusCode.PERMISSION_DENIED)


class Deadline:
    """The time a request has left; each downstream call gets at most that (seconds)."""

    def __init__(self, remaining_s: float | None, default_s: float = 30.0, max_s: float | None = None):
        """``remaining_s``: the caller's deadline (None: ``default_s``), at most ``max_s`` when given."""
        left = remaining_s if remaining_s is not None else default_s
        self.t_end = time.monotonic() + (min(left, max_s) if max_s is not None else left)

    def left(self, stage: str, cap_s: float | None = None) -> float:
        left = self.t_end - time.monotonic()
        if left <= 0.005:
            raise DeadlineExceeded(f"deadline exceeded before {stage}")
        return min(left, cap_s) if cap_s else left


class Stages(Protocol):
    """The model stages as the pipeline sees them: arrays in, arrays out (the gRPC side does all proto work)."""

    async def prepare_scene(self, scene_key: str, depth: np.ndarray, K: Intrinsics, timeout: float) -> None: ...

    async def detect(self, request_id: str, rgb: np.ndarray, prompts: list[str], timeout: float,
                     depth: np.ndarray | None = None) -> list[Detection]: ...

    async def segment(self, request_id: str, crop: np.ndarray, part: str, object_: str, timeout: float,
                      depth: np.ndarray | None = None) -> tuple[np.ndarray, float]: ...

    async def predict(self, scene_key: str, mask: np.ndarray, request: GraspOptions, timeout: float,
                      depth: np.ndarray | None = None, K: Intrinsics | None = None) -> GraspSet | None:
        """Grasps (camera frame) on the prepared scene, or with ``depth`` and ``K`` inline; None when the
        prepared scene is not where the call landed (another replica, or expired)."""

    async def describe(self, timeout: float) -> list[common_pb2.BackendInfo]: ...


@dataclass
class Endpoints:
    detector: str
    segmenter: str
    grasp: str


def _target(addr: str) -> str:
    """``host:port`` -> ``dns:///host:port`` so every resolved replica is balanced over."""
    return addr if "://" in addr or addr.startswith(("dns:", "unix:", "ipv4:", "ipv6:")) else f"dns:///{addr}"


class GrpcStages:
    """Channels are opened on first use, inside the serving event loop (aio channels belong to one loop)."""

    def __init__(self, endpoints: Endpoints, max_message_bytes: int = DEFAULT_MAX_MESSAGE_BYTES,
                 internal_token: str | None = None, shm_dir: str | None = None):
        self.endpoints = endpoints
        # depth to the grasp servers through shared memory when they share this host's directory
        # (anypart.serving.shm; checked here, at start); None: inline, over the socket
        self._shm = SharedFrames(shm_dir) if shm_dir else None
        self.max_message_bytes = max_message_bytes
        # the internal services' bearer token (ANYPART_INTERNAL_TOKEN): only the orchestrator holds it
        self._auth = (("authorization", f"Bearer {internal_token}"),) if internal_token else ()
        self._channels: list = []
        self._prepared_on: OrderedDict[str, str] = OrderedDict()  # scene key -> the grasp replica that holds it

    def _open(self) -> None:
        if self._channels:
            return

        def chan(addr: str, service: str):
            return grpc.aio.insecure_channel(_target(addr), options=channel_options(self.max_message_bytes,
                                                                                  service=service))

        def grasp_stub(addr: str):
            ch = chan(addr, SERVICE_NAMES["grasp"])
            return WireStub(ch, "grasp"), ch

        e = self.endpoints
        self._channels = [chan(e.detector, SERVICE_NAMES["detector"]), chan(e.segmenter, SERVICE_NAMES["segmenter"])]
        self._detector, self._segmenter = (WireStub(ch, role) for role, ch in
                                           zip(("detector", "segmenter"), self._channels))
        self._grasps = ReplicaSet(e.grasp, grasp_stub)

    @property
    def detector(self):
        self._open()
        return self._detector

    @property
    def segmenter(self):
        self._open()
        return self._segmenter

    async def _grasp_order(self, scene_key: str) -> list[tuple[str, object]]:
        self._open()
        return await self._grasps.order(scene_key)

    async def _grasp_call(self, method: str, request, timeout: float, scene_key: str, first: str | None = None):
        """``method`` on the scene's replica (``first`` when given), the next in its order on UNAVAILABLE;
        returns (address, response)."""
        order = await self._grasp_order(scene_key)  # never empty: a set holds at least its target
        if first is not None:
            order.sort(key=lambda a_s: a_s[0] != first)
        for addr, stub in order[:-1]:
            try:
                return addr, await self._call("grasp", getattr(stub, method), request, timeout, scene_key)
            except Unavailable:
                continue  # the next replica in the key's order
        addr, stub = order[-1]
        return addr, await self._call("grasp", getattr(stub, method), request, timeout, scene_key)

    async def _call(self, stage: str, method, request, timeout: float, request_id: str):
        try:
            return await method(request, timeout=timeout, metadata=(("x-request-id", request_id), *self._auth))
        except grpc.aio.AioRpcError as e:
            err = from_rpc_error(e)
            if e.code() in _SERVER_SIDE:
                # a model server's own failure: its text (paths, exception text) stays in this log; the caller
                # gets the stage, the code, the reason and a reference to find it
                log.warning("%s answered %s (reference %s): %s", stage, e.code().name, request_id, err.message)
                msg = (f"{stage} service: {e.code().name.lower().replace('_', ' ')} (reference {request_id}: "
                       "the details are in the orchestrator's log)")
                if e.code() in (grpc.StatusCode.UNAUTHENTICATED, grpc.StatusCode.PERMISSION_DENIED):
                    err = Internal(msg)  # the cluster's internal token, not the caller's: not the caller's fault
                err.message = msg
                err.args = (msg,)
            elif e.code() in (grpc.StatusCode.UNAVAILABLE, grpc.StatusCode.DEADLINE_EXCEEDED):
                err.message = f"{stage}: {err.message}"
            raise err from None

    async def _grasp_call_with_depth(self, method: str, request, depth: np.ndarray, timeout: float, scene_key: str,
                                     first: str | None = None):
        """:meth:`_grasp_call` with ``depth`` in ``request``: through shared memory when it is on (the frame is
        removed when the call returns), else inline; a grasp server that cannot read the frame gets it inline,
        and shared memory stays off from then on."""
        shm, key = self._shm, None
        header, arr = depth_header(depth)
        request.depth.CopyFrom(header)

        async def inline() -> bytes:  # the request with the depth, serialized once (one copy of the frame)
            return await _copy(arr.nbytes, serialize_with, request, [("depth.data", arr)])

        if shm is not None:
            # a call cancelled mid-write removes the frame it wrote (cleanup), the finally below what it sent
            key = await _copy(arr.nbytes, shm.put, arr, cleanup=lambda k: k and shm.drop(k))
        if key is not None:
            request.depth_shm_key = key
        try:
            return await self._grasp_call(method, request if key is not None else await inline(), timeout, scene_key,
                                          first)
        except (NotFound, FailedPrecondition) as e:
            if key is None or e.reason not in _SHM_UNREADABLE:
                raise
            log.warning("a grasp server cannot read this host's shared memory (%s: %s); depth goes inline from now on",
                        e.reason, e.message)
            self._shm = None
            request.ClearField("depth_shm_key")
            return await self._grasp_call(method, await inline(), timeout, scene_key, first)
        finally:
            if key is not None:
                shm.drop(key)

    async def prepare_scene(self, scene_key, depth, K, timeout):
        req = grasp_pb2.PrepareSceneRequest(scene_key=scene_key, intrinsics=encode_intrinsics(K))
        addr, _ = await self._grasp_call_with_depth("PrepareScene", req, depth, timeout, scene_key)
        self._prepared_on[scene_key] = addr  # where PredictGrasps must go (its first choice was maybe down)
        while len(self._prepared_on) > 4096:  # requests that never predicted (failed perception): forget the oldest
            self._prepared_on.popitem(last=False)

    async def detect(self, request_id, rgb, prompts, timeout, depth=None):
        req = await _image_request(detector_pb2.DetectRequest, rgb, depth, request_id=request_id, prompts=prompts)
        r = await self._call("detector", self.detector.Detect, req, timeout, request_id)
        return [Detection((b.x0, b.y0, b.x1, b.y1), float(b.score), b.label) for b in r.boxes]

    async def segment(self, request_id, crop, part, object_, timeout, depth=None):
        req = await _image_request(segmenter_pb2.SegmentRequest, crop, depth, request_id=request_id,
                                   part_prompt=part, object_prompt=object_)
        r = await self._call("segmenter", self.segmenter.Segment, req, timeout, request_id)
        return decode_mask(r.mask, "segmenter.mask", shape=crop.shape[:2]), float(r.score)

    async def predict(self, scene_key, mask, request, timeout, depth=None, K=None):
        req = grasp_pb2.PredictGraspsRequest(scene_key=scene_key, part_mask=encode_mask(mask), options=request.grasp_proto())
        prepared_on = self._prepared_on.pop(scene_key, None)
        try:
            if depth is None:
                _, r = await self._grasp_call("PredictGrasps", req, timeout, scene_key, first=prepared_on)
            else:
                req.intrinsics.CopyFrom(encode_intrinsics(K))
                _, r = await self._grasp_call_with_depth("PredictGrasps", req, depth, timeout, scene_key, prepared_on)
        except NotFound as e:
            if depth is None and e.reason == "SCENE_NOT_FOUND":
                return None  # the scene expired or its replica restarted: the caller sends depth inline
            raise
        except Unavailable:
            if depth is None:
                return None  # no replica answers now: the caller's inline call tries them again
            raise
        return from_proto(list(r.grasps))

    async def describe(self, timeout):
        out = []
        grasp = (await self._grasp_order(""))[0][1]
        for role, stub in (("detector", self.detector), ("segmenter", self.segmenter), ("grasp", grasp)):
            _, req_cls = DESCRIBE[role]
            try:
                r = await stub.Describe(req_cls(), timeout=timeout, metadata=self._auth or None)
                out.append(r.backend)
            except grpc.aio.AioRpcError as e:
                out.append(common_pb2.BackendInfo(stage=role, message=f"unreachable: {e.code().name}"))
        return out

    async def close(self):
        await asyncio.gather(*(c.close() for c in self._channels))
        if self._channels:
            await self._grasps.close()
