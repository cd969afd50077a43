"""The judge of a trial: the checked plan executed on the simulated robot and its outcome read from the simulator
(contacts, lifts, the part's true pixels). Nothing here decides anything the robot does."""
from __future__ import annotations

import numpy as np

from anypart.geometry import backproject, box_iou, iou, transform_points
from anypart.robot import outcomes
from anypart.robot.executor import execute_plan
from anypart.robot.robot import SimRobot
from anypart.robot.sim import SimWorld

def execute_and_judge(world: SimWorld, plan, placed: dict, target, part: str, frame: dict, obs: outcomes.Observation,
                      hold_s: float = 2.0, on_phase=None, probe=None, robot: SimRobot | None = None) -> str:
    """Execute a checked plan on the simulated robot (``robot``, default a SimRobot of ``world``) and judge it
    from the simulator.

    ``placed``: every object in the scene by name; ``frame``: the capture the grasp came from (for the
    judge's TCP offsets); ``probe``: the robot's own probe-lift decision (``execute_plan``). Fills ``obs``
    (contacts, lifts) and returns the outcome category (after a probe that put the object down, what the
    simulator saw then: the runner records the robot's decision).
    """
    z0 = {o.body: world.object_height(o) for o in placed.values()}
    closed: set = set()

    def phase(name: str) -> None:
        nonlocal closed
        if name == "close":
            closed = world.finger_contacts()
        if on_phase is not None:
            on_phase(name, world)

    execute_plan(robot if robot is not None else SimRobot(world), plan, hold_s, phase, probe)
    # judged from the simulator: what happened, not what the robot decided
    obs.contacts_closed = closed
    obs.contacts_held = world.finger_contacts()
    obs.lift_m = {o.body: world.object_height(o) - z0[o.body] for o in placed.values()}
    obs.clearance_m = {o.body: world.lowest_point(o.body) for o in placed.values()}
    gt_mask = world.part_mask(frame, target, part)
    obs.tcp_offset_along_m, obs.tcp_offset_lateral_m = _tcp_offsets(plan.T_base_tcp, frame, gt_mask)
    return outcomes.classify(obs)


def _perception_iou(frame, world: SimWorld, target, part: str, res) -> tuple[float | None, float]:
    """Judging only: the predicted box against the target's true box, the predicted mask against the true part."""
    gt_part = world.part_mask(frame, target, part)
    m = res.mask if res.mask.shape == gt_part.shape else np.zeros_like(gt_part)
    mask_iou = iou(m, gt_part) if (m | gt_part).any() else 0.0
    obj = frame["body"] == target.body
    if res.box is None or not obj.any():
        return None, mask_iou
    rows, cols = np.nonzero(obj)
    return float(box_iou(res.box, (cols.min(), rows.min(), cols.max() + 1, rows.max() + 1))), mask_iou


def _tcp_offsets(T_base_tcp, frame, mask) -> tuple[float, float]:
    """Judging only: the executed TCP against the target part's true visible points (along / across the approach)."""
    pts, _ = backproject(frame["depth"], frame["K"], mask)
    if len(pts) == 0:
        return 0.0, 1.0
    pts = transform_points(frame.get("T_base_cam_true", frame["T_base_cam"]), pts)  # where they truly are
    d = pts - T_base_tcp[:3, 3]
    near = d[np.argmin(np.linalg.norm(d, axis=1))]
    along = float(near @ T_base_tcp[:3, 2])
    lateral = float(np.linalg.norm(near - along * T_base_tcp[:3, 2]))
    return along, lateral
