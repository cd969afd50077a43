"""`anypart bench throughput --perception` against the servers of another build of anypart, driven by this one's
benchmark client: python scripts/throughput_other_build.py SITE [--old-doubles] > out.json

SITE is a directory the other build is installed in (`pip install --no-deps --target SITE anypart-*.whl`); its
servers run with PYTHONPATH=SITE. ``--old-doubles``: a build from before the registered ``synthetic`` mocks
(5285c0e and older) serves its benchmark's delay doubles instead, at zero delay (the same answers).
How docs/results/bench/before_5285c0e/throughput_perception.json was made.
"""
from __future__ import annotations

import json
import sys

import anypart.cluster.launcher as launcher
from anypart.bench.throughput import run


def main(site: str, old_doubles: bool) -> None:
    env = {"PYTHONPATH": site}
    if old_doubles:
        base = launcher.LocalCluster

        class WithOldDoubles(base):  # the benchmark names "synthetic"; that build calls its doubles by path
            def __init__(self, detector=None, segmenter=None, *args, **kwargs):
                super().__init__("anypart.bench.latency:DelayDetector", "anypart.bench.latency:DelaySegmenter",
                                 *args, **kwargs)

        launcher.LocalCluster = WithOldDoubles
        env.update(ANYPART_BENCH_DETECT_S="0", ANYPART_BENCH_SEGMENT_S="0")
    print(json.dumps(run(perception=True, env=env)))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1], "--old-doubles" in sys.argv[2:])
