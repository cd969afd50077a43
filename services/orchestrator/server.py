"""``AnyPartService``: the public API, a thin adapter over :func:`anypart.orchestrator.pipeline.grasp_part`."""
from __future__ import annotations

import os

from anypart.services import ADDRESS_ENV, SERVICE_NAMES, default_address
from anypart.orchestrator.pipeline import grasp_part
from anypart.orchestrator.replicas import static_addresses
from anypart.orchestrator.stages import Deadline, Endpoints, GrpcStages, Stages
from anypart.serving.config import ServerConfig
from anypart.serving.host import ServiceHost, ServiceSpec
from anypart.serving.shm import shm_dir_from_env
from anypart.v1 import anypart_pb2, anypart_pb2_grpc

SERVICE = SERVICE_NAMES["orchestrator"]
DEFAULT_TIMEOUT_S = 30.0  # when the caller sets no deadline
MAX_TIMEOUT_S = 120.0  # a longer caller deadline is cut to this: no request holds a slot longer


def endpoints_from_env(detector: str | None = None, segmenter: str | None = None,
                       grasp: str | None = None) -> Endpoints:
    given = {"detector": detector, "segmenter": segmenter, "grasp": grasp}
    e = Endpoints(**{role: given[role] or os.environ.get(ADDRESS_ENV[role], default_address(role)) for role in given})
    if static_addresses(e.grasp) == []:  # refused at start, not at the first request
        raise ValueError(f"{ADDRESS_ENV['grasp']}={e.grasp!r} lists no address")
    return e


class AnyPartServicer(anypart_pb2_grpc.AnyPartServiceServicer):
    def __init__(self, stages: Stages, overlap: bool = True):
        self.stages = stages
        self.overlap = overlap  # PrepareScene overlaps perception (off only for benchmarks)
        self._grasp_backend: str | None = None

    async def _grasp_backend_name(self) -> str | None:
        if self._grasp_backend is None:
            for info in await self.stages.describe(2.0):
                if info.stage == "grasp" and info.name:
                    self._grasp_backend = info.name
        return self._grasp_backend

    async def GraspPart(self, request, context):
        deadline = Deadline(context.time_remaining(), DEFAULT_TIMEOUT_S, MAX_TIMEOUT_S)
        backend = await self._grasp_backend_name() if request.options.grasp_backend else None
        return await grasp_part(request, self.stages, deadline, backend, self.overlap, release_request=True)

    async def ListBackends(self, request, context):
        remaining = context.time_remaining()
        return anypart_pb2.ListBackendsResponse(backends=await self.stages.describe(min(remaining or 5.0, 5.0)))


def create(config: ServerConfig | None = None, stages: Stages | None = None,
           endpoints: Endpoints | None = None) -> tuple[ServiceHost, AnyPartServicer]:
    if stages is None:
        stages = GrpcStages(endpoints or endpoints_from_env(), (config or ServerConfig()).max_message_bytes,
                            os.environ.get("ANYPART_INTERNAL_TOKEN") or None, shm_dir_from_env())
    servicer = AnyPartServicer(stages, overlap=os.environ.get("ANYPART_OVERLAP", "1") != "0")
    host = ServiceHost("orchestrator", config or ServerConfig(), [
        ServiceSpec(SERVICE, anypart_pb2_grpc.add_AnyPartServiceServicer_to_server, servicer)])
    return host, servicer
