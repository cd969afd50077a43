"""`anypart robot run` in simulation (--camera sim --robot sim) through the real runner's code: observation views
reached by checked motion, a dry run that moves nothing, record and replay."""
from __future__ import annotations

import json
import os

import numpy as np
import pytest

from anypart.robot.runner import CellConfig, CellRunner, Recorder, replay


@pytest.fixture
def demo_cell():
    from anypart.cli.robot import _sim_cell

    world, robot, camera = _sim_cell("demo", 0)
    yield world, robot, camera
    world.close()


class _StandIn:
    """A robot that refuses to move: the dry run must never ask it to."""

    def __init__(self, robot):
        self.robot = robot

    def q(self):
        return self.robot.q()

    def __getattr__(self, name):
        def refuse(*a, **k):
            raise AssertionError(f"a dry run called robot.{name}")
        return refuse


def test_the_runner_grasps_in_simulation_and_a_replay_makes_the_same_choice(lite_cluster, demo_cell, tmp_path):
    from anypart.client import AnyPartClient

    world, robot, camera = demo_cell
    rec_dir = str(tmp_path / "rec")
    with AnyPartClient(lite_cluster["orchestrator"].address, timeout_s=120) as client:
        result = CellRunner(robot, camera, client, CellConfig(), recorder=Recorder(rec_dir)).run("blue mug, handle")
        assert result.views_used == [0, 1, 2] and not result.views_skipped
        assert result.n_grasps > 0 and result.chosen is not None, result
        assert result.outcome in ("holding", "empty hand", "left behind", "hanging")
        assert result.gripper_width_m is not None
        assert result.fell_share is not None  # the wrist camera saw the mug at the close: its verdict counts
        doc = json.loads(open(os.path.join(rec_dir, "run.json")).read())
        assert len(doc["frames"]) == 3 and doc["request"]["prompt"] == "blue mug, handle"
        assert any(d["what"] == "grasp" and d["chosen"] == result.chosen for d in doc["decisions"])
        out = replay(rec_dir, client)
    assert out["same_choice"], out
    assert out["replayed"]["chosen"] == result.chosen == out["replayed"]["planned_on_recorded_response"]


def test_a_dry_run_moves_nothing_and_writes_the_view(lite_cluster, demo_cell, tmp_path):
    from anypart.client import AnyPartClient

    world, robot, camera = demo_cell
    q0 = robot.q().copy()
    with AnyPartClient(lite_cluster["orchestrator"].address, timeout_s=120) as client:
        result = CellRunner(_StandIn(robot), camera, client, CellConfig(), out_dir=str(tmp_path)).run(
            "blue mug, handle", dry_run=True)
    assert result.outcome in ("dry run", "not found", "no safe plan", "no grasp", "cannot hold"), result
    assert result.views_used == ["current"] and len(result.views_planned) == 3
    assert np.abs(robot.q() - q0).max() < 1e-6
    if result.outcome == "dry run":
        assert os.path.isfile(result.view3d)


def test_a_view_whose_path_crosses_an_observed_object_is_skipped_and_recorded(lite_cluster, demo_cell, tmp_path):
    """The second view puts the camera right above the mug seen from the first, its hand in the mug: that path
    enters what the robot observed, so the view is skipped with the reason and the run goes on."""
    from anypart.client import AnyPartClient
    from anypart.robot.trials import DEFAULT_VIEWS

    world, robot, camera = demo_cell
    inside = ((0.53, 0.0, 0.19), (0.53, 0.0, 0.0))
    cfg = CellConfig(views=(DEFAULT_VIEWS[0], inside))
    with AnyPartClient(lite_cluster["orchestrator"].address, timeout_s=120) as client:
        rec = Recorder(str(tmp_path / "rec"))
        result = CellRunner(robot, camera, client, cfg, recorder=rec).run("blue mug, handle", dry_run=False)
    assert result.views_used == [0]
    assert [s["view"] for s in result.views_skipped] == [1]
    why = result.views_skipped[0]["why"]
    assert "observed obstacle" in why, why
    doc = json.loads(open(os.path.join(rec.dir, "run.json")).read())
    assert any(d["what"] == "skip view" and d["view"] == 1 for d in doc["decisions"])


def test_a_run_that_fails_midway_is_still_recorded(lite_cluster, demo_cell, tmp_path):
    from anypart.client import AnyPartClient

    world, robot, camera = demo_cell
    rec = Recorder(str(tmp_path / "rec"))
    with AnyPartClient(lite_cluster["orchestrator"].address, timeout_s=120) as client:
        with pytest.raises(AssertionError, match="robot.execute"):
            CellRunner(_StandIn(robot), camera, client, CellConfig(), recorder=rec).run(("blue mug", "handle"))
    doc = json.loads(open(os.path.join(rec.dir, "run.json")).read())
    assert doc["result"]["outcome"] == "failed" and "robot.execute" in doc["result"]["error"]
    assert doc["prompt"] == ["blue mug", "handle"]


def test_cell_config_refuses_what_it_does_not_know(tmp_path):
    p = tmp_path / "cell.json"
    p.write_text(json.dumps({"workspace_min_m": [0, 0, 0], "workspace_max_m": [1, 1, 1], "dynamics_factor": 0.1}))
    assert CellConfig.load(str(p)).dynamics_factor == 0.1
    p.write_text(json.dumps({"speed": 2}))
    with pytest.raises(ValueError, match="unknown"):
        CellConfig.load(str(p))
    p.write_text(json.dumps({"dynamics_factor": 1.5}))
    with pytest.raises(ValueError, match="dynamics_factor"):
        CellConfig.load(str(p))


def test_the_cell_runner_weighs_at_a_probe_lift(lite_cluster, demo_cell):
    """CellConfig.probe: the lift pauses 2 cm up, the wrist camera and sensor are read; the mug held by its handle
    rises with the hand (no turn in the grip) and weighs what it truly weighs."""
    from anypart.client import AnyPartClient

    world, robot, camera = demo_cell
    mug = next(o for o in world.objects if o.spec.name == "blue mug")
    true_kg, _ = world.mass_properties(mug.body)
    with AnyPartClient(lite_cluster["orchestrator"].address, timeout_s=120) as client:
        result = CellRunner(robot, camera, client, CellConfig(probe=True)).run("blue mug, handle")
    assert result.outcome == "holding", result
    (probe,) = result.probe
    assert not probe["refused"] and probe["turn_deg"] < 3.5
    assert probe["mass_kg"] == pytest.approx(true_kg, rel=0.1)
