"""``hybrid``: Contact-GraspNet's candidates and the analytic antipodal planner's, ranked together by the
stage's one quality model (``anypart.grasp.quality``). Without the Contact-GraspNet checkpoint it is the
antipodal planner alone, and says so in its message."""
from __future__ import annotations

import numpy as np

from anypart.grasp.base import CompoundBackend, GraspBackend
from anypart.grasp.scene import Scene
from anypart.grasps import GraspSet


class HybridBackend(CompoundBackend):
    default_model_id = "contact-graspnet + antipodal"
    missing_message = "Contact-GraspNet checkpoint not found: antipodal candidates only"
    needs_quality_ranking = True  # two planners' scores are not comparable: the quality model ranks them

    def __init__(self, name="hybrid", model_id=None, device=None, **options):
        super().__init__(name, model_id, device, **options)
        from anypart.grasp.backends.antipodal import AntipodalBackend
        from anypart.grasp.backends.contact_graspnet.backend import ContactGraspNetBackend, checkpoint_path

        self.members = [AntipodalBackend("antipodal")]
        if checkpoint_path() is not None:
            self.members.append(ContactGraspNetBackend("contact-graspnet", device=device, **options))

    @property
    def parts(self) -> list[GraspBackend]:
        return self.members

    def predict(self, scene: Scene, region: np.ndarray, rng: np.random.Generator, max_grasps: int) -> GraspSet:
        return GraspSet.concat([p.predict(scene, region, rng, max_grasps) for p in self.parts])
