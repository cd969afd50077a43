"""The region segmenter's head: scores an object's class-agnostic regions against a part prompt.

Input: the regions' features (:mod:`anypart.lite.regions`, R x N_FEATURES, padded to MAX_REGIONS) and the
prompt's 384-d sentence embedding. Each region is encoded alone, then told about its object (the mean and
max of every region's code: one round of set pooling), then scored against the prompt (its projection and
its product with the region's code). Output: one logit per region (padding ignored by the caller).
"""
from __future__ import annotations

import threading
from dataclasses import asdict, dataclass

import torch
from torch import nn

# which regions form the part, with or without a grouping head (the head's own rule is ACCEPT_PROB / ACCEPT_REL)
from anypart.lite.groupnet import ACCEPT_PROB, ACCEPT_REL, accept_regions  # noqa: F401 (the constants re-exported)

MAX_REGIONS = 48  # regions scored per crop (the first in label order when a crop has more; the rest score 0)


@dataclass(frozen=True)
class PartNetConfig:
    n_features: int = 30  # region features (anypart.lite.regions.N_FEATURES)
    text_dim: int = 384  # the sentence encoder's embedding size
    hidden: int = 96  # width of the region code and the text projection

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "PartNetConfig":
        return cls(**d)


class PartNet(nn.Module):
    def __init__(self, config: PartNetConfig | None = None):
        super().__init__()
        self.config = cfg = config or PartNetConfig()
        h = cfg.hidden
        self.norm = nn.LayerNorm(cfg.n_features)
        self.enc = nn.Sequential(nn.Linear(cfg.n_features, h), nn.ReLU(), nn.Linear(h, h), nn.ReLU())
        self.ctx = nn.Sequential(nn.Linear(3 * h, h), nn.ReLU())
        self.text = nn.Sequential(nn.Linear(cfg.text_dim, h), nn.ReLU(), nn.Linear(h, h))
        self.head = nn.Sequential(nn.Linear(3 * h, h), nn.ReLU(), nn.Linear(h, 1))

    def forward(self, feats: torch.Tensor, valid: torch.Tensor, text: torch.Tensor) -> torch.Tensor:
        """feats (B, R, F), valid (B, R) bool, text (B, 384) -> (B, R) logits."""
        z = self.enc(self.norm(feats))
        v = valid[..., None].to(z.dtype)
        n = v.sum(1).clamp(min=1.0)
        mean = (z * v).sum(1) / n
        mx = torch.where(valid[..., None], z, torch.full_like(z, -1e4)).max(1).values
        mx = torch.where(valid.any(1, keepdim=True), mx, torch.zeros_like(mx))
        z = self.ctx(torch.cat([z, mean[:, None].expand_as(z), mx[:, None].expand_as(z)], -1))
        t = self.text(text)[:, None].expand_as(z)
        return self.head(torch.cat([z, t, z * t], -1))[..., 0]


# ------------------------------------------------------------------------------------------ serving
# the heads' files, where they are and their hashes: torch-free, so the model catalogue reads them without torch
from anypart.lite.head_files import (CARD_FILE, OBJECT_CARD_FILE, OBJECT_WEIGHTS_FILE, WEIGHTS_FILE,  # noqa: E402,F401
                                     weights_present, weights_sha256)

MODEL_ID = "anypart/lite-regions"


def part_weights_sha256(directory: str | None = None) -> str:
    """What the part segmenter serves from a weights folder: the part head's SHA-256, and "+" the grouping
    head's where ``groupnet.*`` lie beside it (as :attr:`PartModel.sha256`)."""
    from anypart.lite.groupnet import GROUP_CARD_FILE, GROUP_WEIGHTS_FILE

    sha = weights_sha256(directory)
    if weights_present(directory, (GROUP_WEIGHTS_FILE, GROUP_CARD_FILE)):
        sha += "+" + weights_sha256(directory, GROUP_WEIGHTS_FILE)
    return sha


