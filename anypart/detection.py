"""Open-vocabulary detection as a typed stage: what every detector model implements and the stage function.

On the floor because two services run detection models: the detector service, and the segmenter's
grounded-SAM backend, which detects the part inside the object's crop before SAM masks it.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from anypart.backend import Backend

# The HF zero-shot detectors by name (the paper's variants): hub id and a note. The detector service
# registers them; grounded-SAM resolves its detector's hub id here.
HF_DETECTORS: dict[str, tuple[str, str]] = {
    "owlv2-b16": ("google/owlv2-base-patch16", "OWLv2 B/16"),
    "owlv2-b16-ensemble": ("google/owlv2-base-patch16-ensemble", "OWLv2 B/16 ensemble (the paper's best; default)"),
    "owlv2-b16-finetuned": ("google/owlv2-base-patch16-finetuned", "OWLv2 B/16 fine-tuned"),
    "owlvit-b32": ("google/owlvit-base-patch32", "OWL-ViT B/32"),
    "owlvit-l14": ("google/owlvit-large-patch14", "OWL-ViT L/14"),
    "grounding-dino-tiny": ("IDEA-Research/grounding-dino-tiny", "Grounding DINO tiny"),
    "grounding-dino-base": ("IDEA-Research/grounding-dino-base", "Grounding DINO base"),
}
DEFAULT_HF_DETECTOR = "owlv2-b16-ensemble"


@dataclass
class Detection:
    box: tuple[float, float, float, float]  # x0, y0, x1, y1 in original image pixels
    score: float
    label: str  # the prompt that matched


class DetectorBackend(Backend):
    stage = "detector"

    def detect(self, image: np.ndarray, prompts: list[str]) -> list[Detection]:
        """Boxes for the prompts on an RGB uint8 H x W x 3 image, in original pixels (any order)."""
        raise NotImplementedError


def detect(backend: DetectorBackend, image: np.ndarray, prompts: list[str], score_threshold: float = 0.0,
           max_boxes: int = 0, depth: np.ndarray | None = None) -> list[Detection]:
    """The detection stage: boxes clipped to the image, best first, thresholded (depth for backends that use it)."""
    h, w = image.shape[:2]
    dets = []
    found = backend.detect(image, prompts, depth=depth) if depth is not None else backend.detect(image, prompts)
    for d in found:
        x0, y0, x1, y1 = (float(v) for v in d.box)
        x0, x1 = max(0.0, min(x0, x1)), min(float(w), max(x0, x1))
        y0, y1 = max(0.0, min(y0, y1)), min(float(h), max(y0, y1))
        if x1 - x0 < 1 or y1 - y0 < 1 or d.score < score_threshold:
            continue
        dets.append(Detection((x0, y0, x1, y1), float(d.score), d.label))
    dets.sort(key=lambda b: -b.score)
    return dets[:max_boxes] if max_boxes else dets


def to_proto(dets: list[Detection]) -> list:
    """The wire form (``anypart.v1.Box``) of detections."""
    from anypart.v1 import common_pb2

    return [common_pb2.Box(x0=d.box[0], y0=d.box[1], x1=d.box[2], y1=d.box[3], score=d.score, label=d.label)
            for d in dets]
