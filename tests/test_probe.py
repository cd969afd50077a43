"""The probe lift (anypart.robot.probe): the load read from a wrench, the torque a grasp would bear under a measured
mass, the side the mass lies on; the simulated wrist sensor against the rig's true weight and torque; and in the
simulator, a grasp the pads cannot hold put down after 2 cm instead of lifted, one they can hold lifted."""
from __future__ import annotations

import numpy as np
import pytest

from anypart.hand import GRIP_FORCE_N, LOWEST_OBJECT_FRICTION, PAD_TORSION_RADIUS_M
from anypart.robot.probe import G_M_S2, ProbeConfig, heavy_side, measure_load, measured_ratios, toward_mass

CAP = LOWEST_OBJECT_FRICTION * GRIP_FORCE_N * PAD_TORSION_RADIUS_M


def _top_down(p, y=(0.0, 1.0, 0.0)):
    """A TCP pose at p approaching straight down, closing along y (base frame)."""
    z, y = np.array([0.0, 0.0, -1.0]), np.asarray(y, float)
    T = np.eye(4)
    T[:3, :3] = np.column_stack([np.cross(y, z), y, z])
    T[:3, 3] = p
    return T


def _wrench(mass_kg, com, T):
    F = np.array([0.0, 0.0, -mass_kg * G_M_S2])
    return np.r_[F, np.cross(np.asarray(com) - T[:3, 3], F)]


def test_the_load_gives_the_mass_and_where_the_mass_lies():
    T = _top_down([0.5, 0.0, 0.1])
    com = np.array([0.58, 0.03, 0.07])  # 8 cm along x (across the closing axis), 3 cm along it, 3 cm lower
    load = measure_load(_wrench(0.6, com, T), T)
    assert load.mass_kg == pytest.approx(0.6)
    np.testing.assert_allclose(load.com_base_m[:2], com[:2], atol=1e-9)  # the height is not observable
    # only the offset across the closing axis turns the object about it
    assert load.ratio == pytest.approx(0.6 * G_M_S2 * 0.08 / CAP)
    assert load.ratio > ProbeConfig().max_ratio  # 0.47 N m against 0.25: put down
    light = measure_load(_wrench(0.01, com, T), T)
    assert light.com_base_m is None and measured_ratios(light, T[None]).tolist() == [0.0]
    with pytest.raises(ValueError, match="6 finite"):
        measure_load([0, 0, np.nan, 0, 0, 0], T)


def test_measured_ratios_prefer_the_grasp_over_the_mass():
    T0 = _top_down([0.5, 0.0, 0.1])
    load = measure_load(_wrench(0.5, [0.58, 0.0, 0.05], T0), T0)
    poses = np.stack([_top_down([x, 0.0, 0.1]) for x in (0.50, 0.55, 0.58)])
    r = measured_ratios(load, poses)
    assert r[0] > r[1] > r[2] and r[2] == pytest.approx(0.0, abs=1e-9)
    # the object moved 3 cm along x since the probe: the mass moved with it
    r_moved = measured_ratios(load, poses, shift_m=np.array([-0.03, 0.0, 0.0]))
    assert r_moved[1] == pytest.approx(0.0, abs=1e-9)
    # a grasp closing along x bears no torque from an offset along x
    assert measured_ratios(load, _top_down([0.5, 0.0, 0.1], y=(1.0, 0.0, 0.0))[None])[0] == pytest.approx(0.0, abs=1e-9)


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_after_a_turn_the_next_grasp_lies_toward_what_stayed_down(side):
    T0 = _top_down([0.5, 0.0, 0.1])
    from anypart.robot.hold import Motion

    # the heavy end sank (300 pixels 10 cm that way), the light end rose past the hand (100 pixels the other way)
    seen = Motion(0.7, 0.2, 1000, np.array([0.5 + side * 0.1, 0.02, 0.01]), 300,
                  np.array([0.5 - side * 0.06, 0.0, 0.05]), 100)
    heavy = heavy_side(seen, T0)
    assert np.sign(heavy[0]) == side
    poses = np.stack([_top_down([0.5 + dx, 0.0, 0.1]) for dx in (-0.04, -0.005, 0.005, 0.04)])
    step = toward_mass(T0, heavy, poses)
    np.testing.assert_allclose(step, side * np.array([-0.04, -0.005, 0.005, 0.04]), atol=1e-9)
    # only the rising end seen: the heavy side is the other one
    assert np.sign(heavy_side(Motion(0.5, 0.0, 1000, None, 0, seen.rose_m, 100), T0)[0]) == side
    # the heavy side along the closing axis, not across it: no side to step to
    assert toward_mass(T0, np.array([0.0, 1.0, 0.0]), poses) is None
    assert heavy_side(Motion(0.0, 0.0, 1000), T0) is None