def load_state(net: nn.Module, path: str, what: str) -> None:
    """Load a float16/float32 safetensors file into ``net`` strictly: a missing, unexpected or mis-shaped tensor
    is a FailedPrecondition naming the first of them."""
    from safetensors.torch import load_file

    from anypart.errors import FailedPrecondition

    state = {k: v.float() if v.dtype.is_floating_point else v for k, v in load_file(path).items()}
    own = net.state_dict()
    missing, unexpected = sorted(set(own) - set(state)), sorted(set(state) - set(own))
    bad = sorted(k for k in set(own) & set(state) if own[k].shape != state[k].shape)
    if missing or unexpected or bad:
        raise FailedPrecondition(f"{what} weights {path} do not match the network: missing {missing[:3]}, "
                                 f"unexpected {unexpected[:3]}, wrong shape {bad[:3]}", reason="WEIGHTS_MISMATCH")
    net.load_state_dict(state, strict=True)


class HeadModel:
    """A trained head with its card (strict load, sha256, calibrated ``min_score``); ``score(features, prompt)``."""

    files = (WEIGHTS_FILE, CARD_FILE)
    role = "segmenter"  # the card's calibration key: "<role>_min_score"
    retrain = "anypart train parts"

    def __init__(self, directory: str | None = None, threads: int | None = None):
        import json
        import os
        import threading

        from anypart.errors import MissingWeights
        from anypart.lite.model import weights_dir
        from anypart.lite.text import shared_encoder
        from anypart.torch_utils import setup_torch

        d = weights_dir(directory)
        if not weights_present(d, self.files):
            raise MissingWeights("lite-regions", MODEL_ID, f"{self.files[0]} ships in the package ({d}); retrain "
                                 f"with `{self.retrain}` or set ANYPART_LITE_DIR")
        setup_torch(threads)
        with open(os.path.join(d, self.files[1])) as f:
            self.card = json.load(f)
        self.net = PartNet(PartNetConfig.from_dict(self.card["config"]))
        load_state(self.net, os.path.join(d, self.files[0]), "lite-regions")
        self.net.eval()
        self.min_score = float(self.card.get("calibration", {}).get(f"{self.role}_min_score", 0.0))
        self.sha256 = weights_sha256(d, self.files[0])
        self.text = shared_encoder()
        self.lock = threading.Lock()

    def vocabulary(self):
        """The embeddings of every prompt the head trained on (its card's ``prompts``), encoded once."""
        from anypart.errors import FailedPrecondition

        if getattr(self, "_vocabulary", None) is None:
            prompts = self.card.get("prompts")
            if not prompts:
                raise FailedPrecondition(f"these {MODEL_ID} weights' card lists no training prompts, so a prompt cannot "
                                         f"be snapped to them: retrain with `{self.retrain}`", reason="NO_VOCABULARY")
            self._vocabulary = self.text.encode_many(list(prompts))
        return self._vocabulary

    def reads(self, prompt: str) -> bool:
        """Whether the prompt names an object the way the head was trained to read: exactly one of its card's
        training types' names (``anypart.lite.vocabulary.type_names``), with or without colour words ("the mug" or
        "mugs" are not read). A name it never read moves its answer as an absent object's would
        (docs/results/perception/objnet_candidate): the detector leaves such prompts to the dense network, the part
        segmenter (``prompt_words=read``) reads the part word alone."""
        if getattr(self, "_names", None) is None:
            from anypart.lite.vocabulary import type_names

            types = self.card.get("training_types")
            if not types:
                from anypart.errors import FailedPrecondition

                raise FailedPrecondition(f"this {MODEL_ID} head's card lists no training types, so which names it "
                                         f"read is unknown: retrain with `{self.retrain}`", reason="NO_VOCABULARY")
            self._names = {n.lower() for t in types for n in type_names(t)}
        from anypart.lite.text import without_colours

        return without_colours(prompt).lower() in self._names

    def score(self, features, prompt: str, limit: int = MAX_REGIONS, snap: tuple[int, float] | None = None):
        """Probabilities (R,) of one input's regions or proposals (features (R, F)) for a prompt; at most
        ``limit`` scored, the rest 0. ``snap`` (k, tau): the prompt read through its k nearest training prompts
        (:func:`anypart.lite.text.snap`)."""
        import numpy as np

        r = len(features)
        k = min(r, limit)
        features = np.asarray(features)[:, :self.net.config.n_features]  # a head reads its card's features
        out = np.zeros(r, np.float32)
        if k == 0:
            return out
        f = torch.zeros(1, k, features.shape[1])
        f[0] = torch.from_numpy(np.asarray(features[:k], np.float32))
        valid = torch.ones(1, k, dtype=torch.bool)
        e = self.text.encode([prompt])
        if snap is not None:
            from anypart.lite.text import snap as snap_to

            e = snap_to(e, self.vocabulary(), *snap)
        t = torch.from_numpy(e)
        with self.lock, torch.inference_mode():
            out[:k] = torch.sigmoid(self.net(f, valid, t))[0].numpy()
        return out


