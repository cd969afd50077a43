"""Trials that decide only from what a real robot has: world model, sensor model, protocols, variants, summary."""
from __future__ import annotations

import ast
import pathlib

import numpy as np
import pytest

from anypart.geometry import Intrinsics
from anypart.robot.depth_sensor import DepthNoise
from anypart.robot.errors import CollisionDetected
from anypart.robot.panda import Q_READY

ROOT = pathlib.Path(__file__).resolve().parent.parent


# ------------------------------------------------------------------------------------ decisions
DECISION_MODULES = ["world_model.py", "executor.py", "motion.py", "panda.py", "depth_sensor.py", "runner.py",
                    "cameras.py", "hold.py", "probe.py"]


@pytest.mark.parametrize("module", DECISION_MODULES)
def test_decision_modules_cannot_reach_the_simulator(module):
    """The modules that decide where to move and whether a motion is safe import neither pybullet nor the sim."""
    tree = ast.parse((ROOT / "robot_client" / module).read_text())
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            names.add(node.module or "")
    names.discard("pybullet_data")  # a data package: where the Panda's URDF (the robot's own model) lies
    assert not {n for n in names if n.startswith("pybullet") or n.endswith(".sim")}


# What the trial runner's deciding methods may ask of the simulator, each with the reason (the judge,
# ``execute_and_judge`` and ``_perception_iou``, reads everything: it decides nothing)
WORLD_CALLS_ALLOWED = {
    "capture": "the camera: the robot's sensor",
    "reset_arm": "view_motion='reset' (the earlier figures' shortcut); the default 'planned' moves by checked trajectories",
    "settle": "physics steps",
    "q": "the arm's joint encoders",
    "part_mask": "ground-truth perception only (perception='gt' sends the true mask as a provided mask)",
    "finger_contact_points": "the 3D view of a trial (written after the decision, never read by it)",
}
DECIDING = ("_run", "_regrasp", "_phase_hook", "_wrist_depth", "_hold_verdict", "capture_views", "_move_to_view",
            "_perceive", "_executor", "_prober", "_probe_refused", "_observe_again",
            "_second_try")


def test_the_trial_runner_decides_only_from_what_a_robot_has():
    """trials.py must import the simulator (it steps physics and judges outcomes); its deciding methods may call
    only WORLD_CALLS_ALLOWED on it (the robot's sensors, physics, ground-truth masks where asked for), and
    ``part_mask`` only under ``perception == "gt"``."""
    tree = ast.parse((ROOT / "robot_client" / "trials.py").read_text())
    runner = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "TrialRunner")
    methods = {fn.name for fn in runner.body if isinstance(fn, ast.FunctionDef)}
    assert set(DECIDING) <= methods, f"deciding methods renamed or gone: {set(DECIDING) - methods}"
    seen = {}
    for fn in runner.body:
        if not (isinstance(fn, ast.FunctionDef) and fn.name in DECIDING):
            continue
        for node in ast.walk(fn):
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and \
                    isinstance(node.func.value, ast.Name) and node.func.value.id in ("world", "w"):
                seen.setdefault(node.func.attr, set()).add(fn.name)
    assert set(seen) <= set(WORLD_CALLS_ALLOWED), {k: v for k, v in seen.items() if k not in WORLD_CALLS_ALLOWED}
    assert seen.get("part_mask", set()) <= {"_perceive"}
    perceive = next(f for f in runner.body if isinstance(f, ast.FunctionDef) and f.name == "_perceive")
    gt_branch = next(n for n in ast.walk(perceive) if isinstance(n, ast.If) and "gt" in ast.unparse(n.test))
    assert "part_mask" in ast.unparse(gt_branch.body[0]) and "part_mask" not in ast.unparse(gt_branch.orelse)
    # the judge's feasibility verdict (anypart.robot.feasibility) is recorded; no deciding method makes or reads it
    for fn in runner.body:
        if isinstance(fn, ast.FunctionDef) and fn.name in DECIDING:
            src = ast.unparse(fn)
            assert "feasibility" not in src and "_judge_request" not in src, (fn.name, "reads the judge's verdict")
    # the simulator's own camera pose is kept beside each frame for the judge; no deciding method reads it
    for fn in runner.body:
        if isinstance(fn, ast.FunctionDef) and fn.name in DECIDING:
            written = {id(n.slice) for n in ast.walk(fn) if isinstance(n, ast.Subscript) and isinstance(n.ctx, ast.Store)}
            reads = [n for n in ast.walk(fn) if isinstance(n, ast.Constant) and n.value == "T_base_cam_true"
                     and id(n) not in written]
            assert not reads, (fn.name, "reads the simulator's camera pose")


