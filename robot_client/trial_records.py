"""Trial records: one JSONL per run (its first line the run's options, then one record per trial, resumable) and
the summary of a set of records (the ``--json`` output of ``anypart sim trials``), trained and held-out types apart."""
from __future__ import annotations

import json
import os
from dataclasses import asdict

import numpy as np

from anypart.robot import outcomes
from anypart.robot.objects.split import GROUPS
from anypart.robot.trial_specs import STAGES, TrialConfigError, TrialRecord, object_type

def _rates(records: list[dict]) -> dict:
    n = len(records)
    counts = {c: 0 for c in outcomes.CATEGORIES}
    for r in records:
        counts[r["outcome"]] = counts.get(r["outcome"], 0) + 1
    out = {"trials": n, "success_rate": (counts[outcomes.SUCCESS] / n) if n else 0.0, "outcomes": counts}
    regrasped = [r for r in records if r.get("regrasp")]
    if regrasped:  # the first attempt's outcome where the robot tried again, the only one elsewhere
        first = sum(1 for r in records if (r.get("first_outcome") or r["outcome"]) == outcomes.SUCCESS)
        out.update(success_rate_first_try=first / n, regrasps=len(regrasped),
                   regrasp_successes=sum(1 for r in regrasped if r["outcome"] == outcomes.SUCCESS))
    return out


def _by_verdict(records: list[dict]) -> dict:
    """Trials by the judge's feasibility verdict: how many, how many succeeded, how many the robot declined (no
    grasp, cannot hold: the right answer to a request no grasp can meet), and the success rate on the graspable."""
    from anypart.robot.feasibility import GRASPABLE, VERDICTS

    def first(r):
        return r.get("first_outcome") or r["outcome"]

    by = {}
    for v in VERDICTS:
        rs = [r for r in records if r["feasibility"].get("verdict") == v]
        by[v] = {"trials": len(rs), "successes": sum(r["outcome"] == outcomes.SUCCESS for r in rs),
                 "first_try_successes": sum(first(r) == outcomes.SUCCESS for r in rs),
                 "declined": sum(r["outcome"] in (outcomes.NO_GRASP, outcomes.CANNOT_HOLD) for r in rs)}
    g = by[GRASPABLE]
    return {"judged": len(records), "by_verdict": by,
            "success_rate_graspable": g["successes"] / g["trials"] if g["trials"] else None,
            "success_rate_graspable_first_try": g["first_try_successes"] / g["trials"] if g["trials"] else None}


FEASIBILITY_COLUMNS = ("group", "verdict", "trials", "successes", "declined by the robot")


def feasibility_rows(fz: dict) -> list[list]:
    """A summary's ``feasibility`` block as table rows (FEASIBILITY_COLUMNS): all trials, then each group."""
    return [[g, v, b["trials"], b["successes"], b["declined"]]
            for g, block in [("all", fz)] + list(fz["by_group"].items()) for v, b in block["by_verdict"].items()]


def _group(r: dict) -> str:
    from anypart.robot.objects.split import group_of

    return r.get("group") or group_of(object_type(r["target"]))


def _stat(values: list[float], q: float) -> float | None:
    return float(np.percentile(values, q)) if values else None


