"""The paper's pipeline as one coroutine over :class:`~anypart.orchestrator.stages.Stages`, and better.

parse prompt -> (PrepareScene starts at t=0, overlapping perception) -> detect with the object prompt
-> top box, expanded 5 % -> crop -> segment the part -> paste the mask into the full frame (falling back
to the next box when the mask is empty, if asked) -> predict grasps on the part -> base frame.
A provided box skips detection; a provided mask skips detection and segmentation.
"""
from __future__ import annotations

import asyncio
import logging
import time
import uuid

import numpy as np

from anypart.codec import (decode_depth, decode_image, decode_intrinsics, decode_mask, decode_transform,
                           encode_depth, encode_image, encode_mask, has_mask)
from anypart.errors import AnyPartError, FailedPrecondition, InvalidArgument, NotFound
from anypart.grasps import from_proto, to_proto
from anypart.orchestrator.stages import Deadline, Stages, is_scene_miss
from anypart.prompt import check_request_id, parse_prompt
from anypart.serving.metrics import STAGE_SECONDS
from anypart.v1 import anypart_pb2, common_pb2, grasp_pb2

log = logging.getLogger(__name__)

BOX_EXPAND = 0.05  # the paper: the selected box's scale grows by 5 % before cropping
DEFAULT_DETECTION_THRESHOLD = 0.05


def expand_box(box: tuple[float, float, float, float], scale: float, width: int, height: int) -> tuple[int, int, int, int]:
    """Integer crop [x0, x1) x [y0, y1) of a box grown by ``scale`` about its centre, clipped to the image."""
    x0, y0, x1, y1 = box
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    hw, hh = (x1 - x0) * (1 + scale) / 2, (y1 - y0) * (1 + scale) / 2
    ix0, iy0 = max(0, int(np.floor(cx - hw))), max(0, int(np.floor(cy - hh)))
    ix1, iy1 = min(width, int(np.ceil(cx + hw))), min(height, int(np.ceil(cy + hh)))
    return ix0, iy0, max(ix1, ix0 + 1), max(iy1, iy0 + 1)


class _Timings:
    def __init__(self):
        self.ms: dict[str, float] = {}

    def add(self, stage: str, t0: float) -> None:
        dt = time.perf_counter() - t0
        self.ms[stage] = self.ms.get(stage, 0.0) + dt * 1000.0
        STAGE_SECONDS.labels(stage).observe(dt)


def _decode_request(req: anypart_pb2.GraspPartRequest):
    """The typed job of a request: prompt, RGB, T_base_cam, provided mask; InvalidArgument names the field."""
    prompt = parse_prompt(req.prompt.object, req.prompt.part, req.prompt.text)
    rgb = decode_image(req.rgb, "rgb")
    h, w = rgb.shape[:2]
    depth = decode_depth(req.depth, "depth")
    if depth.shape != (h, w):
        raise InvalidArgument(f"depth is {depth.shape[1]}x{depth.shape[0]} but rgb is {w}x{h}; align them first",
                              field="depth")
    decode_intrinsics(req.intrinsics, "intrinsics", size=(h, w))
    T_base_cam = decode_transform(req.t_base_cam, "t_base_cam")
    provided_mask = decode_mask(req.provided_mask, "provided_mask", shape=(h, w)) if has_mask(req.provided_mask) else None
    if provided_mask is not None and not provided_mask.any():
        raise InvalidArgument("provided mask is empty", field="provided_mask")
    if provided_mask is not None and int((provided_mask & (depth > 0)).sum()) < 3:
        raise InvalidArgument("provided mask covers fewer than 3 pixels with valid depth", field="provided_mask")
    return prompt, rgb, depth, T_base_cam, provided_mask


