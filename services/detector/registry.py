"""Detector backends by name: the paper's eight variants through HF transformers.

Any other zero-shot detection hub id (contains "/") or local model directory is accepted as a name.
"""
from __future__ import annotations

import os

from anypart.backend import Entry, Registry

HF = "anypart.detector.backends.hf:HFZeroShotDetector"
DEFAULT_DETECTOR = "owlv2-b16-ensemble"  # the paper's best, when its weights are on this machine


def _any_model(name: str) -> Entry | None:
    if "/" in name or os.path.isdir(name):
        return Entry(name, HF, name, "zero-shot detection model by hub id or local directory")
    return None


DETECTOR_BACKENDS = Registry("detector", fallback=_any_model)
for _name, _mid, _note in (
    ("owlv2-b16", "google/owlv2-base-patch16", "OWLv2 B/16"),
    ("owlv2-b16-ensemble", "google/owlv2-base-patch16-ensemble", "OWLv2 B/16 ensemble (the paper's best; default)"),
    ("owlv2-b16-finetuned", "google/owlv2-base-patch16-finetuned", "OWLv2 B/16 fine-tuned"),
    ("owlvit-b32", "google/owlvit-base-patch32", "OWL-ViT B/32"),
    ("owlvit-l14", "google/owlvit-large-patch14", "OWL-ViT L/14"),
    ("grounding-dino-tiny", "IDEA-Research/grounding-dino-tiny", "Grounding DINO tiny"),
    ("grounding-dino-base", "IDEA-Research/grounding-dino-base", "Grounding DINO base"),
):
    DETECTOR_BACKENDS.register(_name, HF, _mid, _note)
# OmDet-Turbo has its own adapter: its timm Swin backbone and its processor need code of ours here
DETECTOR_BACKENDS.register("omdet-turbo", "anypart.detector.backends.omdet:OmDetTurboDetector",
                           "omlab/omdet-turbo-swin-tiny-hf", "OmDet-Turbo Swin-T")
DETECTOR_BACKENDS.register("lite", "anypart.detector.backends.lite:LiteDetector", "anypart/lite",
                           "our RGB-D model trained on this project's simulator (weights in the package)")


def default_detector() -> str:
    """owlv2-b16-ensemble when its weights are found offline, else lite (whose weights ship in the package)."""
    from anypart.weights import resolve

    return DEFAULT_DETECTOR if resolve(DEFAULT_DETECTOR, "google/owlv2-base-patch16-ensemble") is not None else "lite"
