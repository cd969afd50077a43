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
from anypart.lite.text import without_colours

MASK_THRESHOLD = lite.MASK_THRESHOLD  # probability above which a pixel belongs to the object
MIN_AREA_PX = 30  # components smaller than this (at the resized probability map's resolution) are noise
# A prompt's colour word must name at least this share of a detection's pixels (by hue and chroma,
# anypart.lite.proposals.colour_match), or the detection is a guess; backend option ``colour_min_share`` (0: off).
# Chosen on development seed 5's trained types (docs/perception.md, "Colour words").
COLOUR_MIN_SHARE = 0.2
RECOGNIZER_MODES = ("auto", "on", "off")  # option ``recognizer``: auto = on where its weights are in the folder
# The option's default: on where its weights are in the weights folder (the shipped folder has them). Off until its
# gate was recalibrated (keep 0.99 on three instances per type, min_prob 0.050): on seed 37, against a rule written
# before the run, trained objects found 100 -> 98.8 %, part mIoU -0.010, absent trained types accepted 65.4 -> 14.3 %
# and 61.7 -> 22.4 % (docs/perception.md, "The type recogniser"); ``recognizer=off`` turns it off.
RECOGNIZER_DEFAULT = "auto"
# Per prompt, the recogniser reads at most this many detections (the best-scored ones; the pipeline takes the top
# box): a noisy map's many components cost no more than this. The others are guesses.
RECOGNIZER_MAX_CHECKS = 4
# Option ``unread``: what answers a prompt whose object word the network never read (none of its card's training
# types' names or synonyms, colour words aside) when its map does not pass the gate. ``map``: the map alone (its
# components are guesses, NOT_FOUND at the default threshold). ``objectness``: the above-plane object the map
# responds to most (among those the prompt's colour words name, where it has any), scored in (0.05, 0.5] by its
# share of the map's response over those objects (UNREAD_SCORE_MIN + UNREAD_SCORE_SPAN x share): a word the
# network cannot read is answered from where the objects are, not refused. A read word is never answered so.
UNREAD_MODES = ("map", "objectness")
UNREAD_DEFAULT = "map"
UNREAD_SCORE_MIN, UNREAD_SCORE_SPAN = 0.05, 0.45
UNREAD_MIN_AREA_PX = 30  # above-plane objects smaller than this (on the resized map) are not candidates
UNREAD_MAX_CHECKS = 8  # the colour check reads at most this many of them, the best-responding first


