"""OmDet-Turbo (omlab/omdet-turbo-swin-tiny-hf) through transformers, without timm or torchvision.

The checkpoint's vision backbone is a timm Swin (``TimmBackbone``); timm and the model's processor both
need torchvision, which does not import beside torch 2.13 on these machines. So:

- the model is transformers' ``OmDetTurboForObjectDetection`` with its backbone module replaced by
  ``TimmSwinFeatures`` (the same network, parameter names and NHWC outputs; see timm_swin.py), and the
  checkpoint's weights loaded into it strictly: a missing or unexpected key is a load error, never a
  silently random layer;
- preprocessing is the checkpoint's own ``DetrImageProcessor`` settings through the PIL processor
  (640 x 640 resize, mean/std on 0-255 pixels); prompts are tokenised as ``OmDetTurboProcessor`` does
  (padding to 77, the task "Detect a, b."); the model's own LRU caches keep class and task embeddings
  per prompt, so the text tower runs once per new prompt;
- post-processing is ``OmDetTurboProcessor.post_process_grounded_object_detection`` re-written with a
  torch batched NMS (torchvision's is not available): sigmoid scores, top-k, threshold, class-wise NMS,
  boxes clipped to the image.
"""
from __future__ import annotations

import glob
import os

import numpy as np

from anypart.detection import Detection
from anypart.detector.backends.hf import HFDetector
from anypart.errors import FailedPrecondition


def box_iou(a, b):
    """IoU matrix of (N, 4) and (M, 4) corner boxes."""
    import torch

    area_a = (a[:, 2] - a[:, 0]).clamp(min=0) * (a[:, 3] - a[:, 1]).clamp(min=0)
    area_b = (b[:, 2] - b[:, 0]).clamp(min=0) * (b[:, 3] - b[:, 1]).clamp(min=0)
    lt = torch.maximum(a[:, None, :2], b[None, :, :2])
    rb = torch.minimum(a[:, None, 2:], b[None, :, 2:])
    inter = (rb - lt).clamp(min=0).prod(-1)
    return inter / (area_a[:, None] + area_b[None, :] - inter).clamp(min=1e-12)


def batched_nms(boxes, scores, labels, iou_threshold: float):
    """torchvision.ops.batched_nms: greedy NMS within each label; indices of kept boxes by score."""
    import torch

    if boxes.numel() == 0:
        return torch.zeros(0, dtype=torch.long)
    order = scores.argsort(descending=True)
    iou = box_iou(boxes[order], boxes[order])
    same = labels[order][:, None] == labels[order][None, :]
    suppress = (iou > iou_threshold) & same
    keep = torch.ones(len(order), dtype=torch.bool)
    for i in range(len(order)):
        if keep[i]:
            later = suppress[i].clone()
            later[: i + 1] = False
            keep &= ~later
    return order[keep]


def post_process(decoder_coord_logits, decoder_class_logits, num_classes: int, image_hw: tuple[int, int],
                 threshold: float = 0.0, nms_threshold: float = 0.5, max_num_det: int = 100):
    """One image's (boxes x0 y0 x1 y1 in pixels, scores, labels), as OmDetTurboProcessor computes them."""
    import torch

    boxes, logits = decoder_coord_logits, decoder_class_logits  # (Q, 4) cx cy w h in [0, 1]; (Q, C)
    scores = torch.sigmoid(logits)
    q, c = scores.shape
    labels_all = torch.arange(c).repeat(q)
    k = min(max_num_det, q * c)
    top, idx = scores.flatten().topk(k, sorted=False)
    labels = labels_all[idx]
    b = boxes.view(-1, 1, 4).repeat(1, c, 1).view(-1, 4)[idx]
    cx, cy, w, h = b.unbind(-1)
    b = torch.stack([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2], -1)
    b = b * torch.tensor([image_hw[1], image_hw[0]] * 2, dtype=b.dtype)
    ok = (top > threshold) & (labels < num_classes)
    b, top, labels = b[ok], top[ok], labels[ok]
    keep = batched_nms(b, top, labels, nms_threshold)
    b, top, labels = b[keep], top[keep], labels[keep]
    b[:, 0::2] = b[:, 0::2].clamp(0, image_hw[1])
    b[:, 1::2] = b[:, 1::2].clamp(0, image_hw[0])
    return b, top, labels


class _TimmBackbone:
    """Builds the stand-in for transformers' TimmBackbone: ``._backbone`` holds the timm-named network."""

    @staticmethod
    def build(backbone_config, timm_kwargs: dict):
        import torch
        from transformers.utils import ModelOutput

        from anypart.detector.backends.timm_swin import TimmSwinFeatures, parse_timm_name

        arch = parse_timm_name(backbone_config.backbone)
        for k in ("embed_dim", "depths", "num_heads", "window_size", "patch_size"):  # explicit sizes win
            if getattr(backbone_config, k, None) is not None:
                arch[k] = getattr(backbone_config, k)
        out_indices = tuple(getattr(backbone_config, "out_indices", None) or (1, 2, 3))

        class TimmBackbone(torch.nn.Module):
            def __init__(self):
                super().__init__()
                self._backbone = TimmSwinFeatures(
                    arch["embed_dim"], tuple(arch["depths"]), tuple(arch["num_heads"]), arch["patch_size"],
                    arch["window_size"], int(timm_kwargs.get("img_size", 224)), out_indices,
                    bool(timm_kwargs.get("always_partition", False)))

            def forward(self, pixel_values):
                return ModelOutput(feature_maps=tuple(self._backbone(pixel_values)))

        return TimmBackbone()


