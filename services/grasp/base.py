"""What every grasp backend implements."""
from __future__ import annotations

import numpy as np

from anypart.backend import Backend
from anypart.grasps import GraspSet
from anypart.grasp.scene import Scene


class GraspBackend(Backend):
    stage = "grasp"

    def predict(self, scene: Scene, region: np.ndarray, rng: np.random.Generator, max_grasps: int) -> GraspSet:
        """Candidate grasps (camera frame, TCP convention) whose contacts lie in ``region`` (H x W bool).

        ``region`` is the part mask (MASK mode) or the scene around it (POST_FILTER mode); the stage
        function does the post-filter, the final collision check, width clipping, NMS and top-k.
        """
        raise NotImplementedError
