"""Kinematics, motion limits, outcome classification and a real simulated grasp."""
from __future__ import annotations

import os

import numpy as np
import pytest

from anypart.robot import outcomes
from anypart.robot.errors import InvalidTarget, LimitViolation, NoSolution
from anypart.robot.motion import plan
from anypart.robot.panda import A_MAX, Q_MAX, Q_MIN, Q_READY, V_MAX, PandaKinematics


@pytest.fixture(scope="module")
def kin():
    return PandaKinematics()


@pytest.fixture(scope="module")
def world():
    from anypart.robot.sim import SimWorld

    w = SimWorld()
    yield w
    w.close()


@pytest.mark.parametrize("seed", range(6))
def test_pinocchio_fk_matches_pybullet(kin, world, seed):
    from anypart.robot.sim import TCP_LINK

    q = np.random.default_rng(seed).uniform(Q_MIN * 0.8, Q_MAX * 0.8)
    world.reset_arm(q)
    np.testing.assert_allclose(kin.fk(q), world.link_pose(TCP_LINK), atol=1e-4)


@pytest.mark.parametrize("seed", range(8))
def test_ik_reaches_reachable_poses_within_limits(kin, seed):
    rng = np.random.default_rng(100 + seed)
    q_true = np.clip(Q_READY + rng.normal(0, 0.35, 7), Q_MIN + 0.05, Q_MAX - 0.05)
    T = kin.fk(q_true)
    q = kin.ik(T, Q_READY)
    assert np.all(q >= Q_MIN - 1e-9) and np.all(q <= Q_MAX + 1e-9)
    np.testing.assert_allclose(kin.fk(q)[:3, 3], T[:3, 3], atol=2e-4)


def test_ik_failures_are_typed(kin):
    T = np.eye(4)
    T[:3, 3] = [2.0, 0, 0.5]  # 2 m away: out of reach
    with pytest.raises(NoSolution):
        kin.ik(T, Q_READY, n_seeds=3)
    T[0, 3] = np.nan
    with pytest.raises(InvalidTarget):
        kin.ik(T, Q_READY)


@pytest.mark.parametrize("factor", [0.1, 0.5, 1.0])
def test_trajectories_stay_within_limits(factor):
    rng = np.random.default_rng(7)
    for _ in range(5):
        a, b = rng.uniform(Q_MIN + 0.1, Q_MAX - 0.1), rng.uniform(Q_MIN + 0.1, Q_MAX - 0.1)
        tr = plan(a, b, factor)
        np.testing.assert_allclose(tr.q[0], a, atol=1e-9)
        np.testing.assert_allclose(tr.q[-1], b, atol=1e-6)
        assert np.all(np.abs(tr.qd) <= V_MAX * factor * 1.001)
        assert np.all(np.abs(tr.qdd) <= A_MAX * factor * 1.001)


def test_trajectory_rejects_out_of_limit_and_nan_goals():
    bad = Q_READY.copy()
    bad[3] = 0.5  # joint 4 must stay below -0.0698
    with pytest.raises(LimitViolation):
        plan(Q_READY, bad)
    bad[3] = np.nan
    with pytest.raises(InvalidTarget):
        plan(Q_READY, bad)


def _obs(closed, held, clearance, along=0.0, lateral=1.0):
    return outcomes.Observation(True, True, 5, frozenset({1}), closed, held, {b: c for b, c in clearance.items()},
                                clearance_m=dict(clearance), tcp_offset_along_m=along, tcp_offset_lateral_m=lateral)


