"""The pipeline's stages called in-process (no gRPC), with the same typed stage functions the servers run:
what the cluster's overhead is measured against, and how the vision benchmark runs the pipeline's perception."""
from __future__ import annotations

import asyncio

import numpy as np


class InProcessStages:
    """:class:`anypart.orchestrator.stages.Stages` over backend objects in this process. Depth reaches a model only
    when it uses depth, as the servers decide."""

    def __init__(self, detector=None, segmenter=None, grasp=None):
        self.det, self.seg, self.grasp = detector, segmenter, grasp
        self._cache = None

    @property
    def cache(self):
        if self._cache is None:
            from anypart.grasp.scene import SceneCache

            self._cache = SceneCache()
        return self._cache

    def _scene_normals(self) -> bool:
        """Scene normals where the ranking reads them, as the grasp server decides."""
        from anypart.grasp.stage import resolve_ranking

        return resolve_ranking(self.grasp) == "quality"

    async def prepare_scene(self, key, depth, K, timeout):
        from anypart.grasp.scene import prepare_scene

        self.cache.put(key, await asyncio.to_thread(prepare_scene, depth, K, normals=self._scene_normals()))

    async def detect(self, rid, rgb, prompts, timeout, depth=None):
        from anypart.detector.stage import detect

        d = depth if getattr(self.det, "uses_depth", False) else None
        return await asyncio.to_thread(detect, self.det, rgb, prompts, 0.0, 0, d)

    async def segment(self, rid, crop, part, obj, timeout, depth=None):
        from anypart.segmenter.stage import segment

        d = depth if getattr(self.seg, "uses_depth", False) else None
        return await asyncio.to_thread(segment, self.seg, crop, part, obj, d)

    async def predict(self, key, mask: np.ndarray, request, timeout, depth=None, K=None):
        from anypart.grasp.scene import prepare_scene
        from anypart.grasp.stage import predict_grasps, resolve_ranking

        scene = self.cache.get(key) if depth is None else await asyncio.to_thread(
            prepare_scene, depth, K, normals=self._scene_normals())
        if scene is None:
            return None
        from anypart.grasp.server import mode_from_proto

        return await asyncio.to_thread(predict_grasps, self.grasp, scene, mask, mode_from_proto(request.mode),
                                       top_k=int(request.top_k), seed=int(request.seed),
                                       ranking=resolve_ranking(self.grasp))

    async def describe(self, timeout):
        return []