class LiteDetector(lite.LiteBackendMixin, DetectorBackend):
    """Scores: a component's mean probability (0.5-1) when the prompt's map passes the weights' calibrated gate
    (its best component on the network's own map reaches ``detector_min_score``); otherwise every component, or
    a best guess without any, is scored at ``GUESS_SCALE`` of its score (< 0.05), so that the default acceptance
    threshold finds nothing (NOT_FOUND) for a prompt naming nothing in view, while the message can say how close
    it came.

    A colour word in the prompt is checked against the detection's own pixels (the above-plane objects it grew to,
    without the table; the component itself where depth finds none): the network's map barely tells a blue mug from
    a red one, the pixels do. A detection whose pixels the word names
    under ``COLOUR_MIN_SHARE`` is a guess too. No type enters the check, only the prompt's colour words.

    A prompt the type recogniser reads (:mod:`anypart.lite.recognizer`: without its colour words, exactly one of
    its trained types' names) is checked against the detection's own crop too: under the recogniser card's
    ``min_prob`` for the types the prompt may name, the detection is a guess. A word it never read is left to the
    network's map. Option ``recognizer``: auto (on where its weights are in the weights folder), on, off
    (``RECOGNIZER_DEFAULT``)."""

    recognizer = None  # the loaded type recogniser, or None (off, or no weights with ``auto``)

    @property
    def recognizer_mode(self) -> str:
        v = str(self.options.get("recognizer", RECOGNIZER_DEFAULT))
        if v not in RECOGNIZER_MODES:
            from anypart.errors import InvalidArgument

            raise InvalidArgument(f"recognizer must be one of {', '.join(RECOGNIZER_MODES)}, not {v!r}",
                                  field="recognizer")
        return v

    @property
    def unread_mode(self) -> str:
        v = str(self.options.get("unread", UNREAD_DEFAULT))
        if v not in UNREAD_MODES:
            from anypart.errors import InvalidArgument

            raise InvalidArgument(f"unread must be one of {', '.join(UNREAD_MODES)}, not {v!r}", field="unread")
        return v

    def training_types(self) -> list[str]:
        """The dense network's training types, from its card (a list, or its repr in older cards)."""
        import ast

        t = self.model.card.get("training_types", [])
        return list(ast.literal_eval(t) if isinstance(t, str) else t)

    def reads_object(self, prompt: str) -> bool:
        """Whether the network read the prompt's object name (colour words aside) in training."""
        from anypart.lite.recognizer import prompt_types

        return prompt_types(without_colours(prompt), self._training_types) is not None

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
        _ = self.colour_min_share, self.unread_mode  # a bad option fails here, before serving
        mode = self.recognizer_mode
        super().load()
        self._training_types = self.training_types()
        from anypart.lite import recognizer as R

        if mode == "on" and not R.present(self.options.get("local_dir")):
            from anypart.errors import MissingWeights

            raise MissingWeights("lite", lite.MODEL_ID, f"recognizer=on needs {R.WEIGHTS_FILE} and {R.CARD_FILE} in "
                                 "the weights folder (`anypart train recognizer`)")
        if mode == "on" or (mode == "auto" and R.present(self.options.get("local_dir"))):
            self.recognizer = R.shared_recognizer(self.options.get("local_dir"))

    def describe(self) -> dict:
        d = super().describe()
        if self.recognizer is not None and d.get("weights_sha256"):
            d["weights_sha256"] += "+" + self.recognizer.sha256  # "<dense network>+<type recogniser>"
        return d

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
        checks = []  # (index in out, the prompt's recogniser types, the detection's pixels) to ask the recogniser
        for prompt, p, gate in zip(prompts, probs, passed):
            words = colour_words(prompt) if min_share > 0 else []
            read = self.recognizer.reads(without_colours(prompt)) if self.recognizer is not None and gate else None
            if (words or read) and rgb_small is None:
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
                elif read:
                    checks.append((len(out), read, coloured))
                out.append(Detection((x0 * sx, y0 * sy, (x0 + bw) * sx, (y0 + bh) * sy), score, prompt))
            if not gate and fg is not None and self.unread_mode == "objectness" and not self.reads_object(prompt):
                if rgb_small is None:
                    rgb_small = cv2.resize(image, (tw, th), interpolation=cv2.INTER_AREA)
                picked = _objectness_pick(p, fg_labels, n_fg, rgb_small, words, min_share)
                if picked is not None:
                    out = [d for d in out if d.label != prompt]  # the map's guesses give way to the pick
                    (x0, y0, x1, y1), score = picked
                    out.append(Detection((x0 * sx, y0 * sy, x1 * sx, y1 * sy), score, prompt))
                    continue
            if all(d.label != prompt for d in out) and p.max() > 0.05:
                # no component: the best guess (the pixels above half the peak), scored as a guess
                rows, cols = np.nonzero(p >= p.max() / 2)
                out.append(Detection((cols.min() * sx, rows.min() * sy, (cols.max() + 1) * sx, (rows.max() + 1) * sy),
                                     lite.GUESS_SCALE * float(p.max()), prompt))
        if checks:
            self._recognise(out, checks, rgb_small, depth, (tw, th))
        return out

    def _recognise(self, out: list[Detection], checks: list, rgb_small: np.ndarray, depth: np.ndarray | None,
                   size: tuple[int, int]) -> None:
        """Detections whose crop the recogniser does not take for a type their prompt may name become guesses."""
        import cv2

        from anypart.lite.recognizer import object_crop

        d_small = None if depth is None else cv2.resize(np.asarray(depth, np.float32), size,
                                                        interpolation=cv2.INTER_NEAREST)
        by_prompt: dict[str, list] = {}
        for c in checks:
            by_prompt.setdefault(out[c[0]].label, []).append(c)
        checks = []
        for cs in by_prompt.values():  # the best-scored ones of each prompt; the rest are guesses
            cs.sort(key=lambda c: -out[c[0]].score)
            checks += cs[:RECOGNIZER_MAX_CHECKS]
            for i, _, _ in cs[RECOGNIZER_MAX_CHECKS:]:
                out[i] = Detection(out[i].box, out[i].score * lite.GUESS_SCALE, out[i].label)
        probs = self.recognizer.probabilities(np.stack([object_crop(rgb_small, d_small, m) for _, _, m in checks]))
        for (i, types, _), pr in zip(checks, probs):
            if float(pr[types].sum()) < self.recognizer.min_prob:
                d = out[i]
                out[i] = Detection(d.box, d.score * lite.GUESS_SCALE, d.label)


def _objectness_pick(p: np.ndarray, fg_labels: np.ndarray, n_fg: int, rgb_small: np.ndarray, words: list[str],
                     min_share: float):
    """The ``unread=objectness`` answer: the above-plane object (``fg_labels`` 1..n_fg-1, at the map's resolution)
    with the highest mean map response ``p``, among those the colour ``words`` name (share >= ``min_share``) where
    there are any; ((x0, y0, x1, y1) on the map, score) or None where no object is large enough. The objects' means
    come from one pass over the map; the colour is read on the UNREAD_MAX_CHECKS best only (bounded work however
    many components a noisy depth makes)."""
    flat = fg_labels.ravel()
    counts = np.bincount(flat, minlength=n_fg)[:n_fg]
    means = np.bincount(flat, weights=p.ravel(), minlength=n_fg)[:n_fg] / np.maximum(counts, 1)
    cands = [k for k in np.argsort(-means, kind="stable") if k > 0 and counts[k] >= UNREAD_MIN_AREA_PX]
    objs = []
    for k in cands[:UNREAD_MAX_CHECKS]:
        m = fg_labels == k
        if words and colour_match(_lab(rgb_small[m]), words) < min_share:
            continue
        objs.append((float(means[k]), m))
    if not objs:
        return None
    total = sum(r for r, _ in objs)
    r, m = objs[0]  # the best mean of those kept (cands are in descending order of it)
    share = r / total if total > 0 else 1.0 / len(objs)
    rows, cols = np.nonzero(m)
    box = (cols.min(), rows.min(), cols.max() + 1, rows.max() + 1)
    return box, UNREAD_SCORE_MIN + UNREAD_SCORE_SPAN * share
