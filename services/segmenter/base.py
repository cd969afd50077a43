"""What every part-segmenter backend implements."""
from __future__ import annotations

import numpy as np

from anypart.backend import Backend


class SegmenterBackend(Backend):
    stage = "segmenter"

    def segment(self, crop: np.ndarray, part: str, object_: str = "") -> tuple[np.ndarray, float]:
        """A boolean mask of the part at the crop's resolution (H x W), and its score."""
        raise NotImplementedError
