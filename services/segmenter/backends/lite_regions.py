"""``lite-regions`` as the part segmenter: class-agnostic regions of the object crop (geometry and colour)
scored against the prompt by a small text-conditioned head (:mod:`anypart.lite.regions`, :mod:`anypart.lite.partnet`).

The part is the union of the regions the head accepts, once the best region passes the weights' calibrated
score; below it the mask is empty (PART_NOT_FOUND) and the score a guess's (< 0.05), as ``lite``'s.
"""
from __future__ import annotations

import numpy as np

from anypart.lite import model as lite
from anypart.lite.text import without_colours
from anypart.segmenter.base import SegmenterBackend

class LiteRegionsSegmenter(SegmenterBackend):
    default_model_id = "anypart/lite-regions"
    uses_depth = True  # the regions stand on the crop's depth; without it the whole crop is one object
    preferred_threads = 1  # a head of ~60 k parameters: one torch thread

    def weights_present(self) -> bool:
        from anypart.lite.partnet import weights_present

        return weights_present(self.options.get("local_dir"))

    def load(self) -> None:
        from anypart.lite.partnet import PartModel, shared_head

        self.model = shared_head(PartModel, self.options.get("local_dir"), self.threads)
        self.loaded = True

    def warmup(self) -> None:
        self.segment(np.zeros((64, 64, 3), np.uint8), "handle", "mug", np.full((64, 64), 0.5, np.float32))

    def segment(self, crop: np.ndarray, part: str, object_: str = "", depth: np.ndarray | None = None):
        prompt = f"{without_colours(object_)} {part}".strip()  # trained on "object part", without colour words
        mask, score, passed = self.model.segment(crop, depth, prompt)
        if not passed:
            return mask, lite.GUESS_SCALE * score
        return mask, score

    def describe(self) -> dict:
        from anypart.lite.partnet import weights_sha256

        d = super().describe()
        if self.loaded:
            d["weights_sha256"] = self.model.sha256
        elif self.weights_present():
            d["weights_sha256"] = weights_sha256(self.options.get("local_dir"))
        return d
