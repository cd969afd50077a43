"""The judge's feasibility check (anypart.robot.feasibility): requests a parallel-jaw hand can and cannot meet, told
apart from the simulator's truth, and counted apart in the trial summary."""
from __future__ import annotations

import numpy as np
import pytest

from anypart.robot.feasibility import (CANNOT_BE_HELD, GRASPABLE, NO_GRASP_EXISTS, antipodal_pairs, judge_request)


def test_antipodal_pairs_across_two_faces_and_never_on_one():
    """Two parallel faces 3 cm apart (normals outward) pair straight across; points of one face never pair."""
    g = np.stack(np.meshgrid(np.linspace(-0.01, 0.01, 5), np.linspace(-0.01, 0.01, 5)), -1).reshape(-1, 2)
    left = np.column_stack([np.full(len(g), -0.015), g])
    right = np.column_stack([np.full(len(g), 0.015), g])
    P = np.vstack([left, right])
    N = np.vstack([np.tile([-1.0, 0, 0], (len(g), 1)), np.tile([1.0, 0, 0], (len(g), 1))])
    pairs, L = antipodal_pairs(P, N, P, N, friction=0.5, max_width_m=0.072)
    assert len(pairs) > 0
    assert np.all((pairs[:, 0] < len(g)) != (pairs[:, 1] < len(g)))  # one point on each face
    assert L.min() >= 0.03 - 1e-9
    # at friction 0.5 (26.6 degrees) a pair leans at most 1.5 cm across 3 cm
    d = P[pairs[:, 1]] - P[pairs[:, 0]]
    assert np.all(np.linalg.norm(d[:, 1:], axis=1) <= 0.5 * 0.03 + 1e-9)
    # one face alone has no pair; a gap wider than the hand has none either
    assert len(antipodal_pairs(left, N[:len(g)], left, N[:len(g)], 0.5, 0.072)[0]) == 0
    wide = np.vstack([left, right + [0.06, 0, 0]])
    assert len(antipodal_pairs(wide, N, wide, N, 0.5, 0.072)[0]) == 0


@pytest.fixture(scope="module")
def library():
    from anypart.robot.objects import load_library

    return {o.name: o for o in load_library()}


def _judge(library, name: str, part: str, quat=(0.0, 0.0, 0.0, 1.0)):
    from anypart.robot.sim import SimWorld

    world = SimWorld(seed=0)
    try:
        obj = world.add_object(library[name], (0.5, 0.0), 0.3, quat)
        return judge_request(world, obj.body, obj.part_links(part))
    finally:
        world.close()


def test_a_mug_handle_is_graspable(library):
    f = _judge(library, "red mug", "handle")
    assert f.verdict == GRASPABLE and f.min_torque_ratio <= 1.0 and f.poses_checked > 0


def test_an_upside_down_bowl_offers_no_grasp_on_its_rim(library):
    """Resting on its rim, the rim is at the table: no hand pose reaches it (upright, it is graspable)."""
    flipped = (1.0, 0.0, 0.0, 0.0)  # 180 degrees about x
    f = _judge(library, "white bowl", "rim", flipped)
    assert f.verdict == NO_GRASP_EXISTS
    assert _judge(library, "white bowl", "rim").verdict == GRASPABLE


def test_a_full_bottle_lying_down_cannot_be_held_by_its_cork(library):
    """A cork at the end of a 1 kg bottle lying on its side: hands fit, every one lets the bottle turn; the body
    near the centre of mass holds."""
    lying = (np.sin(np.pi / 4), 0.0, 0.0, np.cos(np.pi / 4))  # 90 degrees about x
    f = _judge(library, "green wine bottle", "cork", lying)
    assert f.verdict == CANNOT_BE_HELD and f.min_torque_ratio > 1.0
    assert _judge(library, "green wine bottle", "body", lying).verdict == GRASPABLE


def test_the_summary_counts_verdicts_apart_by_group():
    from anypart.robot.trial_records import summarise

    def rec(i, outcome, verdict, group):
        return {"trial_id": f"single/x{i}/p/0/0", "scene": "single", "target": "red mug", "part": "handle",
                "outcome": outcome, "stage": "", "group": group, "timings_ms": {}, "feasibility": {"verdict": verdict}}

    rs = [rec(0, "success", GRASPABLE, "trained"), rec(1, "grippers slipped", GRASPABLE, "trained"),
          rec(2, "could not produce a grasp", NO_GRASP_EXISTS, "trained"),
          rec(3, "cannot hold", CANNOT_BE_HELD, "held-out"), rec(4, "grippers slipped", CANNOT_BE_HELD, "held-out")]
    fz = summarise(rs)["feasibility"]
    assert fz["judged"] == 5 and fz["success_rate_graspable"] == 0.5
    assert fz["by_verdict"][NO_GRASP_EXISTS] == {"trials": 1, "successes": 0, "first_try_successes": 0, "declined": 1}
    assert fz["by_group"]["held-out"]["by_verdict"][CANNOT_BE_HELD]["declined"] == 1
    assert fz["by_group"]["held-out"]["success_rate_graspable"] is None
    assert "feasibility" not in summarise([{**r, "feasibility": {}} for r in rs])


def test_a_knife_lying_flat_is_graspable_by_its_blade(library):
    """A thin blade flat on the table is reached with the fingertips just above the table (the contacts at the tips),
    as the planners reach it: the judge must not call it ungraspable."""
    f = _judge(library, "black knife", "blade")
    assert f.verdict == GRASPABLE