def summarise(records: list[dict]) -> dict:
    """One summary object for a set of trial records (the ``--json`` output of ``anypart sim trials``)."""
    first = records[0] if records else {}
    out = {k: first.get(k, "") for k in ("protocol", "perception", "grasp_backend", "depth_noise")}
    out.update(_rates(records))
    out["by_stage"] = {st: sum(1 for r in records if r.get("stage") == st) for st in STAGES}
    out["by_scene"] = {sc: _rates([r for r in records if r["scene"] == sc])
                       for sc in sorted({r["scene"] for r in records})}
    out["by_group"] = {}  # trained and held-out types apart (anypart.robot.objects.split)
    for g in GROUPS:
        rs = [r for r in records if _group(r) == g]
        out["by_group"][g] = {**_rates(rs), "by_scene": {sc: {k: v for k, v in _rates([r for r in rs if r["scene"] == sc]).items()
                                                              if k != "outcomes"} for sc in sorted({r["scene"] for r in rs})}}
    parts = sorted({f"{object_type(r['target'])}/{r['part']}" for r in records})
    out["by_part"] = {k: {kk: v for kk, v in _rates([r for r in records if f"{object_type(r['target'])}/{r['part']}" == k]).items()
                          if kk != "outcomes"} for k in parts}
    rt = [r["timings_ms"]["client_roundtrip"] for r in records if "client_roundtrip" in r.get("timings_ms", {})]
    pl = [r["timings_ms"]["motion_planning"] for r in records if "motion_planning" in r.get("timings_ms", {})]
    out["roundtrip_ms"] = {"median": _stat(rt, 50), "p95": _stat(rt, 95)}
    out["planning_ms"] = {"median": _stat(pl, 50)}
    checked = [r for r in records if r.get("hold")]
    if checked:  # the robot's own hold verdict after the first lift against what the judge saw of that lift: the
        # hand held something up (success, or a wrong part / object: a re-grasp would not mend perception) or lost
        # it (slipped: let go or hanging under the paper's 10 cm; misaligned / depth: closed on nothing)
        def held(r):
            return (r.get("first_outcome") or r["outcome"]) in (outcomes.SUCCESS, outcomes.WRONG_PART,
                                                                  outcomes.WRONG_OBJECT)
        out["hold_check"] = {
            "lifts": len(checked),
            "held_and_believed": sum(held(r) and r["hold"]["holding"] for r in checked),
            "held_but_doubted": sum(held(r) and not r["hold"]["holding"] for r in checked),
            "lost_and_noticed": sum(not held(r) and not r["hold"]["holding"] for r in checked),
            "lost_unnoticed": sum(not held(r) and r["hold"]["holding"] for r in checked),
            "camera_could_not_tell": sum(r["hold"].get("fell_share") is None for r in checked)}

    def first_ratio(r):  # the first try's executed grasp (a re-grasp's record keeps it in first_try)
        return (r.get("first_try") or {}).get("torque_ratio", r.get("torque_ratio"))

    ratios = [r for r in records if first_ratio(r) is not None]
    if ratios:  # the first executed grasps' torque ratios (the cluster's estimate) by what the judge saw of them
        def med(rs):
            return _stat([first_ratio(r) for r in rs], 50)
        first = lambda r: r.get("first_outcome") or r["outcome"]  # noqa: E731
        out["torque_ratio"] = {"held_median": med([r for r in ratios if first(r) == outcomes.SUCCESS]),
                               "slipped_median": med([r for r in ratios if first(r) == outcomes.SLIPPED]),
                               "slipped_above_1": sum(first(r) == outcomes.SLIPPED and first_ratio(r) > 1 for r in ratios),
                               "held_above_1": sum(first(r) == outcomes.SUCCESS and first_ratio(r) > 1 for r in ratios)}
    judged = [r for r in records if r.get("feasibility")]
    if judged:  # the judge's verdict on each request (anypart.robot.feasibility) beside what the robot did with it
        out["feasibility"] = {**_by_verdict(judged), "by_group": {g: _by_verdict([r for r in judged if _group(r) == g])
                                                                   for g in GROUPS}}
    probed = [r for r in records if r.get("probe")]
    if probed:  # what the probe lifts decided (anypart.robot.probe): how often the robot put the object down, why,
        # and how those trials ended (a success after a refusal is the re-choice's)
        refused = [r for r in probed if any(p.get("refused") for p in r["probe"])]
        out["probe"] = {"trials": len(probed), "probes": sum(len(r["probe"]) for r in probed),
                        "put_down": sum(p.get("refused", False) for r in probed for p in r["probe"]),
                        "turned": sum(p.get("why") == "turned" for r in probed for p in r["probe"]),
                        "heavy": sum(p.get("why") == "heavy" for r in probed for p in r["probe"]),
                        "trials_put_down": len(refused),
                        "then_held": sum(r["outcome"] == outcomes.SUCCESS for r in refused),
                        "then_cannot_hold": sum(r["outcome"] == outcomes.CANNOT_HOLD for r in refused)}
    if any(r.get("mask_iou") is not None for r in records):
        out["perception_iou"] = {
            "mask_median": _stat([r["mask_iou"] for r in records if r.get("mask_iou") is not None], 50),
            "box_median": _stat([r["box_iou"] for r in records if r.get("box_iou") is not None], 50)}
    return out


RUN_KEY = "run"  # the first line of a trial JSONL: {"run": {option: value}}, every option that changes a trial


def load_done(path: str, run_options: dict | None = None) -> dict[str, dict]:
    """The records of an earlier run of the same trial set (resume). ``run_options``: every option that changes
    a trial; a file written with other options is refused (TrialConfigError naming them), and a new file
    starts with them as its first line."""
    done: dict[str, dict] = {}
    header = None
    if os.path.exists(path):
        with open(path) as f:
            lines = [ln.strip() for ln in f]
        lines = [ln for ln in lines if ln]
        for k, line in enumerate(lines):
            try:
                r = json.loads(line)
            except json.JSONDecodeError:
                if k == len(lines) - 1:  # a torn last line (the run was killed mid-write): cut it, that trial reruns
                    tmp = f"{path}.{os.getpid()}.tmp"
                    with open(tmp, "w") as f:
                        f.write("".join(ln + "\n" for ln in lines[:-1]))
                    os.replace(tmp, path)
                    break
                raise TrialConfigError(f"{path}: line {k + 1} is not JSON; the file is damaged") from None
            if RUN_KEY in r and "trial_id" not in r:
                header = r[RUN_KEY]
                continue
            done[r["trial_id"]] = r
    if run_options is None:
        return done
    want = json.loads(json.dumps(run_options))  # as it reads back from JSON
    if header is None and done:
        raise TrialConfigError(f"{path} holds {len(done)} trials of a run whose options were not recorded; "
                               f"move it away or use another --out-dir")
    if header is not None and header != want:
        diff = sorted(k for k in set(header) | set(want) if header.get(k) != want.get(k))
        raise TrialConfigError(f"{path} was written by a run with other options: "
                               + ", ".join(f"{k} {header.get(k)!r} there, {want.get(k)!r} now" for k in diff)
                               + "; use another --out-dir or the same options")
    if header is None:
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        with open(path, "a") as f:
            f.write(json.dumps({RUN_KEY: want}) + "\n")
    return done


def append_record(path: str, rec: TrialRecord) -> dict:
    """Append one record and flush it to disk (an interrupted run keeps every finished trial)."""
    d = asdict(rec)
    with open(path, "a") as f:
        f.write(json.dumps(d) + "\n")
        f.flush()
        os.fsync(f.fileno())
    return d
