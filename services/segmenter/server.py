"""``PartSegmenterService``: a thin gRPC adapter over :mod:`anypart.segmenter.stage` and a part-segmenter backend."""
from __future__ import annotations

import asyncio


from anypart.services import SERVICE_NAMES
from anypart.codec import decode_image_and_depth, encode_mask
from anypart.errors import InvalidArgument
from anypart.prompt import check_text
from anypart.segmenter.stage import segment
from anypart.serving.config import ServerConfig
from anypart.serving.host import ServiceHost
from anypart.serving.metrics import StageClock
from anypart.serving.model import ModelServicer, model_host
from anypart.v1 import segmenter_pb2, segmenter_pb2_grpc

SERVICE = SERVICE_NAMES["segmenter"]


class SegmenterServicer(segmenter_pb2_grpc.PartSegmenterServiceServicer, ModelServicer):
    async def Segment(self, request, context):
        self.require_ready()
        part = check_text(request.part_prompt, "part_prompt").strip()
        obj = check_text(request.object_prompt, "object_prompt").strip()
        if not part:
            raise InvalidArgument("the part prompt must not be empty", field="part_prompt")
        crop, depth = await asyncio.to_thread(decode_image_and_depth, request, getattr(self.backend, "uses_depth", False))
        clock = StageClock()
        with clock.time("segment"):
            mask, score = await self.run(segment, self.backend, crop, part, obj, depth)
        return segmenter_pb2.SegmentResponse(mask=encode_mask(mask), score=score, inference_ms=clock.ms["segment"])

    async def Describe(self, request, context):
        return segmenter_pb2.PartSegmenterServiceDescribeResponse(backend=self.backend_info())


def create(backend_name: str | None = None, config: ServerConfig | None = None, backend=None,
           **backend_options) -> tuple[ServiceHost, SegmenterServicer]:
    from anypart.segmenter.registry import SEGMENTER_BACKENDS, default_segmenter

    return model_host("segmenter", SERVICE, segmenter_pb2_grpc.add_PartSegmenterServiceServicer_to_server,
                      SegmenterServicer, SEGMENTER_BACKENDS, default_segmenter, backend_name, config, backend,
                      **backend_options)