# ------------------------------------------------------------------------------------ world model
@pytest.fixture(scope="module")
def body():
    from anypart.robot.world_model import PandaBody

    return PandaBody()


@pytest.fixture(scope="module")
def kin():
    from anypart.robot.panda import PandaKinematics

    return PandaKinematics()


def _down(x, y, z):
    T = np.diag([1.0, -1.0, -1.0, 1.0])  # TCP z (approach) pointing down
    T[:3, 3] = [x, y, z]
    return T


def _capture(world, kin):
    from anypart.robot.trials import DEFAULT_VIEWS, view_q
    from anypart.robot.world_model import Capture

    caps = []
    for eye, tgt in DEFAULT_VIEWS:
        world.reset_arm(view_q(kin, world.camera.T_hand_cam, eye, tgt))
        f = world.capture()
        caps.append(Capture(f["depth"], f["K"], f["T_base_cam"]))
    world.reset_arm(Q_READY)
    return caps


def _add_wall(world):
    """A 4 x 20 x 15 cm box standing on the table at x = 0.5 m, across the path of a hand moving down there."""
    p = world.p
    half = [0.02, 0.10, 0.075]
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=world.cid)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=[0.3, 0.6, 0.3, 1], physicsClientId=world.cid)
    return p.createMultiBody(0, col, vis, [0.5, 0.0, 0.075], physicsClientId=world.cid)


@pytest.mark.slow
def test_world_model_avoids_what_the_camera_saw_and_only_that(body, kin):
    """An obstacle in the captured depth is avoided; the same obstacle placed after the capture is not (and the
    robot then hits it in the simulation: the trial fails honestly)."""
    from anypart.robot.motion import plan
    from anypart.robot.sim import SimWorld
    from anypart.robot.world_model import WorldModel, WorldModelChecker

    q_above = kin.ik(_down(0.5, 0.0, 0.35), Q_READY)
    q_low = kin.ik(_down(0.5, 0.0, 0.06), q_above)
    traj = plan(q_above, q_low, 0.2)

    seen = SimWorld()
    try:
        _add_wall(seen)
        wm = WorldModel.from_captures(_capture(seen, kin))
        assert wm.plane.estimated and abs(wm.plane.offset_m) < 0.003  # the table top is z = 0
        with pytest.raises(CollisionDetected, match="observed obstacle"):
            WorldModelChecker(wm, body)("pregrasp", traj)
    finally:
        seen.close()

    unseen = SimWorld()
    try:
        wm = WorldModel.from_captures(_capture(unseen, kin))  # captured before the wall exists
        WorldModelChecker(wm, body)("pregrasp", traj)  # the robot cannot know: it plans through
        wall = _add_wall(unseen)
        unseen.reset_arm(q_above)
        unseen.follow(traj.q)
        assert any(b == wall for _, b, _ in unseen.robot_collisions()), "the robot should have run into the wall"
    finally:
        unseen.close()


def test_world_model_support_plane_and_self_collision(body, kin):
    from anypart.robot.motion import Trajectory
    from anypart.robot.world_model import SupportPlane, WorldModel, WorldModelChecker, WorldModelConfig

    cfg = WorldModelConfig(table_height_m=0.0)
    wm = WorldModel(cfg, SupportPlane(np.array([0.0, 0.0, 1.0]), 0.0, False), np.zeros((10, 10, 10), bool))
    check = WorldModelChecker(wm, body)

    def one(q):
        q = np.asarray(q, float)
        return Trajectory(np.zeros(1), q[None], np.zeros((1, 7)), np.zeros((1, 7)), 0.0)

    check("pregrasp", one(Q_READY))  # the ready pose is clear
    q_table = kin.ik(_down(0.5, 0.0, -0.02), Q_READY)  # fingertips 2 cm into the table
    with pytest.raises(CollisionDetected, match="support plane"):
        check("pregrasp", one(q_table))
    folded = Q_READY.copy()
    folded[1], folded[3], folded[5] = 1.5, -3.0, 3.7  # the hand folded back onto the base
    no_table = WorldModel(cfg, SupportPlane(np.array([0.0, 0.0, 1.0]), 1.0, False), np.zeros((10, 10, 10), bool))
    with pytest.raises(CollisionDetected, match="self-collision"):
        WorldModelChecker(no_table, body)("pregrasp", one(folded))


