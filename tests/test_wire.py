"""Frames on the wire without copies (anypart.wire): serialized by hand on the way out, split off the wire bytes
on the way in, the rest of each message parsed as protobuf would."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from anypart import codec, wire
from anypart.services import LARGE_FIELDS
from anypart.v1 import anypart_pb2, common_pb2 as pb, detector_pb2, grasp_pb2


def _grasp_part(seed: int = 0) -> anypart_pb2.GraspPartRequest:
    rng = np.random.default_rng(seed)
    rgb = rng.integers(0, 255, (6, 8, 3), dtype=np.uint8)
    depth = rng.random((6, 8)).astype(np.float32)
    mask = rng.random((6, 8)) > 0.5
    req = anypart_pb2.GraspPartRequest(rgb=codec.encode_image(rgb), request_id="r-1",
                                       prompt=anypart_pb2.Prompt(object="mug", part="handle"),
                                       provided_mask=codec.encode_mask(mask))
    codec.encode_depth(depth, out=req.depth)
    req.options.top_k = 3
    return req


def _rebuilt(msg, payloads):
    """``msg`` with its split-off payloads put back (what protobuf's own parse gives)."""
    out = type(msg)()
    out.CopyFrom(msg)
    for path, view in payloads.items():
        outer, inner = path.split(".")
        field = getattr(getattr(out, outer), inner)
        if isinstance(field, bytes):
            setattr(getattr(out, outer), inner, bytes(view))
        else:
            field.extend(int(v) for v in wire.unpack_varints(view, 1 << 30))
    return out


def test_serialize_with_is_the_wire_form_of_the_message_with_its_payloads_set():
    rgb = np.arange(4 * 5 * 3, dtype=np.uint8).reshape(4, 5, 3)
    depth = np.linspace(0.2, 1.0, 20, dtype=np.float32).reshape(4, 5)
    req = detector_pb2.DetectRequest(image=codec.image_header(rgb), request_id="x", prompts=["mug", "cup"])
    header, arr = codec.depth_header(depth)
    req.depth.CopyFrom(header)
    raw = wire.serialize_with(req, [("image.data", rgb), ("depth.data", arr)])
    ref = detector_pb2.DetectRequest(image=codec.encode_image(rgb), request_id="x", prompts=["mug", "cup"])
    codec.encode_depth(depth, out=ref.depth)
    assert detector_pb2.DetectRequest.FromString(raw) == ref
    with pytest.raises(ValueError, match="unset bytes field"):
        wire.serialize_with(ref, [("image.data", rgb)])  # already set: the two would not merge as meant
    with pytest.raises(ValueError, match="unset bytes field"):
        wire.serialize_with(req, [("image.width", rgb)])  # not a bytes field


def test_split_payloads_gives_views_of_the_wire_bytes_and_the_same_message_as_protobuf():
    req = _grasp_part()
    raw = req.SerializeToString()
    cls, paths = LARGE_FIELDS["/anypart.v1.AnyPartService/GraspPart"]
    msg, got = wire.split_payloads(raw, cls, paths)
    assert sorted(got) == ["depth.data", "provided_mask.counts", "rgb.data"]
    for view in got.values():  # no copy: each one a read-only window on the received bytes
        assert view.obj is raw and view.readonly
    assert not msg.rgb.data and not msg.depth.data and not len(msg.provided_mask.counts)
    assert _rebuilt(msg, got) == req
    # handlers read the views only for this very request, and the fields themselves otherwise
    with wire.receiving(msg, got):
        assert wire.payload(msg, "rgb.data") is got["rgb.data"]
        other = anypart_pb2.GraspPartRequest()
        other.CopyFrom(req)
        assert wire.payload(other, "rgb.data") == req.rgb.data
    assert wire.payload(msg, "rgb.data") == b""


def test_split_payloads_follows_protobufs_merge_rules_and_falls_back_where_it_does_not_walk():
    cls, paths = LARGE_FIELDS["/anypart.v1.DetectorService/Detect"]
    first = detector_pb2.DetectRequest(image=pb.Image(format=pb.PIXEL_FORMAT_RGB8, data=b"old", width=1))
    second = detector_pb2.DetectRequest(image=pb.Image(data=b"new!", height=2), prompts=["a"])
    raw = first.SerializeToString() + second.SerializeToString()  # a field twice: merged, the last bytes win
    msg, got = wire.split_payloads(raw, cls, paths)
    assert _rebuilt(msg, got) == cls.FromString(raw) and bytes(got["image.data"]) == b"new!"
    # mask runs sent unpacked, or in two packed runs (protobuf concatenates): the ordinary parse
    gp_cls, gp_paths = LARGE_FIELDS["/anypart.v1.AnyPartService/GraspPart"]
    twice = (anypart_pb2.GraspPartRequest(provided_mask=pb.Mask(counts=[1, 2])).SerializeToString()
             + anypart_pb2.GraspPartRequest(provided_mask=pb.Mask(counts=[3])).SerializeToString())
    msg, got = wire.split_payloads(twice, gp_cls, gp_paths)
    assert got == {} and list(msg.provided_mask.counts) == [1, 2, 3]
    # more fields than the walk takes: parsed the ordinary way, nothing split
    many = detector_pb2.DetectRequest(prompts=["p"] * (wire.MAX_WALK_FIELDS + 1),
                                      image=pb.Image(data=b"xyz")).SerializeToString()
    msg, got = wire.split_payloads(many, cls, paths)
    assert got == {} and msg == cls.FromString(many)


def test_split_payloads_refuses_what_protobuf_refuses():
    cls, paths = LARGE_FIELDS["/anypart.v1.AnyPartService/GraspPart"]
    raw = _grasp_part(1).SerializeToString()
    rng = np.random.default_rng(0)
    agreed = stricter = 0
    for k in range(400):
        b = bytearray(raw)
        cut = int(rng.integers(1, len(b)))
        if k % 2:
            b = b[:cut]  # truncated
        else:
            for i in rng.integers(0, len(b), 3):
                b[i] = int(rng.integers(0, 256))  # flipped bytes
        b = bytes(b)
        try:
            ref = cls.FromString(b)
        except Exception:
            ref = None
        try:
            msg, got = wire.split_payloads(b, cls, paths)
            mine = _rebuilt(msg, got)
        except Exception:
            mine = None
        if ref is None:
            assert mine is None, k
        elif mine is not None:
            assert mine == ref, k
            agreed += 1
        else:
            stricter += 1  # refused here, accepted by protobuf (a mask run of 2^32 or more, which it truncates)
    assert agreed > 50  # the comparison ran on many accepted messages, not only on refusals
    assert stricter <= 0.05 * (agreed + stricter), (stricter, agreed)


@pytest.mark.skipif(__import__("google.protobuf.internal.api_implementation", fromlist=["Type"]).Type() != "upb",
                    reason="upb's refusals (the pure-Python protobuf accepts overlong keys)")
def test_overlong_keys_and_lengths_are_refused_as_protobuf_refuses_them():
    cls, paths = LARGE_FIELDS["/anypart.v1.DetectorService/Detect"]
    ok = detector_pb2.DetectRequest(request_id="x").SerializeToString()  # field 1 (request_id), length 1, "x"
    padded_key = bytes([ok[0] | 0x80, 0x80, 0x80, 0x80, 0x80, 0x00]) + ok[1:]  # the same key in 6 bytes
    padded_len = ok[:1] + bytes([ok[1] | 0x80, 0x80, 0x80, 0x80, 0x80, 0x00]) + ok[2:]
    for raw in (padded_key, padded_len):
        with pytest.raises(Exception):
            cls.FromString(raw)
        with pytest.raises(ValueError):
            wire.split_payloads(raw, cls, paths)
    with pytest.raises(ValueError, match="2\\^32"):
        wire.unpack_varints(memoryview(bytes([0x85, 0x80, 0x80, 0x80, 0x10])), 4)  # 2^32 + 5


def test_the_walk_is_bounded_over_all_levels_whatever_the_request():
    """1,300 occurrences of a frame's message field, each of 4,095 tiny unknown fields (16 MB): the walk stops
    within its budget and protobuf's own parse answers, in milliseconds rather than seconds."""
    import time

    cls, paths = LARGE_FIELDS["/anypart.v1.AnyPartService/GraspPart"]
    unknown = b"\xf8\x07\x01" * 4095  # field 127, varint 1: unknown to the message
    inner = bytes([0x12]) + wire._encode_varint(len(unknown)) + unknown  # rgb (field 2), a submessage
    raw = inner * 1300
    t0 = time.perf_counter()
    msg, got = wire.split_payloads(raw, cls, paths)
    assert time.perf_counter() - t0 < 0.5 and got == {}
    assert msg == cls.FromString(raw)


def test_a_frames_field_sent_many_times_is_left_to_protobufs_parse():
    cls, paths = LARGE_FIELDS["/anypart.v1.DetectorService/Detect"]
    one = detector_pb2.DetectRequest(image=pb.Image(data=b"px")).SerializeToString()
    msg, got = wire.split_payloads(one * wire.MAX_SPLIT_OCCURRENCES, cls, paths)
    assert bytes(got["image.data"]) == b"px"
    msg, got = wire.split_payloads(one * (wire.MAX_SPLIT_OCCURRENCES + 1), cls, paths)
    assert got == {} and msg.image.data == b"px"


def test_mask_runs_are_counted_before_they_are_decoded():
    h, w = 480, 640
    counts = [h * w] + [0] * 2_000_000
    raw = anypart_pb2.GraspPartRequest(provided_mask=pb.Mask(encoding=pb.MASK_ENCODING_RLE, width=w, height=h,
                                                              counts=counts)).SerializeToString()
    msg, got = wire.split_payloads(raw, *LARGE_FIELDS["/anypart.v1.AnyPartService/GraspPart"])
    with pytest.raises(codec.InvalidArgument, match="more than"):
        codec.decode_mask(msg.provided_mask, "provided_mask", counts=got["provided_mask.counts"])
    assert list(wire.unpack_varints(memoryview(bytes([0x96, 0x01, 0x00, 0xFF, 0xFF, 0x03])), 3)) == [150, 0, 65535]
    with pytest.raises(ValueError, match="truncated"):
        wire.unpack_varints(memoryview(bytes([0x96])), 3)
    m = np.zeros((4, 5), bool)
    m[1, 2:] = True
    raw = anypart_pb2.GraspPartRequest(provided_mask=codec.encode_mask(m)).SerializeToString()
    msg, got = wire.split_payloads(raw, *LARGE_FIELDS["/anypart.v1.AnyPartService/GraspPart"])
    assert codec.has_mask(msg.provided_mask, got["provided_mask.counts"])
    assert np.array_equal(codec.decode_mask(msg.provided_mask, counts=got["provided_mask.counts"]), m)


_BUILD_PROBE = r"""
import json, sys
import numpy as np
from anypart import codec, wire
from anypart.v1 import detector_pb2
rgb = np.full((1200, 1600, 3), 7, np.uint8)
depth = np.full((1200, 1600), 0.6, np.float32)
def hwm():
    return int(next(l for l in open("/proc/self/status") if l.startswith("VmHWM")).split()[1])
open("/proc/self/clear_refs", "w").write("5")
before = hwm()
if sys.argv[1] == "wire":
    req = detector_pb2.DetectRequest(image=codec.image_header(rgb), prompts=["mug"])
    header, arr = codec.depth_header(depth)
    req.depth.CopyFrom(header)
    raw = wire.serialize_with(req, [("image.data", rgb), ("depth.data", arr)])
else:  # the previous release: the frames set in the message, then the message serialized
    req = detector_pb2.DetectRequest(image=codec.encode_image(rgb), prompts=["mug"])
    codec.encode_depth(depth, out=req.depth)
    raw = req.SerializeToString()
print(json.dumps({"len": len(raw), "rise_kb": hwm() - before}))
"""


@pytest.mark.skipif(not os.path.exists("/proc/self/clear_refs"), reason="needs Linux's /proc peak reset")
def test_a_detect_request_is_built_holding_its_frame_once():
    """The orchestrator's Detect request for a 1600 x 1200 frame (13.4 MB): the previous build held it in the
    message and again in its serialization; by hand it is held once, in the wire bytes."""
    env = {"PATH": os.environ.get("PATH", ""), "HOME": os.environ.get("HOME", "/tmp"), "PYTHONPATH": os.getcwd()}

    def probe(which):
        out = subprocess.run([sys.executable, "-c", _BUILD_PROBE, which], capture_output=True, text=True,
                             timeout=120, env=env)
        assert out.returncode == 0, out.stderr[-2000:]
        return json.loads(out.stdout.strip().splitlines()[-1])

    new, old = probe("wire"), probe("message")
    frame_kb = 1200 * 1600 * 7 / 1e3
    assert abs(new["len"] - old["len"]) < 64
    assert new["rise_kb"] < 1.3 * frame_kb < old["rise_kb"], (new, old)
