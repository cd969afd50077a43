"""``lite`` as the detector: the prompted object's mask on the whole RGB-D frame -> boxes (connected components).

With depth, each detected component grows to the whole object it lies on: the pixels that stand above the
support plane (fitted by RANSAC to 1/depth, which is linear in the pixel coordinates for any plane) form
objects; a detection takes the union of the above-plane components it overlaps. The network finds *which*
object the prompt names (a colour word may cover only one part of it); depth says where the object ends.
"""
from __future__ import annotations

import numpy as np

from anypart.detection import Detection
from anypart.detector.base import DetectorBackend
from anypart.lite import model as lite
from anypart.lite.proposals import _lab, above_plane, colour_match, colour_words  # shared with lite-regions

MASK_THRESHOLD = lite.MASK_THRESHOLD  # probability above which a pixel belongs to the object
MIN_AREA_PX = 30  # components smaller than this (at the resized probability map's resolution) are noise
# A prompt's colour word must name at least this share of a detection's pixels (by hue and chroma,
# anypart.lite.proposals.colour_match), or the detection is a guess; backend option ``colour_min_share`` (0: off).
# Chosen on development seed 5's trained types (docs/perception.md, "Colour words").
COLOUR_MIN_SHARE = 0.2


class LiteDetector(lite.LiteBackendMixin, DetectorBackend):
    """Scores: a component's mean probability (0.5-1) when the prompt's map passes the weights' calibrated gate
    (its best component on the network's own map reaches ``detector_min_score``); otherwise every component, or
    a best guess without any, is scored at ``GUESS_SCALE`` of its score (< 0.05), so that the default acceptance
    threshold finds nothing (NOT_FOUND) for a prompt naming nothing in view, while the message can say how close
    it came.

    A colour word in the prompt is checked against the detection's own pixels (the above-plane objects it grew to,
    without the table; the component itself where depth finds none): the network's map barely tells a blue mug from
    a red one, the pixels do. A detection whose pixels the word names
    under ``COLOUR_MIN_SHARE`` is a guess too. No type enters the check, only the prompt's colour words."""

    @property
    def colour_min_share(self) -> float:
        """Option ``colour_min_share`` (0-1; 0 turns the colour check off), else COLOUR_MIN_SHARE; INVALID_ARGUMENT
        naming it otherwise (at load, before serving)."""
        v = self.options.get("colour_min_share", COLOUR_MIN_SHARE)
        try:
            v = float(v)
        except (TypeError, ValueError):
            v = float("nan")
        if not 0.0 <= v <= 1.0:
            from anypart.errors import InvalidArgument

            given = self.options.get("colour_min_share")
            raise InvalidArgument(f"colour_min_share must be a number in [0, 1], not {given!r}", field="colour_min_share")
        return v

    def load(self) -> None:
        _ = self.colour_min_share  # a bad option fails here, before serving
        super().load()

    def warmup(self) -> None:
        self.detect(np.zeros((96, 128, 3), np.uint8), ["mug"])

    def detect(self, image: np.ndarray, prompts: list[str], depth: np.ndarray | None = None) -> list[Detection]:
        import cv2

        from anypart.lite.net import DETECTOR, prepare_input

        cfg = self.model.config
        h, w = image.shape[:2]
        x = prepare_input(image, depth, cfg.det_size, cfg.depth_clip_m)
        probs = self.model.predict(DETECTOR, np.repeat(x[None], len(prompts), 0), prompts)
        # the calibrated gate, on the network's own map as calibrated (anypart.train.lite.calibrate)
        min_score = self.model.calibration["detector_min_score"]
        passed = [lite.component_score(p, lite.CAL_MIN_AREA_PX) >= min_score for p in probs]
        # boxes from the probabilities resized to the image (bilinear): sub-cell box edges instead of whole cells
        scale = min(1.0, 320.0 / max(h, w))  # at most 320 px on the long side: enough for the edges, cheap
        th, tw = max(1, int(round(h * scale))), max(1, int(round(w * scale)))
        probs = np.stack([cv2.resize(p, (tw, th), interpolation=cv2.INTER_LINEAR) for p in probs])
        sy, sx = h / th, w / tw
        fg = above_plane(depth) if depth is not None else None
        if fg is not None:
            fg = cv2.resize(fg.astype(np.uint8), (tw, th), interpolation=cv2.INTER_NEAREST)
            n_fg, fg_labels = cv2.connectedComponents(fg, connectivity=8)
        min_share = self.colour_min_share
        rgb_small = None
        out = []
        for prompt, p, gate in zip(prompts, probs, passed):
            words = colour_words(prompt) if min_share > 0 else []
            if words and rgb_small is None:
                rgb_small = cv2.resize(image, (tw, th), interpolation=cv2.INTER_AREA)
            n, labels, stats, _ = cv2.connectedComponentsWithStats((p > MASK_THRESHOLD).astype(np.uint8), 8)
            for k in range(1, n):
                x0, y0, bw, bh, area = stats[k]
                if area < MIN_AREA_PX:
                    continue
                comp = coloured = labels == k  # coloured: the pixels the colour check reads
                score = float(p[comp].mean())
                if fg is not None:  # grow to the above-plane objects this detection lies on
                    ids, counts = np.unique(fg_labels[comp], return_counts=True)
                    objs = ids[(ids > 0) & (counts >= 0.2 * area)]
                    if len(objs):
                        coloured = np.isin(fg_labels, objs)  # the objects' own pixels, not the table's
                        rows, cols = np.nonzero(comp | coloured)
                        x0, y0, bw, bh = cols.min(), rows.min(), cols.max() + 1 - cols.min(), rows.max() + 1 - rows.min()
                if not gate:  # the prompt names nothing the network is sure of: its components are guesses
                    score *= lite.GUESS_SCALE
                elif words and colour_match(_lab(rgb_small[coloured]), words) < min_share:  # another colour
                    score *= lite.GUESS_SCALE
                out.append(Detection((x0 * sx, y0 * sy, (x0 + bw) * sx, (y0 + bh) * sy), score, prompt))
            if all(d.label != prompt for d in out) and p.max() > 0.05:
                # no component: the best guess (the pixels above half the peak), scored as a guess
                rows, cols = np.nonzero(p >= p.max() / 2)
                out.append(Detection((cols.min() * sx, rows.min() * sy, (cols.max() + 1) * sx, (rows.max() + 1) * sy),
                                     lite.GUESS_SCALE * float(p.max()), prompt))
        return out
