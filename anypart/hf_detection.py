"""Zero-shot detectors through HF transformers: OWLv2, OWL-ViT, Grounding DINO (and any model of those families).

Loading is offline first (a local directory, $ANYPART_MODELS_DIR, or the HF cache); missing weights
raise MissingWeights naming the model id and the download command. Preprocessing uses the PIL image
processors (the torchvision-backed "fast" ones do not import beside torch 2.13 here).
OWLv2 pads images to a square at the bottom/right, so its boxes are mapped back with the padded size.

Text embeddings are cached per prompt list: for OWLv2 / OWL-ViT the text tower runs once per new prompt
and each request runs only the image tower and the heads (the model's own ``image_embedder``,
``class_predictor`` and ``box_predictor``: the same computation as its ``forward``, tested). Grounding
DINO fuses text and image inside its encoder, so only its tokens are cached.

On the floor because two services run it: the detector service serves it (``anypart.detector.backends.hf``,
this class under the detector's backend contract) and the segmenter's grounded-SAM runs it inside the
object's crop. It is a ``Backend`` (the lifecycle) whose ``detect`` answers as a detector backend does.
"""
from __future__ import annotations

import numpy as np

from anypart import weights
from anypart.backend import Backend
from anypart.detection import Detection
from anypart.errors import FailedPrecondition

SUPPORTED = ("owlv2", "owlvit", "grounding-dino")
# OmDet-Turbo has its own adapter (backends/omdet.py: a timm-free Swin backbone and its own processing)
UNSUPPORTED = {"omdet-turbo": "OmDet-Turbo checkpoints are served by the omdet-turbo backend: "
                              "`anypart serve detector --backend omdet-turbo --model-dir DIR`"}


class HFZeroShotDetector(Backend):
    stage = "detector"

    def __init__(self, name: str, model_id: str | None = None, device: str | None = None,
                 local_dir: str | None = None, threads: int | None = None, box_threshold: float = 0.0, **options):
        super().__init__(name, model_id or name, device, **options)
        self.local_dir = local_dir
        self.threads = threads
        self.box_threshold = float(box_threshold)
        self._text_cache: dict[tuple[str, ...], dict] = {}
        self._query_cache: dict[tuple[str, ...], tuple] = {}
        self.text_tower_calls = 0  # how often the text tower ran (the cache's hit rate, in tests and metrics)

    def weights_present(self) -> bool:
        return weights.resolve(self.name, self.model_id, self.local_dir) is not None

    def _open(self):
        """The weights' directory and config (offline), with torch set up for this server's device."""
        path = weights.require(self.name, self.model_id, self.local_dir)
        from transformers import AutoConfig

        from anypart.torch_utils import setup_torch

        self.device = setup_torch(self.threads, self.device)
        cfg = AutoConfig.from_pretrained(path, local_files_only=True)
        self.family = cfg.model_type
        return path, cfg

    def load(self) -> None:
        import torch
        from transformers import AutoModelForZeroShotObjectDetection, AutoTokenizer

        path, cfg = self._open()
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
        self._query_cache.clear()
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

    def _query_embeds(self, prompts: list[str]):
        """OWL query embeddings (1, Q, D), L2-normalised as in the model's forward, and the query mask (1, Q)."""
        import torch

        key = tuple(prompts)
        if key not in self._query_cache:
            text = self._text_inputs(prompts)
            tower = getattr(self.model, self.family)  # Owlv2Model / OwlViTModel
            with torch.inference_mode():
                out = tower.get_text_features(input_ids=text["input_ids"], attention_mask=text["attention_mask"])
            emb = out.pooler_output if hasattr(out, "pooler_output") else out
            emb = emb / torch.linalg.norm(emb, ord=2, dim=-1, keepdim=True)
            self.text_tower_calls += 1
            if len(self._query_cache) > 64:
                self._query_cache.clear()
            self._query_cache[key] = (emb[None], (text["input_ids"][:, 0] > 0)[None])
        return self._query_cache[key]

    def _owl_forward(self, pixels, prompts: list[str]):
        """What ``Owl*ForObjectDetection.forward`` computes, with the text side taken from the cache."""
        import torch
        from transformers.modeling_outputs import ModelOutput

        query_embeds, query_mask = self._query_embeds(prompts)
        with torch.inference_mode():
            feature_map = self.model.image_embedder(pixel_values=pixels)[0]
            b, h, w, d = feature_map.shape
            feats = feature_map.reshape(b, h * w, d)
            logits = self.model.class_predictor(feats, query_embeds, query_mask)[0]
            boxes = self.model.box_predictor(feats, feature_map)
        return ModelOutput(logits=logits, pred_boxes=boxes)

    def detect(self, image: np.ndarray, prompts: list[str]) -> list[Detection]:
        """Boxes for the prompts on an RGB uint8 H x W x 3 image, in original pixels (any order, not clipped)."""
        import torch
        from PIL import Image

        h, w = image.shape[:2]
        pil = Image.fromarray(image)
        pixels = self.image_processor(images=pil, return_tensors="pt")["pixel_values"].to(self.device, self.dtype)
        if self.family in ("owlv2", "owlvit"):
            out = self._owl_forward(pixels, prompts)
        else:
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
