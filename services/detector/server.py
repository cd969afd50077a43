"""``DetectorService``: a thin gRPC adapter over :mod:`anypart.detector.stage` and a detector backend."""
from __future__ import annotations

import asyncio


from anypart.services import SERVICE_NAMES
from anypart.codec import decode_image_and_depth
from anypart.detector.stage import detect, to_proto
from anypart.errors import InvalidArgument
from anypart.prompt import MAX_PROMPTS, check_text
from anypart.serving.config import ServerConfig
from anypart.serving.host import ServiceHost
from anypart.serving.metrics import StageClock
from anypart.serving.model import ModelServicer, model_host
from anypart.v1 import detector_pb2, detector_pb2_grpc

SERVICE = SERVICE_NAMES["detector"]


class DetectorServicer(detector_pb2_grpc.DetectorServiceServicer, ModelServicer):
    async def Detect(self, request, context):
        self.require_ready()
        if len(request.prompts) > MAX_PROMPTS:
            raise InvalidArgument(f"at most {MAX_PROMPTS} prompts per call ({len(request.prompts)})", field="prompts")
        prompts = [check_text(p, f"prompts[{i}]").strip() for i, p in enumerate(request.prompts)]
        prompts = [p for p in prompts if p]
        if not prompts:
            raise InvalidArgument("at least one non-empty object prompt is required", field="prompts")
        image, depth = await asyncio.to_thread(decode_image_and_depth, request, getattr(self.backend, "uses_depth", False))
        clock = StageClock()
        with clock.time("detect"):
            dets = await self.run(detect, self.backend, image, prompts, request.score_threshold,
                                  request.max_boxes, depth)
        return detector_pb2.DetectResponse(boxes=to_proto(dets), inference_ms=clock.ms["detect"])

    async def Describe(self, request, context):
        return detector_pb2.DetectorServiceDescribeResponse(backend=self.backend_info())


def create(backend_name: str | None = None, config: ServerConfig | None = None, backend=None,
           **backend_options) -> tuple[ServiceHost, DetectorServicer]:
    from anypart.detector.registry import DETECTOR_BACKENDS, default_detector

    return model_host("detector", SERVICE, detector_pb2_grpc.add_DetectorServiceServicer_to_server, DetectorServicer,
                      DETECTOR_BACKENDS, default_detector, backend_name, config, backend, **backend_options)
