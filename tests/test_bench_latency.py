"""The latency benchmark's synthetic run: every figure docs/benchmarks.md's latency table reads is present, the
overhead pair is measured, the clusters are gone afterwards, and a --busy-core spinner runs on CPU 0 and is gone
after its block, even one that raised."""
from __future__ import annotations

import os
import time


def _children() -> set[int]:
    out: set[int] = set()
    for tid in os.listdir(f"/proc/{os.getpid()}/task"):
        try:
            with open(f"/proc/{os.getpid()}/task/{tid}/children") as f:
                out |= {int(x) for x in f.read().split()}
        except FileNotFoundError:  # the thread ended between the listing and the read
            continue
    return out


def test_latency_benchmark_reports_each_configuration_and_leaves_no_process():
    from anypart.bench.latency import run_repeated

    before = _children()
    # without the spinner here: it takes CPU 0 from the suite's other worker (its own test is below)
    res = run_repeated(n=1, runs=1, busy_core=False)
    assert set(res["configs"]) == {"in-process, provided mask", "in-process, perception, overlap",
                                   "cluster, provided mask", "cluster, perception, overlap",
                                   "cluster, perception, serial"}
    assert res["busy_core"] is False and res["runs"] == 1 and len(res["overhead_runs_ms"]) == 1
    assert res["overhead_ms"] == res["configs"]["cluster, provided mask"]["median_ms"] - \
        res["configs"]["in-process, provided mask"]["median_ms"]
    pairs = res["overhead_samples_ms"]  # 9 interleaved pairs at n=1, each side's samples in order
    assert len(pairs["in_process"]) == len(pairs["cluster"]) == res["overhead_pairs"] == 9
    assert res["overhead_paired_ms"] == sorted(c - i for c, i in zip(pairs["cluster"], pairs["in_process"]))[4]
    assert res["shared_memory"]  # the local cluster's default: depth to the grasp server through /dev/shm
    assert res["overhead_paired_runs_ms"] == [res["overhead_paired_ms"]]
    assert res["overhead_samples_runs_ms"] == [pairs]
    # the synthetic perception's delays are really spent (the servers got their -o delay_s)
    assert res["stages_ms"]["detect"] >= 150 and res["stages_ms"]["segment"] >= 150
    assert set(res["peak_rss_mb"]) == {"detector", "segmenter", "grasp", "orchestrator"}
    left = _children() - before
    assert not left, f"processes left running: {left}"  # the clusters are gone


def test_the_busy_core_spinner_runs_on_cpu_0_and_is_reaped_even_after_an_error():
    import pytest

    from anypart.bench.latency import busy_core_spinner

    before = _children()
    with pytest.raises(RuntimeError, match="inside"):
        with busy_core_spinner() as p:
            assert p.poll() is None and p.pid in _children()
            t_end = time.monotonic() + 10  # until it has pinned itself
            while time.monotonic() < t_end and _cpus(p.pid) != "0":
                time.sleep(0.05)
            assert _cpus(p.pid) == "0"
            raise RuntimeError("inside")
    assert p.returncode is not None and not _children() - before


def _cpus(pid: int) -> str:
    with open(f"/proc/{pid}/status") as f:
        return next(line.split()[1] for line in f if line.startswith("Cpus_allowed_list"))
