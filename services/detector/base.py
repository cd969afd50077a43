"""What every detector backend implements."""
from __future__ import annotations

import numpy as np

from anypart.backend import Backend
from anypart.detection import Detection


class DetectorBackend(Backend):
    stage = "detector"

    def detect(self, image: np.ndarray, prompts: list[str]) -> list[Detection]:
        """Boxes for the prompts on an RGB uint8 H x W x 3 image, in original pixels (any order).

        Backends that use depth (``uses_depth = True``) also take ``depth=`` (H x W metres); the stage
        function clips, thresholds, ranks and cuts the boxes."""
        raise NotImplementedError