def test_unobserved_space_option():
    """With unobserved='occupied' the space behind a surface is an obstacle; with 'free' it is not."""
    from anypart.geometry import look_at
    from anypart.robot.world_model import Capture, WorldModel, WorldModelConfig

    K = Intrinsics(300.0, 300.0, 80.0, 60.0)
    depth = np.full((120, 160), 0.5, np.float32)  # the table, 0.5 m below a downward camera
    depth[50:70, 70:90] = 0.4  # a 10 cm tall block's top
    T = look_at((0.5, 0.0, 0.5), (0.5, 0.0, 0.0), up=(1, 0, 0))
    cap = [Capture(depth, K, T)]
    below_block = np.array([[0.5, 0.0, 0.05]])  # inside the block, under its seen top
    kw = dict(table_height_m=0.0, bounds_min_m=(0.3, -0.2, -0.02), bounds_max_m=(0.7, 0.2, 0.3))
    free = WorldModel.from_captures(cap, WorldModelConfig(unobserved="free", **kw))
    occ = WorldModel.from_captures(cap, WorldModelConfig(unobserved="occupied", **kw))
    assert not free.hits(below_block).any() and occ.hits(below_block).any()
    top = np.array([[0.5, 0.0, 0.098]])
    assert free.hits(top).any() and occ.hits(top).any()
    empty_air = np.array([[0.5, 0.04, 0.2]])  # seen through (in front of the table): free in both
    assert not free.hits(empty_air).any() and not occ.hits(empty_air).any()


# ------------------------------------------------------------------------------------ depth noise
def test_depth_noise_statistics():
    K = Intrinsics(615.0, 615.0, 319.5, 239.5)
    z = 0.6
    depth = np.full((480, 640), z, np.float32)
    n = DepthNoise()
    out = n.apply(depth, K.fx, K.fy, np.random.default_rng(0))
    valid = out > 0
    err = out[valid] - z
    sigma = n.sigma_m(z, K.fx)
    assert abs(sigma - 0.6 ** 2 * 0.08 / (615 * 0.05)) < 1e-12
    # quantised to 1 mm, unbiased, spread as modelled (quantisation adds q^2/12 to the variance)
    assert np.allclose(out[valid] * 1000, np.round(out[valid] * 1000), atol=1e-3)
    assert abs(err.mean()) < 2e-4
    assert abs(err.std() - np.sqrt(sigma ** 2 + 0.001 ** 2 / 12)) < 0.1 * sigma
    assert 0.001 < 1 - valid.mean() < 0.004  # only the random dropout on a flat, frontal plane
    # the noise grows with distance squared
    far = n.apply(np.full((200, 200), 1.2, np.float32), K.fx, K.fy, np.random.default_rng(1))
    assert far[far > 0].std() / err.std() == pytest.approx(4.0, rel=0.15)


def test_depth_noise_invalidates_edges_and_grazing_surfaces_and_none_is_exact():
    K = Intrinsics(615.0, 615.0, 319.5, 239.5)
    rng = np.random.default_rng(0)
    step = np.full((100, 100), 0.6, np.float32)
    step[:, 50:] = 0.5  # a 10 cm depth edge at column 50
    out = DepthNoise(dropout=0.0).apply(step, K.fx, K.fy, rng)
    assert (out[:, 49:51] == 0).mean() > 0.95 and (out[:, 10:40] > 0).mean() > 0.99
    # a plane whose normal is 88 degrees from the optical axis (rays meet it at 85-88 degrees in rows 50-80)
    th = np.radians(88.0)
    v = ((np.arange(100) - 50.0) / K.fy)[:, None]
    grazing = np.repeat(0.5 * np.cos(th) / (np.sin(th) * v + np.cos(th)), 100, axis=1).astype(np.float32)
    assert (DepthNoise(dropout=0.0).apply(grazing, K.fx, K.fy, rng)[50:80, 2:-2] == 0).mean() > 0.95
    tilted = np.repeat(0.5 * np.cos(np.radians(40)) / (np.sin(np.radians(40)) * v + np.cos(np.radians(40))), 100, 1)
    assert (DepthNoise(dropout=0.0).apply(tilted.astype(np.float32), K.fx, K.fy, rng)[50:80, 2:-2] > 0).mean() > 0.99
    np.testing.assert_array_equal(DepthNoise.named("none").apply(step, K.fx, K.fy, rng), step)
    with pytest.raises(ValueError, match="d435 or none"):
        DepthNoise.named("kinect")


