"""Large bytes fields received without copies.

Parsing a request copies every bytes field into the message, and each read of such a field copies it again: a
frame of N bytes is held three times beside the wire bytes gRPC keeps for the whole call. For the requests that
carry frames (the ``LARGE_FIELDS`` of :mod:`anypart.services`) the server's guard splits the frames off the
wire bytes before parsing (:func:`split_payloads`: the rest of the message is parsed as usual) and keeps them as
read-only views of those wire bytes for the call (:func:`receiving`); handlers read a frame with
:func:`payload`, which falls back to the message's field when nothing was split (a direct call, a test).

The split walks only the top-level fields and, inside the named message fields, their fields; past
``MAX_WALK_FIELDS`` fields in all (both levels together) or ``MAX_SPLIT_OCCURRENCES`` occurrences of the named
message fields the message is parsed the ordinary way instead (C speed, copies), so the walk costs at most a few
milliseconds whatever the request (a request of many tiny fields cannot make it slow).
"""
from __future__ import annotations

import contextlib
import contextvars

MAX_WALK_FIELDS = 4096  # fields walked in all (every level) before falling back to the ordinary parse
MAX_SPLIT_OCCURRENCES = 8  # occurrences of the named message fields before falling back to the ordinary parse

_RECEIVED: contextvars.ContextVar[tuple[object, dict[str, memoryview]] | None] = contextvars.ContextVar(
    "anypart_received_payloads", default=None)


class _Fallback(Exception):
    """The split does not apply (too many fields, a wire type it does not walk): parse the ordinary way."""


def _varint(buf: memoryview, i: int) -> tuple[int, int]:
    shift = result = 0
    n = len(buf)
    while True:
        if i >= n or shift > 63:
            raise ValueError("truncated or overlong varint")
        b = buf[i]
        i += 1
        result |= (b & 0x7F) << shift
        if b < 0x80:
            return result, i
        shift += 7


def _encode_varint(n: int) -> bytes:
    out = bytearray()
    while True:
        b, n = n & 0x7F, n >> 7
        out.append(b | (0x80 if n else 0))
        if not n:
            return bytes(out)


class _Budget:
    """Fields walked by one split, over every level together (the walk stops at MAX_WALK_FIELDS in all)."""

    def __init__(self, limit: int = MAX_WALK_FIELDS):
        self.left = limit

    def take(self) -> None:
        self.left -= 1
        if self.left < 0:
            raise _Fallback


def _fields(buf: memoryview, budget: _Budget):
    """(field number, wire type, start of the field, end of its key, start of its value, end) for each field of
    ``buf`` (a length-delimited value starts after its length). Keys and lengths longer than 5 bytes or a length
    of 2 GiB and more are refused, as protobuf refuses them."""
    i, n = 0, len(buf)
    while i < n:
        budget.take()
        start = i
        key, i = _varint(buf, i)
        key_end = i
        if key_end - start > 5 or key >> 3 == 0:
            raise ValueError("a field key longer than 5 bytes or of field number 0")
        number, wire_type = key >> 3, key & 7
        if wire_type == 0:
            _, end = _varint(buf, i)
        elif wire_type == 1:
            end = i + 8
        elif wire_type == 5:
            end = i + 4
        elif wire_type == 2:
            at = i
            length, i = _varint(buf, i)
            if i - at > 5 or length >= 1 << 31:
                raise ValueError("a length longer than 5 bytes or of 2 GiB and more")
            end = i + length
        else:  # groups: not in our protos; the ordinary parser decides
            raise _Fallback
        if end > n:
            raise ValueError("a field runs past the end of the message")
        yield number, wire_type, start, key_end, i, end
        i = end


def split_payloads(raw: bytes, cls, paths: tuple[str, ...]):
    """(message, {path: view}) from a serialized ``cls``: each ``"field.subfield"`` bytes field in ``paths``
    returned as a read-only view of ``raw`` (the last occurrence wins, as protobuf merges) and left out of the
    parsed message, likewise a repeated scalar sent packed (its varints undecoded: :func:`unpack_varints`);
    every other field parsed as usual. Raises what ``cls.FromString`` raises on bad input, or
    ValueError for a truncated one."""
    outer_fields, repeated = {}, set()
    for path in paths:
        outer_name, inner_name = path.split(".")
        f = cls.DESCRIPTOR.fields_by_name[outer_name]
        inner = f.message_type.fields_by_name[inner_name]
        outer_fields.setdefault(f.number, {})[inner.number] = path
        if inner.is_repeated:
            repeated.add(path)
    buf = memoryview(raw).toreadonly()
    budget = _Budget()
    try:
        kept: list = []
        found: dict[str, memoryview] = {}
        occurrences = 0
        for number, wire_type, start, key_end, value, end in _fields(buf, budget):
            inner_paths = outer_fields.get(number) if wire_type == 2 else None
            if inner_paths is None:
                kept.append(buf[start:end])
                continue
            occurrences += 1
            if occurrences > MAX_SPLIT_OCCURRENCES:  # a frame's message field sent again and again: protobuf's parse
                raise _Fallback
            sub = buf[value:end]
            sub_kept = []
            for inner, inner_type, s_start, _, s_value, s_end in _fields(sub, budget):
                if inner in inner_paths:
                    path = inner_paths[inner]
                    # a bytes field or one packed run of a repeated scalar; anything else (unpacked elements,
                    # runs that protobuf would concatenate) is left to the ordinary parse
                    if inner_type != 2 or (path in repeated and path in found):
                        raise _Fallback
                    found[path] = sub[s_value:s_end]
                else:
                    sub_kept.append(sub[s_start:s_end])
            body = b"".join(sub_kept)
            kept += [buf[start:key_end], _encode_varint(len(body)), body]
    except _Fallback:
        return cls.FromString(raw), {}
    return cls.FromString(b"".join(kept)), found


