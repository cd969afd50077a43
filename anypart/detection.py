"""Detection's shared vocabulary: the ``Detection`` record, the HF zero-shot detectors by name, and the box
hygiene every detection run ends with.

On the floor because several layers use them: the orchestrator reads ``Detection`` (and never imports torch),
and two services run detection models: the detector service (its backend base and stage function are in
``anypart.detector.base`` / ``anypart.detector.stage``), and the segmenter's grounded-SAM backend, which runs a
zero-shot detector (``anypart.hf_detection``) inside the object's crop before SAM masks the part.
"""
from __future__ import annotations

from dataclasses import dataclass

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


def clip_and_rank(found, image_shape, score_threshold: float = 0.0, max_boxes: int = 0) -> list[Detection]:
    """A model's raw boxes made clean: clipped to the image (``image_shape``: H, W, ...), boxes under a pixel
    and scores under the threshold dropped, best first, at most ``max_boxes`` (0: all).

    The detector stage (``anypart.detector.stage.detect``) and grounded-SAM both end with it."""
    h, w = image_shape[:2]
    dets = []
    for d in found:
        x0, y0, x1, y1 = (float(v) for v in d.box)
        x0, x1 = max(0.0, min(x0, x1)), min(float(w), max(x0, x1))
        y0, y1 = max(0.0, min(y0, y1)), min(float(h), max(y0, y1))
        if x1 - x0 < 1 or y1 - y0 < 1 or d.score < score_threshold:
            continue
        dets.append(Detection((x0, y0, x1, y1), float(d.score), d.label))
    dets.sort(key=lambda b: -b.score)
    return dets[:max_boxes] if max_boxes else dets
