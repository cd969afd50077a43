"""Conversions between protocol messages and numpy arrays, with validation.

Every decoder raises :class:`anypart.errors.InvalidArgument` naming the offending field;
nothing here trusts a caller's sizes. Arrays follow the conventions of ``common.proto``:
images H x W x 3 uint8 RGB, depth H x W float32 metres (0 = no measurement), masks H x W bool.
"""
from __future__ import annotations

import re

import cv2
import numpy as np

from anypart.errors import InvalidArgument
from anypart.geometry import Intrinsics
from anypart.v1 import common_pb2 as pb
from anypart.wire import payload, unpack_varints

MAX_SIDE = 8192  # pixels; larger images are rejected before any allocation
MAX_PIXELS = 4096 * 3072  # width x height of any decoded image or mask (12.6 MP: 38 MB as RGB), read from its header
MAX_FOCAL_PX = 1e5  # focal lengths beyond this (or below MIN_FOCAL_PX) are not a camera
MIN_FOCAL_PX = 1.0
MAX_FOV_DEG = 170.0  # a field of view wider than this (a focal length below size / (2 tan 85 deg)) is no camera
MAX_JPEG_SEGMENTS = 256  # segments before a JPEG's frame header (real files have fewer than 20)
MAX_MASK_RUNS = 1 << 20  # run lengths in an RLE mask (a part of a 12.6 MP frame has far fewer; send a PNG beyond)
DECODED_BYTES_PER_PIXEL = 3  # every encoded image is decoded straight to 8-bit RGB: the budget is 3 B per pixel


# ---------------------------------------------------------------- images
def _check_size(width: int, height: int, field: str) -> None:
    if width <= 0 or height <= 0:
        raise InvalidArgument(f"width and height must be positive (got {width}x{height})", field=field)
    if width > MAX_SIDE or height > MAX_SIDE:
        raise InvalidArgument(f"image side exceeds {MAX_SIDE} px (got {width}x{height})", field=field)
    if width * height > MAX_PIXELS:
        raise InvalidArgument(f"image has {width * height} pixels, more than {MAX_PIXELS} ({width}x{height})",
                              field=field)


_JPEG_FILL = re.compile(rb"\xff+")
_JPEG_SOF = {0xC0, 0xC1, 0xC2, 0xC3, 0xC5, 0xC6, 0xC7, 0xC9, 0xCA, 0xCB, 0xCD, 0xCE, 0xCF}


def encoded_size(data: bytes) -> tuple[int, int]:
    """(width, height) declared by a PNG or JPEG header, read without decoding; ValueError if there is none."""
    if data[:8] == b"\x89PNG\r\n\x1a\n":
        if len(data) < 24 or data[12:16] != b"IHDR":
            raise ValueError("PNG without an IHDR header")
        return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    if data[:2] == b"\xff\xd8":
        i, n, segments = 2, len(data), 0
        while i + 4 <= n:
            if data[i] != 0xFF:
                raise ValueError("JPEG marker expected")
            i = _JPEG_FILL.match(data, i).end() - 1  # any run of fill bytes, skipped in C
            if i + 4 > n:
                break
            marker = data[i + 1]
            segments += 1
            if segments > MAX_JPEG_SEGMENTS:
                raise ValueError(f"more than {MAX_JPEG_SEGMENTS} segments before the frame header")
            if marker in (0xD8, 0x01) or 0xD0 <= marker <= 0xD7:  # markers without a length
                i += 2
                continue
            length = int.from_bytes(data[i + 2:i + 4], "big")
            if marker in _JPEG_SOF:
                if i + 9 > n:
                    break
                return int.from_bytes(data[i + 7:i + 9], "big"), int.from_bytes(data[i + 5:i + 7], "big")
            if length < 2:
                raise ValueError("JPEG segment length below 2")
            i += 2 + length
        raise ValueError("JPEG without a frame header")
    raise ValueError("neither a PNG nor a JPEG")


def _imdecode(data: bytes, flags: int, field: str) -> np.ndarray:
    """cv2.imdecode after the header's size has passed the bounds (no allocation before that). ``flags`` must
    decode to 8 bits (IMREAD_COLOR or IMREAD_GRAYSCALE): a 16-bit or alpha file is reduced by the decoder row by
    row, never held at its own depth (3 bytes per pixel at most, whatever the file declares)."""
    if flags not in (cv2.IMREAD_COLOR, cv2.IMREAD_GRAYSCALE):
        raise ValueError("decode to 8-bit colour or grey only")
    flags |= cv2.IMREAD_IGNORE_ORIENTATION  # pixels as stored: an EXIF rotation would misalign them with the depth
    try:
        w, h = encoded_size(data)
    except ValueError as e:
        raise InvalidArgument(f"could not read the encoded image's header: {e}", field=f"{field}.data") from None
    _check_size(w, h, field)
    arr = cv2.imdecode(np.frombuffer(data, np.uint8), flags)
    if arr is None:
        raise InvalidArgument("could not decode the encoded image", field=f"{field}.data")
    if arr.shape[:2] != (h, w):  # a header that lies about the size
        raise InvalidArgument(f"decoded {arr.shape[1]}x{arr.shape[0]} but the header says {w}x{h}", field=f"{field}.data")
    return arr