# ------------------------------------------------------------------------------------ protocols
def _grasps(kin, n=3):
    from anypart.grasps import GraspSet

    poses = np.stack([_down(0.5, -0.05 + 0.05 * i, 0.1) for i in range(n)])
    return GraspSet(poses, np.full(n, 0.04), np.linspace(1, 0.5, n), np.zeros((n, 2, 3)))


class _RejectFirst:
    """A collision checker that rejects every segment of the top-ranked grasp (at y = -0.05 m)."""

    def __init__(self, kin):
        self.kin = kin

    def __call__(self, name, traj, opening_m):
        if name == "approach" and self.kin.fk(traj.q[-1])[1, 3] < -0.04:
            raise CollisionDetected("approach: rejected for the test")


def test_paper_protocol_executes_only_the_top_grasp(kin):
    from anypart.robot.executor import GraspExecutor

    gs = _grasps(kin)
    paper = GraspExecutor(kin, _RejectFirst(kin), protocol="paper").choose(gs, Q_READY)
    assert paper.plan is None and {s.index for s in paper.skipped} == {0}
    robust = GraspExecutor(kin, _RejectFirst(kin), protocol="robust").choose(gs, Q_READY)
    assert robust.plan is not None and robust.plan.index == 1
    with pytest.raises(ValueError, match="protocol"):
        GraspExecutor(kin, protocol="hopeful")


def test_a_grasp_the_weight_would_turn_is_declined_and_none_left_means_cannot_hold(kin):
    """The torque gate: grasps above max_torque_ratio are skipped before planning; with none left the result says
    cannot_hold (the trial's distinct outcome, nothing moved); a ratio that is not a finite number >= 0 is invalid."""
    from anypart.robot.executor import GraspExecutor

    gs = _grasps(kin)
    gs.torque_ratio = np.array([3.0, 0.5, 0.2])
    robust = GraspExecutor(kin, protocol="robust", max_torque_ratio=1.5).choose(gs, Q_READY)
    assert robust.plan is not None and robust.plan.index == 1 and not robust.cannot_hold
    assert robust.skipped[0].index == 0 and robust.skipped[0].reason.startswith("CannotHold")
    paper = GraspExecutor(kin, protocol="paper", max_torque_ratio=1.5).choose(gs, Q_READY)
    assert paper.plan is None and paper.cannot_hold
    gs.torque_ratio = np.array([3.0, 2.0, 1.6])
    none_holds = GraspExecutor(kin, protocol="robust", max_torque_ratio=1.5).choose(gs, Q_READY)
    assert none_holds.plan is None and none_holds.cannot_hold and len(none_holds.skipped) == 3
    # without a gate the same grasps are planned as before; the default gate (MAX_TORQUE_RATIO) declines them all
    assert GraspExecutor(kin, protocol="robust", max_torque_ratio=float("inf")).choose(gs, Q_READY).plan.index == 0
    from anypart.robot.executor import MAX_TORQUE_RATIO

    assert MAX_TORQUE_RATIO < 1.6 and GraspExecutor(kin, protocol="robust").choose(gs, Q_READY).cannot_hold
    gs.torque_ratio = np.array([np.nan, -1.0, 0.1])
    bad = GraspExecutor(kin, protocol="robust", max_torque_ratio=1.5).choose(gs, Q_READY)
    assert bad.plan.index == 2 and all(s.reason.startswith("InvalidGrasp") for s in bad.skipped)
    with pytest.raises(ValueError, match="max_torque_ratio"):
        GraspExecutor(kin, max_torque_ratio=0.0)