@pytest.mark.parametrize("obs,expected", [
    (outcomes.Observation(produced=False), outcomes.NO_GRASP),
    (outcomes.Observation(produced=True, feasible=False), outcomes.KINEMATICS),
    (outcomes.Observation(produced=True, feasible=False, cannot_hold=True), outcomes.CANNOT_HOLD),  # declined
    (_obs({(5, 1)}, {(5, 1)}, {5: 0.10}), outcomes.SUCCESS),  # 10 cm above the table by the part, held
    (_obs({(5, 1)}, {(5, 1)}, {5: 0.099}), outcomes.SLIPPED),  # held but 1 mm short of 10 cm: not a success
    (_obs({(5, 1)}, {(5, -1)}, {5: 0.12}), outcomes.WRONG_PART),  # slid onto another part during the hold
    (_obs({(5, -1)}, {(5, -1)}, {5: 0.1}), outcomes.WRONG_PART),
    (_obs({(7, -1)}, {(7, -1)}, {5: 0.0, 7: 0.1}), outcomes.WRONG_OBJECT),
    (_obs({(5, 1)}, set(), {5: 0.01}), outcomes.SLIPPED),
    (_obs({(5, 1)}, set(), {5: 0.14}), outcomes.SLIPPED),  # lifted but let go by the end of the hold
    (_obs(set(), set(), {5: 0.0}, 0.03, 0.005), outcomes.DEPTH),
    (_obs(set(), set(), {5: 0.0}, 0.0, 0.05), outcomes.MISALIGNED),
])
def test_outcome_classification(obs, expected):
    """The paper's success rule: at least 10 cm above the table, by the named part, still held after the hold."""
    assert outcomes.classify(obs) == expected
    assert outcomes.LIFT_SUCCESS_M == 0.10


def test_object_library_has_part_links():
    from anypart.robot.objects import load_library

    lib = load_library()
    assert len({o.type for o in lib}) >= 40
    mug = next(o for o in lib if o.name == "blue mug")
    assert set(mug.parts) == {"body", "handle", "rim"}


@pytest.mark.slow
@pytest.mark.parametrize("yaw_deg", [-45, 30])
def test_simulated_panda_lifts_the_mug_by_its_handle(cluster, yaw_deg):
    """Through the real servers: capture, GraspPart (ground-truth mask), IK, Ruckig, execute, lift 15 cm."""
    from anypart.client import AnyPartClient
    from anypart.robot.objects import load_library
    from anypart.robot.trials import TrialRunner
    from anypart.robot.trial_specs import TrialSpec

    lib = load_library()
    spec = TrialSpec("t", "single", [("blue mug", 0.5, 0.0, float(np.radians(yaw_deg)), 0)], "blue mug", "handle", 0)
    with AnyPartClient(cluster["orchestrator"].address) as c:
        rec = TrialRunner(c, lib, "gt", "antipodal").run(spec)
    assert rec.outcome == outcomes.SUCCESS, (rec.outcome, rec.error, rec.skipped[:3])
    assert rec.clearance_m >= outcomes.LIFT_SUCCESS_M and rec.lift_m > 0.10


@pytest.mark.slow
def test_a_hand_that_feels_empty_after_the_lift_observes_again_and_tries_once_more(cluster, monkeypatch):
    """The re-grasp decision reads the robot's own hand: here it reports closed fingers after the first lift, so
    the robot opens, re-observes, asks the cluster again and executes a grasp away from the first; both outcomes
    are recorded. With a hand that reads as holding, nothing is retried."""
    from anypart.client import AnyPartClient
    from anypart.robot import robot as robot_mod
    from anypart.robot.objects import load_library
    from anypart.robot.trials import TrialConfig, TrialRunner
    from anypart.robot.trial_records import summarise
    from anypart.robot.trial_specs import TrialSpec

    lib = load_library()
    spec = TrialSpec("t", "single", [("blue mug", 0.5, 0.0, float(np.radians(30)), 0)], "blue mug", "handle", 0)
    readings = iter([0.0])  # after the first lift: nothing between the fingers; then 20 mm (held)
    monkeypatch.setattr(robot_mod.SimRobot, "gripper_width", lambda self: next(readings, 0.02))
    with AnyPartClient(cluster["orchestrator"].address) as c:
        rec = TrialRunner(c, lib, "gt", "antipodal", config=TrialConfig(regrasp=True)).run(spec)
        assert rec.regrasp.startswith("the fingers closed") and rec.first_outcome == outcomes.SUCCESS
        assert rec.outcome in outcomes.CATEGORIES and rec.skipped is not None
        s = summarise([vars(rec)])
        assert s["regrasps"] == 1 and s["success_rate_first_try"] == 1.0
        monkeypatch.setattr(robot_mod.SimRobot, "gripper_width", lambda self: 0.02)
        steady = TrialRunner(c, lib, "gt", "antipodal", config=TrialConfig(regrasp=True)).run(spec)
    assert steady.regrasp == "" and steady.first_outcome == ""
    with pytest.raises(ValueError, match="robust"):
        TrialConfig(regrasp=True, protocol="paper").validate()