def serialize_with(msg, payloads: list[tuple[str, object]]) -> bytes:
    """``msg`` serialized, followed by each ``("field.subfield", buffer)`` payload written as that bytes field
    of that singular message field: the wire form of ``msg`` with the payloads set, without the two copies of
    each payload that setting it in the message and then serializing the message would make (a frame is held
    once, in the result). A second occurrence of a singular message field merges into the first (protobuf's
    rule), so ``msg`` carries the submessage's other fields (format, size) and must leave the payload unset.
    ``buffer``: bytes, or a C-contiguous array (its raw bytes; depth must already be little-endian float32)."""
    import numpy as np

    parts = [msg.SerializeToString()]
    for path, buf in payloads:
        outer_name, inner_name = path.split(".")
        outer = msg.DESCRIPTOR.fields_by_name[outer_name]
        inner = outer.message_type.fields_by_name[inner_name] if outer.message_type is not None else None
        if (inner is None or inner.type != inner.TYPE_BYTES or outer.is_repeated
                or getattr(getattr(msg, outer_name), inner_name)):
            raise ValueError(f"{path}: must be an unset bytes field of a singular message field")
        view = buf if isinstance(buf, bytes) else memoryview(np.ascontiguousarray(buf)).cast("B")
        n = len(view)
        head = _encode_varint(inner.number << 3 | 2) + _encode_varint(n)
        parts += [_encode_varint(outer.number << 3 | 2), _encode_varint(len(head) + n), head, view]
    return b"".join(parts)


def unpack_varints(view, max_count: int):
    """A packed run of uint32 varints as uint64, decoded with numpy; ValueError when it holds more than
    ``max_count`` of them (counted before any is decoded), a varint longer than 5 bytes or a value of 2^32 or
    more (protobuf accepts those and truncates them: stricter here), or is malformed."""
    import numpy as np

    b = np.frombuffer(view, np.uint8)
    last = b < 0x80  # the last byte of each varint (one byte per byte sent: counted before anything larger)
    n = int(np.count_nonzero(last))
    if n > max_count:
        raise ValueError(f"{n} values: more than {max_count}")
    ends = np.flatnonzero(last)
    del last
    if len(b) and (not len(ends) or ends[-1] != len(b) - 1):
        raise ValueError("a truncated varint")
    starts = np.concatenate([[0], ends[:-1] + 1]).astype(np.int64)
    lengths = ends - starts + 1
    if len(lengths) and lengths.max() > 5:
        raise ValueError("a varint longer than 5 bytes")
    out = np.zeros(len(ends), np.uint64)
    for k in range(5):
        m = lengths > k
        if not m.any():
            break
        out[m] |= (b[starts[m] + k] & 0x7F).astype(np.uint64) << np.uint64(7 * k)
    if len(out) and int(out.max()) >= 1 << 32:
        # protobuf would keep the low 32 bits of such a uint32: refused instead (no mask has such a run)
        raise ValueError("a value of 2^32 or more in a uint32 field")
    return out


@contextlib.contextmanager
def receiving(request, payloads: dict[str, memoryview]):
    """For the duration of a call: ``request``'s split-off payloads, for :func:`payload`."""
    token = _RECEIVED.set((request, payloads) if payloads else None)
    try:
        yield
    finally:
        _RECEIVED.reset(token)


def payload(request, path: str):
    """The bytes of ``request``'s field ``path`` (``"depth.data"``): the guard's view of the wire bytes when it
    split them off this very request, else the field itself (one read: each read of a bytes field copies it)."""
    got = _RECEIVED.get()
    if got is not None and got[0] is request and path in got[1]:
        return got[1][path]
    outer, inner = path.split(".")
    return getattr(getattr(request, outer), inner)
