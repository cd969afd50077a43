"""A D435-like depth sensor model, applied to the simulator's exact depth before anyone sees it.

Stereo depth error grows with the square of the distance: a disparity error of ``subpixel_px``
pixels at focal length ``f`` (pixels) and baseline ``b`` (metres) gives an axial RMS error

    sigma_z(z) = z**2 * subpixel_px / (f * b)          (metres)

(Intel's D400 depth-quality note; with the D435's 50 mm baseline, f = 615 px and 0.08 px it is
1.0 mm at 0.5 m and 4.2 mm at 1 m). Besides the noise, a stereo sensor returns no depth

- at depth edges: pixels within ``edge_px`` of a jump larger than ``edge_jump_m`` (one camera sees the
  far surface the other cannot: the invalid band of every D435 image);
- at grazing angles: where the angle between the viewing ray and the surface normal exceeds
  ``grazing_deg`` (the projected pattern and the texture are too foreshortened to match);
- at random, a fraction ``dropout`` of pixels;

and it reports depth in steps of ``quantum_m`` (the D435's default depth unit is 1 mm).
Invalid pixels are 0, as the sensor and the wire protocol have them. ``DepthNoise.none()`` (the
trials' ``--depth-noise none``) returns the exact depth unchanged.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class DepthNoise:
    subpixel_px: float = 0.08  # disparity RMS error, pixels (D435: 0.08 typical)
    baseline_m: float = 0.050  # stereo baseline, m (D435: 50 mm)
    quantum_m: float = 0.001  # depth unit, m (D435 default: 1 mm)
    edge_jump_m: float = 0.02  # a neighbouring depth difference above this is a depth edge, m
    edge_px: int = 1  # pixels invalidated on each side of a depth edge
    grazing_deg: float = 80.0  # surfaces seen at more than this angle from their normal give no depth, degrees
    dropout: float = 0.002  # fraction of the remaining pixels dropped at random
    enabled: bool = True  # False: the exact depth passes through unchanged

    @classmethod
    def none(cls) -> "DepthNoise":
        return cls(enabled=False)

    @classmethod
    def named(cls, name: str) -> "DepthNoise":
        """``d435`` (the default) or ``none``; a ValueError names the choices otherwise."""
        if name == "d435":
            return cls()
        if name == "none":
            return cls.none()
        raise ValueError(f"unknown depth noise {name!r}: choose d435 or none")

    @property
    def name(self) -> str:
        return "d435" if self.enabled else "none"

    def sigma_m(self, z_m: np.ndarray, fx_px: float) -> np.ndarray:
        """Axial RMS error at depth ``z_m`` for a focal length of ``fx_px`` pixels."""
        return np.asarray(z_m) ** 2 * self.subpixel_px / (fx_px * self.baseline_m)

    def apply(self, depth_m: np.ndarray, fx_px: float, fy_px: float, rng: np.random.Generator) -> np.ndarray:
        """A noisy copy of ``depth_m`` (H x W float32 metres, 0 = no return), as the sensor would report it."""
        depth = np.asarray(depth_m, np.float32)
        if not self.enabled:
            return depth.copy()
        valid = depth > 0
        invalid = ~valid | self.edge_mask(depth) | self.grazing_mask(depth, fx_px, fy_px)
        invalid |= rng.random(depth.shape) < self.dropout
        noisy = depth + rng.standard_normal(depth.shape).astype(np.float32) * self.sigma_m(depth, fx_px).astype(np.float32)
        noisy = np.round(noisy / self.quantum_m) * self.quantum_m
        noisy[invalid | (noisy <= 0)] = 0.0
        return noisy.astype(np.float32)

    def edge_mask(self, depth: np.ndarray) -> np.ndarray:
        """Pixels within ``edge_px`` of a depth jump (or of a pixel without depth) larger than ``edge_jump_m``."""
        import cv2

        d = np.where(depth > 0, depth, 0.0).astype(np.float32)
        k = np.ones((3, 3), np.uint8)
        big = np.where(depth > 0, d, np.float32(1e3))
        jump = (cv2.dilate(d, k) - d > self.edge_jump_m) | (d - cv2.erode(big, k) > self.edge_jump_m)
        jump &= depth > 0
        if self.edge_px > 1:
            jump = cv2.dilate(jump.astype(np.uint8), np.ones((2 * self.edge_px - 1,) * 2, np.uint8)) > 0
        return jump

    def grazing_mask(self, depth: np.ndarray, fx_px: float, fy_px: float) -> np.ndarray:
        """Pixels whose surface normal (from depth gradients) is more than ``grazing_deg`` from the viewing ray."""
        h, w = depth.shape
        z = depth.astype(np.float64)
        # camera-frame points with unit-focal normalised coordinates; normal = dP/du x dP/dv
        u = (np.arange(w) - w / 2) / fx_px
        v = (np.arange(h) - h / 2) / fy_px
        X = u[None, :] * z
        Y = v[:, None] * z
        P = np.stack([X, Y, z], axis=-1)
        du = np.zeros_like(P)
        dv = np.zeros_like(P)
        du[:, 1:-1] = (P[:, 2:] - P[:, :-2]) / 2
        dv[1:-1] = (P[2:] - P[:-2]) / 2
        n = np.cross(du, dv)
        nn = np.linalg.norm(n, axis=-1)
        ray = P / np.maximum(np.linalg.norm(P, axis=-1, keepdims=True), 1e-9)
        cos = np.abs(np.einsum("hwi,hwi->hw", n, ray)) / np.maximum(nn, 1e-12)
        out = (nn > 0) & (cos < np.cos(np.radians(self.grazing_deg)))
        out[:, [0, -1]] = False
        out[[0, -1], :] = False
        return out & (depth > 0)