def test_probe_config_is_validated():
    with pytest.raises(ValueError):
        ProbeConfig(lift_m=0.2).validate()
    with pytest.raises(ValueError):
        ProbeConfig(max_ratio=0.0).validate()


def test_the_simulated_wrist_sensor_reads_the_true_weight_and_torque():
    """The rig of `anypart bench hand`, lifted by its bar: the reading after the hold is the rig's weight and the
    moment of its weight about the TCP, to the sensor's resolution; the hand empty reads nothing."""
    from apps.bench.hand import hold_trial
    from anypart.robot.sim import TCP_LINK

    seen = {}

    def phase(name, world):
        if name in ("approach", "lift + hold"):
            m, com = world.mass_properties(world.objects[0].body)
            T = world.link_pose(TCP_LINK)
            seen[name] = (world.hand_load(), _wrench(m, com, T))

    assert hold_trial(0.2, 0.6, 0.08, on_phase=phase) == "success"
    np.testing.assert_allclose(seen["approach"][0], 0.0, atol=1e-9)
    reading, truth = seen["lift + hold"]
    np.testing.assert_allclose(reading, truth, atol=0.02)
    assert abs(truth[4]) > 0.1  # the moment is there to read (0.13 N m about the closing axis)


def _rig_probe(head_kg: float, friction: float, camera: bool):
    """The rig grasped across its bar 8 cm from the head, planned with a 2 cm probe and executed with a Prober on
    the simulated robot (wrist sensor, and with ``camera`` the wrist camera at the world's true mount): whether
    it lifted on, the prober, and the rig's lowest point above the table at the end, m."""
    from apps.bench.hand import rig_scene
    from anypart.robot.executor import GraspExecutor, execute_plan
    from anypart.robot.panda import PandaKinematics
    from anypart.robot.probe import Prober
    from anypart.robot.robot import SimRobot

    with rig_scene(head_kg, friction, 0.08) as (world, rig, grasps):
        kin = PandaKinematics()
        choice = GraspExecutor(kin, None, protocol="paper", probe_m=0.02).choose(grasps, world.q())
        assert choice.plan is not None and "probe" in choice.plan.segments
        robot = SimRobot(world, rng=np.random.default_rng(0))

        def wrist():
            f = world.capture()
            return f["depth"], f["K"], f["T_base_cam"]

        prober = Prober(kin, ProbeConfig(), wrist_depth=wrist if camera else None,
                        plane=(np.array([0.0, 0.0, 1.0]), 0.0) if camera else None)

        def phase(name):
            if name == "close":
                prober.note_close(robot.q())

        lifted = execute_plan(robot, choice.plan, 0.5, phase, prober)
        world.settle(120)
        return lifted, prober, world.lowest_point(rig.body)


@pytest.mark.slow
def test_a_torque_the_pads_hold_only_at_high_friction_is_weighed_and_put_down():
    """Friction 1.0 holds what friction 0.4 would not: the rig rises with the hand at the probe, the sensor weighs a
    torque ratio over the limit (1.5 at the world's lowest friction), and the robot puts it down."""
    lifted, prober, low = _rig_probe(head_kg=0.6, friction=1.0, camera=False)
    assert not lifted and prober.why == "heavy"
    assert prober.loads[-1].ratio > 1.5 and prober.loads[-1].mass_kg == pytest.approx(0.669, rel=0.05)
    assert low < 0.005  # back on the table, not dropped from the lift


@pytest.mark.slow
def test_a_grasp_that_turns_at_the_probe_is_seen_and_put_down_and_a_light_one_lifted():
    lifted, prober, low = _rig_probe(head_kg=0.6, friction=0.4, camera=True)
    assert not lifted and prober.why == "turned" and prober.records()[-1]["turn_deg"] > 3.5
    assert low < 0.005
    # the camera saw the head's side (-x) stay down: the next grasp goes that way
    assert heavy_side(prober.motions[-1], prober.T_probe)[0] < 0
    lifted, prober, low = _rig_probe(head_kg=0.1, friction=0.4, camera=True)
    assert lifted and not prober.refused and low > 0.10
    rec = prober.records()[-1]
    assert rec["turn_deg"] < 1.0 and rec["mass_kg"] == pytest.approx(0.169, rel=0.05) and rec["ratio"] < 1.0


