"""Grounded SAM: an open-vocabulary detector run on the crop with the part prompt; its best box prompts
SAM (transformers ``SamModel``) for the part's mask.

Preprocessing uses ``SamImageProcessorPil`` (no torchvision); the box is mapped to SAM's resized
frame here (the processor that would do it, SamProcessor, needs torchvision on these machines).
"""
from __future__ import annotations

import numpy as np

from anypart import weights
from anypart.detector.backends.hf import HFZeroShotDetector
from anypart.segmenter.base import SegmenterBackend


class GroundedSamBackend(SegmenterBackend):
    def __init__(self, name: str = "grounded-sam", model_id: str | None = None, device: str | None = None,
                 local_dir: str | None = None, threads: int | None = None, detector: str = "owlv2-b16-ensemble",
                 detector_model_id: str | None = None, detector_dir: str | None = None, box_threshold: float = 0.05,
                 **options):
        super().__init__(name, model_id or "facebook/sam-vit-base", device, **options)
        self.local_dir = local_dir
        self.threads = threads
        self.box_threshold = float(box_threshold)
        from anypart.detector.registry import DETECTOR_BACKENDS

        entry_id = detector_model_id or (DETECTOR_BACKENDS.entry(detector).model_id if detector else None)
        self.detector = HFZeroShotDetector(detector, entry_id, device, local_dir=detector_dir, threads=threads)

    def weights_present(self) -> bool:
        return weights.resolve(self.name, self.model_id, self.local_dir) is not None and self.detector.weights_present()

    def load(self) -> None:
        path = weights.require(self.name, self.model_id, self.local_dir)
        self.detector.load()
        import torch
        from transformers import SamImageProcessorPil, SamModel

        from anypart.torch_utils import setup_torch

        self.device = setup_torch(self.threads, self.device)
        self.dtype = torch.float16 if self.device == "cuda" else torch.float32
        self.sam = SamModel.from_pretrained(path, local_files_only=True, dtype=self.dtype).to(self.device).eval()
        self.processor = SamImageProcessorPil.from_pretrained(path, local_files_only=True)
        self.loaded = True

    def warmup(self) -> None:
        self.segment(np.zeros((48, 64, 3), np.uint8), "handle", "mug")

    def mask_for_box(self, crop: np.ndarray, box) -> tuple[np.ndarray, float]:
        """SAM's mask (crop resolution) for a box (x0, y0, x1, y1) in crop pixels, and its IoU score."""
        import torch

        inp = self.processor(images=crop, return_tensors="pt")
        (oh, ow), (rh, rw) = inp["original_sizes"][0].tolist(), inp["reshaped_input_sizes"][0].tolist()
        sx, sy = rw / ow, rh / oh
        boxes = torch.tensor([[[box[0] * sx, box[1] * sy, box[2] * sx, box[3] * sy]]], dtype=self.dtype,
                             device=self.device)
        with torch.inference_mode():
            out = self.sam(pixel_values=inp["pixel_values"].to(self.device, self.dtype), input_boxes=boxes,
                           multimask_output=False)
        masks = self.processor.post_process_masks(out.pred_masks.float().cpu(), inp["original_sizes"],
                                                  inp["reshaped_input_sizes"])
        return masks[0][0, 0].numpy().astype(bool), float(out.iou_scores.float().reshape(-1)[0])

    def segment(self, crop: np.ndarray, part: str, object_: str = "") -> tuple[np.ndarray, float]:
        from anypart.detector.server import detect

        prompt = f"{object_} {part}".strip() if object_ else part
        boxes = detect(self.detector, crop, [prompt], score_threshold=self.box_threshold, max_boxes=1)
        if not boxes:
            return np.zeros(crop.shape[:2], bool), 0.0
        b = boxes[0]
        mask, iou = self.mask_for_box(crop, (b.x0, b.y0, b.x1, b.y1))
        return mask, iou * float(b.score)
