"""Development aid: replay the antipodal planner on requests saved by scripts/dev_dump_requests.py and print what
it returns (grasps, their torque ratios, time), so a planner change can be read on exactly what a trial asked.

    python scripts/dev_replay_planner.py DUMP_DIR [PATTERN]
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np


def replay(path: Path):
    from anypart.geometry import Intrinsics
    from anypart.grasp.backends.antipodal import AntipodalBackend
    from anypart.grasp.scene import prepare_scene
    from anypart.grasp.stage import predict_grasps

    d = np.load(path)
    K = Intrinsics(*map(float, d["K"]))  # fx, fy, cx, cy, as dev_dump_requests.py saves them
    scene = prepare_scene(d["depth"].astype(np.float32), K)
    t0 = time.perf_counter()
    g = predict_grasps(AntipodalBackend(), scene, d["mask"].astype(bool), seed=int(d["seed"]), ranking="backend")
    return g, (time.perf_counter() - t0) * 1000.0


def main() -> None:
    root = Path(sys.argv[1])
    pattern = sys.argv[2] if len(sys.argv) > 2 else "*.npz"
    for p in sorted(root.glob(pattern)):
        g, ms = replay(p)
        tr = np.round(np.sort(g.torque_ratio)[:5], 2).tolist()
        print(f"{p.name}: {len(g)} grasps in {ms:.0f} ms; lowest torque ratios {tr}")


if __name__ == "__main__":
    main()
