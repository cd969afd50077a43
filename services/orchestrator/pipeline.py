"""The paper's pipeline as four steps with typed values between them, over :class:`~anypart.orchestrator.stages.Stages`.

1. ``decode_job``: the request -> a :class:`GraspJob` (arrays, intrinsics, options); INVALID_ARGUMENT names the field.
2. ``perceive``: detect with the object prompt -> top box, expanded 5 % -> crop -> segment the part -> paste the
   mask into the full frame (the next box when the mask is empty, if asked) -> :class:`Perceived`. A provided
   box skips detection; a provided mask skips detection and segmentation.
3. ``predict``: grasps on the part from the scene prepared at t=0 (overlapping step 2), or with the depth inline
   when that scene is not found; with a provided mask there is nothing to overlap, so one call with the depth
   inline (one round trip instead of PrepareScene then PredictGrasps).
4. ``encode_response``: camera- and base-frame grasps, the mask, the box, the stage timings.
"""
from __future__ import annotations

import asyncio
import os
import logging
import time
import uuid
from dataclasses import dataclass

import numpy as np

from anypart.serving.threads import to_thread_to_end
from anypart.codec import (decode_depth, decode_image, decode_intrinsics, decode_mask, decode_transform, depth_nbytes,
                           encode_mask, has_mask, image_size)
from anypart.geometry import Intrinsics
from anypart.detection import Detection
from anypart.errors import FailedPrecondition, InvalidArgument, NotFound
from anypart.grasps import MIN_MASK_PIXELS, GraspSet, to_proto
from anypart.options import GraspOptions
from anypart.serving.config import DEFAULT_MAX_MESSAGE_BYTES
from anypart.orchestrator.stages import Deadline, Stages
from anypart.orchestrator.qualifiers import select
from anypart.prompt import PartPrompt, check_request_id, parse_prompt
from anypart.wire import payload
from anypart.serving.metrics import StageClock
from anypart.v1 import anypart_pb2, common_pb2

log = logging.getLogger(__name__)

BOX_EXPAND = 0.05  # the paper: the selected box's scale grows by 5 % before cropping
# A frame's decoded size (RGB 3 B + float32 depth 4 B per pixel) must fit one internal message (the Detect request
# carries both), so it is bounded before anything is decoded; compressed images cannot smuggle in more.
FRAME_BYTES_PER_PIXEL = 7  # with a provided mask only the depth travels on: 4
MAX_FRAME_BYTES = int(os.environ.get("ANYPART_MAX_MESSAGE_BYTES", DEFAULT_MAX_MESSAGE_BYTES)) - (256 << 10)


def expand_box(box: tuple[float, float, float, float], scale: float, width: int, height: int) -> tuple[int, int, int, int]:
    """Integer crop [x0, x1) x [y0, y1) of a box grown by ``scale`` about its centre, clipped to the image."""
    x0, y0, x1, y1 = box
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    hw, hh = (x1 - x0) * (1 + scale) / 2, (y1 - y0) * (1 + scale) / 2
    ix0, iy0 = max(0, int(np.floor(cx - hw))), max(0, int(np.floor(cy - hh)))
    ix1, iy1 = min(width, int(np.ceil(cx + hw))), min(height, int(np.ceil(cy + hh)))
    return ix0, iy0, max(ix1, ix0 + 1), max(iy1, iy0 + 1)


@dataclass
class GraspJob:
    """One GraspPart request as typed values: what every later step reads."""

    request_id: str  # the caller's id (echoed, logged) or a generated one
    prompt: PartPrompt
    rgb: np.ndarray  # H x W x 3 uint8
    depth: np.ndarray  # H x W float32, metres, 0 = no depth
    K: Intrinsics
    T_base_cam: np.ndarray | None  # 4 x 4, when the caller wants base-frame grasps too
    provided_mask: np.ndarray | None  # H x W bool: skips detection and segmentation
    provided_box: tuple[float, float, float, float] | None  # x0, y0, x1, y1 pixels: skips detection
    options: GraspOptions


