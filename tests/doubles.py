"""Test doubles for backends that fail (they live only in tests/).

The working stand-ins are real registered backends: ``synthetic`` detector and segmenter
(services/*/backends/synthetic.py), keyed on the colours of :mod:`anypart.synthetic` scenes.
Servers load these doubles as ``--backend tests.doubles:WeightlessDetector``.
"""
from __future__ import annotations

from anypart.detector.base import DetectorBackend
from anypart.errors import MissingWeights


class WeightlessDetector(DetectorBackend):
    default_model_id = "test/not-here"

    def weights_present(self):
        return False

    def load(self):
        raise MissingWeights(self.name, self.model_id, "Run `anypart models download test` (test double).")


class CrashingDetector(DetectorBackend):
    """A detector with a bug: its exception text carries a path and an address that must not reach a caller."""

    def detect(self, image, prompts, depth=None):
        raise RuntimeError("boom at /opt/secret/weights.bin object at 0x7f00deadbeef")
