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


class CompoundBackend(GraspBackend):
    """A backend made of other grasp backends (``members``, set by the subclass): one lifecycle over all of them, in
    order; the server's thread budget set on it is each member's. ``missing_message`` is its message when only the
    first member could be built (a checkpoint not found)."""

    members: list[GraspBackend]
    missing_message = ""

    def weights_present(self) -> bool:
        return all(p.weights_present() for p in self.members)

    def load(self) -> None:
        for p in self.members:
            if self.threads is not None:
                p.threads = self.threads
            p.load()
        if len(self.members) == 1 and self.missing_message:
            self.message = self.missing_message
        self.loaded = True

    def warmup(self) -> None:
        for p in self.members:
            p.warmup()

    def unload(self) -> None:
        for p in self.members:
            p.unload()
        self.loaded = False