@dataclass
class Perceived:
    mask: np.ndarray  # H x W bool, the part
    box: Detection | None  # the object box the mask came from (None when the caller gave the mask)
    score: float  # the segmenter's confidence (1.0 for a provided mask)
    part: str = ""  # which of the prompt's part candidates the mask is of
    detection_rank: int = 0  # the chosen box's rank by score among the detections


def decode_job(req: anypart_pb2.GraspPartRequest) -> GraspJob:
    """Step 1: the request as a typed job; InvalidArgument names the field. Runs at the servicer, in a thread."""
    rid = check_request_id(req.request_id) or uuid.uuid4().hex[:12]
    prompt = parse_prompt(req.prompt.object, req.prompt.part, req.prompt.text)
    # the options bound the work, so they are checked before any image is decoded
    opts = GraspOptions.from_proto(req.options)
    # every size from the headers first (rgb's header, depth's declared size and byte count, the intrinsics):
    # nothing is decoded for a request that fails any of them
    # the frames and mask runs as received (anypart.wire: views of the wire bytes under the guard)
    rgb_data, depth_data = payload(req, "rgb.data"), payload(req, "depth.data")
    counts = payload(req, "provided_mask.counts")
    with_mask = has_mask(req.provided_mask, counts)
    h, w = image_size(req.rgb, "rgb", rgb_data)
    per_px = 4 if with_mask else FRAME_BYTES_PER_PIXEL  # the Detect request carries RGB + depth
    if h * w * per_px > MAX_FRAME_BYTES:  # it could not travel to the model services decoded
        raise InvalidArgument(f"a {w}x{h} frame decodes to {h * w * per_px / 1e6:.1f} MB for the model services, "
                              f"more than the {MAX_FRAME_BYTES / 1e6:.1f} MB one internal message may carry "
                              "(ANYPART_MAX_MESSAGE_BYTES); 1920x1080 fits", field="rgb")
    depth_nbytes(req.depth, "depth")
    if (req.depth.height, req.depth.width) != (h, w):
        raise InvalidArgument(f"depth is {req.depth.width}x{req.depth.height} but rgb is {w}x{h}; align them first",
                              field="depth")
    K = decode_intrinsics(req.intrinsics, "intrinsics", size=(h, w))
    depth = decode_depth(req.depth, "depth", depth_data)
    rgb = decode_image(req.rgb, "rgb", rgb_data)
    T_base_cam = decode_transform(req.t_base_cam, "t_base_cam")
    provided_mask = decode_mask(req.provided_mask, "provided_mask", shape=(h, w), counts=counts) if with_mask else None
    if provided_mask is not None and not provided_mask.any():
        raise InvalidArgument("provided mask is empty", field="provided_mask")
    if provided_mask is not None and int((provided_mask & (depth > 0)).sum()) < MIN_MASK_PIXELS:
        raise InvalidArgument(f"provided mask covers fewer than {MIN_MASK_PIXELS} pixels with valid depth",
                              field="provided_mask")
    box = None
    if req.HasField("provided_box") and (req.provided_box.x1 > req.provided_box.x0):
        b = req.provided_box
        if not (0 <= b.x0 < b.x1 <= w and 0 <= b.y0 < b.y1 <= h):
            raise InvalidArgument(f"box must lie inside the {w}x{h} image with x0 < x1, y0 < y1",
                                  field="provided_box")
        box = (float(b.x0), float(b.y0), float(b.x1), float(b.y1))
    return GraspJob(rid, prompt, rgb, depth, K, T_base_cam, provided_mask, box, opts)


