"""scripts/join_trials.py: one summary from a run split over processes, refused where the parts disagree."""
from __future__ import annotations

import importlib.util
import json
import pathlib

import pytest

SCRIPT = pathlib.Path(__file__).resolve().parent.parent / "scripts" / "join_trials.py"
spec = importlib.util.spec_from_file_location("join_trials", SCRIPT)
join_trials = importlib.util.module_from_spec(spec)
spec.loader.exec_module(join_trials)


def _part(tmp_path, name, run, outcomes, weights="aa"):
    records = tmp_path / f"{name}.jsonl"
    lines = [{"run": run}] + [{"trial_id": f"{name}/{i}", "scene": "single", "target": "blue mug", "part": "handle",
                               "group": "trained", "outcome": o, "stage": "none", "timings_ms": {}}
                              for i, o in enumerate(outcomes)]
    records.write_text("\n".join(json.dumps(x) for x in lines) + "\n")
    log = tmp_path / f"{name}.log"
    log.write_text("a table first\n" + json.dumps({"weights_sha256": {"segmenter": weights},
                                                   "command": f"anypart sim trials --only {name}"}) + "\n")
    return f"{records}:{log}"


def test_the_joined_summary_counts_every_record_of_both_parts(tmp_path):
    run = {"seed": 11, "code": "abc"}
    out = join_trials.join([_part(tmp_path, "a", run, ["success", "grippers slipped"]),
                            _part(tmp_path, "b", {**run, "code": "abc-dirty"}, ["success"])])
    assert out["trials"] == 3 and out["outcomes"]["success"] == 2 and out["outcomes"]["grippers slipped"] == 1
    assert out["by_group"]["trained"]["trials"] == 3 and out["codes"] == ["abc", "abc-dirty"]
    assert out["weights_sha256"] == {"segmenter": "aa"} and len(out["commands"]) == 2


def test_parts_of_different_runs_are_refused(tmp_path):
    a = _part(tmp_path, "a", {"seed": 11}, ["success"])
    with pytest.raises(SystemExit, match="seed"):
        join_trials.join([a, _part(tmp_path, "b", {"seed": 12}, ["success"])])
    with pytest.raises(SystemExit, match="weights"):
        join_trials.join([a, _part(tmp_path, "c", {"seed": 11}, ["success"], weights="bb")])
    with pytest.raises(SystemExit, match="more than one"):
        join_trials.join([a, a])
