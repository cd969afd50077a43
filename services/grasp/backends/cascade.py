"""``cascade``: the analytic antipodal planner first, Contact-GraspNet only where it has no answer.

The antipodal planner's checks are strict (the friction cone on the observed faces, the outline square to the pads,
nothing touched before the part, the hand free of the whole observed cloud), and where they leave nothing the
request ends "could not produce a grasp". A learned planner proposes from the whole scene's shape instead; where the
first has no grasp, its grasps on the part (after the stage's same on-part filter, collision check and top-k) are
the answer. Every part is ranked as the stage was asked (``ranking``: for both parts here the default is the
backend's own score). Without the Contact-GraspNet checkpoint it is the antipodal planner alone,
and says so in its message.
"""
from __future__ import annotations

import numpy as np

from anypart.grasp.base import CompoundBackend, GraspBackend
from anypart.grasp.scene import Scene
from anypart.grasps import GraspSet


class CascadeBackend(CompoundBackend):
    default_model_id = "antipodal, then contact-graspnet"
    missing_message = "Contact-GraspNet checkpoint not found: the antipodal planner alone"

    def __init__(self, name="cascade", model_id=None, device=None, **options):
        super().__init__(name, model_id, device, **options)
        from anypart.grasp.backends.antipodal import AntipodalBackend
        from anypart.grasp.backends.contact_graspnet.backend import ContactGraspNetBackend, checkpoint_path

        antipodal_options = {k: v for k, v in options.items() if k in ("first_touch_m", "table_clearance_m", "roll")}
        self.members = [AntipodalBackend("antipodal", **antipodal_options)]
        if checkpoint_path() is not None:
            cgn_options = {k: v for k, v in options.items() if k not in antipodal_options}
            self.members.append(ContactGraspNetBackend("contact-graspnet", device=device, **cgn_options))

    @property
    def cascade(self) -> list[GraspBackend]:
        """The planners in the order they are asked: the stage (``predict_grasps``) asks the next only when the one
        before it has no grasp left after its own post-processing."""
        return self.members

    def predict(self, scene: Scene, region: np.ndarray, rng: np.random.Generator, max_grasps: int) -> GraspSet:
        """The first part's candidates that are not empty (the stage's ``predict_grasps`` runs the cascade on its
        final grasps instead; this is for callers of ``predict`` alone)."""
        for p in self.cascade:
            found = p.predict(scene, region, rng, max_grasps)
            if len(found):
                return found
        return GraspSet()
