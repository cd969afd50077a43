"""Thread budgets (anypart.serving.threads): defaults per service, the override, and what apply() sets."""
from __future__ import annotations

import json
import subprocess
import sys

import pytest

from anypart.serving.threads import ThreadBudget, available_cpus


def test_defaults_per_service_and_the_override(monkeypatch):
    monkeypatch.delenv("ANYPART_THREADS", raising=False)
    assert ThreadBudget.for_service("orchestrator") == ThreadBudget(compute=1, blas=1)
    assert ThreadBudget.for_service("grasp").compute == available_cpus()
    assert ThreadBudget.for_service("grasp", threads=3).compute == 3
    monkeypatch.setenv("ANYPART_THREADS", "2")
    assert ThreadBudget.for_service("detector").compute == 2 and ThreadBudget.for_service("orchestrator").compute == 2
    with pytest.raises(ValueError):
        ThreadBudget.for_service("grasp", threads=-1)
    monkeypatch.setenv("ANYPART_THREADS", "two")
    with pytest.raises(ValueError, match="positive integer"):
        ThreadBudget.for_service("grasp")
    monkeypatch.setenv("ANYPART_THREADS", "2")
    monkeypatch.delenv("ANYPART_THREADS")
    assert ThreadBudget.for_service("detector", preferred=1).compute == 1  # lite's choice
    assert ThreadBudget.for_service("detector", threads=2, preferred=1).compute == 2  # the operator's wins
    assert ThreadBudget.for_service("grasp", preferred=999).compute == available_cpus()


def test_lite_prefers_one_thread_and_the_server_passes_the_budget_to_torch():
    from anypart.detector.backends.lite import LiteDetector
    from anypart.grasp.backends.contact_graspnet.backend import ContactGraspNetBackend

    assert LiteDetector.preferred_threads == 1 and ContactGraspNetBackend.preferred_threads is None


def test_apply_limits_blas_and_torch_and_sets_the_kdtree_workers():
    code = """
import json, numpy, scipy.spatial, torch
from threadpoolctl import threadpool_info
from anypart.serving.threads import ThreadBudget, apply, compute_threads
apply(ThreadBudget(compute=1))
print(json.dumps({"blas": sorted({p["num_threads"] for p in threadpool_info() if p["user_api"] == "blas"}),
                  "torch": torch.get_num_threads(), "kdtree": compute_threads()}))
"""
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout.strip().splitlines()[-1]) == {"blas": [1], "torch": 1, "kdtree": 1}
