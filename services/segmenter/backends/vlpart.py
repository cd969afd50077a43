"""VLPart (facebookresearch/VLPart) through detectron2, when it is installed.

detectron2 is not on PyPI and VLPart has no setup.py. Install steps (a machine with a CUDA toolchain
and internet):

    pip install 'git+https://github.com/facebookresearch/detectron2.git'
    git clone https://github.com/facebookresearch/VLPart /opt/VLPart
    pip install -r /opt/VLPart/requirements.txt          # its INSTALL.md: requirements only
    export VLPART_HOME=/opt/VLPart                       # the checkout: put on sys.path, configs resolved there
    # weights from VLPart's MODEL_ZOO.md, e.g. r50_pascalpart.pth, swinbase_cascade_lvis_paco_pascalpart_partimagenet.pth
    export ANYPART_MODELS_DIR=/models   # put the .pth files at $ANYPART_MODELS_DIR/<backend name>.pth

VLPart's configs name files relative to the checkout, so ``load`` makes the checkout the working
directory of this (single-backend) server process. The custom vocabulary follows VLPart's
demo/predictor.py: "a " + "object part" through VLPart's own CLIP RN50 text encoder (built once, each
vocabulary's D x C embedding cached), then ``reset_cls_test(model, embedding)`` (two arguments; it
adds the background column, normalises and sets ``zs_weight_inference``). The ``*-joint`` backends use
the LVIS + PACO + PascalPart + PartImageNet models (the broadest vocabulary).
Without detectron2 the server stays NOT_SERVING and every call answers FAILED_PRECONDITION saying so.
"""
from __future__ import annotations

import os
import sys
from collections import OrderedDict

import numpy as np

from anypart.errors import FailedPrecondition, MissingWeights
from anypart.segmenter.base import SegmenterBackend

CONFIGS = {"vlpart-r50": "configs/pascal_part/r50_pascalpart.yaml",
           "vlpart-swinb": "configs/pascal_part/swinbase_cascade_pascalpart.yaml",
           "vlpart-r50-joint": "configs/joint/r50_lvis_paco_pascalpart_partimagenet.yaml",
           "vlpart-swinb-joint": "configs/joint/swinbase_cascade_lvis_paco_pascalpart_partimagenet.yaml"}
MAX_VOCAB_CACHE = 256  # vocabularies whose text embedding is kept


class VLPartBackend(SegmenterBackend):
    def __init__(self, name: str = "vlpart-r50", model_id: str | None = None, device: str | None = None,
                 local_dir: str | None = None, threads: int | None = None, score_threshold: float = 0.3, **options):
        super().__init__(name, model_id, device, **options)
        self.local_dir = local_dir
        self.score_threshold = score_threshold
        self.home = options.get("vlpart_home") or os.environ.get("VLPART_HOME", "")
        self._embeddings: OrderedDict[tuple, object] = OrderedDict()

    def _weights_file(self) -> str | None:
        root = self.local_dir or os.environ.get("ANYPART_MODELS_DIR", "")
        path = os.path.join(root, f"{self.name}.pth") if root else ""
        return path if path and os.path.isfile(path) else None

    def weights_present(self) -> bool:
        return self._weights_file() is not None

    def load(self) -> None:
        if self.home and self.home not in sys.path:
            sys.path.insert(0, self.home)  # VLPart has no setup.py: its modules import from the checkout
        try:
            import detectron2  # noqa: F401
            import vlpart  # noqa: F401
        except ImportError:
            raise FailedPrecondition(
                f"backend {self.name!r} needs detectron2 and VLPart, which are not installed (detectron2 is not on "
                "PyPI) or VLPART_HOME is not its checkout; see services/segmenter/backends/vlpart.py for the "
                "install steps, or serve another segmenter (--backend lite)", reason="MISSING_LIBRARY") from None
        weights_file = self._weights_file()
        if weights_file is None:
            raise MissingWeights(self.name, self.model_id, "Download the VLPart checkpoint from "
                                 "https://github.com/facebookresearch/VLPart (MODEL_ZOO) to "
                                 f"$ANYPART_MODELS_DIR/{self.name}.pth.")
        from detectron2.config import get_cfg
        from detectron2.engine import DefaultPredictor
        from vlpart.config import add_vlpart_config
        from vlpart.modeling.text_encoder.text_encoder import build_text_encoder

        if self.home:
            os.chdir(self.home)  # its configs and metadata paths are relative to the checkout
        cfg = get_cfg()
        add_vlpart_config(cfg)
        cfg.merge_from_file(CONFIGS[self.name])
        cfg.MODEL.WEIGHTS = weights_file
        cfg.MODEL.DEVICE = self.device
        self.predictor = DefaultPredictor(cfg)
        self.text_encoder = build_text_encoder(pretrain=True)  # CLIP RN50's text tower (1024-d), once
        self.text_encoder.eval()
        self.loaded = True

    def embeddings(self, vocabulary: list[str]):
        """The D x C text embedding of a vocabulary as VLPart's demo builds it ("a " + name, ':' -> ' '), cached."""
        key = tuple(vocabulary)
        if key not in self._embeddings:
            texts = ["a " + x.lower().replace(":", " ") for x in vocabulary]
            self._embeddings[key] = self.text_encoder(texts).detach().permute(1, 0).contiguous().cpu()
            while len(self._embeddings) > MAX_VOCAB_CACHE:
                self._embeddings.popitem(last=False)
        self._embeddings.move_to_end(key)
        return self._embeddings[key]

    def segment(self, crop: np.ndarray, part: str, object_: str = "") -> tuple[np.ndarray, float]:
        from demo.predictor import reset_cls_test  # from the checkout (VLPART_HOME on sys.path)

        vocab = [f"{object_}:{part}" if object_ else part]  # a one-class custom vocabulary
        reset_cls_test(self.predictor.model, self.embeddings(vocab))
        out = self.predictor(crop[:, :, ::-1])["instances"].to("cpu")
        if len(out) == 0:
            return np.zeros(crop.shape[:2], bool), 0.0
        keep = out.scores.numpy() >= self.score_threshold
        if not keep.any():
            return np.zeros(crop.shape[:2], bool), float(out.scores.max())
        masks = out.pred_masks.numpy()[keep]
        return masks.any(axis=0), float(out.scores.numpy()[keep].max())
