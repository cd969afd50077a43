"""Development aid: replay the antipodal planner on requests saved by scripts/dev_dump_requests.py and print what
it returns (grasps, their torque ratios, time), so a planner change can be read on exactly what a trial asked.

    python scripts/dev_replay_planner.py DUMP_DIR [PATTERN] [--tallies]

``--tallies``: also print, for each candidate batch the planner evaluated (its passes: the usual depths, the
fingertips, the tilts), how many candidates survived each of its checks in order, so a request that found no grasp
says which check stopped it.
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np


def replay(path: Path, tallies: list | None = None):
    from anypart.geometry import Intrinsics
    from anypart.grasp.backends.antipodal import AntipodalBackend
    from anypart.grasp.scene import prepare_scene
    from anypart.grasp.stage import predict_grasps

    d = np.load(path)
    K = Intrinsics(*map(float, d["K"]))  # fx, fy, cx, cy, as dev_dump_requests.py saves them
    scene = prepare_scene(d["depth"].astype(np.float32), K)
    t0 = time.perf_counter()
    backend = AntipodalBackend()
    backend.tallies = tallies
    g = predict_grasps(backend, scene, d["mask"].astype(bool), seed=int(d["seed"]), ranking="backend")
    return g, (time.perf_counter() - t0) * 1000.0


def main() -> None:
    args = [a for a in sys.argv[1:] if a != "--tallies"]
    show_tallies = "--tallies" in sys.argv[1:]
    root = Path(args[0])
    pattern = args[1] if len(args) > 1 else "*.npz"
    for p in sorted(root.glob(pattern)):
        tallies: list = []
        g, ms = replay(p, tallies if show_tallies else None)
        tr = np.round(np.sort(g.torque_ratio)[:5], 2).tolist()
        print(f"{p.name}: {len(g)} grasps in {ms:.0f} ms; lowest torque ratios {tr}")
        for k, tally in enumerate(tallies):
            print(f"  batch {k}: " + " -> ".join(f"{name} {n}" for name, n in tally.items()))


if __name__ == "__main__":
    main()