class PartModel(HeadModel):
    """The part head; ``segment(crop, depth, prompt)`` -> (mask at the crop's size, score, passed the gate).
    With ``groupnet.*`` beside its weights (:mod:`anypart.lite.groupnet`), the part's regions are grown from the
    best one by the grouping head's rule; ``sha256`` then names both files ("<part head>+<grouping head>")."""

    def __init__(self, directory: str | None = None, threads: int | None = None):
        from anypart.lite.groupnet import GROUP_CARD_FILE, GROUP_WEIGHTS_FILE
        from anypart.lite.model import weights_dir

        super().__init__(directory, threads)
        # the gate of a request read by its part word alone (calibrated on such readings; older cards: the one gate)
        self.min_score_part_word = float(self.card.get("calibration", {}).get("segmenter_min_score_part_word",
                                                                             self.min_score))
        d = weights_dir(directory)
        self.group = GroupModel(d) if weights_present(d, (GROUP_WEIGHTS_FILE, GROUP_CARD_FILE)) else None
        if self.group is not None:
            self.sha256 = part_weights_sha256(d)  # "<part head>+<grouping head>"

    def segment(self, crop, depth, prompt: str | list[str], seed: int = 0, snap: tuple[int, float] | None = None,
                grouping: bool = True, min_score: float | None = None):
        """``prompt``: one prompt, or several readings of one request ("kettle handle", "handle") whose region
        probabilities are averaged before the gate; ``snap``: see :meth:`score`; ``grouping``: False serves the
        part head's own accept rule even where a grouping head is present; ``min_score``: the gate (default the
        card's calibrated one)."""
        import numpy as np

        from anypart.lite.regions import paste, propose

        reg = propose(crop, depth, seed=seed, n_features=self.net.config.n_features)
        texts = [prompt] if isinstance(prompt, str) else list(prompt)
        p = np.mean([self.score(reg.features, t, snap=snap) for t in texts], axis=0) if len(reg.features) \
            else np.zeros(0, np.float32)
        best = float(p.max()) if len(p) else 0.0
        if best < (self.min_score if min_score is None else min_score) or best <= 0.0:
            return np.zeros(crop.shape[:2], bool), best, False
        if grouping and self.group is not None:
            k = min(len(p), MAX_REGIONS)  # the regions the part head scored (the rest score 0)
            accept = np.zeros(len(p), bool)
            accept[:k] = self.group.accept(p[:k], reg.features[:k])
        else:
            accept = accept_regions(p, None)  # the part head's own rule
        mask = paste(reg, accept, crop.shape[:2])
        return mask, float(p[accept].mean()), True


