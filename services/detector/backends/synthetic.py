"""The ``synthetic`` detector: mock hardware for the scenes of :mod:`anypart.synthetic`.

Registered like a real backend (as lerobot registers its mock robots), so tests, benchmarks and a
newcomer's first ``anypart up --detector synthetic`` run the whole cluster without model weights.
It answers only for prompts naming a known object (``mug``, ``box``, ``cup``): the box of every
pixel that is neither table nor empty. Options: ``delay_s`` (float seconds slept per call, to stand
in for a model's time; default 0).
"""
from __future__ import annotations

import time

import numpy as np

from anypart.detection import Detection
from anypart.detector.base import DetectorBackend
from anypart.synthetic import OBJECTS, TABLE_RGB, delay_option


class SyntheticDetector(DetectorBackend):
    default_model_id = "anypart/synthetic"

    def __init__(self, name: str, model_id: str | None = None, device: str | None = None, **options):
        super().__init__(name, model_id, device, **options)
        self.delay_s = delay_option(self.options)  # a bad value stops the server at start, not at a request

    def detect(self, image: np.ndarray, prompts: list[str]) -> list[Detection]:
        if self.delay_s > 0:
            time.sleep(self.delay_s)
        fg = np.any(image != TABLE_RGB, axis=2) & np.any(image != 0, axis=2)
        rows, cols = np.nonzero(fg)
        if not len(rows):
            return []
        box = (cols.min(), rows.min(), cols.max() + 1, rows.max() + 1)
        return [Detection(box, 0.9, p) for p in prompts if any(k in p for k in OBJECTS)]