async def perceive(stages: Stages, deadline: Deadline, request_id: str, prompt: PartPrompt, rgb: np.ndarray,
                   depth: np.ndarray | None, options: GraspOptions = GraspOptions(),
                   provided_box: tuple[float, float, float, float] | None = None, tm: StageClock | None = None,
                   require_part: bool = True) -> Perceived:
    """Step 2: detect the object (RGB and depth), crop the top box expanded by 5 %, segment the part on the crop,
    paste the mask into the full frame (the next box when the part is empty there, if asked). Arrays in, arrays
    out; the vision benchmark runs the same function. NOT_FOUND names what was missing; with
    ``require_part=False`` an empty mask (and the top box, if any) comes back instead."""
    tm = tm or StageClock()
    h, w = rgb.shape[:2]
    empty = np.zeros((h, w), dtype=bool)
    if provided_box is not None:
        boxes = [Detection(provided_box, 1.0, prompt.object)]
    else:
        t = time.perf_counter()
        found = await stages.detect(request_id, rgb, [prompt.object], deadline.left("detect"), depth=depth)
        tm.add("detect", t)
        best = max((b.score for b in found), default=None)
        boxes = sorted((b for b in found if b.score >= options.detection_threshold), key=lambda b: -b.score)
        if not boxes:
            if not require_part:
                return Perceived(empty, None, 0.0)
            seen = "nothing" if best is None else f"best score {best:.3f} < threshold {options.detection_threshold:.3f}"
            raise NotFound(f"object {prompt.object!r} not detected ({seen})", reason="OBJECT_NOT_FOUND",
                           metadata={"best_score": "" if best is None else f"{best:.4f}"})
    rank = 0
    if provided_box is None:
        boxes, rank = select(boxes, prompt.qualifiers, prompt.free_text, prompt.object, depth)
    tries = 1 + options.box_fallbacks
    parts = prompt.parts  # at most anypart.prompt.MAX_PART_CANDIDATES
    for i, box in enumerate(boxes[:tries]):
        x0, y0, x1, y1 = expand_box(box.box, BOX_EXPAND, w, h)
        crop_depth = depth[y0:y1, x0:x1] if depth is not None else None
        for part in parts:
            t = time.perf_counter()
            crop_mask, score = await stages.segment(request_id, rgb[y0:y1, x0:x1], part, prompt.object,
                                                    deadline.left("segment"), depth=crop_depth)
            tm.add("segment", t)
            # a part needs MIN_MASK_PIXELS with valid depth (fewer: not found here, as the grasp stage would refuse it)
            if crop_mask.any() and (crop_depth is None or
                                    int((crop_mask & (crop_depth > 0)).sum()) >= MIN_MASK_PIXELS):
                mask = empty.copy()
                mask[y0:y1, x0:x1] = crop_mask
                return Perceived(mask, box, float(score), part, rank + i)
        log.info("part %s empty in box %s; %s", "/".join(parts), [round(v, 1) for v in box.box],
                 "trying the next box" if tries > 1 else "no fallback asked")
    if not require_part:
        return Perceived(empty, boxes[0], 0.0, parts[0], rank)
    raise NotFound(f"part {'/'.join(map(repr, parts))} not found on {prompt.object!r} "
                   f"(tried {min(tries, len(boxes))} box(es))", reason="PART_NOT_FOUND")


async def predict(job: GraspJob, scene_key: str, prepared: bool, mask: np.ndarray, stages: Stages,
                  deadline: Deadline) -> GraspSet:
    """Step 3: grasps on the part from the prepared scene; when it is not there (it was not prepared, or lives on
    another replica, or expired), the same call with the depth inline."""
    o = job.options
    if prepared:
        grasps = await stages.predict(scene_key, mask, o, deadline.left("predict_grasps"))
        if grasps is not None:
            return grasps
    return await stages.predict(scene_key, mask, o, deadline.left("predict_grasps"), depth=job.depth, K=job.K)


def encode_response(job: GraspJob, seen: Perceived, grasps: GraspSet, timings: dict[str, float]
                    ) -> anypart_pb2.GraspPartResponse:
    """Step 4: the wire response (base-frame poses beside the camera-frame ones when T_base_cam was sent)."""
    resp = anypart_pb2.GraspPartResponse(
        request_id=job.request_id, grasps=to_proto(grasps, job.T_base_cam) if len(grasps) else [],
        mask=encode_mask(seen.mask, job.options.mask_encoding), mask_score=seen.score,
        prompt=anypart_pb2.Prompt(object=job.prompt.object, part=seen.part or job.prompt.part))
    p = job.prompt
    resp.resolution.CopyFrom(anypart_pb2.Resolution(
        object=p.object, part=seen.part or p.part, task=p.task, qualifiers=list(p.qualifiers),
        part_candidates=list(p.parts), rule=p.rule, confidence=p.confidence, chosen_detection=seen.detection_rank))
    if seen.box is not None:
        x0, y0, x1, y1 = seen.box.box
        resp.box.CopyFrom(common_pb2.Box(x0=x0, y0=y0, x1=x1, y1=y1, score=seen.box.score, label=seen.box.label))
        resp.has_box = True
    resp.timings.extend(common_pb2.StageTiming(stage=k, ms=v) for k, v in timings.items())
    return resp