class GroupModel:
    """The trained pair head with its card (strict load, sha256, the accept rule the folds chose)."""

    def __init__(self, directory: str):
        import json
        import os

        from anypart.lite.groupnet import GROUP_CARD_FILE, GROUP_WEIGHTS_FILE, RULES, GroupNet, GroupNetConfig

        with open(os.path.join(directory, GROUP_CARD_FILE)) as f:
            self.card = json.load(f)
        self.net = GroupNet(GroupNetConfig.from_dict(self.card["config"]))
        load_state(self.net, os.path.join(directory, GROUP_WEIGHTS_FILE), "lite-regions grouping")
        self.net.eval()
        chosen = self.card.get("rule", {})
        self.rule = str(chosen.get("name", "rule"))
        self.threshold = float(chosen.get("threshold", 0.5))
        self.mix_weight = float(chosen.get("mix_weight", 0.5))
        if self.rule not in RULES:
            from anypart.errors import FailedPrecondition

            raise FailedPrecondition(f"{GROUP_CARD_FILE} names rule {self.rule!r}, not one of {RULES}",
                                     reason="WEIGHTS_MISMATCH")
        self.sha256 = weights_sha256(directory, GROUP_WEIGHTS_FILE)

    def affinity(self, features):
        """(R, R) same-part probabilities of one object's regions (features (R, F), R <= MAX_REGIONS)."""
        import numpy as np

        features = np.asarray(features, np.float32)[:, :self.net.config.n_features]
        r = len(features)
        if r == 0:
            return np.zeros((0, 0), np.float32)
        with torch.inference_mode():
            f = torch.from_numpy(np.ascontiguousarray(features))[None]
            return torch.sigmoid(self.net(f, torch.ones(1, r, dtype=torch.bool)))[0].numpy()

    def accept(self, p, features):
        """The regions of the part by the card's rule (``p``: the part head's probabilities of those regions)."""
        from anypart.lite.groupnet import accept_regions

        return accept_regions(p, self.affinity(features) if self.rule != "rule" else None, self.rule,
                              self.threshold, self.mix_weight)


class ObjectModel(HeadModel):
    """The object head; ``detect(proposals, prompt, dense)`` -> [(box, probability)] per above-plane proposal
    and whether the best passed the calibrated gate. Its card names the dense lite weights it was trained to
    read (``dense_weights_sha256``); :meth:`check_dense` refuses others."""

    files = (OBJECT_WEIGHTS_FILE, OBJECT_CARD_FILE)
    role = "detector"
    retrain = "anypart train objects"

    def check_dense(self, sha256: str) -> None:
        """FailedPrecondition unless ``sha256`` is the dense lite weights' hash the head was trained on."""
        from anypart.errors import FailedPrecondition

        want = self.card.get("dense_weights_sha256")
        if want and want != sha256:
            raise FailedPrecondition(f"the lite-regions object head was trained on dense lite weights {want[:12]}, "
                                     f"these are {sha256[:12]}: retrain with `anypart train objects`",
                                     reason="WEIGHTS_MISMATCH")

    def detect(self, proposals, prompt: str, dense=None):
        """``dense``: the dense lite network's detector map for the prompt (a feature; None: zeros)."""
        from anypart.lite.proposals import MAX_PROPOSALS, prompt_features

        p = self.score(prompt_features(proposals, prompt, dense), prompt, limit=MAX_PROPOSALS)
        best = float(p.max()) if len(p) else 0.0
        return [(tuple(float(v) for v in proposals.boxes[i]), float(p[i])) for i in range(proposals.n)], \
            bool(best >= self.min_score and best > 0.0)


_SHARED: dict = {}
_SHARED_LOCK = threading.Lock()


def shared_head(model_cls, directory: str | None = None, threads: int | None = None):
    """One loaded head of a kind (PartModel, ObjectModel) per weights folder and process."""
    from anypart.lite.model import weights_dir

    key = (model_cls.__name__, weights_dir(directory))
    with _SHARED_LOCK:
        if key not in _SHARED:
            _SHARED[key] = model_cls(key[1], threads)
        return _SHARED[key]