def test_trial_backend_options_are_refused_with_a_server_and_malformed_ones_name_their_flag(tmp_path, monkeypatch):
    from typer.testing import CliRunner

    import anypart.robot.objects as objects
    from anypart.cli import app

    def no_world(*a, **k):  # refused before any work is paid: the world's objects are never loaded nor rested
        raise AssertionError("the world was loaded before the options were checked")

    monkeypatch.setattr(objects, "load_library", no_world)

    # backend options go to the run's own cluster: a --server cluster runs its own (no traffic is sent to it)
    r = CliRunner().invoke(app, ["sim", "trials", "--server", "127.0.0.1:1", "--limit", "1", "--detector-option",
                                 "colour_min_share=0", "--out-dir", str(tmp_path), "--json"])
    assert r.exit_code == 2 and "--detector-option" in r.output and "runs its own" in r.output
    r = CliRunner().invoke(app, ["sim", "trials", "--limit", "1", "--segmenter-option", "grouping", "--out-dir",
                                 str(tmp_path), "--json"])
    assert r.exit_code == 2 and "--segmenter-option" in r.output and "'grouping' is not KEY=VALUE" in r.output
    r = CliRunner().invoke(app, ["sim", "trials", "--limit", "1", "--grasp-option", "first_touch_m", "--out-dir",
                                 str(tmp_path), "--json"])
    assert r.exit_code == 2 and "--grasp-option" in r.output and "'first_touch_m' is not KEY=VALUE" in r.output
    r = CliRunner().invoke(app, ["sim", "trials", "--server", "127.0.0.1:1", "--limit", "1", "--grasp-option",
                                 "first_touch_m=inf", "--out-dir", str(tmp_path), "--json"])
    assert r.exit_code == 2 and "--grasp-option" in r.output and "runs its own" in r.output


@pytest.mark.slow
def test_short_trials_run_end_to_end(cluster, tmp_path):
    import json

    from typer.testing import CliRunner

    from anypart.cli import app

    # views by a reset: reaching them by checked motion costs about 5 s a trial and has its own test
    # (test_cell.py::test_trial_views_can_be_reached_by_checked_motion_instead_of_a_reset)
    r = CliRunner().invoke(app, ["sim", "trials", "--server", cluster["orchestrator"].address, "--scenes", "both",
                                 "--limit", "3", "--multi-scenes", "1", "--out-dir", str(tmp_path), "--view3d", "all",
                                 "--view-motion", "reset", "--json"])
    assert r.exit_code == 0, r.output
    summary = json.loads(r.output.strip().splitlines()[-1])
    assert summary["trials"] == 3 and sum(summary["outcomes"].values()) == 3
    assert (tmp_path / "sankey_gt_robust.png").exists()
    assert summary["protocol"] == "robust" and summary["depth_noise"] == "d435" and "by_part" in summary
    jsonl = tmp_path / "trials_antipodal_gt_robust_d435_shipped_seed0.jsonl"
    head, *lines = jsonl.read_text().splitlines()
    assert len(lines) == 3 and json.loads(head)["run"]["seed"] == 0  # the run's options come first
    # the judge's feasibility verdict on each request, counted apart in the summary; the same verdicts again from
    # the records alone (`sim feasibility` rebuilds each scene from its settled poses)
    verdicts = [json.loads(x)["feasibility"]["verdict"] for x in lines]
    assert summary["feasibility"]["judged"] == 3
    assert sum(b["trials"] for b in summary["feasibility"]["by_verdict"].values()) == 3
    rf = CliRunner().invoke(app, ["sim", "feasibility", str(jsonl), "--quiet", "--json"])
    assert rf.exit_code == 0, rf.output
    again = [json.loads(x)["feasibility"]["verdict"]
             for x in (tmp_path / "trials_antipodal_gt_robust_d435_shipped_seed0.feasibility.jsonl").read_text().splitlines()[1:]]
    assert again == verdicts and json.loads(rf.output.strip().splitlines()[-1])["feasibility"]["judged"] == 3
    # every trial that reached the cluster has its 3D view, beside one shared plotly.min.js
    views = [json.loads(x)["images"].get("view3d") for x in lines if json.loads(x)["view"] is not None]
    assert views and all(v and os.path.exists(v) for v in views)
    assert (tmp_path / "views" / "plotly.min.js").exists()
    # the report: its tables and flow are there and every link and image it names exists
    import re

    page = (tmp_path / "report.html").read_text()
    for heading in ("Outcome flow", "By scene type", "Outcomes", "What the requests allow", "By object / part",
                    "Failed trials"):
        assert f"<h2>{heading}" in page
    links = re.findall(r'(?:href|src)="([^"]+)"', page) + re.findall(r"src='([^']+)'", page)
    assert "plotly.min.js" in links and all((tmp_path / l).exists() for l in links), links
    # an interrupted run resumes: a second invocation runs nothing new
    r2 = CliRunner().invoke(app, ["sim", "trials", "--server", cluster["orchestrator"].address, "--limit", "3",
                                  "--multi-scenes", "1", "--view-motion", "reset", "--out-dir", str(tmp_path), "--json"])
    assert r2.exit_code == 0 and len(jsonl.read_text().splitlines()) == 4
    # ... and one with another option is refused, naming it
    r3 = CliRunner().invoke(app, ["sim", "trials", "--server", cluster["orchestrator"].address, "--limit", "3",
                                  "--multi-scenes", "2", "--view-motion", "reset", "--out-dir", str(tmp_path), "--json"])
    assert r3.exit_code != 0 and "multi_scenes" in r3.output


