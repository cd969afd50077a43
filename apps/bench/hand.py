"""`anypart bench hand`: what the simulated Panda hand holds against a torque about its closing axis.

A test rig, as one would measure a real gripper: a bar (the handle, 24 x 24 mm, 20 cm) with a head at one end
whose mass is varied, lying on the table; a top-down grasp closes across the bar at a fixed lever arm from the
head's centre of mass, lifts 15 cm (the executor's lift) and holds 2 s, judged by the trials' categories (held: 10 cm
clear of the table, by the bar, after the hold). A lift that could not be planned counts neither way. The head's weight times the
lever is the torque about the closing axis that only the pads' torsional friction resists. For each object
friction a grid of torques is lifted: the largest torque below which every lift held and the smallest that slipped
bracket the capacity; ``torsion_radius_m`` is the effective radius r in capacity = friction x grip force x r (two
pads, each pressing with half the grip force) at the held torque, the figure
:class:`anypart.grasp.quality.GripModel` takes at the lowest friction.
"""
from __future__ import annotations

import contextlib
import os
import tempfile
import time

import numpy as np

HANDLE_M = (0.20, 0.024, 0.024)  # bar length, width, height, m
HEAD_M = (0.04, 0.06, 0.05)  # head extent (x, y, z), m; the bar starts at its +x face
WOOD_KG_M3 = 600.0  # the bar's density


def rig_urdf(path: str, head_kg: float, friction: float, handle_m=HANDLE_M, head_m=HEAD_M) -> None:
    """The rig as a URDF: links "handle" (a bar from x = 0 along +x, on the table) and "head" (a box at x < 0)."""
    L, w, h = handle_m
    hx, hy, hz = head_m
    bar_kg = L * w * h * WOOD_KG_M3

    def link(name, size, xyz, kg):
        ix = kg * (size[1] ** 2 + size[2] ** 2) / 12
        iy = kg * (size[0] ** 2 + size[2] ** 2) / 12
        iz = kg * (size[0] ** 2 + size[1] ** 2) / 12
        o = f'<origin xyz="{xyz[0]:.4f} {xyz[1]:.4f} {xyz[2]:.4f}"/>'
        g = f'<geometry><box size="{size[0]} {size[1]} {size[2]}"/></geometry>'
        return (f'<link name="{name}"><contact><lateral_friction value="{friction:.3f}"/>'
                f'<spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>'
                f'<inertial>{o}<mass value="{kg:.4f}"/><inertia ixx="{ix:.3e}" ixy="0" ixz="0" iyy="{iy:.3e}" '
                f'iyz="0" izz="{iz:.3e}"/></inertial><visual>{o}{g}</visual><collision>{o}{g}</collision></link>')

    with open(path, "w") as f:
        f.write('<robot name="rig">' + link("handle", handle_m, (L / 2, 0, h / 2), bar_kg)
                + link("head", head_m, (-hx / 2, 0, hz / 2), head_kg)
                + '<joint name="head_joint" type="fixed"><parent link="handle"/><child link="head"/></joint></robot>')


@contextlib.contextmanager
def rig_scene(head_kg: float, friction: float, lever_m: float):
    """The rig resting on the simulated table with the arm at Q_READY, and its grasp: a top-down grasp across the
    bar ``lever_m`` from the head's centre of mass (a GraspSet of one). Yields (world, target, grasps); the world
    is closed after."""
    from anypart.grasps import GraspSet, stack_poses
    from anypart.robot.objects import ObjectSpec
    from anypart.robot.panda import Q_READY
    from anypart.robot.sim import SimWorld
    from anypart.robot.trial_specs import OBJECT_XY

    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "rig.urdf")
        rig_urdf(path, head_kg, friction)
        world = SimWorld(seed=0)
        try:
            target = world.add_object(ObjectSpec("rig", ("handle", "head"), path), OBJECT_XY, 0.0)
            world.settle(240)
            lo, hi = world.p.getAABB(target.body, -1, physicsClientId=world.cid)  # the bar's bounds
            z, y = np.array([0, 0, -1.0]), np.array([0, 1.0, 0])
            c = np.array([lo[0] + lever_m - HEAD_M[0] / 2, (lo[1] + hi[1]) / 2, lo[2] + HANDLE_M[2] / 2])
            if c[0] < lo[0] + 0.015:
                raise ValueError(f"lever {lever_m} m puts the grasp on the head")
            R = np.column_stack([np.cross(y, z), y, z])
            w = HANDLE_M[1]
            grasps = GraspSet(stack_poses(R[None], c[None]), np.array([w + 0.01]), np.ones(1),
                              np.array([[c - y * w / 2, c + y * w / 2]]))
            world.reset_arm(Q_READY)
            yield world, target, grasps
        finally:
            world.close()


