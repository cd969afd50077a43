"""``lite`` as the part segmenter: the prompted part's mask on the object crop (RGB-D), "object part" as the prompt."""
from __future__ import annotations

import numpy as np

from anypart.lite import model as lite
from anypart.lite.text import without_colours
from anypart.segmenter.base import SegmenterBackend

MASK_THRESHOLD = lite.MASK_THRESHOLD  # probability above which a pixel belongs to the part


class LiteSegmenter(lite.LiteBackendMixin, SegmenterBackend):
    """The part's mask where its mean probability reaches the weights' calibrated ``segmenter_min_score``;
    below it an empty mask (the part is not there)."""

    def warmup(self) -> None:
        self.segment(np.zeros((64, 64, 3), np.uint8), "handle", "mug")

    def segment(self, crop: np.ndarray, part: str, object_: str = "", depth: np.ndarray | None = None):
        import cv2

        from anypart.lite.net import SEGMENTER, prepare_input

        cfg = self.model.config
        x = prepare_input(crop, depth, cfg.seg_size, cfg.depth_clip_m)
        prompt = f"{without_colours(object_)} {part}".strip()  # trained on "object part", without colour words
        p_net = self.model.predict(SEGMENTER, x[None], [prompt])[0]
        gate = lite.mask_score(p_net) >= self.model.calibration["segmenter_min_score"]  # as calibrated
        p = cv2.resize(p_net, (crop.shape[1], crop.shape[0]), interpolation=cv2.INTER_LINEAR)
        mask = p > MASK_THRESHOLD
        score = float(p[mask].mean()) if mask.any() else float(p.max())
        if not gate:
            # below the weights' calibrated score: a part this object does not have (PART_NOT_FOUND), reported
            # as a guess's score
            return np.zeros_like(mask), lite.GUESS_SCALE * score
        return mask, score