def test_a_path_traced_backwards_is_the_checked_path():
    from anypart.robot.motion import plan, reversed_trajectory
    from anypart.robot.panda import Q_READY

    fwd = plan(Q_READY, Q_READY + 0.1, 0.2)
    back = reversed_trajectory(fwd)
    back.validate(0.2)
    np.testing.assert_allclose(back.q[0], fwd.q[-1]) and np.testing.assert_allclose(back.q[-1], fwd.q[0])
    np.testing.assert_allclose(back.qd, -fwd.qd[::-1])
    assert back.t[0] == 0.0 and back.duration == fwd.duration
    np.testing.assert_allclose(reversed_trajectory(back).q, fwd.q)


def test_the_summary_counts_what_the_probes_decided():
    from anypart.robot import outcomes
    from anypart.robot.trial_records import summarise

    def rec(i, outcome, probe):
        return {"trial_id": f"t{i}", "scene": "single", "target": "red mug", "part": "handle", "outcome": outcome,
                "stage": "none", "perception": "gt", "grasp_backend": "antipodal", "protocol": "robust",
                "depth_noise": "d435", "timings_ms": {}, "probe": probe}

    ok = {"refused": False, "why": ""}
    s = summarise([rec(0, outcomes.SUCCESS, [ok]),
                   rec(1, outcomes.SUCCESS, [{"refused": True, "why": "turned"}, ok]),
                   rec(2, outcomes.CANNOT_HOLD, [{"refused": True, "why": "heavy"}, {"refused": True, "why": "turned"}]),
                   rec(3, outcomes.SLIPPED, [])])
    assert s["probe"] == {"trials": 3, "probes": 5, "put_down": 3, "turned": 2, "heavy": 1, "trials_put_down": 2,
                          "then_held": 1, "then_cannot_hold": 1}
    assert "probe" not in summarise([rec(0, outcomes.SUCCESS, [])])


@pytest.mark.slow
def test_a_trial_put_down_at_the_probe_observes_again_and_tries_toward_the_heavy_side(cluster, monkeypatch):
    """Through the real servers: the first probe is made to read a turn (the camera's reading replaced), so the
    robot puts the mug down, observes again, asks for three times the grasps and executes one toward the side it
    was told sank; both probes are recorded and the summary counts the put-down. Without --regrasp the same put-down
    is the outcome "cannot hold"."""
    from anypart.client import AnyPartClient
    from anypart.robot import outcomes
    from anypart.robot.hold import GripTurn, Motion
    from anypart.robot.objects import load_library
    from anypart.robot.probe import Prober
    from anypart.robot.trial_records import summarise
    from anypart.robot.trials import TrialConfig, TrialRunner
    from anypart.robot.trial_specs import TrialSpec

    real_call = Prober.__call__
    told = {"n": 0}

    def first_turns(self, robot, plan):
        ok = real_call(self, robot, plan)
        told["n"] += 1
        if told["n"] == 1:  # the first probe of the trial: a turn, the mug's far side seen sinking along +x
            p = self.T_probe[:3, 3]
            self.turns[-1] = GripTurn(8.0, 0.5, 0.02, 500)
            self.motions[-1] = Motion(0.6, 0.3, 1000, p + np.array([0.08, 0.0, -0.02]), 300, None, 0)
            self.refused, self.why = True, "turned"
            return False
        return ok

    monkeypatch.setattr(Prober, "__call__", first_turns)
    lib = load_library()
    # the mug at yaw 0 (at 30 degrees, since the palm's clearance, the re-grasp the cluster ranks first turns 5.2
    # degrees in its own probe and is put down too: a real outcome, not this test's; 0, 45 and 60 degrees lift)
    spec = TrialSpec("t", "single", [("blue mug", 0.5, 0.0, 0.0, 0)], "blue mug", "handle", 0)
    with AnyPartClient(cluster["orchestrator"].address) as c:
        rec = TrialRunner(c, lib, "gt", "antipodal", config=TrialConfig(regrasp=True, probe=ProbeConfig(),
                                                                        feasibility=False, view3d="none")).run(spec)
        assert rec.first_outcome == outcomes.CANNOT_HOLD and "put down" in rec.regrasp, (rec.regrasp, rec.skipped)
        assert rec.probe[0]["refused"] and rec.probe[0]["why"] == "turned"
        assert rec.outcome in outcomes.CATEGORIES and rec.first_try["probe"]["why"] == "turned"
        # a grasp toward +x was found and executed, probed again, and lifted
        assert len(rec.probe) == 2 and not rec.probe[1]["refused"] and "8.0 degrees" in rec.regrasp
        assert summarise([vars(rec)])["probe"]["trials_put_down"] == 1
        told["n"] = 0
        once = TrialRunner(c, lib, "gt", "antipodal", config=TrialConfig(probe=ProbeConfig(), feasibility=False,
                                                                         view3d="none")).run(spec)
    assert once.outcome == outcomes.CANNOT_HOLD and once.lift_m < 0.03 and len(once.probe) == 1
