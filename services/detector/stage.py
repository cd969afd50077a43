"""The detection stage as a function: image + prompts -> boxes clipped to the image, best first, thresholded;
and their wire form."""
from __future__ import annotations

import numpy as np

from anypart.detection import Detection, clip_and_rank
from anypart.detector.base import DetectorBackend


def detect(backend: DetectorBackend, image: np.ndarray, prompts: list[str], score_threshold: float = 0.0,
           max_boxes: int = 0, depth: np.ndarray | None = None) -> list[Detection]:
    """The detection stage: boxes clipped to the image, best first, thresholded (depth for backends that use it)."""
    found = backend.detect(image, prompts, depth=depth) if depth is not None else backend.detect(image, prompts)
    return clip_and_rank(found, image.shape, score_threshold, max_boxes)


def to_proto(dets: list[Detection]) -> list:
    """The wire form (``anypart.v1.Box``) of detections."""
    from anypart.v1 import common_pb2

    return [common_pb2.Box(x0=d.box[0], y0=d.box[1], x1=d.box[2], y1=d.box[3], score=d.score, label=d.label)
            for d in dets]
