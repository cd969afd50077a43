"""The lite detector's time per frame with its type recogniser on and off, on the first N images of a dataset (one
torch thread, as served; the two interleaved so both see the same machine).
Usage: python scripts/time_recognizer.py DATASET [N]"""
import sys
import time

import numpy as np

from anypart.bench.vision import read_dataset
from anypart.detector.registry import DETECTOR_BACKENDS

root, n = sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 60
det = DETECTOR_BACKENDS.create("lite", threads=1, recognizer="on")
det.load()
rec = det.recognizer
frames = []
for k, (split, sid, rgb, gt, meta) in enumerate(read_dataset(root)):
    if k >= n:
        break
    frames.append((rgb, meta.get("depth_m"), meta["object"].split(" ", 1)[-1]))  # the type's name: read
ms = {"on": [], "off": []}
for rep in range(2):
    for rgb, depth, prompt in frames:
        for mode in ms:
            det.recognizer = rec if mode == "on" else None
            t = time.perf_counter()
            det.detect(rgb, [prompt], depth)
            if rep:  # the first pass warms up
                ms[mode].append(1000 * (time.perf_counter() - t))
for mode, v in ms.items():
    print(f"recognizer {mode}: median {np.median(v):.1f} ms, p90 {np.percentile(v, 90):.1f} ms over {len(v)} frames")
