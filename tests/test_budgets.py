"""No small request buys large work: decode budgets, header scans, run lengths, far-off cameras, tiny depths.

Each case here was found by a fuzzer or a review on the previous release (issue "Hardening, second
round"); each test fails on that code.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import time

import cv2
import numpy as np
import pytest

from anypart import codec
from anypart.errors import InvalidArgument
from anypart.v1 import common_pb2 as pb

_RSS_PROBE = r"""
import json, sys
import cv2, numpy as np
from anypart import codec
from anypart.v1 import common_pb2 as pb
data = open(sys.argv[1], "rb").read()
before = int(next(l for l in open("/proc/self/status") if l.startswith("VmRSS")).split()[1])  # kB, now
if sys.argv[2] == "codec":
    rgb = codec.decode_image(pb.Image(format=pb.PIXEL_FORMAT_PNG, data=data), "rgb")
else:  # the previous release's decode: the file's own depth, then a float64 division
    arr = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
    rgb = cv2.cvtColor((arr / 257).astype(np.uint8), cv2.COLOR_BGRA2RGB)
# VmHWM, this process image's own peak (getrusage's maxrss would also count the forked parent's pages before exec)
after = int(next(l for l in open("/proc/self/status") if l.startswith("VmHWM")).split()[1])
print(json.dumps({"shape": list(rgb.shape), "dtype": str(rgb.dtype), "delta_kb": after - before}))
"""


@pytest.mark.slow
def test_a_16_bit_rgba_png_at_the_pixel_limit_decodes_without_a_16_bit_or_float_copy(tmp_path):
    """A 16-bit RGBA PNG of 4096 x 3072 compresses to a few MB; decoded it is a 38 MB RGB frame. The previous
    decode held the file's 16-bit array and a float64 copy of it (~540 MB measured); the codec's must stay
    under 4x the frame and under half of the previous one measured in the same way."""
    big = np.zeros((3072, 4096, 4), np.uint16)
    big[::7, ::5] = 40000
    ok, buf = cv2.imencode(".png", big)
    assert ok and len(buf) < 8 << 20
    path = tmp_path / "bomb.png"
    path.write_bytes(buf.tobytes())
    env = {"PATH": os.environ.get("PATH", ""), "HOME": os.environ.get("HOME", "/tmp"), "PYTHONPATH": os.getcwd()}

    def probe(which):
        out = subprocess.run([sys.executable, "-c", _RSS_PROBE, str(path), which], capture_output=True, text=True,
                             timeout=120, env=env)
        assert out.returncode == 0, out.stderr[-2000:]
        return json.loads(out.stdout.strip().splitlines()[-1])

    new, old = probe("codec"), probe("previous")
    assert new["shape"] == [3072, 4096, 3] and new["dtype"] == "uint8"
    assert new["delta_kb"] / 1e3 < 4 * 3072 * 4096 * 3 / 1e6 and new["delta_kb"] < 0.5 * old["delta_kb"], (new, old)


def test_16_bit_and_alpha_pngs_decode_to_the_same_8_bit_rgb():
    rgb = (np.arange(12 * 10 * 3).reshape(12, 10, 3) % 256).astype(np.uint8)
    bgr16 = cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR).astype(np.uint16) * 257
    bgra = np.concatenate([cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), np.full((12, 10, 1), 255, np.uint8)], 2)
    for arr in (bgr16, bgra):
        ok, buf = cv2.imencode(".png", arr)
        out = codec.decode_image(pb.Image(format=pb.PIXEL_FORMAT_PNG, data=buf.tobytes()))
        assert out.dtype == np.uint8 and np.array_equal(out, rgb)


def test_jpeg_fill_bytes_are_scanned_in_bounded_time_and_segments_are_capped():
    ok, buf = cv2.imencode(".jpg", np.zeros((8, 8, 3), np.uint8))
    jpg = buf.tobytes()
    filled = jpg[:2] + b"\xff" * (8 << 20) + jpg[2:]  # 8 MB of fill bytes before the first marker
    t0 = time.perf_counter()
    assert codec.encoded_size(filled) == (8, 8)
    assert time.perf_counter() - t0 < 0.2  # was ~3 s in Python
    segments = jpg[:2] + b"\xff\xfe\x00\x02" * 100_000 + jpg[2:]  # 100k empty comment segments
    t0 = time.perf_counter()
    with pytest.raises(ValueError, match="segments"):
        codec.encoded_size(segments)
    assert time.perf_counter() - t0 < 0.05


def test_rle_masks_refuse_empty_runs_and_too_many_runs_before_any_work():
    h, w = 480, 640
    zeros = pb.Mask(encoding=pb.MASK_ENCODING_RLE, width=w, height=h, counts=[h * w] + [0] * 2_000_000)
    t0 = time.perf_counter()
    with pytest.raises(InvalidArgument) as e:
        codec.decode_mask(zeros)
    assert e.value.violations[0][0] == "mask.counts" and time.perf_counter() - t0 < 0.2
    inner_zero = pb.Mask(encoding=pb.MASK_ENCODING_RLE, width=2, height=2, counts=[1, 0, 3])
    with pytest.raises(InvalidArgument, match="is 0"):
        codec.decode_mask(inner_zero)
    m = np.zeros((4, 5), bool)
    m[0, 0] = m[2, 1:4] = True
    assert np.array_equal(codec.decode_mask(codec.encode_mask(m)), m)  # a leading empty run is still allowed


def test_a_camera_wider_than_170_degrees_is_refused_naming_the_focal_length():
    with pytest.raises(InvalidArgument) as e:
        codec.decode_intrinsics(pb.CameraIntrinsics(fx=1.0, fy=600.0, cx=-600.0, cy=240.0), size=(480, 640))
    assert [f for f, _ in e.value.violations] == ["intrinsics.fx"]
    codec.decode_intrinsics(pb.CameraIntrinsics(fx=300.0, fy=300.0, cx=320.0, cy=240.0), size=(480, 640))


def test_a_depth_of_a_few_pixels_is_invalid_argument_not_internal():
    from anypart.geometry import Intrinsics
    from anypart.grasp.scene import prepare_scene

    d = np.zeros((480, 640), np.float32)
    d[200:202, 300:305] = 0.6  # 10 valid pixels, one voxel
    with pytest.raises(InvalidArgument) as e:
        prepare_scene(d, Intrinsics(600.0, 600.0, 320.0, 240.0))
    assert e.value.violations[0][0] == "depth.data"


def test_grasp_part_checks_every_header_before_decoding_the_rgb(monkeypatch):
    """A request whose depth does not match its image is refused before the image is decoded."""
    from anypart.orchestrator import pipeline
    from anypart.v1 import anypart_pb2

    decoded = []
    monkeypatch.setattr(pipeline, "decode_image", lambda *a, **k: decoded.append(1))
    rgb = codec.encode_image(np.zeros((48, 64, 3), np.uint8), pb.PIXEL_FORMAT_PNG)
    req = anypart_pb2.GraspPartRequest(rgb=rgb, depth=codec.encode_depth(np.zeros((40, 64), np.float32)),
                                       intrinsics=pb.CameraIntrinsics(fx=60, fy=60, cx=32, cy=24))
    req.prompt.object, req.prompt.part = "mug", "handle"
    with pytest.raises(InvalidArgument) as e:
        pipeline.decode_job(req)
    assert e.value.violations[0][0] == "depth" and not decoded


def test_a_cancelled_call_waits_for_its_thread_and_cleans_up_what_it_made():
    """Work cancelled means threads stopped or never started: the cancelled caller is released only when its
    running thread ends (its slot stays counted), queued work never starts, and a result made for nobody is
    handed to ``cleanup``."""
    import asyncio
    import threading

    from anypart.serving.threads import to_thread_to_end

    ended, cleaned = threading.Event(), []

    def work():
        time.sleep(0.3)
        ended.set()
        return "frame-key"

    async def main():
        t = asyncio.ensure_future(to_thread_to_end(work, cleanup=cleaned.append))
        await asyncio.sleep(0.05)
        t0 = time.perf_counter()
        t.cancel()
        with pytest.raises(asyncio.CancelledError):
            await t
        return time.perf_counter() - t0

    waited = asyncio.run(main())
    assert ended.is_set() and waited > 0.2 and cleaned == ["frame-key"]


def test_a_shared_memory_frame_written_for_a_cancelled_call_is_removed(tmp_path):
    import asyncio

    from anypart.orchestrator import stages as st
    from anypart.serving.shm import SharedFrames

    shm = SharedFrames(str(tmp_path))
    depth = np.zeros((2048, 2048), np.float32)  # 16 MB: written in a worker thread

    async def main():
        t = asyncio.ensure_future(st._copy(depth.nbytes, shm.put, depth, cleanup=lambda k: k and shm.drop(k)))
        await asyncio.sleep(0)
        t.cancel()
        with pytest.raises(asyncio.CancelledError):
            await t

    asyncio.run(main())
    assert os.listdir(tmp_path) == []


def test_a_caller_deadline_is_capped():
    from anypart.orchestrator.server import MAX_TIMEOUT_S
    from anypart.orchestrator.stages import Deadline

    assert Deadline(10 * 3600.0, 30.0, MAX_TIMEOUT_S).left("x") <= MAX_TIMEOUT_S
    assert 29.0 < Deadline(None, 30.0, MAX_TIMEOUT_S).left("x") <= 30.0


def test_one_minimum_of_valid_mask_pixels_for_the_orchestrator_and_the_grasp_stage():
    """A mask with 3-4 valid pixels once passed the orchestrator (3) and failed the grasp stage (5) under another
    field's name; one minimum now, and a model's mask below it is "part not found", not a grasp-stage error."""
    from anypart.grasps import MIN_MASK_PIXELS
    from anypart.orchestrator import pipeline
    from anypart.v1 import anypart_pb2

    depth = np.full((48, 64), 0.6, np.float32)
    m = np.zeros((48, 64), bool)
    m[10, 10:10 + MIN_MASK_PIXELS - 1] = True
    req = anypart_pb2.GraspPartRequest(rgb=codec.encode_image(np.zeros((48, 64, 3), np.uint8)),
                                       depth=codec.encode_depth(depth), provided_mask=codec.encode_mask(m),
                                       intrinsics=pb.CameraIntrinsics(fx=60, fy=60, cx=32, cy=24))
    req.prompt.object, req.prompt.part = "mug", "handle"
    with pytest.raises(InvalidArgument) as e:
        pipeline.decode_job(req)
    assert e.value.violations[0][0] == "provided_mask" and str(MIN_MASK_PIXELS) in e.value.violations[0][1]


def test_a_jpeg_with_an_exif_rotation_decodes_as_stored():
    """EXIF orientation is not applied: the pixels must stay aligned with the depth they came with."""
    img = np.zeros((40, 60, 3), np.uint8)
    img[:, :30] = 255
    jpg = cv2.imencode(".jpg", img)[1].tobytes()
    # an APP1 Exif segment with Orientation = 6 (rotate 90 degrees), little-endian TIFF
    tiff = b"II*\x00\x08\x00\x00\x00" + b"\x01\x00" + b"\x12\x01\x03\x00\x01\x00\x00\x00\x06\x00\x00\x00" + b"\x00\x00\x00\x00"
    app1 = b"Exif\x00\x00" + tiff
    rotated = jpg[:2] + b"\xff\xe1" + (len(app1) + 2).to_bytes(2, "big") + app1 + jpg[2:]
    out = codec.decode_image(pb.Image(format=pb.PIXEL_FORMAT_JPEG, data=rotated))
    assert out.shape == (40, 60, 3) and out[:, :25].mean() > 200 and out[:, 35:].mean() < 50


def test_work_still_queued_when_its_call_is_cancelled_never_starts():
    import asyncio
    import threading

    from anypart.serving import threads

    release, ran = threading.Event(), []

    async def main():
        busy = [asyncio.ensure_future(threads.to_thread_to_end(release.wait, 5)) for _ in range(threads.POOL_WORKERS)]
        await asyncio.sleep(0.05)  # every worker is taken
        queued = asyncio.ensure_future(threads.to_thread_to_end(ran.append, "ran"))
        await asyncio.sleep(0.05)
        queued.cancel()
        with pytest.raises(asyncio.CancelledError):
            await queued
        release.set()
        await asyncio.gather(*busy)
        await asyncio.sleep(0.05)

    asyncio.run(main())
    assert ran == []
