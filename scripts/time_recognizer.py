"""The lite detector's time per frame with its type recogniser on and off, on the first N images of a dataset (one
torch thread, as served; the two interleaved so both see the same machine).
Usage: python scripts/time_recognizer.py DATASET [N]"""
import sys

from time_colour_check import interleaved_ms, load_frames, report

from anypart.detector.registry import DETECTOR_BACKENDS

root, n = sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 60
det = DETECTOR_BACKENDS.create("lite", threads=1, recognizer="on")
det.load()
rec = det.recognizer
frames = load_frames(root, n, lambda meta: meta["object"].split(" ", 1)[-1])  # the type's name: a prompt it reads
report("recognizer", interleaved_ms(det, frames, {"on": lambda: setattr(det, "recognizer", rec),
                                                  "off": lambda: setattr(det, "recognizer", None)}))