async def _perceive_beside_prepare(job: GraspJob, stages: Stages, deadline: Deadline, scene_key: str, overlap: bool,
                                   tm: StageClock) -> tuple[Perceived, bool]:
    """Step 2 with PrepareScene started first and running beside it (``overlap=False``: before it). Returns what
    was perceived and whether the scene was prepared (a failed preparation is not an error: step 3 then sends
    the depth inline)."""
    async def prepare():
        t = time.perf_counter()
        await stages.prepare_scene(scene_key, job.depth, job.K, deadline.left("prepare_scene"))
        tm.add("prepare_scene", t)

    prep = asyncio.create_task(prepare())
    if not overlap:
        await asyncio.wait([prep])
    try:
        seen = await perceive(stages, deadline, job.request_id, job.prompt, job.rgb, job.depth, job.options,
                              job.provided_box, tm)
        t_wait = time.perf_counter()
        try:
            await prep
            prepared = True
        except NotFound:
            prepared = False
        tm.add("wait_prepare", t_wait)
        return seen, prepared
    finally:
        if not prep.done():
            prep.cancel()


async def run_job(job: GraspJob, stages: Stages, deadline: Deadline, overlap: bool = True,
                  tm: StageClock | None = None) -> tuple[Perceived, GraspSet, dict[str, float]]:
    """Steps 2 and 3 with the scene prepared at t=0, overlapping perception (``overlap=False``: before it, the
    paper's serial order, for benchmarks). Returns what was perceived, the grasps and the stage timings (ms)."""
    t_start = time.perf_counter()
    tm = tm or StageClock()
    # The scene's key is ours, never the caller's string: two callers that send one request id cannot
    # read or replace each other's prepared scene.
    scene_key = uuid.uuid4().hex
    if job.provided_mask is not None:
        # nothing to overlap: one PredictGrasps with the depth inline (one round trip, no cached scene), not
        # PrepareScene then PredictGrasps
        seen, prepared = Perceived(job.provided_mask, None, 1.0, job.prompt.part), False
    else:
        seen, prepared = await _perceive_beside_prepare(job, stages, deadline, scene_key, overlap, tm)
    t = time.perf_counter()
    grasps = await predict(job, scene_key, prepared, seen.mask, stages, deadline)
    tm.add("predict_grasps", t)
    tm.ms["total"] = (time.perf_counter() - t_start) * 1000.0
    return seen, grasps, tm.ms


async def grasp_part(req: anypart_pb2.GraspPartRequest, stages: Stages, deadline: Deadline,
                     grasp_backend: str | None = None, overlap: bool = True,
                     release_request: bool = False) -> anypart_pb2.GraspPartResponse:
    """The four steps for one request: decode (in a worker thread: the event loop never waits on it), perceive,
    predict, encode. ``grasp_backend``: the backend this cluster runs, checked against the caller's expectation.
    ``release_request``: clear the request's images once decoded (the server owns its request; a caller that
    sends the same request again does not)."""
    t0 = time.perf_counter()
    tm = StageClock()
    if req.options.grasp_backend and grasp_backend and req.options.grasp_backend != grasp_backend:
        raise FailedPrecondition(f"this cluster's grasp service runs {grasp_backend!r}, not "
                                 f"{req.options.grasp_backend[:64]!r}")
    job = await to_thread_to_end(decode_job, req)  # a cancelled call keeps its slot until decoding ends
    if release_request:  # decoded into the job: the wire copies go now, not at the end of the call
        for f in ("rgb", "depth", "provided_mask"):
            req.ClearField(f)
    tm.add("validate", t0)
    seen, grasps, ms = await run_job(job, stages, deadline, overlap, tm)
    ms["total"] += ms["validate"]
    return encode_response(job, seen, grasps, ms)