async def grasp_part(req: anypart_pb2.GraspPartRequest, stages: Stages, deadline: Deadline,
                     grasp_backend: str | None = None, overlap: bool = True) -> anypart_pb2.GraspPartResponse:
    """``overlap=False`` prepares the scene before perception (the paper's serial order, for benchmarks)."""
    t_start = time.perf_counter()
    tm = _Timings()
    rid = check_request_id(req.request_id) or uuid.uuid4().hex[:12]  # the caller's id: echoed and logged
    # The scene's key is ours, never the caller's string: two callers that send one request id cannot
    # read or replace each other's prepared scene.
    scene_key = uuid.uuid4().hex
    opts = req.options

    # ---- validation (INVALID_ARGUMENT names the field); nothing is sent downstream before it passes.
    # Decoding runs in a worker thread: the event loop (health checks, other calls) never waits on it.
    t0 = time.perf_counter()
    if opts.grasp_backend and grasp_backend and opts.grasp_backend != grasp_backend:
        raise FailedPrecondition(f"this cluster's grasp service runs {grasp_backend!r}, not "
                                 f"{opts.grasp_backend[:64]!r}")
    prompt, rgb, depth, T_base_cam, provided_mask = await asyncio.to_thread(_decode_request, req)
    h, w = rgb.shape[:2]
    tm.add("validate", t0)

    # ---- scene work starts now and overlaps perception
    async def prepare():
        t = time.perf_counter()
        await stages.prepare_scene(scene_key, req.depth, req.intrinsics, deadline.left("prepare_scene"))
        tm.add("prepare_scene", t)

    prep = asyncio.create_task(prepare())
    if not overlap:
        await asyncio.wait([prep])
    try:
        box_used = None
        mask_score = 1.0
        if provided_mask is not None:
            mask = provided_mask
        else:
            mask, box_used, mask_score = await _perceive(req, stages, deadline, tm, rid, prompt, rgb, depth, opts)
        t_wait = time.perf_counter()
        prepared = True
        try:
            await prep
        except NotFound:
            prepared = False
        tm.add("wait_prepare", t_wait)
        g_opts = grasp_pb2.GraspOptions(top_k=opts.top_k or 10, mode=opts.mode, seed=opts.seed)
        t = time.perf_counter()
        try:
            if not prepared:
                raise NotFound("scene not prepared", reason="SCENE_NOT_FOUND")
            grasps = await stages.predict(scene_key, mask, g_opts, deadline.left("predict_grasps"))
        except AnyPartError as e:
            if not is_scene_miss(e):
                raise
            # the prepared scene lives on another replica (or expired): send depth inline
            grasps = await stages.predict(scene_key, mask, g_opts, deadline.left("predict_grasps"), req.depth,
                                          req.intrinsics)
        tm.add("predict_grasps", t)
    finally:
        if not prep.done():
            prep.cancel()

    if T_base_cam is not None and grasps:
        grasps = to_proto(from_proto(grasps), T_base_cam)
    resp = anypart_pb2.GraspPartResponse(
        request_id=rid, grasps=grasps, mask=encode_mask(mask, opts.mask_encoding or common_pb2.MASK_ENCODING_RLE),
        mask_score=mask_score, prompt=anypart_pb2.Prompt(object=prompt.object, part=prompt.part))
    if box_used is not None:
        resp.box.CopyFrom(box_used)
        resp.has_box = True
    tm.ms["total"] = (time.perf_counter() - t_start) * 1000.0
    resp.timings.extend(common_pb2.StageTiming(stage=k, ms=v) for k, v in tm.ms.items())
    return resp


async def _perceive(req, stages: Stages, deadline: Deadline, tm: _Timings, rid: str, prompt, rgb: np.ndarray,
                    depth: np.ndarray, opts):
    """Detect (on RGB and depth), crop the top box expanded by 5 %, segment the part on the crop (RGB and depth)."""
    h, w = rgb.shape[:2]
    if req.HasField("provided_box") and (req.provided_box.x1 > req.provided_box.x0):
        b = req.provided_box
        if not (0 <= b.x0 < b.x1 <= w and 0 <= b.y0 < b.y1 <= h):
            raise InvalidArgument(f"box must lie inside the {w}x{h} image with x0 < x1, y0 < y1",
                                  field="provided_box")
        boxes = [b]
    else:
        t = time.perf_counter()
        boxes = await stages.detect(rid, req.rgb, [prompt.object], deadline.left("detect"), depth=req.depth)
        tm.add("detect", t)
        threshold = opts.detection_threshold or DEFAULT_DETECTION_THRESHOLD
        best = max((b.score for b in boxes), default=None)
        boxes = sorted((b for b in boxes if b.score >= threshold), key=lambda b: -b.score)
        if not boxes:
            seen = "nothing" if best is None else f"best score {best:.3f} < threshold {threshold:.3f}"
            raise NotFound(f"object {prompt.object!r} not detected ({seen})", reason="OBJECT_NOT_FOUND",
                           metadata={"best_score": "" if best is None else f"{best:.4f}"})
    tries = 1 + int(opts.box_fallbacks)
    for box in boxes[:tries]:
        x0, y0, x1, y1 = expand_box((box.x0, box.y0, box.x1, box.y1), BOX_EXPAND, w, h)
        crop = encode_image(rgb[y0:y1, x0:x1])
        crop_depth = encode_depth(depth[y0:y1, x0:x1])
        t = time.perf_counter()
        crop_mask, score = await stages.segment(rid, crop, prompt.part, prompt.object, deadline.left("segment"),
                                                depth=crop_depth)
        tm.add("segment", t)
        if crop_mask.any():
            mask = np.zeros((h, w), dtype=bool)
            mask[y0:y1, x0:x1] = crop_mask
            return mask, box, score
        log.info("part %r empty in box %s; %s", prompt.part, [box.x0, box.y0, box.x1, box.y1],
                 "trying the next box" if tries > 1 else "no fallback asked")
    raise NotFound(f"part {prompt.part!r} not found on {prompt.object!r} (tried {min(tries, len(boxes))} box(es))",
                   reason="PART_NOT_FOUND")
