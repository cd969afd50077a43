"""Test doubles for the model backends (they live only in tests/).

They key on the colours of :mod:`anypart.grasp.synthetic` scenes, so the answers are known:
the detector boxes every pixel that is neither table nor empty; the segmenter masks the pixels of
the part's colour. Servers load them as ``--backend tests.doubles:ColourDetector``.
"""
from __future__ import annotations

import os
import time

import numpy as np

from anypart.detection import Detection, DetectorBackend
from anypart.errors import MissingWeights
from anypart.segmenter.base import SegmenterBackend

TABLE = (170, 150, 120)
PART_COLOURS = {"handle": (220, 180, 40), "body": (40, 90, 200), "box": (200, 60, 60)}
KNOWN_OBJECTS = ("mug", "box", "cup")


def _delay():
    d = float(os.environ.get("ANYPART_FAKE_DELAY_S", "0") or 0)
    if d:
        time.sleep(d)


class ColourDetector(DetectorBackend):
    default_model_id = "test/colour-detector"

    def detect(self, image, prompts):
        _delay()
        out = []
        for p in prompts:
            if not any(k in p for k in KNOWN_OBJECTS):
                continue
            fg = np.any(image != TABLE, axis=2) & np.any(image != 0, axis=2)
            rows, cols = np.nonzero(fg)
            if len(rows):
                out.append(Detection((cols.min(), rows.min(), cols.max() + 1, rows.max() + 1), 0.9, p))
        return out


class ColourSegmenter(SegmenterBackend):
    default_model_id = "test/colour-segmenter"

    def segment(self, crop, part, object_=""):
        _delay()
        colour = PART_COLOURS.get(part)
        if colour is None:
            return np.zeros(crop.shape[:2], bool), 0.0
        m = np.all(crop == colour, axis=2)
        return m, 0.8 if m.any() else 0.0


class SlowSegmenter(ColourSegmenter):
    def segment(self, crop, part, object_=""):
        time.sleep(float(self.options.get("delay_s", 2.0)))
        return super().segment(crop, part, object_)


class WeightlessDetector(DetectorBackend):
    default_model_id = "test/not-here"

    def weights_present(self):
        return False

    def load(self):
        raise MissingWeights(self.name, self.model_id, "Run `anypart models download test` (test double).")
