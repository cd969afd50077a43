"""The HF zero-shot detectors (OWLv2, OWL-ViT, Grounding DINO, by name or hub id) as detector backends.

The model itself is on the floor (``anypart.hf_detection``) because the segmenter's grounded-SAM runs the same
model inside the object's crop, and no service imports another; this class puts it under this service's
contract (``DetectorBackend``). Its ``detect`` is the model's.
"""
from __future__ import annotations

from anypart.detector.base import DetectorBackend
from anypart.hf_detection import HFZeroShotDetector


class HFDetector(HFZeroShotDetector, DetectorBackend):
    """``HFZeroShotDetector`` served by the detector service."""