def decode_image(msg: pb.Image, field: str = "rgb", data: bytes | memoryview | None = None) -> np.ndarray:
    """An RGB uint8 H x W x 3 array from an Image message (raw pixels: a read-only view of the message's bytes).
    ``data``: the pixels when they were received apart from the message (:func:`anypart.wire.payload`)."""
    fmt = msg.format
    if data is None:
        data = msg.data  # one read: each read of a bytes field copies it
    if not data:
        raise InvalidArgument("image data is empty", field=f"{field}.data")
    if fmt in (pb.PIXEL_FORMAT_PNG, pb.PIXEL_FORMAT_JPEG):
        arr = _imdecode(data, cv2.IMREAD_COLOR, field)  # 8-bit BGR whatever the file's depth and channels
        return cv2.cvtColor(arr, cv2.COLOR_BGR2RGB, dst=arr)  # in place: no second frame
    if fmt in (pb.PIXEL_FORMAT_RGB8, pb.PIXEL_FORMAT_GRAY8):
        channels = msg.channels or (3 if fmt == pb.PIXEL_FORMAT_RGB8 else 1)
        want = 3 if fmt == pb.PIXEL_FORMAT_RGB8 else 1
        if channels != want:
            raise InvalidArgument(f"channels must be {want} for this format (got {channels})", field=f"{field}.channels")
        _check_size(msg.width, msg.height, field)
        expected = msg.width * msg.height * channels
        if len(data) != expected:
            raise InvalidArgument(
                f"byte length {len(data)} does not match width x height x channels = "
                f"{msg.width}x{msg.height}x{channels} = {expected}",
                field=f"{field}.data",
            )
        arr = np.frombuffer(data, np.uint8).reshape(msg.height, msg.width, channels)
        return np.repeat(arr, 3, axis=2) if channels == 1 else arr
    raise InvalidArgument("format must be set (RGB8, GRAY8, PNG or JPEG)", field=f"{field}.format")


