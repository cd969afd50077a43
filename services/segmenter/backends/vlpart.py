"""VLPart (facebookresearch/VLPart) through detectron2, when it is installed.

detectron2 is not on PyPI. Install steps (a machine with a CUDA toolchain and internet):

    pip install 'git+https://github.com/facebookresearch/detectron2.git'
    git clone https://github.com/facebookresearch/VLPart && pip install -e VLPart
    # weights from VLPart's release page, e.g. r50_pascalpart.pth / swinbase_cascade_pascalpart.pth
    export ANYPART_MODELS_DIR=/models   # put the .pth files at $ANYPART_MODELS_DIR/<backend name>.pth

Without detectron2 the server stays NOT_SERVING and every call answers FAILED_PRECONDITION saying so.
"""
from __future__ import annotations

import os

import numpy as np

from anypart.errors import FailedPrecondition, MissingWeights
from anypart.segmenter.base import SegmenterBackend

CONFIGS = {"vlpart-r50": "configs/pascal_part/r50_pascalpart.yaml",
           "vlpart-swinb": "configs/pascal_part/swinbase_cascade_pascalpart.yaml"}


class VLPartBackend(SegmenterBackend):
    def __init__(self, name: str = "vlpart-r50", model_id: str | None = None, device: str | None = None,
                 local_dir: str | None = None, threads: int | None = None, score_threshold: float = 0.3, **options):
        super().__init__(name, model_id, device, **options)
        self.local_dir = local_dir
        self.score_threshold = score_threshold

    def _weights_file(self) -> str | None:
        root = self.local_dir or os.environ.get("ANYPART_MODELS_DIR", "")
        path = os.path.join(root, f"{self.name}.pth") if root else ""
        return path if path and os.path.isfile(path) else None

    def weights_present(self) -> bool:
        return self._weights_file() is not None

    def load(self) -> None:
        try:
            import detectron2  # noqa: F401
            import vlpart  # noqa: F401
        except ImportError:
            raise FailedPrecondition(
                f"backend {self.name!r} needs detectron2 and VLPart, which are not installed (detectron2 is not on "
                "PyPI); see services/segmenter/backends/vlpart.py for the install steps, or serve another "
                "segmenter (--backend clipseg)", reason="MISSING_LIBRARY") from None
        weights_file = self._weights_file()
        if weights_file is None:
            raise MissingWeights(self.name, self.model_id, "Download the VLPart checkpoint from "
                                 "https://github.com/facebookresearch/VLPart (MODEL_ZOO) to "
                                 f"$ANYPART_MODELS_DIR/{self.name}.pth.")
        from detectron2.config import get_cfg
        from detectron2.engine import DefaultPredictor
        from vlpart.config import add_vlpart_config

        cfg = get_cfg()
        add_vlpart_config(cfg)
        cfg.merge_from_file(CONFIGS[self.name])
        cfg.MODEL.WEIGHTS = weights_file
        cfg.MODEL.DEVICE = self.device
        self.predictor = DefaultPredictor(cfg)
        self.loaded = True

    def segment(self, crop: np.ndarray, part: str, object_: str = "") -> tuple[np.ndarray, float]:
        # a one-class custom vocabulary, as VLPart's demo/predictor.py builds it (not run here: no detectron2)
        from vlpart.modeling.text_encoder.text_encoder import build_text_encoder  # noqa: F401
        from demo.predictor import get_clip_embeddings, reset_cls_test

        vocab = [f"{object_}:{part}" if object_ else part]
        reset_cls_test(self.predictor.model, get_clip_embeddings(vocab), len(vocab))
        out = self.predictor(crop[:, :, ::-1])["instances"].to("cpu")
        if len(out) == 0:
            return np.zeros(crop.shape[:2], bool), 0.0
        keep = out.scores.numpy() >= self.score_threshold
        if not keep.any():
            return np.zeros(crop.shape[:2], bool), float(out.scores.max())
        masks = out.pred_masks.numpy()[keep]
        return masks.any(axis=0), float(out.scores.numpy()[keep].max())