@pytest.mark.slow
@pytest.mark.parametrize("head_kg,slips", [(0.15, False), (0.8, True)])
def test_a_scripted_slip_is_seen_by_the_wrist_camera_and_a_firm_hold_is_not(head_kg, slips):
    """The rig of `anypart bench hand` (a bar with a head, grasped 8 cm from the head's centre of mass, friction 0.4):
    a light head is held, a heavy one turns the bar out of the grip. The robot's verdict (anypart.robot.hold), from
    its wrist camera's depth at the close and after the hold and its finger opening, agrees with the judge."""
    from anypart.bench.hand import hold_trial
    from anypart.robot.camera import CameraSpec
    from anypart.robot.depth_sensor import DepthNoise
    from anypart.robot.hold import object_motion, verdict

    kin = PandaKinematics()
    rng = np.random.default_rng(0)
    seen = {}

    def phase(name, w):
        if name in ("close", "lift + hold"):
            f = w.capture()
            T = kin.frame_pose(w.q(), "panda_hand") @ CameraSpec().T_hand_cam  # the robot's belief
            seen[name] = (DepthNoise().apply(f["depth"], f["K"].fx, f["K"].fy, rng), f["K"], T)
        if name == "lift + hold":
            seen["width"] = w.finger_opening()

    out = hold_trial(head_kg, 0.4, 0.08, on_phase=phase)
    assert out == (outcomes.SLIPPED if slips else outcomes.SUCCESS)
    (d0, K, T0), (d1, _, _) = seen["close"], seen["lift + hold"]
    m = object_motion(d0, d1, K, T0, np.array([0.0, 0.0, 1.0]), 0.0)  # the table top is z = 0 in the base frame
    assert m is not None
    v = verdict(seen["width"], m)
    assert v.holding is (not slips), (m, v.why)
    assert (m.fell > 0.5) if slips else (m.moved < 0.05 and m.fell < 0.05)