def hold_trial(head_kg: float, friction: float, lever_m: float, hold_s: float = 2.0, on_phase=None) -> str:
    """One lift of the rig, grasped across the bar ``lever_m`` from the head's centre of mass: the outcome.
    ``on_phase(name, world)`` is called after each executed phase (see ``execute_and_judge``)."""
    from anypart.robot import outcomes
    from anypart.robot.executor import GraspExecutor
    from anypart.robot.panda import PandaKinematics
    from anypart.robot.trial_judge import execute_and_judge

    with rig_scene(head_kg, friction, lever_m) as (world, target, grasps):
        choice = GraspExecutor(PandaKinematics(), None, protocol="paper").choose(grasps, world.q())
        if choice.plan is None:
            return outcomes.KINEMATICS
        frame = world.capture()
        frame["T_base_cam_true"] = frame["T_base_cam"]
        obs = outcomes.Observation(produced=True, feasible=True, target_body=target.body,
                                   target_links=target.part_links("handle"))
        return execute_and_judge(world, choice.plan, {"rig": target}, target, "handle", frame, obs, hold_s,
                                 on_phase)


def capacity(friction: float, lever_m: float = 0.08, torques_nm=tuple(np.round(np.arange(0.1, 0.601, 0.025), 3))) -> dict:
    """Lift the rig at each torque of a grid (N m, the head's mass set to make it): the largest torque below which
    every lift held (``held_nm``) and the smallest that slipped (``slipped_nm``); near the edge the outcome flips
    from one torque to the next, as a real grip's does."""
    from anypart.hand import GRIP_FORCE_N
    from anypart.robot.outcomes import SUCCESS

    g = 9.81
    bar_kg = float(np.prod(HANDLE_M)) * WOOD_KG_M3
    bar_lever = (HEAD_M[0] / 2 + HANDLE_M[0] / 2) - lever_m  # the bar's own weight turns the other way

    from anypart.robot.outcomes import KINEMATICS

    runs = []
    for tau in torques_nm:
        head_kg = (tau / g + bar_kg * bar_lever) / lever_m
        runs.append({"torque_nm": float(tau), "head_kg": round(head_kg, 4),
                     "outcome": hold_trial(head_kg, friction, lever_m)})
    slips = [r["torque_nm"] for r in runs if r["outcome"] not in (SUCCESS, KINEMATICS)]
    first_slip = min(slips) if slips else None
    held = max([r["torque_nm"] for r in runs if r["outcome"] == SUCCESS and (first_slip is None or r["torque_nm"] < first_slip)],
               default=None)
    return {"friction": friction, "lever_m": lever_m, "held_nm": held, "slipped_nm": first_slip,
            "held_above_first_slip": sum(r["outcome"] == SUCCESS and r["torque_nm"] > (first_slip or np.inf) for r in runs),
            "torsion_radius_m": None if held is None else round(held / (friction * GRIP_FORCE_N), 5), "runs": runs}


def run(frictions=(0.4, 0.6, 1.0), lever_m: float = 0.08) -> dict:
    from anypart.hand import GRIP_FORCE_N

    t0 = time.perf_counter()
    rows = [capacity(f, lever_m) for f in frictions]
    return {"grip_force_n": GRIP_FORCE_N, "handle_m": HANDLE_M, "head_m": HEAD_M, "rows": rows,
            "wall_s": round(time.perf_counter() - t0, 1)}
