"""`anypart bench grasp`'s open-loop simulation: each backend's grasps executed in pybullet and judged there."""
from __future__ import annotations

import numpy as np

from anypart.bench.grasp_sim import OpenLoopConfig, run
from anypart.grasp.backends.antipodal import AntipodalBackend


class MisaimedBackend(AntipodalBackend):
    """The antipodal planner's grasps held 6 cm back along their approach: still over the part, they close on air."""

    def predict(self, scene, region, rng, max_grasps):
        g = super().predict(scene, region, rng, max_grasps)
        g.poses[:, :3, 3] -= 0.06 * g.poses[:, :3, 2]
        return g


def test_open_loop_success_is_judged_in_simulation():
    cfg = OpenLoopConfig(types=("spatula",), top_k=1, hold_s=0.5)
    res = run(("antipodal", "tests.test_grasp_open_loop:MisaimedBackend"), cfg)
    good, bad = res["backends"]["antipodal"], res["backends"]["tests.test_grasp_open_loop:MisaimedBackend"]
    for r in (good, bad):
        assert r["cases"] == 2  # a spatula's handle and flipper
        assert sum(r["outcomes"].values()) == r["executed"] + r["unreachable"] + r["no_grasp_cases"]
        assert r["executed"] + r["unreachable"] + r["no_grasp_cases"] <= r["cases"] * cfg.top_k
    assert good["success_at_1"] == 1.0, good["outcomes"]
    assert bad["success_at_1"] == 0.0 and bad["executed"] >= 1, bad["outcomes"]
    assert res["variant_seed"] == 4 and np.isfinite(good["stage_ms_median"])