def test_the_hold_check_counts_only_the_object_near_the_hand_and_says_when_it_cannot_tell():
    from anypart.geometry import Intrinsics
    from anypart.robot.hold import Motion, object_motion, verdict

    K = Intrinsics(300.0, 300.0, 49.5, 49.5)
    T = np.diag([1.0, -1.0, -1.0, 1.0])  # looking straight down from z = 0.3 m
    T[2, 3] = 0.3
    table = np.full((100, 100), 0.3, np.float32)  # the plane z = 0, 0.3 m below the camera
    closed = table.copy()
    closed[40:60, 40:60] = 0.2  # an object 10 cm tall under the hand
    up, off = np.array([0.0, 0.0, 1.0]), 0.0
    held = object_motion(closed, closed, K, T, up, off)
    assert (held.moved, held.fell, held.pixels) == (0.0, 0.0, 400)  # it rose with the camera
    left = table + 0.15  # the hand rose 15 cm and the object stayed: the table and the object fell away
    left[40:60, 40:60] = 0.35
    m = object_motion(closed, left, K, T, up, off)
    assert m.moved == 1.0 and m.fell == 1.0
    turned = closed.copy()
    turned[40:60, 40:50] = 0.23  # half of it turned 3 cm away from the camera: moved, not left behind
    m = object_motion(closed, turned, K, T, up, off)
    assert m.moved == pytest.approx(0.5) and m.fell == 0.0
    assert object_motion(table, table, K, T, up, off) is None  # only the table near the hand: cannot tell
    assert verdict(0.0005, held).holding is False and "closed to" in verdict(0.0005, held).why
    assert verdict(0.02, Motion(1.0, 0.9, 400)).holding is False
    assert verdict(0.02, Motion(0.9, 0.1, 400)).holding is True  # turned in the grip but came up
    assert verdict(0.02, None).holding is True and "could not tell" in verdict(0.02, None).why


@pytest.mark.slow
def test_a_torque_no_grasp_on_the_part_can_hold_is_the_distinct_outcome_and_nothing_is_lifted(cluster, tmp_path):
    """A 12 x 12 x 10 cm block of 2 kg with a 15 cm bar: the prompt names the bar. Every grasp on it lies 7 cm or more
    from the block's centre, so the cluster's torque ratio (its mass and centre of mass from the observed block) is
    far above MAX_TORQUE_RATIO: the robot declines every one before anything moves ('cannot hold', not a slip)."""
    from anypart.bench.hand import rig_urdf
    from anypart.client import AnyPartClient
    from anypart.robot.objects import ObjectSpec
    from anypart.robot.trial_specs import TrialSpec
    from anypart.robot.trials import TrialConfig, TrialRunner

    path = str(tmp_path / "rig.urdf")
    rig_urdf(path, 2.0, 0.6, handle_m=(0.15, 0.024, 0.024), head_m=(0.12, 0.12, 0.10))
    lib = [ObjectSpec("grey rig", ("handle", "head"), path)]
    spec = TrialSpec("t", "single", [("grey rig", 0.52, 0.0, float(np.radians(90)), 0)], "grey rig", "handle", 0)
    with AnyPartClient(cluster["orchestrator"].address) as c:
        rec = TrialRunner(c, lib, "gt", "antipodal", config=TrialConfig(view3d="none")).run(spec)
    assert rec.n_grasps > 0, rec.error
    assert rec.outcome == outcomes.CANNOT_HOLD, (rec.outcome, rec.skipped, rec.torque_ratio)
    grasp_skips = [s for s in rec.skipped if s.startswith("#")]  # (a skipped view would be listed too)
    assert grasp_skips and all("CannotHold" in s for s in grasp_skips), rec.skipped
    assert rec.lift_m == 0.0 and rec.chosen_rank is None  # nothing moved


