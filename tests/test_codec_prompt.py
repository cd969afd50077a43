from __future__ import annotations

import numpy as np
import pytest

from anypart import codec
from anypart.errors import InvalidArgument
from anypart.grasps import grasp_frame, matrix_from_quat, quat_from_matrix
from anypart.prompt import parse_prompt
from anypart.v1 import common_pb2 as pb


@pytest.mark.parametrize("seed", range(5))
def test_rle_round_trip(seed):
    rng = np.random.default_rng(seed)
    m = rng.random((37, 53)) > 0.6
    msg = codec.encode_mask(m)
    assert msg.encoding == pb.MASK_ENCODING_RLE
    np.testing.assert_array_equal(codec.decode_mask(msg), m)
    for enc in (pb.MASK_ENCODING_PNG, pb.MASK_ENCODING_RAW):
        np.testing.assert_array_equal(codec.decode_mask(codec.encode_mask(m, enc)), m)


def test_raw_image_byte_length_must_match():
    img = codec.encode_image(np.zeros((4, 5, 3), np.uint8))
    img.data = img.data[:-1]
    with pytest.raises(InvalidArgument) as e:
        codec.decode_image(img)
    assert e.value.violations[0][0] == "rgb.data"


def test_png_and_jpeg_images_decode():
    rng = np.random.default_rng(0)
    img = rng.integers(0, 255, (20, 30, 3), dtype=np.uint8)
    np.testing.assert_array_equal(codec.decode_image(codec.encode_image(img, pb.PIXEL_FORMAT_PNG)), img)
    assert codec.decode_image(codec.encode_image(img, pb.PIXEL_FORMAT_JPEG)).shape == img.shape


@pytest.mark.parametrize("bad", [np.nan, -0.5, np.inf])
def test_depth_rejects_nan_negative_inf(bad):
    d = np.ones((4, 4), np.float32)
    d[1, 2] = bad
    with pytest.raises(InvalidArgument) as e:
        codec.decode_depth(codec.encode_depth(d))
    assert e.value.violations[0][0] == "depth.data"


def test_depth_uint16_millimetres():
    d = np.full((3, 3), 0.512, np.float32)
    out = codec.decode_depth(codec.encode_depth(d, pb.DEPTH_ENCODING_UINT16))
    np.testing.assert_allclose(out, 0.512, atol=1e-6)


def test_float32_depth_is_forwarded_without_copies():
    """What the orchestrator does with a request's depth: decode (a read-only view of the message's bytes), then
    fill the next request's field with those same bytes; a writable or sliced array is encoded afresh."""
    d = np.random.default_rng(0).uniform(0.2, 2.0, (48, 64)).astype(np.float32)
    wire = codec.encode_depth(d)
    view = codec.decode_depth(wire)
    assert not view.flags.writeable and view.base is not None
    np.testing.assert_array_equal(view, d)
    assert codec._wire_bytes(view) is view.base.base  # the one bytes object read from the message
    out = pb.DepthImage()
    assert codec.encode_depth(view, out=out) is out and out.data == wire.data and (out.width, out.height) == (64, 48)
    assert codec._wire_bytes(d) is None and codec._wire_bytes(view[:, :32]) is None  # writable; not the whole bytes
    np.testing.assert_array_equal(codec.decode_depth(codec.encode_depth(view[:, :32])), d[:, :32])
    scaled = codec.decode_depth(pb.DepthImage(encoding=pb.DEPTH_ENCODING_FLOAT32, width=64, height=48,
                                              data=d.tobytes(), scale=0.5))
    assert scaled.flags.writeable and np.allclose(scaled, d * 0.5)  # a scale: a new array


def test_zero_intrinsics_rejected_per_field():
    with pytest.raises(InvalidArgument) as e:
        codec.decode_intrinsics(pb.CameraIntrinsics(fx=0, fy=0, cx=1, cy=1))
    assert {f for f, _ in e.value.violations} == {"intrinsics.fx", "intrinsics.fy"}


def test_transform_must_be_rigid():
    T = np.eye(4)
    T[0, 0] = 2
    with pytest.raises(InvalidArgument):
        codec.decode_transform(codec.encode_transform(T))
    assert codec.decode_transform(pb.Transform()) is None


@pytest.mark.parametrize("text,obj,part", [
    ("red mug, handle", "red mug", "handle"), ("mug: handle", "mug", "handle"),
    ("the handle of the red mug", "red mug", "handle"), ("knife's blade", "knife", "blade"),
])
def test_parse_prompt(text, obj, part):
    p = parse_prompt(text=text)
    assert (p.object, p.part) == (obj, part)


def test_parse_prompt_resolves_instructions_and_rejects_what_names_nothing():
    p = parse_prompt(text="mug")  # an object alone: pick it up, by its handle if it has one, else its body
    assert (p.object, p.parts, p.task, p.free_text) == ("mug", ("handle", "body"), "", True)
    p = parse_prompt(text="pour from the red jug")
    assert (p.object, p.part, p.task) == ("red jug", "handle", "pour")
    for bad in ("!!!", "the", "12 34"):
        with pytest.raises(InvalidArgument) as e:
            parse_prompt(text=bad)
        assert e.value.violations[0][0] == "prompt.text"
    with pytest.raises(InvalidArgument) as e:
        parse_prompt(object_="mug")
    assert e.value.violations[0][0] == "prompt.part"


@pytest.mark.parametrize("seed", range(10))
def test_grasp_frame_is_orthonormal_and_quaternions_round_trip(seed):
    rng = np.random.default_rng(seed)
    a, c = rng.normal(size=3), rng.normal(size=3)
    T = grasp_frame(a, c, rng.normal(size=3))
    np.testing.assert_allclose(T[:3, 2], a / np.linalg.norm(a))
    assert abs(T[:3, 1] @ T[:3, 2]) < 1e-12
    np.testing.assert_allclose(matrix_from_quat(quat_from_matrix(T[:3, :3])), T[:3, :3], atol=1e-9)
