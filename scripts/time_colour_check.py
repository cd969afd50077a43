"""The lite detector's time per frame with its colour check on and off, on the first N images of a dataset (one
torch thread, as served). Usage: python scripts/time_colour_check.py DATASET [N]"""
import sys
import time

import numpy as np

from anypart.bench.vision import read_dataset
from anypart.detector.registry import DETECTOR_BACKENDS

root, n = sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 60
det = DETECTOR_BACKENDS.create("lite", threads=1)
det.load()
frames = []
for k, (split, sid, rgb, gt, meta) in enumerate(read_dataset(root)):
    if k >= n:
        break
    frames.append((rgb, meta.get("depth_m"), meta["object"]))
ms = {0.0: [], 0.2: []}
for rep in range(2):
    for rgb, depth, prompt in frames:
        for share in ms:  # interleaved, so both see the same machine
            det.options["colour_min_share"] = share
            t = time.perf_counter()
            det.detect(rgb, [prompt], depth)
            if rep:  # the first pass warms up
                ms[share].append(1000 * (time.perf_counter() - t))
for share, v in ms.items():
    print(f"colour_min_share {share}: median {np.median(v):.1f} ms, p90 {np.percentile(v, 90):.1f} ms over {len(v)} frames")