def test_after_the_lift_the_wrist_camera_tells_an_object_that_hangs_toward_the_table_from_one_lifted_clear():
    """``lowest_seen``: the lowest of the surface joined to the hand, above the plane; with ``clear_m`` set, an
    object held but hanging lower than that is not held (it turned in the grip), and one lifted clear is."""
    from anypart.geometry import Intrinsics
    from anypart.robot.hold import HoldCheckConfig, Motion, lowest_seen, verdict

    K = Intrinsics(300.0, 300.0, 49.5, 49.5)
    T = np.diag([1.0, -1.0, -1.0, 1.0])  # looking straight down from z = 0.3 m at the plane z = 0
    T[2, 3] = 0.3
    up, off, at = np.array([0.0, 0.0, 1.0]), 0.0, np.array([0.0, 0.0, 0.15])
    frame = np.full((100, 100), 0.3, np.float32)
    frame[40:60, 45:55] = 0.15  # a bar's top under the hand, 15 cm up
    clear = frame.copy()
    clear[40:60, 55:60] = 0.17  # the rest of the bar beside it, 13 cm up: lifted clear
    hanging = frame.copy()
    hanging[40:60, 55:70] = np.linspace(0.16, 0.27, 15, dtype=np.float32)[None]  # sloping down to 3 cm above it
    assert lowest_seen(clear, K, T, up, off, at) == pytest.approx(0.13, abs=1e-3)
    low = lowest_seen(hanging, K, T, up, off, at)
    assert low == pytest.approx(0.03, abs=0.005)
    assert lowest_seen(np.full((100, 100), 0.3, np.float32), K, T, up, off, at) is None  # nothing held: cannot tell
    cfg = HoldCheckConfig(clear_m=0.08)
    held = Motion(0.3, 0.1, 400)
    v = verdict(0.02, held, cfg, lowest_m=low)
    assert not v.holding and v.hanging and "hangs 3." in v.why
    assert verdict(0.02, held, cfg, lowest_m=0.13).holding
    assert verdict(0.02, held, cfg, lowest_m=None).holding  # the camera does not see it: no guess
    assert verdict(0.02, held, HoldCheckConfig(clear_m=None), lowest_m=low).holding  # not checked without clear_m
    assert not verdict(0.02, held, lowest_m=low).holding  # checked by default


def test_a_neighbour_left_on_the_table_is_not_taken_for_the_object_hanging():
    """In clutter the wrist camera may see a neighbour that touched the lifted object, joined to it without a depth
    step: only what lies within the target's reach from the hand (its world-model voxels) counts, which a turn in
    the grip keeps and a neighbour left on the table does not."""
    from anypart.geometry import Intrinsics
    from anypart.robot.hold import lowest_seen
    from anypart.robot.world_model import Capture, WorldModel, WorldModelConfig

    K = Intrinsics(300.0, 300.0, 49.5, 49.5)
    T = np.diag([1.0, -1.0, -1.0, 1.0])  # looking straight down from z = 0.3 m at the plane z = 0
    T[:3, 3] = (0.5, 0.0, 0.3)  # inside the world model's bounds
    up, off = np.array([0.0, 0.0, 1.0]), 0.0
    seen = np.full((100, 100), 0.3, np.float32)
    seen[35:65, 40:60] = 0.25  # the object's top, 5 cm up (the TCP there at the close)
    wm = WorldModel.from_captures([Capture(seen, K, T)], WorldModelConfig(table_height_m=0.0))
    pts_target = np.array([[0.5, 0.0, 0.05]])
    assert wm.set_target(pts_target) > 0
    reach = wm.target_reach(pts_target[0])
    assert 0.01 < reach < 0.06, reach
    after = np.full((100, 100), 0.3, np.float32)
    after[35:65, 40:60] = 0.15  # lifted 10 cm with the hand (the TCP at 15 cm) ...
    after[35:65, 60:80] = np.linspace(0.16, 0.29, 20, dtype=np.float32)[None]  # ... a neighbour sloping to the table
    at = np.array([0.5, 0.0, 0.15])
    assert lowest_seen(after, K, T, up, off, at) < 0.02  # joined without a step, it reaches the table ...
    assert lowest_seen(after, K, T, up, off, at, reach_m=reach) > 0.12  # ... out of the object's reach


