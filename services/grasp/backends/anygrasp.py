"""AnyGrasp (licensed SDK, graspnet.net) with the paper's post-filter.

The SDK (``gsnet`` module and a license folder) cannot be installed from PyPI. When it is not
importable the server stays NOT_SERVING and answers FAILED_PRECONDITION saying how to get it.
The stage function applies the post-filter: grasps whose contacts reproject off the mask are dropped.
"""
from __future__ import annotations

import os

import numpy as np

from anypart.errors import FailedPrecondition
from anypart.grasp.base import GraspBackend
from anypart.grasp.scene import Scene
from anypart.grasps import GraspSet, stack_poses
from anypart.hand import MAX_OPENING_M

# AnyGrasp's gripper frame (graspnetAPI): x the approach (fingers run along +x from the palm to the fingertips
# at x = depth), y the closing direction, z = x cross y; its translation is the grasp point on the object.
# Ours: z the approach, y the closing direction, x = y cross z, origin between the fingertips. So
# R_ours = R_ag @ M with M's columns (0, 0, -1), (0, 1, 0), (1, 0, 0): z_ours = x_ag, y_ours = y_ag,
# x_ours = -z_ag; and origin = t + depth * x_ag.
M_AG_TO_OURS = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])


def from_graspnet_array(rows: np.ndarray) -> GraspSet:
    """Grasps from graspnetAPI GraspGroup rows [score, width, height, depth, R (9, row-major), t (3), object id]."""
    rows = np.asarray(rows, np.float64).reshape(-1, 17)
    if len(rows) == 0:
        return GraspSet()
    score, width, depth = rows[:, 0], rows[:, 1], rows[:, 3]
    R_ag = rows[:, 4:13].reshape(-1, 3, 3)
    t = rows[:, 13:16]
    R = R_ag @ M_AG_TO_OURS
    origin = t + R_ag[:, :, 0] * depth[:, None]  # between the fingertips
    poses = stack_poses(R, origin)
    contacts = np.stack([origin - R[:, :, 1] * width[:, None] / 2, origin + R[:, :, 1] * width[:, None] / 2], 1)
    return GraspSet(poses, width, score, contacts)


class AnyGraspBackend(GraspBackend):
    default_model_id = "anygrasp-sdk"

    def __init__(self, name="anygrasp", model_id=None, device=None, checkpoint: str | None = None, **options):
        super().__init__(name, model_id, device or "cuda", **options)
        self.checkpoint = checkpoint or os.environ.get("ANYGRASP_CHECKPOINT", "")

    def weights_present(self) -> bool:
        return bool(self.checkpoint) and os.path.isfile(self.checkpoint)

    def load(self) -> None:
        try:
            from gsnet import AnyGrasp  # the licensed SDK
        except ImportError:
            raise FailedPrecondition(
                "backend 'anygrasp' needs the licensed AnyGrasp SDK (module gsnet), which is not installed: "
                "request a license at https://github.com/graspnet/anygrasp_sdk, install it, and set "
                "ANYGRASP_CHECKPOINT to its checkpoint", reason="MISSING_LIBRARY") from None
        if not self.weights_present():
            raise FailedPrecondition("set ANYGRASP_CHECKPOINT to the AnyGrasp checkpoint file",
                                     reason="MISSING_WEIGHTS")

        class Cfg:
            checkpoint_path = self.checkpoint
            max_gripper_width = MAX_OPENING_M
            gripper_height = 0.03
            top_down_grasp = False
            debug = False

        self.net = AnyGrasp(Cfg)
        self.net.load_net()
        self.loaded = True

    def predict(self, scene: Scene, region: np.ndarray, rng: np.random.Generator, max_grasps: int) -> GraspSet:
        pts = scene.region_points(region)
        lims = [*(pts.min(0) - 0.05), *(pts.max(0) + 0.05)]
        lims = [lims[0], lims[3], lims[1], lims[4], lims[2], lims[5]]
        gg, _ = self.net.get_grasp(scene.points.astype(np.float32), np.zeros_like(scene.points, np.float32),
                                   lims=lims, apply_object_mask=True, dense_grasp=False, collision_detection=True)
        if gg is None or len(gg) == 0:
            return GraspSet()
        return from_graspnet_array(np.asarray(gg.grasp_group_array))
