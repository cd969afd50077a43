"""CLIPSeg (CIDAS/clipseg-rd64-refined) through HF transformers: a part prompt -> a thresholded mask.

Preprocessing is our own, matching CLIPSeg's ViT image processor (PIL bicubic resize to the model's
352 px square, scale to [0, 1], CLIP mean/std; tests compare it with ViTImageProcessorPil), so no
torchvision is needed.
"""
from __future__ import annotations

import numpy as np

from anypart import weights
from anypart.segmenter.base import SegmenterBackend

CLIP_MEAN = np.array([0.48145466, 0.4578275, 0.40821073], np.float32)
CLIP_STD = np.array([0.26862954, 0.26130258, 0.27577711], np.float32)


def preprocess(crop: np.ndarray, size: int) -> np.ndarray:
    """(1, 3, size, size) float32: PIL bicubic resize to a square, scale to [0, 1], CLIP normalisation."""
    from PIL import Image

    x = np.asarray(Image.fromarray(crop).resize((size, size), Image.BICUBIC), dtype=np.float32) / 255.0
    x = (x - CLIP_MEAN) / CLIP_STD
    return x.transpose(2, 0, 1)[None]


class CLIPSegBackend(SegmenterBackend):
    def __init__(self, name: str = "clipseg", model_id: str | None = None, device: str | None = None,
                 local_dir: str | None = None, threads: int | None = None, threshold: float = 0.4, **options):
        super().__init__(name, model_id or "CIDAS/clipseg-rd64-refined", device, **options)
        self.local_dir = local_dir
        self.threads = threads
        self.threshold = float(threshold)
        self._text_cache: dict[str, dict] = {}

    def weights_present(self) -> bool:
        return weights.resolve(self.name, self.model_id, self.local_dir) is not None

    def load(self) -> None:
        path = weights.require(self.name, self.model_id, self.local_dir)
        import torch
        from transformers import AutoTokenizer, CLIPSegForImageSegmentation

        from anypart.torch_utils import setup_torch

        self.device = setup_torch(self.threads, self.device)
        self.dtype = torch.float16 if self.device == "cuda" else torch.float32
        self.model = CLIPSegForImageSegmentation.from_pretrained(path, local_files_only=True,
                                                                 dtype=self.dtype).to(self.device).eval()
        self.tokenizer = AutoTokenizer.from_pretrained(path, local_files_only=True)
        self.size = int(self.model.config.vision_config.image_size)
        self.loaded = True

    def warmup(self) -> None:
        self.segment(np.zeros((32, 32, 3), np.uint8), "handle")

    def _text(self, part: str) -> dict:
        if part not in self._text_cache:
            tok = self.tokenizer([part], padding="max_length", max_length=77, truncation=True, return_tensors="pt")
            self._text_cache[part] = {k: v.to(self.device) for k, v in tok.items()}
        return self._text_cache[part]

    def probabilities(self, crop: np.ndarray, part: str) -> np.ndarray:
        """Per-pixel part probability at the crop's resolution."""
        import cv2
        import torch

        pix = torch.from_numpy(preprocess(crop, self.size)).to(self.device, self.dtype)
        with torch.inference_mode():
            logits = self.model(pixel_values=pix, **self._text(part)).logits
        prob = torch.sigmoid(logits.float()).reshape(logits.shape[-2], logits.shape[-1]).cpu().numpy()
        return cv2.resize(prob, (crop.shape[1], crop.shape[0]), interpolation=cv2.INTER_LINEAR)

    def segment(self, crop: np.ndarray, part: str, object_: str = "") -> tuple[np.ndarray, float]:
        prob = self.probabilities(crop, part)
        mask = prob >= self.threshold
        return mask, float(prob[mask].mean()) if mask.any() else float(prob.max())
