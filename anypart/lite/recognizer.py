"""The type recogniser: which of its trained types an object in view is, read from the object's own RGB-D pixels.

The dense ``lite`` detector's map carries objectness more than identity: it answers "mug" with only a bottle in
view (absent trained types accepted 61-63 % on seed 23, ``docs/perception.md``). The recogniser is a small CNN
over one object's square crop (RGB, its above-plane mask, depth relative to the object's median) with one logit
per type it was trained on. The lite detector asks it only about prompts it *reads* (the prompt without its
colour words is exactly one of its types' names): the detection is kept when the probability of the types
the prompt may name (every type sharing a word with the prompt: "bottle" may be a wine bottle) reaches the
card's calibrated ``min_prob``, and is a guess otherwise. A word it never read goes on to the dense network
alone: no rule names a type, and a held-out type's own prompt is never refused by it.

Crops are cut the same way in training (:mod:`anypart.train.recognizer`) and at inference
(:func:`object_crop`).
"""
from __future__ import annotations

import json
import os
import threading

import numpy as np

CROP_PX = 48  # side of the square crop the network reads, pixels
MARGIN = 0.1  # the crop's side is the object's longer box side times (1 + 2 x this)
DEPTH_RANGE_M = 0.15  # relative depth is clipped to +- this and scaled to +-1
WEIGHTS_FILE, CARD_FILE = "recognizer.safetensors", "recognizer.json"


def object_crop(rgb: np.ndarray, depth_m: np.ndarray | None, mask: np.ndarray, size: int = CROP_PX,
                margin: float = MARGIN, shift: tuple[float, float] = (0.0, 0.0)) -> np.ndarray:
    """(5, size, size) float32: RGB in [0, 1], the mask, relative depth (0 where unknown or without depth) of the
    square around ``mask`` (bool, the image's shape; at least one pixel). ``shift``: the square's centre moved
    by these fractions of its side (training jitter)."""
    import cv2

    mask = np.asarray(mask, bool)
    rows, cols = np.nonzero(mask)
    y0, y1, x0, x1 = rows.min(), rows.max() + 1, cols.min(), cols.max() + 1
    side = max(y1 - y0, x1 - x0, 2) * (1.0 + 2.0 * margin)
    cy, cx = (y0 + y1) / 2.0 + shift[1] * side, (x0 + x1) / 2.0 + shift[0] * side
    s = size / side
    M = np.array([[s, 0.0, size / 2.0 - s * cx], [0.0, s, size / 2.0 - s * cy]], np.float32)
    out = np.zeros((5, size, size), np.float32)
    out[:3] = cv2.warpAffine(np.ascontiguousarray(rgb), M, (size, size), flags=cv2.INTER_AREA if s < 1 else
                             cv2.INTER_LINEAR, borderValue=(0, 0, 0)).transpose(2, 0, 1) / 255.0
    out[3] = cv2.warpAffine(mask.astype(np.uint8), M, (size, size), flags=cv2.INTER_NEAREST)
    if depth_m is not None:
        d = np.asarray(depth_m, np.float32)
        valid = mask & (d > 0)
        if valid.any():
            med = float(np.median(d[valid]))
            dc = cv2.warpAffine(d, M, (size, size), flags=cv2.INTER_NEAREST)
            out[4] = np.where(dc > 0, np.clip(dc - med, -DEPTH_RANGE_M, DEPTH_RANGE_M) / DEPTH_RANGE_M, 0.0)
    return out


def build_net(n_types: int, channels: tuple[int, ...] = (24, 48, 72, 96)):
    """conv-BN-ReLU x 2 and a 2 x 2 max-pool per stage, global average pooling, one logit per type."""
    from torch import nn

    layers, cin = [], 5
    for c in channels:
        layers += [nn.Conv2d(cin, c, 3, padding=1, bias=False), nn.BatchNorm2d(c), nn.ReLU(inplace=True),
                   nn.Conv2d(c, c, 3, padding=1, bias=False), nn.BatchNorm2d(c), nn.ReLU(inplace=True),
                   nn.MaxPool2d(2)]
        cin = c
    layers += [nn.AdaptiveAvgPool2d(1), nn.Flatten(), nn.Dropout(0.2), nn.Linear(cin, n_types)]
    return nn.Sequential(*layers)


def softmax_probabilities(net, crops: np.ndarray, batch: int = 512) -> np.ndarray:
    """(N, types) softmax of an eval-mode recogniser network over (N, 5, CROP_PX, CROP_PX) crops, ``batch`` at a
    time."""
    import torch

    if not len(crops):
        return np.zeros((0, net[-1].out_features), np.float32)
    with torch.inference_mode():
        return np.concatenate([torch.softmax(net(torch.from_numpy(np.asarray(crops[i:i + batch], np.float32))), 1)
                               .numpy() for i in range(0, len(crops), batch)])


def prompt_types(prompt_name: str, card_types: list[str]) -> list[int] | None:
    """Which of the card's types a prompt (without colour words) may name, or None where the recogniser does not
    read it (the prompt is none of its types' names exactly). A read prompt may name every type that shares a word
    with it ("bottle": a bottle, a wine bottle, a spray bottle), as the benchmark's absent-type prompts do."""
    from anypart.lite.vocabulary import type_names

    name = " ".join(prompt_name.lower().split())
    if not any(name == n for t in card_types for n in type_names(t)):
        return None
    words = set(name.split())
    return [i for i, t in enumerate(card_types) if any(words & set(n.split()) for n in type_names(t))]


def present(directory: str | None = None) -> bool:
    from anypart.lite.model import weights_dir

    d = weights_dir(directory)
    return all(os.path.isfile(os.path.join(d, f)) for f in (WEIGHTS_FILE, CARD_FILE))


class Recognizer:
    """The recogniser's weights (strict load) and card; ``probabilities(crops)`` -> (N, types) softmax."""

    def __init__(self, directory: str | None = None):
        import torch

        from anypart.lite.head_files import weights_sha256
        from anypart.lite.model import weights_dir
        from anypart.lite.partnet import load_state

        d = weights_dir(directory)
        with open(os.path.join(d, CARD_FILE)) as f:
            self.card = json.load(f)
        self.types: list[str] = list(self.card["types"])
        self.min_prob = float(self.card["calibration"]["min_prob"])
        self.net = build_net(len(self.types), tuple(self.card["channels"]))
        load_state(self.net, os.path.join(d, WEIGHTS_FILE), "recogniser")  # strict: FAILED_PRECONDITION naming a key
        self.net.eval()
        self.sha256 = weights_sha256(d, WEIGHTS_FILE)
        self.torch = torch
        self.lock = threading.Lock()

    def probabilities(self, crops: np.ndarray) -> np.ndarray:
        with self.lock:
            return softmax_probabilities(self.net, crops)

    def reads(self, prompt_name: str) -> list[int] | None:
        return prompt_types(prompt_name, self.types)


_SHARED: dict[str, Recognizer] = {}
_SHARED_LOCK = threading.Lock()


def shared_recognizer(directory: str | None = None) -> Recognizer:
    """One recogniser per weights folder and process."""
    from anypart.lite.model import weights_dir

    d = weights_dir(directory)
    with _SHARED_LOCK:
        if d not in _SHARED:
            _SHARED[d] = Recognizer(d)
        return _SHARED[d]