def test_the_hand_model_every_planner_and_the_judge_check_covers_the_hand_collision_meshes():
    """The boxes of :mod:`anypart.gripper` are what the planners keep clear of the scene and the judge of the true
    geometry; the robot checks (and pybullet simulates) the URDF's collision meshes. Every mesh sample of the hand
    and the fingers, in the TCP frame, lies in a box (the rails' plate on the palm's face included: 7.6 mm of hand a
    box without it misses), and no box reaches more than 4 mm past the meshes' extent (the palm is symmetric in y,
    the mesh 3.6 mm shorter on one side)."""
    from anypart import gripper
    from anypart.robot.panda import PandaKinematics
    from anypart.robot.world_model import PandaBody

    body, kin = PandaBody(), PandaKinematics()
    q = np.array([0.0, -0.5, 0.0, -2.2, 0.0, 1.7, 0.785])
    width = gripper.MAX_WIDTH_M
    T_geoms, T_tcp = body.placements(q, width), kin.fk(q)
    boxes = {k: v for k, v in gripper.boxes(width).items() if k != "closing"}
    pts = []
    for g in [body.hand_idx] + body.finger_idx:
        P = body.points[g] @ T_geoms[g, :3, :3].T + T_geoms[g, :3, 3]
        pts.append((P - T_tcp[:3, 3]) @ T_tcp[:3, :3])
    local = np.concatenate(pts)
    covered = np.zeros(len(local), bool)
    for lo, hi in boxes.values():
        covered |= np.all((local >= lo - 5e-4) & (local <= hi + 5e-4), axis=1)
    assert covered.all(), f"{(~covered).sum()} mesh samples outside the hand's boxes, e.g. {local[~covered][:3]}"
    lo_all = np.min([lo for lo, _ in boxes.values()], axis=0)
    hi_all = np.max([hi for _, hi in boxes.values()], axis=0)
    assert np.all(lo_all >= local.min(0) - 0.004) and np.all(hi_all <= local.max(0) + 0.004)
    without_plate = np.zeros(len(local), bool)
    for k, (lo, hi) in boxes.items():
        if k != "plate":
            without_plate |= np.all((local >= lo - 5e-4) & (local <= hi + 5e-4), axis=1)
    assert not without_plate.all()  # the plate is what covers the rails


def _answer_ik_from_another_branch(kin, T_target, q_near, seed: int) -> None:
    """``kin.ik`` answers ``T_target`` with a solution on another branch (joints more than 1.5 rad from ``q_near``),
    as a solver seeded elsewhere would; every other target as before."""
    far, rng = None, np.random.default_rng(seed)
    while far is None:
        q = kin._solve(T_target, rng.uniform(Q_MIN, Q_MAX))
        if q is not None and np.abs(q - q_near).max() > 1.5:
            far = q
    real_ik = kin.ik
    kin.ik = lambda target, q_now, **k: far if np.allclose(target, T_target) else real_ik(target, q_now, **k)


def test_a_segment_whose_joint_chord_leaves_its_line_is_followed_along_the_line():
    """IK for the lift's end may land on another branch (here forced: a solution reached from another seed); the
    joint chord to it leaves the straight lift, so the executor follows the line through IK solutions 2 cm apart,
    each from the one before, and the lift keeps to the line and ends at its target. Without that path (the line
    passes a limit), the grasp is refused as before."""
    from anypart.robot.errors import CollisionDetected
    from anypart.robot.executor import MAX_LINE_DEVIATION_M, GraspExecutor

    kin = PandaKinematics()
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])  # approach straight down
    T[:3, 3] = [0.5, 0.1, 0.15]
    T_lift = T.copy()
    T_lift[2, 3] += 0.15
    ex = GraspExecutor(kin)
    q_grasp = ex.plan_one(T, Q_READY)["lift"].q[0]
    # another branch at the lift's end: elbow and wrist far from the grasp's configuration
    _answer_ik_from_another_branch(kin, T_lift, q_grasp, seed=0)
    segs = ex.plan_one(T, Q_READY)
    lift = segs["lift"]
    assert ex._line_deviation(lift, T[:3, 3], T_lift[:3, 3]) <= MAX_LINE_DEVIATION_M
    assert np.allclose(kin.fk(lift.q[-1])[:3, 3], T_lift[:3, 3], atol=1e-3)
    assert np.abs(lift.q[-1] - q_grasp).max() < 1.0  # it stayed on the grasp's branch, not the forced one
    assert np.allclose(lift.q[0], segs["approach"].q[-1])  # one continuous motion
    lift.validate(ex.dynamics_factor * 0.5)
    kin.ik_along_line = lambda *a, **k: None
    with pytest.raises(CollisionDetected, match="lift leaves its straight line"):
        ex.plan_one(T, Q_READY)


