"""Which of an object's regions belong to one part: a class-agnostic pair affinity between regions.

The part head (:mod:`anypart.lite.partnet`) says how well each region matches the prompt; on a shape it never
saw it often finds the part's best region but not the rest of the part (the part's extent). This head reads the
same region features (:mod:`anypart.lite.regions`) without any prompt and says, for every pair of regions of an
object, how likely they lie on the same part. The part is then grown from the part head's best region
(:func:`accept_regions`). It is trained on which regions share a part in the trained types' renders: no type
and no part word is an input, so it learns what a part boundary looks like rather than any object's parts.

Optional: a weights folder without ``groupnet.*`` serves the part head's own accept rule. The trained head is
loaded by :class:`anypart.lite.partnet.GroupModel`.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import torch
from torch import nn

GROUP_WEIGHTS_FILE, GROUP_CARD_FILE = "groupnet.safetensors", "groupnet.json"
# The part head's own rule (served without a grouping head; "rule" below), once the prompt passed the calibrated gate
# (its best region's probability): every region at or above ACCEPT_PROB, or within ACCEPT_REL of the best one when
# that is lower (a small part the head is less sure of still gets its best regions). Set on development seed 5,
# trained types only.
ACCEPT_PROB, ACCEPT_REL = 0.4, 0.7
# How the accepted regions are chosen from the part head's probabilities p and the affinity a to the best region:
# "rule": the part head's own rule alone (ACCEPT_PROB / ACCEPT_REL); "grow": the best region and every
# region whose affinity to it is at least the threshold; "rule_or_grow" / "rule_and_grow": either / both;
# "mix": w * p / p_best + (1 - w) * a at least the threshold (w the card's ``mix_weight``).
RULES = ("rule", "grow", "rule_or_grow", "rule_and_grow", "mix")


@dataclass(frozen=True)
class GroupNetConfig:
    n_features: int = 30  # region features read (the first n of anypart.lite.regions.N_FEATURES)
    hidden: int = 96  # width of the region code

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "GroupNetConfig":
        return cls(**d)


class GroupNet(nn.Module):
    """feats (B, R, F), valid (B, R) bool -> (B, R, R) symmetric same-part logits."""

    def __init__(self, config: GroupNetConfig | None = None):
        super().__init__()
        self.config = cfg = config or GroupNetConfig()
        h = cfg.hidden
        self.norm = nn.LayerNorm(cfg.n_features)
        self.enc = nn.Sequential(nn.Linear(cfg.n_features, h), nn.ReLU(), nn.Linear(h, h), nn.ReLU())
        self.ctx = nn.Sequential(nn.Linear(3 * h, h), nn.ReLU())
        self.pair = nn.Sequential(nn.Linear(2 * h, h), nn.ReLU(), nn.Linear(h, 1))

    def forward(self, feats: torch.Tensor, valid: torch.Tensor) -> torch.Tensor:
        z = self.enc(self.norm(feats))
        v = valid[..., None].to(z.dtype)
        mean = (z * v).sum(1) / v.sum(1).clamp(min=1.0)
        mx = torch.where(valid[..., None], z, torch.full_like(z, -1e4)).max(1).values
        mx = torch.where(valid.any(1, keepdim=True), mx, torch.zeros_like(mx))
        z = self.ctx(torch.cat([z, mean[:, None].expand_as(z), mx[:, None].expand_as(z)], -1))
        a, b = z[:, :, None], z[:, None, :]
        out = self.pair(torch.cat([a * b, (a - b).abs()], -1))[..., 0]
        return 0.5 * (out + out.transpose(1, 2))


def accept_regions(p: np.ndarray, aff: np.ndarray | None, rule: str = "rule", threshold: float = 0.5,
                   mix_weight: float = 0.5, valid: np.ndarray | None = None) -> np.ndarray:
    """Which regions form the part. ``p`` (..., R) the part head's probabilities; ``aff`` (..., R, R) the
    pair affinities (None with ``rule="rule"``); ``valid`` (..., R) the regions that exist (default: all).
    The best region is always accepted (the caller has already passed the gate)."""
    if rule not in RULES:
        raise ValueError(f"rule must be one of {RULES}, not {rule!r}")
    p = np.asarray(p, np.float32)
    valid = np.ones(p.shape, bool) if valid is None else np.asarray(valid, bool)
    best = p.max(-1, keepdims=True)
    own = (p >= np.minimum(ACCEPT_PROB, ACCEPT_REL * best)) & valid
    if rule == "rule":
        return own
    if aff is None:
        raise ValueError(f"rule {rule!r} needs the pair affinities")
    seed = p.argmax(-1)
    a = np.take_along_axis(np.asarray(aff), seed[..., None, None], axis=-2)[..., 0, :]  # affinity to the best
    if rule == "mix":
        grown = mix_weight * p / np.maximum(best, 1e-6) + (1.0 - mix_weight) * a >= threshold
    else:
        grown = a >= threshold
    grown &= valid
    np.put_along_axis(grown, seed[..., None], True, axis=-1)
    if rule == "grow" or rule == "mix":
        return grown
    return own | grown if rule == "rule_or_grow" else own & grown  # the best region is in both
