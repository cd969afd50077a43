"""The ``synthetic`` part segmenter: mock hardware for the scenes of :mod:`anypart.synthetic`.

Registered like a real backend, so the cluster runs end to end without weights. The mask is the
crop's pixels of the part's colour (``anypart.synthetic.PART_RGB``: handle, body, box); an unknown
part gets an empty mask and score 0. Options: ``delay_s`` (float seconds slept per call; default 0).
"""
from __future__ import annotations

import time

import numpy as np

from anypart.segmenter.base import SegmenterBackend
from anypart.synthetic import PART_RGB, delay_option


class SyntheticSegmenter(SegmenterBackend):
    default_model_id = "anypart/synthetic"

    def __init__(self, name: str, model_id: str | None = None, device: str | None = None, **options):
        super().__init__(name, model_id, device, **options)
        self.delay_s = delay_option(self.options)  # a bad value stops the server at start, not at a request

    def segment(self, crop: np.ndarray, part: str, object_: str = "") -> tuple[np.ndarray, float]:
        if self.delay_s > 0:
            time.sleep(self.delay_s)
        colour = PART_RGB.get(part)
        if colour is None:
            return np.zeros(crop.shape[:2], bool), 0.0
        mask = np.all(crop == colour, axis=2)
        return mask, 0.8 if mask.any() else 0.0
