"""Open-loop grasp success per backend: each backend's ranked grasps executed in pybullet on held-out variants.

A fixed grid of cases (one generated instance per object type with a variant seed the planners were not
developed on, every part, each yaw of ``yaws_deg`` at the trials' placement) is captured from the trials'
fixed views through the D435-like sensor model; the view showing most of the part (ground-truth mask:
perception isolated) is given to every backend in-process. Each backend's top-k grasps are then executed
one by one, each in a fresh world from the ready pose, open-loop: Pinocchio IK and Ruckig segments, no
world-model collision check and no fallback to another grasp, judged by the trials' outcome categories.

- ``success_at_1``: cases whose top-ranked grasp lifted and held the part (an unreachable or missing grasp
  counts as a failure);
- ``success_executed``: successes among all executed top-k grasps (unreachable ones left out);
- ``unreachable``: grasps with no IK solution, a limit violation or an approach off its straight line.
"""
from __future__ import annotations

import tempfile
import time
from collections import Counter
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class OpenLoopConfig:
    variant_seed: int = 4  # generated object instances; the planners were developed on seed 1
    yaws_deg: tuple[float, ...] = (0.0,)  # object yaw at the trials' placement, degrees
    top_k: int = 3  # grasps executed per backend and case
    depth_noise: str = "d435"  # the sensor model, or "none"
    types: tuple[str, ...] = ()  # object types to keep ("mug", "frying pan"); empty: every type of the world
    hold_s: float = 2.0  # hold after the lift before judging, s


def cases(cfg: OpenLoopConfig, out_dir: str) -> tuple[list, list[tuple[str, str, float]]]:
    from anypart.robot.objects import load_library
    from anypart.robot.objects.families import generate_variants
    from anypart.robot.trial_specs import object_type

    generate_variants(1, cfg.variant_seed, out_dir)
    lib = load_library(out_dir)
    if cfg.types:
        lib = [o for o in lib if object_type(o.name) in cfg.types]
    return lib, [(o.name, part, float(yaw)) for o in lib for part in o.parts for yaw in cfg.yaws_deg]


def _by_group(by_type: dict) -> dict:
    """success_at_1 of trained and held-out types apart (anypart.robot.objects.split)."""
    from anypart.robot.objects.split import GROUPS, group_of

    out = {}
    for g in GROUPS:
        rows = [r for t, r in by_type.items() if group_of(t) == g]
        n = sum(r["cases"] for r in rows)
        out[g] = {"cases": n, "success_at_1": sum(r["top1"] for r in rows) / n if n else None}
    return out


def _place(lib: dict, name: str, yaw_deg: float, seed: int):
    from anypart.robot.sim import SimWorld
    from anypart.robot.trial_specs import OBJECT_XY

    world = SimWorld(seed=seed)
    target = world.add_object(lib[name], OBJECT_XY, float(np.radians(yaw_deg)))
    world.settle(240)
    return world, target


