"""``lite`` as the detector: the prompted object's mask on the whole RGB-D frame -> boxes (connected components)."""
from __future__ import annotations

import numpy as np

from anypart.detector.base import Detection, DetectorBackend
from anypart.lite import model as lite

MASK_THRESHOLD = 0.5  # probability above which a pixel belongs to the object
MIN_AREA_PX = 6  # components smaller than this (at the network's resolution) are noise


class LiteDetector(DetectorBackend):
    """Scores: a component's mean probability (0.5-1); a sub-threshold best guess: a tenth of its peak (< 0.05)."""

    default_model_id = lite.MODEL_ID
    uses_depth = True  # the server passes the request's depth (DetectRequest.depth) when present

    def weights_present(self) -> bool:
        return lite.weights_present(self.options.get("local_dir"))

    def load(self) -> None:
        self.model = lite.shared_model(self.options.get("local_dir"), self.options.get("threads"))
        self.loaded = True

    def warmup(self) -> None:
        self.detect(np.zeros((96, 128, 3), np.uint8), ["mug"])

    def detect(self, image: np.ndarray, prompts: list[str], depth: np.ndarray | None = None) -> list[Detection]:
        import cv2

        from anypart.lite.net import DETECTOR, prepare_input

        cfg = self.model.config
        h, w = image.shape[:2]
        x = prepare_input(image, depth, cfg.det_size, cfg.depth_clip_m)
        probs = self.model.predict(DETECTOR, np.repeat(x[None], len(prompts), 0), prompts)
        sy, sx = h / cfg.det_size[0], w / cfg.det_size[1]
        out = []
        for prompt, p in zip(prompts, probs):
            n, labels, stats, _ = cv2.connectedComponentsWithStats((p > MASK_THRESHOLD).astype(np.uint8), 8)
            for k in range(1, n):
                x0, y0, bw, bh, area = stats[k]
                if area < MIN_AREA_PX:
                    continue
                score = float(p[labels == k].mean())
                out.append(Detection((x0 * sx, y0 * sy, (x0 + bw) * sx, (y0 + bh) * sy), score, prompt))
            if all(d.label != prompt for d in out) and p.max() > 0.05:
                # no component: the best guess (the pixels above half the peak), scored at a tenth of its peak
                # probability so that no acceptance threshold takes it, while NOT_FOUND can say how close it came
                rows, cols = np.nonzero(p >= p.max() / 2)
                out.append(Detection((cols.min() * sx, rows.min() * sy, (cols.max() + 1) * sx, (rows.max() + 1) * sy),
                                     0.1 * float(p.max()), prompt))
        return out