def test_plan_through_is_one_trajectory_resting_at_each_configuration():
    from anypart.robot.motion import plan_through

    qs = [Q_READY, Q_READY + 0.05, Q_READY + np.array([0.1, 0.0, -0.05, 0.05, 0.0, 0.02, 0.1])]
    tr = plan_through(qs, 0.2)
    assert np.allclose(tr.q[0], qs[0]) and np.allclose(tr.q[-1], qs[-1]) and np.all(np.diff(tr.t) > 0)
    assert abs(tr.t[-1] - tr.duration) < 1e-9
    k = int(np.argmin(np.abs(tr.q - qs[1]).max(axis=1)))  # passes the middle one, at rest there
    assert np.abs(tr.q[k] - qs[1]).max() < 1e-6 and np.abs(tr.qd[k]).max() < 1e-6
    tr.validate(0.2)
    with pytest.raises(ValueError):
        plan_through([Q_READY])


def test_a_pregrasp_motion_that_meets_an_obstacle_goes_over_it():
    """The direct motion to the pre-grasp pose is refused by the checker (an obstacle below the arc it takes); the
    executor goes through the pose VIA_RISE_M above the pre-grasp instead. If that is refused too, the grasp is
    refused naming both."""
    from anypart.robot.errors import CollisionDetected
    from anypart.robot.executor import VIA_RISE_M, GraspExecutor

    kin = PandaKinematics()
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])
    T[:3, 3] = [0.55, -0.15, 0.12]
    z_pre = T[2, 3] + 0.10  # the pre-grasp pose: 10 cm back along a downward approach
    T_start = T.copy()
    T_start[:3, 3] = [0.45, 0.15, 0.2]  # the hand starts low, beside the target
    q_now = kin.ik(T_start, Q_READY)

    def highest(traj):
        return max(kin.fk(q)[2, 3] for q in traj.q[:: max(1, len(traj.q) // 40)])

    def low_obstacle(name, traj, opening_m):
        if name == "pregrasp" and highest(traj) < z_pre + 0.1:
            raise CollisionDetected("pregrasp: panda_hand_0 enters an observed obstacle at t=1.00 s")

    segs = GraspExecutor(kin, collision_checker=low_obstacle).plan_one(T, q_now)
    assert highest(segs["pregrasp"]) >= z_pre + VIA_RISE_M - 0.01
    assert np.allclose(segs["pregrasp"].q[-1], segs["approach"].q[0])
    direct = GraspExecutor(kin).plan_one(T, q_now)["pregrasp"]
    assert highest(direct) < z_pre + 0.1  # without the obstacle: the direct motion, as before

    def everywhere(name, traj, opening_m):
        if name == "pregrasp":
            raise CollisionDetected("pregrasp: panda_link7_0 enters the target at t=1.00 s")

    with pytest.raises(CollisionDetected, match="above it"):
        GraspExecutor(kin, collision_checker=everywhere).plan_one(T, q_now)


def test_after_a_followed_segment_every_later_one_starts_where_it_ends():
    """With a probe: the approach's IK forced onto another branch, the approach is followed along its line, and the
    probe and the lift each start where the segment before them now ends (one continuous motion)."""
    from anypart.robot.executor import MAX_LINE_DEVIATION_M, GraspExecutor

    kin = PandaKinematics()
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])
    T[:3, 3] = [0.5, 0.1, 0.15]
    ex = GraspExecutor(kin, probe_m=0.02)
    q_grasp = ex.plan_one(T, Q_READY)["approach"].q[-1]
    _answer_ik_from_another_branch(kin, T, q_grasp, seed=1)
    segs = ex.plan_one(T, Q_READY)
    T_pre = T.copy()
    T_pre[2, 3] += 0.10
    assert ex._line_deviation(segs["approach"], T_pre[:3, 3], T[:3, 3]) <= MAX_LINE_DEVIATION_M
    names = list(segs)
    assert names == ["pregrasp", "approach", "probe", "lift"]
    for a, b in zip(names[:-1], names[1:]):
        assert np.allclose(segs[a].q[-1], segs[b].q[0], atol=1e-9), (a, b)
