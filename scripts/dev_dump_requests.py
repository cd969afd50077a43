"""Development aid: run `anypart sim trials ...` in this process and save every GraspPart request the robot sends
(RGB, depth, intrinsics, mask, T_base_cam, prompt) as one .npz per call under DUMP_DIR, so a planner can be
replayed on exactly what it was asked (scripts/dev_replay_planner.py). Nothing here changes what a trial decides.

    python scripts/dev_dump_requests.py DUMP_DIR sim trials --only 'single/green_stapler/base/-90/0' ...
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np


def _k(K) -> np.ndarray:
    """fx, fy, cx, cy of an Intrinsics or a 3x3 matrix."""
    if hasattr(K, "fx"):
        return np.array([K.fx, K.fy, K.cx, K.cy], dtype=np.float64)
    K = np.asarray(K, dtype=np.float64)
    return np.array([K[0, 0], K[1, 1], K[0, 2], K[1, 2]]) if K.shape == (3, 3) else K


def main() -> None:
    out = Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    from anypart.client import AnyPartClient

    original = AnyPartClient.grasp_part
    calls = {"n": 0}

    def dumping(self, rgb, depth_m, intrinsics, prompt, **kwargs):
        mask = kwargs.get("mask")
        name = "_".join(str(p) for p in (prompt if isinstance(prompt, tuple) else (prompt,))).replace(" ", "-")
        np.savez_compressed(out / f"{calls['n']:04d}_{name}.npz", rgb=rgb, depth=depth_m, K=_k(intrinsics),
                            mask=np.zeros(0) if mask is None else mask,
                            T_base_cam=np.asarray(kwargs.get("T_base_cam", np.eye(4))),
                            prompt=np.array(str(prompt)), seed=np.array(kwargs.get("seed", 0)))
        calls["n"] += 1
        return original(self, rgb, depth_m, intrinsics, prompt, **kwargs)

    AnyPartClient.grasp_part = dumping
    from anypart.cli import app

    sys.argv = ["anypart"] + sys.argv[2:]
    app()


if __name__ == "__main__":
    main()
