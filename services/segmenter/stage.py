"""The segmentation stage as a function: a crop + part prompt -> the part's mask at the crop's resolution."""
from __future__ import annotations

import cv2
import numpy as np

from anypart.segmenter.base import SegmenterBackend


def segment(backend: SegmenterBackend, crop: np.ndarray, part: str, object_: str = "",
            depth: np.ndarray | None = None) -> tuple[np.ndarray, float]:
    """The segmentation stage: a boolean mask at the crop's resolution (resized when a backend differs)."""
    mask, score = backend.segment(crop, part, object_, depth=depth) if depth is not None else \
        backend.segment(crop, part, object_)
    mask = np.asarray(mask)
    if mask.shape != crop.shape[:2]:
        mask = cv2.resize(mask.astype(np.uint8), (crop.shape[1], crop.shape[0]), interpolation=cv2.INTER_NEAREST)
    return mask.astype(bool), float(score)