def run(backends: tuple[str, ...] = ("antipodal", "contact-graspnet", "hybrid"), cfg: OpenLoopConfig = OpenLoopConfig(),
        progress=None) -> dict:
    """``progress(done, total, label)`` is called after each case."""
    from anypart.bench.grasp import ready_backends
    from anypart.grasp.scene import prepare_scene
    from anypart.grasp.stage import predict_grasps, resolve_ranking
    from anypart.robot import outcomes
    from anypart.robot.depth_sensor import DepthNoise
    from anypart.robot.errors import RobotError
    from anypart.robot.executor import GraspExecutor
    from anypart.robot.panda import Q_READY
    from anypart.robot.trials import TrialConfig, TrialRunner
    from anypart.robot.trial_judge import execute_and_judge
    from anypart.robot.trial_specs import object_type

    t_start = time.perf_counter()
    loaded, missing = ready_backends(backends)
    out: dict = {"variant_seed": cfg.variant_seed, "yaws_deg": list(cfg.yaws_deg), "top_k": cfg.top_k,
                 "depth_noise": cfg.depth_noise, "backends": dict(missing)}
    with tempfile.TemporaryDirectory() as tmp:
        library, grid = cases(cfg, tmp)
        lib = {o.name: o for o in library}
        runner = TrialRunner(None, library, "gt", "", None, save_images=False,
                             # open loop: the same three frames for every backend, the views reached by a reset
                             # (no robot decision here depends on how the arm got there)
                             config=TrialConfig(depth_noise=DepthNoise.named(cfg.depth_noise), view_motion="reset"))
        stats = {n: {"cases": 0, "top1": 0, "executed": 0, "success": 0, "unreachable": 0, "no_grasp": 0,
                     "outcomes": Counter(), "by_type": {}, "ms": []} for n in loaded}
        for ci, (obj, part, yaw) in enumerate(grid):
            seed = 1000 + ci
            world, target = _place(lib, obj, yaw, seed)
            frames = runner.capture_views(world, np.random.default_rng(seed))
            masks = [world.part_mask(f, target, part) & (f["depth"] > 0) for f in frames]
            world.close()
            v = int(np.argmax([m.sum() for m in masks]))
            frame, mask = frames[v], masks[v]
            scene = prepare_scene(frame["depth"], frame["K"])
            for name, backend in loaded.items():
                st = stats[name]
                st["cases"] += 1
                t = time.perf_counter()
                g = predict_grasps(backend, scene, mask, top_k=cfg.top_k, seed=0,
                                   ranking=resolve_ranking(backend)) if mask.any() else None
                st["ms"].append((time.perf_counter() - t) * 1000.0)
                typ = object_type(obj)
                row = st["by_type"].setdefault(typ, {"cases": 0, "top1": 0})
                row["cases"] += 1
                if g is None or len(g) == 0:
                    st["no_grasp"] += 1
                    st["outcomes"][outcomes.NO_GRASP] += 1
                    continue
                gb = g.transformed(frame["T_base_cam"])
                for k in range(len(gb)):
                    world, target = _place(lib, obj, yaw, seed)
                    try:
                        world.reset_arm(Q_READY)
                        choice = GraspExecutor(runner.kin, None, protocol="paper").choose(gb.take([k]), world.q())
                        if choice.plan is None:
                            st["unreachable"] += 1
                            st["outcomes"][outcomes.KINEMATICS] += 1
                            continue
                        links = target.part_links(part)
                        obs = outcomes.Observation(produced=True, feasible=True, target_body=target.body,
                                                   target_links=links)
                        res = execute_and_judge(world, choice.plan, {obj: target}, target, part, frame, obs, cfg.hold_s)
                    except RobotError:
                        st["unreachable"] += 1
                        st["outcomes"][outcomes.KINEMATICS] += 1
                        continue
                    finally:
                        world.close()
                    st["executed"] += 1
                    st["outcomes"][res] += 1
                    ok = res == outcomes.SUCCESS
                    st["success"] += ok
                    if k == 0 and ok:
                        st["top1"] += 1
                        row["top1"] += 1
            if progress is not None:
                progress(ci + 1, len(grid), f"{obj} / {part}")
    for name, st in stats.items():
        out["backends"][name] = {
            "cases": st["cases"], "success_at_1": st["top1"] / max(1, st["cases"]),
            "success_executed": st["success"] / max(1, st["executed"]), "executed": st["executed"],
            "unreachable": st["unreachable"], "no_grasp_cases": st["no_grasp"],
            "outcomes": dict(st["outcomes"]), "stage_ms_median": float(np.median(st["ms"])) if st["ms"] else None,
            "by_type": {t: r["top1"] / r["cases"] for t, r in sorted(st["by_type"].items())},
            "by_group": _by_group(st["by_type"])}
    import resource

    out["wall_s"] = time.perf_counter() - t_start
    out["peak_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    return out
