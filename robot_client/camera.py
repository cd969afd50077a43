"""A wrist-mounted RGB-D camera with D435-like intrinsics, and its hand-eye transform."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from anypart.geometry import Intrinsics

# D435 colour stream, approximate pinhole intrinsics (pixels)
D435 = {
    (640, 480): Intrinsics(fx=615.0, fy=615.0, cx=319.5, cy=239.5),
    (848, 480): Intrinsics(fx=610.0, fy=610.0, cx=423.5, cy=239.5),
}


def default_T_hand_cam() -> np.ndarray:
    """Camera on the hand, 6 cm along hand x and 4 cm back toward the flange, looking along the approach (z)."""
    T = np.eye(4)
    T[:3, 3] = [0.06, 0.0, -0.04]
    return T


@dataclass
class CameraSpec:
    width: int = 640
    height: int = 480
    near_m: float = 0.05
    far_m: float = 3.0
    T_hand_cam: np.ndarray = field(default_factory=default_T_hand_cam)

    @property
    def K(self) -> Intrinsics:
        if (self.width, self.height) not in D435:
            raise ValueError(f"supported resolutions: {sorted(D435)}")
        return D435[(self.width, self.height)]