def build_model(cfg):
    """OmDetTurboForObjectDetection for a config whose backbone is timm's Swin, with random weights."""
    import copy

    from transformers import OmDetTurboForObjectDetection, SwinConfig

    build_cfg = copy.deepcopy(cfg)  # a minimal placeholder backbone, replaced right after construction
    build_cfg.backbone_config = SwinConfig(embed_dim=8, depths=[1, 1, 1, 1], num_heads=[1, 1, 1, 1],
                                           out_features=["stage2", "stage3", "stage4"])
    build_cfg.timm_kwargs = {}
    model = OmDetTurboForObjectDetection(build_cfg)
    model.config = cfg
    model.vision_backbone.vision_backbone = _TimmBackbone.build(cfg.backbone_config, cfg.timm_kwargs)
    return model


def load_state_dict(path: str) -> dict:
    """Every tensor of a checkpoint directory (safetensors, sharded or not; else pytorch_model.bin)."""
    import torch

    files = sorted(glob.glob(os.path.join(path, "*.safetensors")))
    if files:
        from safetensors.torch import load_file

        sd = {}
        for f in files:
            sd.update(load_file(f))
        return sd
    bins = sorted(glob.glob(os.path.join(path, "pytorch_model*.bin")))
    if not bins:
        raise FailedPrecondition(f"{path}: no model.safetensors or pytorch_model.bin", reason="MISSING_WEIGHTS")
    sd = {}
    for f in bins:
        sd.update(torch.load(f, map_location="cpu", weights_only=True))
    return sd


class OmDetTurboDetector(HFDetector):
    """Weights lookup, device set-up, warm-up and the prompt cache are the HF detectors'; loading,
    text encoding and post-processing are OmDet-Turbo's own."""

    def __init__(self, name: str = "omdet-turbo", model_id: str | None = None, device: str | None = None,
                 local_dir: str | None = None, threads: int | None = None, box_threshold: float = 0.0,
                 nms_threshold: float = 0.5, max_num_det: int = 100, **options):
        super().__init__(name, model_id or "omlab/omdet-turbo-swin-tiny-hf", device, local_dir=local_dir,
                         threads=threads, box_threshold=box_threshold, **options)
        self.nms_threshold, self.max_num_det = float(nms_threshold), int(max_num_det)

    def load(self) -> None:
        import torch
        from transformers import AutoTokenizer, DetrImageProcessorPil, OmDetTurboForObjectDetection

        path, cfg = self._open()
        if self.family != "omdet-turbo":
            raise FailedPrecondition(f"{self.model_id}: model type {self.family!r} is not 'omdet-turbo'")
        timm = getattr(cfg.backbone_config, "model_type", None) == "timm_backbone"
        if timm:  # the timm-named Swin in place of TimmBackbone, then the checkpoint's weights, strictly
            model = build_model(cfg)
            sd = load_state_dict(path)
            missing, unexpected = model.load_state_dict(sd, strict=False)
            if missing or unexpected:
                raise FailedPrecondition(
                    f"{self.model_id}: the checkpoint does not match the OmDet-Turbo model ({len(missing)} missing "
                    f"keys, e.g. {missing[:3]}; {len(unexpected)} unexpected, e.g. {unexpected[:3]})",
                    reason="WEIGHTS_MISMATCH")
        else:  # a transformers backbone: the library's own loading path
            model = OmDetTurboForObjectDetection.from_pretrained(path, local_files_only=True)
        self.dtype = torch.float16 if self.device == "cuda" else torch.float32
        self.model = model.to(self.device, self.dtype).eval()
        self.tokenizer = AutoTokenizer.from_pretrained(path, local_files_only=True)
        self.image_processor = DetrImageProcessorPil.from_pretrained(path, local_files_only=True)
        self.loaded = True

    def _text_inputs(self, prompts: list[str]) -> dict:
        """OmDetTurboProcessor's text encoding: the classes and the task "Detect a, b.", padded to 77."""
        import torch

        key = tuple(prompts)
        if key not in self._text_cache:
            kw = dict(padding="max_length", truncation=True, max_length=77, return_tensors="pt")
            task = self.tokenizer([f"Detect {', '.join(prompts)}."], **kw)
            classes = self.tokenizer(list(prompts), **kw)
            if len(self._text_cache) > 64:
                self._text_cache.clear()
            self._text_cache[key] = {
                "tasks_input_ids": task["input_ids"].to(self.device),
                "tasks_attention_mask": task["attention_mask"].to(self.device),
                "classes_input_ids": classes["input_ids"].to(self.device),
                "classes_attention_mask": classes["attention_mask"].to(self.device),
                "classes_structure": torch.tensor([len(prompts)], dtype=torch.long, device=self.device)}
        return self._text_cache[key]

    def detect(self, image: np.ndarray, prompts: list[str]) -> list[Detection]:
        import torch
        from PIL import Image

        h, w = image.shape[:2]
        pixels = self.image_processor(images=Image.fromarray(image), return_tensors="pt")["pixel_values"]
        with torch.inference_mode():
            out = self.model(pixel_values=pixels.to(self.device, self.dtype), **self._text_inputs(prompts))
        boxes, scores, labels = post_process(out.decoder_coord_logits[0].float().cpu(),
                                             out.decoder_class_logits[0].float().cpu(), len(prompts), (h, w),
                                             self.box_threshold, self.nms_threshold, self.max_num_det)
        return [Detection(tuple(float(v) for v in b), float(s), prompts[int(l)])
                for b, s, l in zip(boxes.tolist(), scores.tolist(), labels.tolist())]
