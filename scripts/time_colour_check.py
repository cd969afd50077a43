"""The lite detector's time per frame with its colour check on and off, on the first N images of a dataset (one
torch thread, as served). Usage: python scripts/time_colour_check.py DATASET [N]"""
import sys
import time

import numpy as np

from anypart.bench.vision import read_dataset


def load_frames(root: str, n: int, prompt=lambda meta: meta["object"]) -> list:
    """(rgb, depth in metres, prompt) of a dataset's first ``n`` images."""
    frames = []
    for k, (split, sid, rgb, gt, meta) in enumerate(read_dataset(root)):
        if k >= n:
            break
        frames.append((rgb, meta.get("depth_m"), prompt(meta)))
    return frames


def interleaved_ms(det, frames: list, modes: dict) -> dict:
    """Each frame's detection time (ms) in every mode (name -> a callable setting it on ``det``), the modes
    interleaved so that all see the same machine; the first pass over the frames warms up."""
    ms = {name: [] for name in modes}
    for rep in range(2):
        for rgb, depth, prompt in frames:
            for name, apply in modes.items():
                apply()
                t = time.perf_counter()
                det.detect(rgb, [prompt], depth)
                if rep:
                    ms[name].append(1000 * (time.perf_counter() - t))
    return ms


def report(label: str, ms: dict) -> None:
    for name, v in ms.items():
        print(f"{label} {name}: median {np.median(v):.1f} ms, p90 {np.percentile(v, 90):.1f} ms over {len(v)} frames")


if __name__ == "__main__":
    from anypart.detector.registry import DETECTOR_BACKENDS

    root, n = sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 60
    det = DETECTOR_BACKENDS.create("lite", threads=1)
    det.load()
    report("colour_min_share", interleaved_ms(det, load_frames(root, n), {
        share: (lambda s=share: det.options.__setitem__("colour_min_share", s)) for share in (0.0, 0.2)}))
