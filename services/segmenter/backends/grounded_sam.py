"""Grounded SAM: an open-vocabulary detector run on the crop with the part prompt; its best box prompts
SAM or SAM 2 (transformers ``SamModel`` / ``Sam2Model``, chosen by the checkpoint's model type) for the
part's mask.

SAM: preprocessing uses ``SamImageProcessorPil`` (no torchvision); the box is mapped to SAM's resized
frame here (the processor that would do it, SamProcessor, needs torchvision on these machines).
SAM 2: its image processor imports torchvision, so ``Sam2Preprocess`` does the same computation in
torch: a resize to the processor's square size (1024 x 1024, aspect not kept) with antialiased bilinear
interpolation on uint8 (the kernel torchvision's resize calls on the CPU), rescale by 1/255, ImageNet
normalisation; boxes scale by (1024 / w, 1024 / h) as ``Sam2Processor`` does, and the 256 x 256
low-resolution mask is upsampled bilinearly to the crop and thresholded at 0, as its ``post_process_masks``.

The detector is the floor's HF zero-shot model (``anypart.hf_detection``, the one the detector service serves),
run here on the crop; its boxes are cleaned as the detector stage cleans them (``anypart.detection.clip_and_rank``):
a segmenter never calls the detector service's code.
"""
from __future__ import annotations

import numpy as np

from anypart import weights
from anypart.detection import HF_DETECTORS, clip_and_rank
from anypart.hf_detection import HFZeroShotDetector
from anypart.segmenter.base import SegmenterBackend


class Sam2Preprocess:
    """``Sam2ImageProcessor`` + ``Sam2Processor``'s box and mask handling, without torchvision."""

    def __init__(self, size=(1024, 1024), image_mean=(0.485, 0.456, 0.406), image_std=(0.229, 0.224, 0.225),
                 rescale_factor: float = 1 / 255):
        self.size = (int(size[0]), int(size[1]))  # (height, width)
        self.mean, self.std, self.rescale = tuple(image_mean), tuple(image_std), float(rescale_factor)

    @classmethod
    def from_pretrained(cls, path: str) -> "Sam2Preprocess":
        import json
        import os

        f = os.path.join(path, "preprocessor_config.json")
        cfg = json.load(open(f)) if os.path.exists(f) else {}
        size = cfg.get("size") or {"height": 1024, "width": 1024}
        kw = {k: cfg[k] for k in ("image_mean", "image_std", "rescale_factor") if k in cfg}
        return cls((size["height"], size["width"]), **kw)

    def pixels(self, image: np.ndarray):
        """(H, W, 3) uint8 RGB -> (1, 3, h, w) float32 normalised pixel values."""
        import torch
        import torch.nn.functional as F

        t = torch.from_numpy(np.array(image, dtype=np.uint8)).permute(2, 0, 1)[None]  # a writable copy
        t = F.interpolate(t, size=self.size, mode="bilinear", align_corners=False, antialias=True).float()
        mean = torch.tensor(self.mean).view(1, 3, 1, 1)
        std = torch.tensor(self.std).view(1, 3, 1, 1)
        return (t * self.rescale - mean) / std

    def box(self, box, image_hw: tuple[int, int]) -> list[float]:
        """A box (x0, y0, x1, y1) in image pixels -> the model's input frame."""
        sx, sy = self.size[1] / image_hw[1], self.size[0] / image_hw[0]
        return [box[0] * sx, box[1] * sy, box[2] * sx, box[3] * sy]

    @staticmethod
    def mask(low_res, image_hw: tuple[int, int], threshold: float = 0.0) -> np.ndarray:
        """(h', w') mask logits -> (H, W) bool at the image's resolution."""
        import torch.nn.functional as F

        up = F.interpolate(low_res[None, None].float(), size=image_hw, mode="bilinear", align_corners=False)
        return (up[0, 0] > threshold).cpu().numpy()


class GroundedSamBackend(SegmenterBackend):
    def __init__(self, name: str = "grounded-sam", model_id: str | None = None, device: str | None = None,
                 local_dir: str | None = None, threads: int | None = None, detector: str = "owlv2-b16-ensemble",
                 detector_model_id: str | None = None, detector_dir: str | None = None, box_threshold: float = 0.05,
                 **options):
        super().__init__(name, model_id or "facebook/sam-vit-base", device, **options)
        self.local_dir = local_dir
        self.threads = threads
        self.box_threshold = float(box_threshold)
        entry_id = detector_model_id or (HF_DETECTORS[detector][0] if detector in HF_DETECTORS else detector)
        self.detector = HFZeroShotDetector(detector, entry_id, device, local_dir=detector_dir, threads=threads)

    def weights_present(self) -> bool:
        return weights.resolve(self.name, self.model_id, self.local_dir) is not None and self.detector.weights_present()

    def load(self) -> None:
        path = weights.require(self.name, self.model_id, self.local_dir)
        self.detector.load()
        import torch
        from transformers import AutoConfig

        from anypart.torch_utils import setup_torch

        self.device = setup_torch(self.threads, self.device)
        self.dtype = torch.float16 if self.device == "cuda" else torch.float32
        self.family = AutoConfig.from_pretrained(path, local_files_only=True).model_type
        if self.family == "sam2":
            from transformers import Sam2Model

            self.sam = Sam2Model.from_pretrained(path, local_files_only=True, dtype=self.dtype).to(self.device).eval()
            self.processor = Sam2Preprocess.from_pretrained(path)
        elif self.family == "sam":
            from transformers import SamImageProcessorPil, SamModel

            self.sam = SamModel.from_pretrained(path, local_files_only=True, dtype=self.dtype).to(self.device).eval()
            self.processor = SamImageProcessorPil.from_pretrained(path, local_files_only=True)
        else:
            from anypart.errors import FailedPrecondition

            raise FailedPrecondition(f"{self.model_id}: model type {self.family!r} is neither SAM ('sam') nor "
                                     "SAM 2 ('sam2')")
        self.loaded = True

    def warmup(self) -> None:
        self.segment(np.zeros((48, 64, 3), np.uint8), "handle", "mug")

    def mask_for_box(self, crop: np.ndarray, box) -> tuple[np.ndarray, float]:
        """SAM's mask (crop resolution) for a box (x0, y0, x1, y1) in crop pixels, and its IoU score."""
        import torch

        if self.family == "sam2":
            hw = crop.shape[:2]
            boxes = torch.tensor([[self.processor.box(box, hw)]], dtype=self.dtype, device=self.device)
            with torch.inference_mode():
                out = self.sam(pixel_values=self.processor.pixels(crop).to(self.device, self.dtype),
                               input_boxes=boxes, multimask_output=False)
            return self.processor.mask(out.pred_masks[0, 0, 0], hw), float(out.iou_scores.float().reshape(-1)[0])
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
        prompt = f"{object_} {part}".strip() if object_ else part
        boxes = clip_and_rank(self.detector.detect(crop, [prompt]), crop.shape, self.box_threshold, max_boxes=1)
        if not boxes:
            return np.zeros(crop.shape[:2], bool), 0.0
        b = boxes[0]
        mask, iou = self.mask_for_box(crop, b.box)
        return mask, iou * float(b.score)
