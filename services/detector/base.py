"""What every detector backend implements."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from anypart.backend import Backend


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
