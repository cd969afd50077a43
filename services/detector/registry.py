"""Detector backends by name: the paper's eight variants through HF transformers.

Any other zero-shot detection hub id (contains "/") or local model directory is accepted as a name.
"""
from __future__ import annotations

import os

from anypart.backend import Entry, Registry, register_own
from anypart.detection import DEFAULT_HF_DETECTOR, HF_DETECTORS

HF = "anypart.detector.backends.hf:HFDetector"
DEFAULT_DETECTOR = DEFAULT_HF_DETECTOR  # the paper's best, when its weights are on this machine


def _any_model(name: str) -> Entry | None:
    if "/" in name or os.path.isdir(name):
        return Entry(name, HF, name, "zero-shot detection model by hub id or local directory")
    return None


DETECTOR_BACKENDS = Registry("detector", fallback=_any_model)
for _name, (_mid, _note) in HF_DETECTORS.items():
    DETECTOR_BACKENDS.register(_name, HF, _mid, _note)
# OmDet-Turbo has its own adapter: its timm Swin backbone and its processor need code of ours here
DETECTOR_BACKENDS.register("omdet-turbo", "anypart.detector.backends.omdet:OmDetTurboDetector",
                           "omlab/omdet-turbo-swin-tiny-hf", "OmDet-Turbo Swin-T")
register_own(DETECTOR_BACKENDS)


def default_detector() -> str:
    """owlv2-b16-ensemble when its weights are found offline, else lite (whose weights ship in the package)."""
    from anypart.weights import resolve

    return DEFAULT_DETECTOR if resolve(DEFAULT_DETECTOR, HF_DETECTORS[DEFAULT_DETECTOR][0]) is not None else "lite"
