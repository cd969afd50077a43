"""Loading and running the lite network: strict safetensors load, one shared model per process, both roles."""
from __future__ import annotations

import json
import os
import threading

import numpy as np

from anypart.errors import FailedPrecondition, MissingWeights

MASK_THRESHOLD = 0.5  # probability above which a pixel belongs to the mask (both roles)
# A detection or part below the weights' calibrated score (their card's "calibration") is reported as a guess
# scored at this fraction of its score: below any acceptance threshold of 0.05 or more, so it is NOT_FOUND,
# while the message can still say how close it came.
GUESS_SCALE = 0.049  # (just under 0.05: a saturated guess, 1.0 x this, stays below the default threshold)
CAL_MIN_AREA_PX = 5  # the calibrated gate's smallest component on the detector's 128 x 96 map, pixels
# Scores of weights without a calibration (trained before it existed): every component is accepted.
UNCALIBRATED = {"detector_min_score": 0.0, "segmenter_min_score": 0.0}

WEIGHTS_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "weights")
MODEL_ID = "anypart/lite"


def weights_dir(override: str | None = None) -> str:
    return override or os.environ.get("ANYPART_LITE_DIR") or WEIGHTS_DIR


def weights_present(override: str | None = None) -> bool:
    d = weights_dir(override)
    return os.path.isfile(os.path.join(d, "lite.safetensors")) and os.path.isfile(os.path.join(d, "config.json"))


def weights_sha256(directory: str | None = None) -> str:
    """The SHA-256 (hex) of a weights folder's lite.safetensors: which weights a figure was measured with."""
    import hashlib

    h = hashlib.sha256()
    with open(os.path.join(weights_dir(directory), "lite.safetensors"), "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


class LiteModel:
    """The network and its text encoder; ``predict(role, inputs, prompts)`` -> mask probabilities."""

    def __init__(self, directory: str | None = None, threads: int | None = None):
        import torch
        from safetensors.torch import load_file

        from anypart.lite.net import LiteConfig, LiteNet
        from anypart.lite.text import shared_encoder
        from anypart.torch_utils import setup_torch

        d = weights_dir(directory)
        if not weights_present(d):
            raise MissingWeights("lite", MODEL_ID, f"the weights ship in the package ({WEIGHTS_DIR}); "
                                 "retrain with `anypart train lite` or set ANYPART_LITE_DIR")
        setup_torch(threads)
        with open(os.path.join(d, "config.json")) as f:
            self.card = json.load(f)
        self.config = LiteConfig.from_dict(self.card["config"])
        self.net = LiteNet(self.config)
        state = {k: v.float() if v.dtype.is_floating_point else v for k, v in load_file(os.path.join(d, "lite.safetensors")).items()}
        own = self.net.state_dict()
        missing, unexpected = sorted(set(own) - set(state)), sorted(set(state) - set(own))
        bad = [k for k in set(own) & set(state) if own[k].shape != state[k].shape]
        if missing or unexpected or bad:
            raise FailedPrecondition(f"lite weights in {d} do not match the network: missing {missing[:3]}, "
                                     f"unexpected {unexpected[:3]}, wrong shape {sorted(bad)[:3]}",
                                     reason="WEIGHTS_MISMATCH")
        self.net.load_state_dict(state, strict=True)
        self.calibration = {**UNCALIBRATED, **self.card.get("calibration", {})}
        self.sha256 = weights_sha256(d)
        self.net.eval()
        self.text = shared_encoder()
        self.torch = torch
        self.lock = threading.Lock()

    def predict(self, role: int, inputs: np.ndarray, prompts: list[str]) -> np.ndarray:
        """inputs (N, 5, H, W) float32 for N prompts -> (N, H, W) probabilities."""
        torch = self.torch
        t = torch.from_numpy(self.text.encode(prompts))
        with self.lock, torch.inference_mode():
            logits = self.net(torch.from_numpy(np.ascontiguousarray(inputs, np.float32)), t,
                              torch.full((len(prompts),), role, dtype=torch.long))
        return torch.sigmoid(logits[:, 0]).numpy()


def component_score(p: np.ndarray, min_area_px: int) -> float:
    """The detector's score of a probability map: the best connected component's mean probability (pixels above
    MASK_THRESHOLD, at least ``min_area_px``), 0 when there is none."""
    import cv2

    n, labels, stats, _ = cv2.connectedComponentsWithStats((p > MASK_THRESHOLD).astype(np.uint8), 8)
    best = 0.0
    for k in range(1, n):
        if stats[k][4] >= min_area_px:
            best = max(best, float(p[labels == k].mean()))
    return best


def mask_score(p: np.ndarray) -> float:
    """The segmenter's score of a probability map: the mean probability of its mask, 0 when it is empty."""
    m = p > MASK_THRESHOLD
    return float(p[m].mean()) if m.any() else 0.0


_SHARED: dict[str, LiteModel] = {}
_SHARED_LOCK = threading.Lock()


def shared_model(directory: str | None = None, threads: int | None = None) -> LiteModel:
    """One LiteModel per weights folder and process (a detector and a segmenter in one process share it)."""
    d = weights_dir(directory)
    with _SHARED_LOCK:
        if d not in _SHARED:
            _SHARED[d] = LiteModel(d, threads)
        return _SHARED[d]


class LiteBackendMixin:
    """What both lite backends share: the weights lookup, the shared model, and depth from the request."""

    default_model_id = MODEL_ID
    uses_depth = True  # the server passes the request's depth (DetectRequest / SegmentRequest .depth) when present
    # a small net on 128 x 96: a second torch thread costs more than it gives, and competes with the grasp
    # server's scene preparation on a 2-core machine (docs/benchmarks.md, Latency)
    preferred_threads = 1

    def weights_present(self) -> bool:
        return weights_present(self.options.get("local_dir"))

    def load(self) -> None:
        self.model = shared_model(self.options.get("local_dir"), self.threads)
        self.loaded = True

    def describe(self) -> dict:
        d = super().describe()
        if self.loaded:
            d["weights_sha256"] = self.model.sha256
        elif self.weights_present():
            d["weights_sha256"] = weights_sha256(self.options.get("local_dir"))
        return d
