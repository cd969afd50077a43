"""Zero-shot detectors through HF transformers: OWLv2, OWL-ViT, Grounding DINO (and any model of those families).

Loading is offline first (a local directory, $ANYPART_MODELS_DIR, or the HF cache); missing weights
raise MissingWeights naming the model id and the download command. Preprocessing uses the PIL image
processors (the torchvision-backed "fast" ones do not import beside torch 2.13 here).
OWLv2 pads images to a square at the bottom/right, so its boxes are mapped back with the padded size.
"""
from __future__ import annotations

import numpy as np

from anypart import weights
from anypart.detector.base import Detection, DetectorBackend
from anypart.errors import FailedPrecondition

SUPPORTED = ("owlv2", "owlvit", "grounding-dino")
# OmDet-Turbo's checkpoint uses a timm Swin backbone (config backbone "timm_backbone") and its processor
# uses torchvision's NMS; timm and torchvision do not import beside torch 2.13 on these machines.
UNSUPPORTED = {"omdet-turbo": "OmDet-Turbo needs timm (its Swin backbone) and torchvision (its processor), which do "
                              "not import beside torch 2.13.0 here; serve it where torchvision works, or pick "
                              "another detector"}


class HFZeroShotDetector(DetectorBackend):
    def __init__(self, name: str, model_id: str | None = None, device: str | None = None,
                 local_dir: str | None = None, threads: int | None = None, box_threshold: float = 0.0, **options):
        super().__init__(name, model_id or name, device, **options)
        self.local_dir = local_dir
        self.threads = threads
        self.box_threshold = float(box_threshold)
        self._text_cache: dict[tuple[str, ...], dict] = {}

    def weights_present(self) -> bool:
        return weights.resolve(self.name, self.model_id, self.local_dir) is not None

    def load(self) -> None:
        path = weights.require(self.name, self.model_id, self.local_dir)
        import torch
        from transformers import AutoConfig, AutoModelForZeroShotObjectDetection, AutoTokenizer

        from anypart.torch_utils import setup_torch

        self.device = setup_torch(self.threads, self.device)
        cfg = AutoConfig.from_pretrained(path, local_files_only=True)
        self.family = cfg.model_type
        if self.family in UNSUPPORTED:
            raise FailedPrecondition(f"{self.model_id}: {UNSUPPORTED[self.family]}", reason="MISSING_LIBRARY")
        if self.family not in SUPPORTED:
            raise FailedPrecondition(f"{self.model_id}: model type {self.family!r} is not one of {SUPPORTED}")
        self.dtype = torch.float16 if self.device == "cuda" else torch.float32
        self.model = AutoModelForZeroShotObjectDetection.from_pretrained(
            path, local_files_only=True, dtype=self.dtype).to(self.device).eval()
        self.tokenizer = AutoTokenizer.from_pretrained(path, local_files_only=True)
        if self.family == "owlv2":
            from transformers import Owlv2ImageProcessorPil as P
        elif self.family == "owlvit":
            from transformers import OwlViTImageProcessorPil as P
        else:
            from transformers import GroundingDinoImageProcessorPil as P
        self.image_processor = P.from_pretrained(path, local_files_only=True)
        self.loaded = True

    def warmup(self) -> None:
        self.detect(np.zeros((64, 64, 3), np.uint8), ["object"])

    def unload(self) -> None:
        self.model = None
        self._text_cache.clear()
        self.loaded = False

    def _text_inputs(self, prompts: list[str]) -> dict:
        """Tokenised prompts, cached per prompt list (the same prompts arrive request after request)."""
        key = tuple(prompts)
        if key not in self._text_cache:
            if self.family == "grounding-dino":
                text = ". ".join(p.lower() for p in prompts) + "."
                tok = self.tokenizer([text], return_tensors="pt")
            else:
                max_len = getattr(self.model.config.text_config, "max_position_embeddings", 16)
                tok = self.tokenizer(prompts, padding="max_length", max_length=max_len, truncation=True,
                                     return_tensors="pt")
            if len(self._text_cache) > 64:
                self._text_cache.clear()
            self._text_cache[key] = {k: v.to(self.device) for k, v in tok.items()}
        return self._text_cache[key]

    def detect(self, image: np.ndarray, prompts: list[str]) -> list[Detection]:
        import torch
        from PIL import Image

        h, w = image.shape[:2]
        pil = Image.fromarray(image)
        pixels = self.image_processor(images=pil, return_tensors="pt")["pixel_values"].to(self.device, self.dtype)
        text = self._text_inputs(prompts)
        with torch.inference_mode():
            out = self.model(pixel_values=pixels, **text)
        if self.family == "grounding-dino":
            from transformers import GroundingDinoProcessor

            proc = GroundingDinoProcessor(image_processor=self.image_processor, tokenizer=self.tokenizer)
            res = proc.post_process_grounded_object_detection(
                out, text["input_ids"], threshold=self.box_threshold, text_threshold=self.box_threshold,
                target_sizes=[(h, w)])[0]
            labels = res.get("text_labels") or res.get("labels")
            return [Detection(tuple(float(v) for v in b), float(s), _match_prompt(str(l), prompts))
                    for b, s, l in zip(res["boxes"].tolist(), res["scores"].tolist(), labels)]
        side = (max(h, w), max(h, w)) if self.family == "owlv2" else (h, w)  # OWLv2 pads to a square
        res = self.image_processor.post_process_object_detection(out, threshold=self.box_threshold,
                                                                 target_sizes=[side])[0]
        return [Detection(tuple(float(v) for v in b), float(s), prompts[int(l)])
                for b, s, l in zip(res["boxes"].tolist(), res["scores"].tolist(), res["labels"].tolist())]


def _match_prompt(label: str, prompts: list[str]) -> str:
    for p in prompts:
        if p.lower() in label.lower() or label.lower() in p.lower():
            return p
    return prompts[0]