def encode_image(rgb: np.ndarray, fmt: int = pb.PIXEL_FORMAT_RGB8) -> pb.Image:
    rgb = np.ascontiguousarray(rgb, dtype=np.uint8)
    if rgb.ndim != 3 or rgb.shape[2] != 3:
        raise ValueError(f"expected H x W x 3 uint8 RGB, got {rgb.shape}")
    h, w = rgb.shape[:2]
    if fmt == pb.PIXEL_FORMAT_RGB8:
        return pb.Image(format=fmt, data=rgb.tobytes(), width=w, height=h, channels=3)
    ext = ".png" if fmt == pb.PIXEL_FORMAT_PNG else ".jpg"
    ok, buf = cv2.imencode(ext, cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    if not ok:
        raise ValueError("encoding failed")
    return pb.Image(format=fmt, data=buf.tobytes(), width=w, height=h, channels=3)


def image_size(msg: pb.Image, field: str = "rgb", data: bytes | memoryview | None = None) -> tuple[int, int]:
    """(height, width) of an image message from its header or fields, within the size bounds, without decoding
    (``data`` as for :func:`decode_image`)."""
    if msg.format in (pb.PIXEL_FORMAT_RGB8, pb.PIXEL_FORMAT_GRAY8):
        _check_size(msg.width, msg.height, field)
        return msg.height, msg.width
    if msg.format not in (pb.PIXEL_FORMAT_PNG, pb.PIXEL_FORMAT_JPEG):
        raise InvalidArgument("format must be set (RGB8, GRAY8, PNG or JPEG)", field=f"{field}.format")
    try:
        w, h = encoded_size(msg.data if data is None else data)
    except ValueError as e:
        raise InvalidArgument(f"could not read the encoded image's header: {e}", field=f"{field}.data") from None
    _check_size(w, h, field)
    return h, w


# ---------------------------------------------------------------- depth
_DEPTH_FORMATS = {pb.DEPTH_ENCODING_UINT16: (2, "<u2", 0.001),  # bytes per pixel, dtype, default scale to metres
                  pb.DEPTH_ENCODING_FLOAT32: (4, "<f4", 1.0)}


def depth_nbytes(msg: pb.DepthImage, field: str = "depth") -> int:
    """The byte count a DepthImage's width, height and encoding imply, after the size bounds."""
    _check_size(msg.width, msg.height, field)
    if msg.encoding not in _DEPTH_FORMATS:
        raise InvalidArgument("encoding must be UINT16 (millimetres) or FLOAT32 (metres)", field=f"{field}.encoding")
    return msg.width * msg.height * _DEPTH_FORMATS[msg.encoding][0]


def decode_depth(msg: pb.DepthImage, field: str = "depth", data: bytes | bytearray | None = None) -> np.ndarray:
    """Float32 H x W depth in metres; 0 marks pixels without a measurement. Float32 metres at scale 1 (what the
    SDK and the orchestrator send) come back as a view of the message's bytes (read-only), without a copy;
    other encodings as a new array. ``data``: the pixels when they did not come in the message (shared memory:
    :mod:`anypart.serving.shm`), checked the same way."""
    nbytes = depth_nbytes(msg, field)
    itemsize, dtype, default_scale = _DEPTH_FORMATS[msg.encoding]
    if data is None:
        data = msg.data  # one read: each read of a bytes field copies it
    if len(data) != nbytes:
        raise InvalidArgument(
            f"byte length {len(data)} does not match width x height x {itemsize} = {nbytes}",
            field=f"{field}.data",
        )
    scale = msg.scale or default_scale
    if not np.isfinite(scale) or scale <= 0:
        raise InvalidArgument(f"scale must be a positive finite number (got {msg.scale})", field=f"{field}.scale")
    depth = np.frombuffer(data, dtype).reshape(msg.height, msg.width)
    if depth.dtype != np.float32 or scale != 1.0:
        depth = depth.astype(np.float32)  # one writable copy; the scale in place
        depth *= np.float32(scale)
    if msg.encoding == pb.DEPTH_ENCODING_FLOAT32:
        lo, hi = depth.min(), depth.max()  # NaN propagates through both: one pass each, no temporaries
        if not (np.isfinite(lo) and np.isfinite(hi)):
            raise InvalidArgument("depth contains NaN or infinite values (use 0 for no measurement)", field=f"{field}.data")
        if lo < 0:
            raise InvalidArgument("depth contains negative values", field=f"{field}.data")
    return depth


def decode_image_and_depth(request, wants_depth: bool) -> tuple[np.ndarray, np.ndarray | None]:
    """A Detect / Segment request's image, and its depth when the backend uses depth and one came (same size);
    the pixels as received (:func:`anypart.wire.payload`: views of the wire bytes under the servers' guard)."""
    image = decode_image(request.image, "image", payload(request, "image.data"))
    data = payload(request, "depth.data") if wants_depth and request.HasField("depth") else b""
    if not data:
        return image, None
    depth = decode_depth(request.depth, "depth", data)
    if depth.shape != image.shape[:2]:
        raise InvalidArgument(f"depth is {depth.shape[1]}x{depth.shape[0]} but the image is "
                              f"{image.shape[1]}x{image.shape[0]}", field="depth")
    return image, depth


def encode_depth(depth_m: np.ndarray, encoding: int = pb.DEPTH_ENCODING_FLOAT32, out: pb.DepthImage | None = None
                 ) -> pb.DepthImage:
    """A DepthImage of ``depth_m`` (metres); filled into ``out`` (a request's field) when given, which saves the
    copy that assigning a finished message would make. A depth that :func:`decode_depth` returned as a view of a
    message's bytes is sent as those bytes (read-only: they are the array)."""
    depth_m = np.asarray(depth_m)
    h, w = depth_m.shape
    msg = pb.DepthImage() if out is None else out
    msg.encoding, msg.width, msg.height = encoding, w, h
    if encoding == pb.DEPTH_ENCODING_UINT16:
        msg.data = np.clip(np.round(np.nan_to_num(depth_m) * 1000.0), 0, 65535).astype("<u2").tobytes()
        msg.scale = 0.001
        return msg
    wire = _wire_bytes(depth_m)
    msg.data = wire if wire is not None else np.ascontiguousarray(depth_m, dtype="<f4").tobytes()
    msg.scale = 1.0
    return msg


def _wire_bytes(a: np.ndarray) -> bytes | None:
    """The bytes object a read-only little-endian float32 array is a whole, contiguous view of, else None."""
    base = a.base.base if isinstance(a.base, np.ndarray) else a.base
    if (isinstance(base, bytes) and a.dtype == np.dtype("<f4") and a.flags.c_contiguous
            and not a.flags.writeable and len(base) == a.nbytes):
        return base
    return None


# ---------------------------------------------------------------- intrinsics / transforms
def decode_intrinsics(msg: pb.CameraIntrinsics, field: str = "intrinsics",
                      size: tuple[int, int] | None = None) -> Intrinsics:
    """Pinhole intrinsics; focal lengths within [MIN_FOCAL_PX, MAX_FOCAL_PX], the principal point within one
    image size of the image (``size`` = (H, W)) or within MAX_FOCAL_PX of the origin when no size is known."""
    vals = {"fx": msg.fx, "fy": msg.fy, "cx": msg.cx, "cy": msg.cy}
    bad = [(f"{field}.{k}", "must be finite") for k, v in vals.items() if not np.isfinite(v)]
    bad += [(f"{field}.{k}", f"must lie in [{MIN_FOCAL_PX:g}, {MAX_FOCAL_PX:g}] px")
            for k in ("fx", "fy") if np.isfinite(vals[k]) and not MIN_FOCAL_PX <= vals[k] <= MAX_FOCAL_PX]
    if size:  # a focal length so short that the view is wider than MAX_FOV_DEG is no camera (and spreads the
        # frame's points over kilometres)
        for k, extent in (("fx", size[1]), ("fy", size[0])):
            f_min = extent / (2.0 * np.tan(np.radians(MAX_FOV_DEG) / 2.0))
            if np.isfinite(vals[k]) and MIN_FOCAL_PX <= vals[k] < f_min:
                bad.append((f"{field}.{k}", f"must be at least {f_min:.1f} px for a {extent} px side "
                                            f"(a field of view below {MAX_FOV_DEG:g} deg)"))
    for k, extent in (("cx", size[1] if size else None), ("cy", size[0] if size else None)):
        lo, hi = (-extent, 2 * extent) if extent else (-MAX_FOCAL_PX, MAX_FOCAL_PX)
        if np.isfinite(vals[k]) and not lo <= vals[k] <= hi:
            bad.append((f"{field}.{k}", f"must lie in [{lo:g}, {hi:g}] px"))
    if bad:
        raise InvalidArgument(bad)
    return Intrinsics(**vals)


def encode_intrinsics(k: Intrinsics) -> pb.CameraIntrinsics:
    return pb.CameraIntrinsics(fx=k.fx, fy=k.fy, cx=k.cx, cy=k.cy)


def decode_transform(msg: pb.Transform, field: str = "t_base_cam") -> np.ndarray | None:
    """A 4x4 rigid transform, or None when the message is empty."""
    if not msg.matrix:
        return None
    if len(msg.matrix) != 16:
        raise InvalidArgument(f"matrix must have 16 values (got {len(msg.matrix)})", field=f"{field}.matrix")
    T = np.array(msg.matrix, dtype=np.float64).reshape(4, 4)
    if not np.isfinite(T).all():
        raise InvalidArgument("matrix contains NaN or infinite values", field=f"{field}.matrix")
    R = T[:3, :3]
    if not np.allclose(T[3], [0, 0, 0, 1], atol=1e-6) or not np.allclose(R @ R.T, np.eye(3), atol=1e-4) \
            or np.linalg.det(R) < 0:
        raise InvalidArgument("matrix must be a rigid transform (orthonormal rotation, last row 0 0 0 1)",
                              field=f"{field}.matrix")
    return T


def encode_transform(T: np.ndarray) -> pb.Transform:
    return pb.Transform(matrix=[float(v) for v in np.asarray(T, dtype=np.float64).reshape(16)])


# ---------------------------------------------------------------- headers for frames sent by hand
def image_header(image: np.ndarray) -> pb.Image:
    """An RGB8 Image message without its pixels (:func:`anypart.wire.serialize_with` adds them as
    ``"<field>.data"``)."""
    h, w = image.shape[:2]
    if image.ndim != 3 or image.shape[2] != 3 or image.dtype != np.uint8:
        raise ValueError(f"expected H x W x 3 uint8 RGB, got {image.shape} {image.dtype}")
    return pb.Image(format=pb.PIXEL_FORMAT_RGB8, width=w, height=h, channels=3)


def depth_header(depth_m: np.ndarray) -> tuple[pb.DepthImage, np.ndarray]:
    """A float32 DepthImage message without its pixels, and the little-endian float32 array to send as them."""
    arr = np.ascontiguousarray(depth_m, dtype="<f4")
    h, w = arr.shape
    return pb.DepthImage(encoding=pb.DEPTH_ENCODING_FLOAT32, width=w, height=h, scale=1.0), arr


# ---------------------------------------------------------------- masks
def rle_encode(mask: np.ndarray) -> list[int]:
    """Row-major run lengths alternating off/on, starting with off."""
    flat = np.asarray(mask, dtype=bool).ravel()
    if flat.size == 0:
        return []
    change = np.flatnonzero(flat[1:] != flat[:-1]) + 1
    bounds = np.concatenate([[0], change, [flat.size]])
    runs = np.diff(bounds).tolist()
    if flat[0]:
        runs = [0] + runs
    return [int(r) for r in runs]


def rle_decode(counts, height: int, width: int) -> np.ndarray:
    """The mask of run lengths (off first); only the first run may be empty (an encoder never writes another),
    so a mask has at most H x W + 1 runs, and at most MAX_MASK_RUNS are read. ``counts``: a sequence, or the
    packed varints as received (a memoryview: :func:`anypart.wire.payload`)."""
    cap = min(MAX_MASK_RUNS, height * width + 1)
    if isinstance(counts, memoryview):  # packed varints as received (anypart.wire): counted before decoding
        try:
            counts = unpack_varints(counts, cap)
        except ValueError as e:
            raise ValueError(f"run lengths: {e} (send such a mask as PNG)") from None
    n = len(counts)
    if n > cap:
        raise ValueError(f"{n} run lengths: more than {cap} (send such a mask as PNG)")
    runs = np.asarray(counts, dtype=np.int64)
    if n > 1 and not runs[1:].all():
        raise ValueError("a run length after the first is 0")
    total = int(runs.sum()) if n else 0
    if total != height * width:
        raise ValueError(f"run lengths sum to {total}, expected {height * width}")
    values = np.zeros(n, dtype=bool)
    values[1::2] = True
    return np.repeat(values, runs).reshape(height, width)


def encode_mask(mask: np.ndarray, encoding: int = pb.MASK_ENCODING_RLE) -> pb.Mask:
    mask = np.asarray(mask, dtype=bool)
    h, w = mask.shape
    if encoding in (pb.MASK_ENCODING_UNSPECIFIED, pb.MASK_ENCODING_RLE):
        return pb.Mask(encoding=pb.MASK_ENCODING_RLE, counts=rle_encode(mask), width=w, height=h)
    if encoding == pb.MASK_ENCODING_PNG:
        ok, buf = cv2.imencode(".png", mask.astype(np.uint8) * 255)
        return pb.Mask(encoding=encoding, data=buf.tobytes(), width=w, height=h)
    return pb.Mask(encoding=pb.MASK_ENCODING_RAW, data=mask.astype(np.uint8).tobytes(), width=w, height=h)


def decode_mask(msg: pb.Mask, field: str = "mask", shape: tuple[int, int] | None = None, counts=None) -> np.ndarray:
    """A boolean H x W mask; ``shape`` (H, W) when it must match an image; ``counts``: the run lengths when they
    were received apart from the message (:func:`anypart.wire.payload`)."""
    if msg.encoding == pb.MASK_ENCODING_PNG:
        data = msg.data  # one read: each read of a bytes field copies it
        if not data:
            raise InvalidArgument("PNG mask data is empty", field=f"{field}.data")
        mask = _imdecode(data, cv2.IMREAD_GRAYSCALE, field) > 0
    else:
        _check_size(msg.width, msg.height, field)
        if msg.encoding == pb.MASK_ENCODING_RAW:
            data = msg.data
            if len(data) != msg.width * msg.height:
                raise InvalidArgument(f"byte length {len(data)} does not match width x height = "
                                      f"{msg.width * msg.height}", field=f"{field}.data")
            mask = np.frombuffer(data, np.uint8).reshape(msg.height, msg.width) > 0
        elif msg.encoding == pb.MASK_ENCODING_RLE:
            try:
                mask = rle_decode(msg.counts if counts is None else counts, msg.height, msg.width)
            except ValueError as e:
                raise InvalidArgument(str(e), field=f"{field}.counts") from None
        else:
            raise InvalidArgument("encoding must be RAW, PNG or RLE", field=f"{field}.encoding")
    if shape is not None and mask.shape != tuple(shape):
        raise InvalidArgument(f"mask is {mask.shape[1]}x{mask.shape[0]} but the image is {shape[1]}x{shape[0]}",
                              field=field)
    return mask


def has_mask(msg: pb.Mask, counts=None) -> bool:
    """Whether a mask was sent (``counts`` as for :func:`decode_mask`)."""
    return (bool(msg.data) or bool(len(msg.counts if counts is None else counts))
            or msg.encoding != pb.MASK_ENCODING_UNSPECIFIED)
