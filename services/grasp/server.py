"""``GraspService``: a thin gRPC adapter over :mod:`anypart.grasp.stage` and the scene cache."""
from __future__ import annotations

import os
import time

from anypart.services import SERVICE_NAMES
from anypart.serving.threads import to_thread_to_end
from anypart.codec import decode_depth, decode_intrinsics, decode_mask, depth_nbytes
from anypart.errors import InvalidArgument, NotFound
from anypart.grasp.registry import GRASP_BACKENDS
from anypart.grasp.scene import SceneCache, prepare_scene
from anypart.grasp.stage import Mode, predict_grasps, resolve_ranking
from anypart.grasps import to_proto
from anypart.options import GraspOptions
from anypart.serving.config import ServerConfig
from anypart.serving.host import ServiceHost
from anypart.serving.metrics import StageClock
from anypart.serving.model import ModelServicer, model_host
from anypart.serving.shm import check_directory, read_frame, shm_dir_from_env
from anypart.v1 import common_pb2, grasp_pb2, grasp_pb2_grpc
from anypart.wire import payload

SERVICE = SERVICE_NAMES["grasp"]


def mode_from_proto(mode: int) -> Mode:
    return Mode.POST_FILTER if mode == common_pb2.CONDITIONING_MODE_POST_FILTER else Mode.MASK


class GraspServicer(grasp_pb2_grpc.GraspServiceServicer, ModelServicer):
    def __init__(self, backend, cache: SceneCache | None = None, ranking: str | None = None,
                 shm_dir: str | None = None):
        ModelServicer.__init__(self, backend)
        self.cache = cache or SceneCache()
        # where co-located orchestrators put depth frames (anypart.serving.shm; default: ANYPART_SHM_DIR, checked
        # here, at start); None: inline depth only
        shm_dir = shm_dir if shm_dir is not None else shm_dir_from_env()
        self.shm_dir = check_directory(shm_dir) if shm_dir else None
        # auto (default): the quality model for backends whose candidates have no common score (hybrid),
        # each backend's own score otherwise (it measured better for antipodal: docs/benchmarks.md); or force one
        self.ranking = ranking or os.environ.get("ANYPART_GRASP_RANKING", "auto")

    async def _scene(self, depth_msg, k_msg, shm_key: str = "", data: bytes | memoryview | None = None):
        """Decode and prepare a scene off the loop; the pixels from shared memory (``shm_key``), or ``data`` as
        received (:func:`anypart.wire.payload`), or the message."""
        def decode_and_prepare():
            pixels = read_frame(self.shm_dir, shm_key, depth_nbytes(depth_msg), "depth_shm_key") if shm_key else data
            depth = decode_depth(depth_msg, "depth", pixels)
            # scene normals only where the ranking reads them (the quality model): the other backends estimate
            # their own on the part, or need none
            return prepare_scene(depth, decode_intrinsics(k_msg, "intrinsics", size=depth.shape),
                                 normals=self._ranking() == "quality")

        return await to_thread_to_end(decode_and_prepare)  # a cancelled call keeps its slot until it ends

    def _ranking(self) -> str:
        return resolve_ranking(self.backend, self.ranking)

    async def PrepareScene(self, request, context):
        self.require_ready()
        if not request.scene_key:
            raise InvalidArgument("scene_key is required to key the prepared scene", field="scene_key")
        with StageClock().time("prepare_scene"):
            scene = await self._scene(request.depth, request.intrinsics, request.depth_shm_key,
                                      None if request.depth_shm_key else payload(request, "depth.data"))
        self.cache.put(request.scene_key, scene)
        return grasp_pb2.PrepareSceneResponse(num_points=len(scene.points), prepare_ms=scene.prepare_ms)

    async def PredictGrasps(self, request, context):
        self.require_ready()
        opts = GraspOptions.from_proto(request.options)  # the work's bounds, before any decoding
        clock = StageClock()
        t0 = time.perf_counter()
        cached = False
        inline = payload(request, "depth.data") if request.HasField("depth") and not request.depth_shm_key else b""
        if inline or (request.HasField("depth") and request.depth_shm_key):
            scene = await self._scene(request.depth, request.intrinsics, request.depth_shm_key, inline or None)
        else:
            scene = self.cache.get(request.scene_key) if request.scene_key else None
            if scene is None:
                raise NotFound(f"no prepared scene for key {request.scene_key!r} on this replica; "
                               "call PrepareScene first or send depth and intrinsics inline",
                               reason="SCENE_NOT_FOUND")
            cached = True
        mask = decode_mask(request.part_mask, "part_mask", shape=scene.shape)
        with clock.time("predict_grasps"):
            grasps = await self.run(predict_grasps, self.backend, scene, mask, mode_from_proto(opts.mode),
                                    opts.top_k, opts.seed, None, self._ranking())
        clock.add("predict_call", t0)  # the whole call: the stage, scene lookup (or inline preparation), mask decode
        return grasp_pb2.PredictGraspsResponse(grasps=to_proto(grasps), scene_cached=cached,
                                               predict_ms=clock.ms["predict_call"])

    async def Describe(self, request, context):
        return grasp_pb2.GraspServiceDescribeResponse(backend=self.backend_info())


def create(backend_name: str | None = None, config: ServerConfig | None = None, backend=None,
           **backend_options) -> tuple[ServiceHost, GraspServicer]:
    """A grasp server (not started) over the named backend, or over a backend instance."""
    from anypart.grasp.registry import default_backend

    return model_host("grasp", SERVICE, grasp_pb2_grpc.add_GraspServiceServicer_to_server, GraspServicer,
                      GRASP_BACKENDS, default_backend, backend_name, config, backend, **backend_options)
