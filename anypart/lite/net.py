"""The lite network: a compact RGB-D U-Net whose every stage is FiLM-conditioned on a prompt embedding.

Input (B, 5, H, W): RGB in [0, 1] (3), depth relative to the image's median valid depth, in metres,
clipped to +-0.5 (1), and the valid-depth mask (1). Conditioning: the prompt's 384-d sentence
embedding concatenated with a learned role embedding (0 = detector: the prompted object on the whole
frame; 1 = segmenter: the prompted part on an object crop). Output (B, 1, H, W): mask logits.
H and W must be multiples of 8 (the encoder halves them three times).
"""
from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import torch
from torch import nn
from torch.nn import functional as F

DETECTOR, SEGMENTER = 0, 1
ROLE_NAMES = ("detector", "segmenter")


@dataclass(frozen=True)
class LiteConfig:
    text_dim: int = 384  # the sentence encoder's embedding size
    role_dim: int = 32  # learned role embedding size
    channels: tuple[int, ...] = (16, 32, 64, 96)  # feature channels per resolution, finest first
    det_size: tuple[int, int] = (128, 160)  # (H, W) of the detector's input frame, pixels
    seg_size: tuple[int, int] = (96, 96)  # (H, W) of the segmenter's input crop, pixels
    depth_clip_m: float = 0.5  # relative depth is clipped to +- this, metres

    def to_dict(self) -> dict:
        d = asdict(self)
        d["channels"], d["det_size"], d["seg_size"] = list(self.channels), list(self.det_size), list(self.seg_size)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "LiteConfig":
        d = dict(d)
        for k in ("channels", "det_size", "seg_size"):
            d[k] = tuple(d[k])
        return cls(**d)


class RoleBatchNorm(nn.Module):
    """Batch normalisation with one set of running statistics per role (the affine weights are shared).

    The detector sees whole frames, the segmenter object crops: their feature statistics differ, so a
    single set of running statistics fits neither at inference. Every batch holds one role.
    """

    def __init__(self, c: int, roles: int = 2, momentum: float | None = 0.1, eps: float = 1e-5):
        super().__init__()
        self.weight = nn.Parameter(torch.ones(c))
        self.bias = nn.Parameter(torch.zeros(c))
        self.register_buffer("running_mean", torch.zeros(roles, c))
        self.register_buffer("running_var", torch.ones(roles, c))
        self.register_buffer("num_batches_tracked", torch.zeros(roles, dtype=torch.long))
        self.momentum, self.eps = momentum, eps

    def forward(self, x, role: int):
        if self.training:
            self.num_batches_tracked[role] += 1
            m = self.momentum if self.momentum is not None else 1.0 / float(self.num_batches_tracked[role])
            mean, var = self.running_mean[role], self.running_var[role]  # views: updated in place
            return F.batch_norm(x, mean, var, self.weight, self.bias, True, m, self.eps)
        return F.batch_norm(x, self.running_mean[role], self.running_var[role], self.weight, self.bias, False, 0.0,
                            self.eps)


class _Block(nn.Module):
    """conv-BN-ReLU, FiLM (gamma, beta from the condition), conv-BN-ReLU; BN statistics per role."""

    def __init__(self, cin: int, cout: int, cond: int):
        super().__init__()
        self.c1 = nn.Conv2d(cin, cout, 3, padding=1, bias=False)
        self.b1 = RoleBatchNorm(cout)
        self.c2 = nn.Conv2d(cout, cout, 3, padding=1, bias=False)
        self.b2 = RoleBatchNorm(cout)
        self.film = nn.Linear(cond, 2 * cout)
        nn.init.zeros_(self.film.weight)
        nn.init.zeros_(self.film.bias)

    def forward(self, x, c, role: int):
        x = F.relu(self.b1(self.c1(x), role))
        g, b = self.film(c).chunk(2, dim=1)
        x = x * (1 + g[:, :, None, None]) + b[:, :, None, None]
        return F.relu(self.b2(self.c2(x), role))


class LiteNet(nn.Module):
    def __init__(self, config: LiteConfig | None = None):
        super().__init__()
        self.config = cfg = config or LiteConfig()
        ch = cfg.channels
        cond = cfg.text_dim + cfg.role_dim
        self.role = nn.Embedding(2, cfg.role_dim)
        self.cond = nn.Sequential(nn.Linear(cond, cond), nn.ReLU(inplace=True))
        self.enc = nn.ModuleList([_Block(5 if i == 0 else ch[i - 1], ch[i], cond) for i in range(len(ch))])
        self.dec = nn.ModuleList([_Block(ch[i + 1] + ch[i], ch[i], cond) for i in reversed(range(len(ch) - 1))])
        self.head = nn.Conv2d(ch[0], 1, 1)

    def forward(self, x: torch.Tensor, text: torch.Tensor, role: torch.Tensor) -> torch.Tensor:
        """role: (B,) long, all equal (a batch holds one role)."""
        r = int(role[0])
        if bool((role != r).any()):
            raise ValueError("a batch holds one role")
        c = self.cond(torch.cat([text, self.role(role)], dim=1))
        skips = []
        for i, blk in enumerate(self.enc):
            if i:
                x = F.max_pool2d(x, 2)
            x = blk(x, c, r)
            skips.append(x)
        for blk, skip in zip(self.dec, reversed(skips[:-1])):
            x = F.interpolate(x, size=skip.shape[-2:], mode="bilinear", align_corners=False)
            x = blk(torch.cat([x, skip], dim=1), c, r)
        return self.head(x)


def prepare_input(rgb: np.ndarray, depth_m: np.ndarray | None, size: tuple[int, int],
                  depth_clip_m: float = 0.5) -> np.ndarray:
    """(5, H, W) float32 network input from an RGB uint8 image and its depth (metres, 0 = none; None: no depth)."""
    import cv2

    h, w = size
    x = np.empty((5, h, w), np.float32)
    x[:3] = cv2.resize(rgb, (w, h), interpolation=cv2.INTER_AREA).transpose(2, 0, 1) / 255.0
    if depth_m is None:
        x[3:] = 0.0
        return x
    d = cv2.resize(np.asarray(depth_m, np.float32), (w, h), interpolation=cv2.INTER_NEAREST)
    valid = d > 0
    med = float(np.median(d[valid])) if valid.any() else 0.0
    x[3] = np.where(valid, np.clip(d - med, -depth_clip_m, depth_clip_m), 0.0)
    x[4] = valid
    return x


def n_parameters(net: nn.Module) -> int:
    return sum(p.numel() for p in net.parameters())