# ------------------------------------------------------------------------------------ variants
def test_variants_are_reproducible_and_varied(tmp_path):
    from anypart.robot.objects import load_library
    from anypart.robot.objects.families import FAMILIES, generate_variants

    a = generate_variants(2, 5, tmp_path / "a")
    b = generate_variants(2, 5, tmp_path / "b")
    c = generate_variants(2, 6, tmp_path / "c")
    assert len(a) == 2 * len(FAMILIES)
    assert [pathlib.Path(v.path).read_text() for v in a] == [pathlib.Path(v.path).read_text() for v in b]
    assert [v.params for v in a] != [v.params for v in c]
    lib = load_library(tmp_path / "a")
    assert len({o.name for o in lib}) == len(lib)  # names are prompts: unique
    for v in a:
        f = FAMILIES[v.type]
        for k, (lo, hi) in f.ranges.items():
            assert lo <= v.params[k] <= hi
    mug = next(v for v in a if v.type == "mug")
    text = pathlib.Path(mug.path).read_text()
    body = text.split('<link name="body">')[1].split("</link>")[0]
    assert body.count("<collision>") >= 16  # a thin wall: a ring of boxes, not a solid cylinder
    assert "<lateral_friction" in text


def test_bad_trial_sets_are_refused_before_any_trial(tmp_path):
    from anypart.robot.objects import load_library, read_object
    from anypart.robot.trial_specs import TrialConfigError, TrialSpec, validate_trials

    lib = load_library()
    ok = TrialSpec("ok", "single", [("blue mug", 0.5, 0.0, 0.0)], "blue mug", "handle", 0)
    validate_trials([ok], lib)
    with pytest.raises(TrialConfigError, match="no part 'spout'"):
        validate_trials([TrialSpec("p", "single", [("blue mug", 0.5, 0.0, 0.0)], "blue mug", "spout", 0)], lib)
    with pytest.raises(TrialConfigError, match="outside the workspace"):
        validate_trials([TrialSpec("far", "single", [("blue mug", 1.5, 0.0, 0.0)], "blue mug", "handle", 0)], lib)
    with pytest.raises(TrialConfigError, match="not in the library"):
        validate_trials([TrialSpec("x", "single", [("teapot", 0.5, 0.0, 0.0)], "teapot", "spout", 0)], lib)
    empty = tmp_path / "empty.urdf"
    empty.write_text('<?xml version="1.0"?><robot name="ghost"></robot>')
    with pytest.raises(ValueError, match="at least one link"):
        read_object(empty)


# ------------------------------------------------------------------------------------ summary
def test_summary_schema():
    from anypart.robot import outcomes
    from anypart.robot.trial_records import summarise
    from anypart.robot.trial_specs import STAGES

    recs = [{"trial_id": f"t{i}", "scene": "single" if i < 3 else "multi", "target": "red mug" if i % 2 else "black knife",
             "part": "handle", "outcome": outcomes.SUCCESS if i < 2 else outcomes.SLIPPED, "stage": "none" if i < 2 else "execution",
             "perception": "gt", "grasp_backend": "antipodal", "protocol": "paper", "depth_noise": "d435",
             "timings_ms": {"client_roundtrip": 100.0 + i, "motion_planning": 10.0}} for i in range(4)]
    s = summarise(recs)
    for k in ("protocol", "perception", "grasp_backend", "depth_noise", "trials", "success_rate", "outcomes",
              "by_scene", "by_part", "roundtrip_ms", "planning_ms", "by_stage"):
        assert k in s, k
    assert s["protocol"] == "paper" and s["trials"] == 4 and s["success_rate"] == 0.5
    assert set(s["by_scene"]) == {"single", "multi"} and s["by_scene"]["single"]["trials"] == 3
    assert set(s["by_part"]) == {"mug/handle", "knife/handle"}
    assert s["roundtrip_ms"]["median"] == pytest.approx(101.5) and s["planning_ms"]["median"] == 10.0
    assert set(s["by_stage"]) == set(STAGES) and s["by_stage"]["execution"] == 2


def test_a_regrasp_with_nothing_left_after_a_turn_in_the_grip_says_cannot_hold():
    from anypart.robot import outcomes
    from anypart.robot.trials import regrasp_dead_end

    # the weight turned the object in the grip and no grasp nearer the side that sank, or of a lower torque
    # ratio, is left: the robot says it cannot hold the part, not that it found no grasp
    assert regrasp_dead_end(toward_sank=True, turned=True)[0] == outcomes.CANNOT_HOLD
    assert regrasp_dead_end(toward_sank=False, turned=True) == (
        outcomes.CANNOT_HOLD, "no grasp away from the first with a lower torque ratio")
    # the fingers closed on nothing: the re-observation found no other grasp
    assert regrasp_dead_end(toward_sank=False, turned=False) == (outcomes.NO_GRASP, "no grasp away from the first")
