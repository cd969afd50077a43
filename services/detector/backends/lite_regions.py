"""``lite-regions`` as the detector: class-agnostic object proposals (the above-plane components of the RGB-D
frame) scored against each prompt by a small text-conditioned head (their colour against the prompt's colour words,
their shape and size, and the dense lite network's map for the prompt on them) (:mod:`anypart.lite.proposals`,
:class:`anypart.lite.partnet.ObjectModel`).

Where the prompt's best proposal passes the weights' calibrated score, every proposal keeps its probability
(the pipeline takes the best; two above the gate for one prompt are two candidates); otherwise the best one
is returned as a guess scored at ``GUESS_SCALE`` of its probability (< 0.05: NOT_FOUND at the default
threshold, with how close it came). Proposals are what stands above the support plane: without depth the
dense lite network answers alone (``lite``'s boxes).

A prompt naming an object by a name the head never read (not one of its card's training types' names) is the
dense network's too (``lite``'s boxes, its colour check included): the head scores a name it never read as low on
the object it names as on an absent one. Backend option ``unread=head`` sends every prompt to the head;
``read=veto`` lets the dense network choose the object for a prompt the head reads too, the head only refusing
(a guess) a detection whose proposal it does not take for the prompt.
"""
from __future__ import annotations

import numpy as np

from anypart.detection import Detection
from anypart.detector.base import DetectorBackend
from anypart.lite import model as lite

class LiteRegionsDetector(DetectorBackend):
    default_model_id = "anypart/lite-regions"
    uses_depth = True  # proposals stand on the depth; a request without it gets the dense lite network's boxes
    preferred_threads = 1

    def weights_present(self) -> bool:
        from anypart.lite.head_files import OBJECT_CARD_FILE, OBJECT_WEIGHTS_FILE, weights_present

        return (weights_present(self.options.get("local_dir"), (OBJECT_WEIGHTS_FILE, OBJECT_CARD_FILE))
                and lite.weights_present(self.options.get("local_dir")))

    def load(self) -> None:
        from anypart.lite.partnet import ObjectModel, shared_head

        self.model = shared_head(ObjectModel, self.options.get("local_dir"), self.threads)
        self.dense = lite.shared_model(self.options.get("local_dir"), self.threads)  # one of the head's inputs
        self.model.check_dense(self.dense.sha256)
        _ = self.routes  # an unknown option value fails here, before serving
        self.loaded = True

    @property
    def routes(self) -> tuple[str, str]:
        """(``read``, ``unread``): who answers a prompt the head reads ("choose": the head; "veto": the dense
        network, the head refusing) and one it never read ("dense" or "head"); INVALID_ARGUMENT naming the option
        for any other value."""
        from anypart.errors import InvalidArgument

        read, unread = str(self.options.get("read", "choose")), str(self.options.get("unread", "dense"))
        for name, value, allowed in (("read", read, ("choose", "veto")), ("unread", unread, ("dense", "head"))):
            if value not in allowed:
                raise InvalidArgument(f"{name} must be {' or '.join(allowed)}, not {value!r}", field=name)
        return read, unread

    def warmup(self) -> None:
        d = np.full((96, 128), 0.6, np.float32)
        d[30:60, 40:80] = 0.5
        self.detect(np.zeros((96, 128, 3), np.uint8), ["mug"], d)

    def detect(self, image: np.ndarray, prompts: list[str], depth: np.ndarray | None = None) -> list[Detection]:
        from anypart.lite.proposals import propose

        if depth is None:
            return self._dense_only(image, prompts)
        from anypart.lite.net import DETECTOR, prepare_input

        read, unread_route = self.routes
        unread = [q for q in prompts if unread_route == "dense" and not self.model.reads(q)]
        prompts = [q for q in prompts if q not in unread]
        veto = read == "veto"
        # the dense network's boxes: for the prompts it answers alone, and, in veto mode, for those the head judges
        dense_boxes = self._dense_only(image, unread + (prompts if veto else []), depth) if unread or veto else []
        out = [d for d in dense_boxes if d.label in unread]
        if not prompts:
            return out
        props = propose(image, depth)
        cfg = self.dense.config
        x = prepare_input(image, depth, cfg.det_size, cfg.depth_clip_m)
        maps = (self.dense.predict(DETECTOR, np.repeat(x[None], len(prompts), 0), prompts) if props.n
                else [None] * len(prompts))
        for prompt, dense in zip(prompts, maps):
            scored, passed = self.model.detect(props, prompt, dense)
            if veto:  # the dense network chooses, the head only refuses what it does not take for the prompt
                out += [self._vetoed(d, scored) for d in dense_boxes if d.label == prompt]
            elif passed:
                out += [Detection(box, p, prompt) for box, p in scored if p >= self.model.min_score]
            elif scored:
                box, p = max(scored, key=lambda bp: bp[1])
                out.append(Detection(box, lite.GUESS_SCALE * p, prompt))
        return out

    def _vetoed(self, d: Detection, scored: list) -> Detection:
        """The dense detection ``d`` as a guess unless the head's probability of the proposal it covers most
        (box IoU) passes the head's gate."""
        from anypart.geometry import box_iou

        if d.score <= lite.GUESS_SCALE or not scored:  # already a guess, or no proposal for the head to judge
            return d
        box, p = max(scored, key=lambda bp: box_iou(bp[0], d.box))
        if box_iou(box, d.box) > 0 and p >= self.model.min_score:
            return d
        return Detection(d.box, lite.GUESS_SCALE * d.score, d.label)

    def _dense_only(self, image: np.ndarray, prompts: list[str], depth: np.ndarray | None = None) -> list[Detection]:
        from anypart.detector.backends.lite import LiteDetector

        d = LiteDetector(self.name, self.model_id, **self.options)
        d.model, d.loaded = self.dense, True
        return d.detect(image, prompts, depth)

    def describe(self) -> dict:
        from anypart.lite.head_files import OBJECT_WEIGHTS_FILE, weights_sha256

        d = super().describe()
        if self.loaded:
            d["weights_sha256"] = self.model.sha256  # the object head's (its card names the dense weights')
        elif self.weights_present():
            d["weights_sha256"] = weights_sha256(self.options.get("local_dir"), OBJECT_WEIGHTS_FILE)
        return d
