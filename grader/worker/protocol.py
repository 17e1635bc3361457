"""The wire format between the grader and its sandboxed worker: JSON plus raw numeric arrays.

Nothing that crosses the pipe is ever unpickled. A message is a length-prefixed JSON header
followed by the bytes of the arrays it mentions; an array is described in the header by its
dtype and shape, and only plain numeric dtypes (bool, int, uint, float, complex) are accepted,
so decoding is ``json.loads`` and ``np.frombuffer`` and nothing else. Every length is checked
against a limit before anything is allocated, so a hostile worker cannot make the grader
allocate more than ``MAX_MESSAGE`` bytes.

Values inside the header are JSON with a few tagged forms (see ``encode``): tuples, numpy
arrays and scalars, complex numbers, non-finite floats, and "opaque" objects (anything else,
sent as its type name and a short repr, and rebuilt as a stand-in with that name and repr).
"""
from __future__ import annotations

import json
import math
import re
import struct
from types import SimpleNamespace

import numpy

# Bound at import: in the sandbox worker a submission may replace numpy's functions.
np = SimpleNamespace(**{name: getattr(numpy, name) for name in (
    "asarray", "ascontiguousarray", "dtype", "frombuffer", "generic", "ndarray")})

MAGIC = b"MSP1"
MAX_HEADER = 8 << 20
MAX_MESSAGE = 768 << 20
MAX_DEPTH = 32
MAX_ITEMS = 100_000
REPR_LIMIT = 300
_KINDS = set("biufc")


class ProtocolError(Exception):
    """A message that is malformed, too large, or not what was expected."""


class Opaque:
    """Stand-in for a value the other side could not send as data (its type name and repr)."""

    def __init__(self, type_name: str, text: str):
        self._text = text

    def __repr__(self) -> str:
        return self._text


_OPAQUE_TYPES: dict[str, type] = {}


def opaque(type_name: str, text: str) -> Opaque:
    """An Opaque whose class is named ``type_name``, so messages can say what was returned."""
    name = type_name if type_name.isidentifier() else "object"
    cls = _OPAQUE_TYPES.get(name)
    if cls is None:
        cls = _OPAQUE_TYPES[name] = type(name, (Opaque,), {"__module__": "sandbox"})
    return cls(name, text)


def _safe_repr(value) -> str:
    try:
        text = repr(value)
    except BaseException:  # a hostile __repr__
        text = f"<{type(value).__name__} object>"
    return text if len(text) <= REPR_LIMIT else text[:REPR_LIMIT] + "..."


_DTYPES: dict[str, np.dtype] = {}


def check_dtype(text: str) -> np.dtype:
    known = _DTYPES.get(text)
    if known is not None:
        return known
    try:
        dtype = np.dtype(text)
    except TypeError as exc:
        raise ProtocolError(f"bad dtype {text!r}") from exc
    if dtype.kind not in _KINDS or dtype.fields is not None or dtype.subdtype is not None or dtype.hasobject:
        raise ProtocolError(f"dtype {text!r} is not a plain numeric type")
    if len(_DTYPES) < 64:
        _DTYPES[text] = dtype
    return dtype


class Encoder:
    """Turns a value into JSON-able data, collecting arrays to send after the header."""

    def __init__(self):
        self.arrays: list[np.ndarray] = []

    def encode(self, value, depth: int = 0):
        if depth > MAX_DEPTH:
            return {"~opaque": type(value).__name__, "repr": "<too deeply nested>"}
        if value is None or isinstance(value, (bool, str)):
            return value
        if isinstance(value, int) and type(value) is int:
            return value
        if type(value) is float:
            return value if math.isfinite(value) else {"~float": repr(value)}
        if isinstance(value, np.ndarray):
            if value.dtype.kind in _KINDS and value.dtype.fields is None and not value.dtype.hasobject:
                self.arrays.append(np.ascontiguousarray(value))
                return {"~array": len(self.arrays) - 1}
            return {"~opaque": "ndarray", "repr": _safe_repr(value)}
        if isinstance(value, np.generic) and value.dtype.kind in _KINDS:
            self.arrays.append(np.asarray(value).reshape(1))
            return {"~scalar": len(self.arrays) - 1}
        if type(value) is complex:
            return {"~complex": [repr(value.real), repr(value.imag)]}
        if type(value) in (tuple, list):
            items = [self.encode(v, depth + 1) for v in value[:MAX_ITEMS]]
            return {"~tuple": items} if type(value) is tuple else items
        if type(value) is dict and all(type(k) is str for k in value):
            return {"~dict": {k: self.encode(v, depth + 1) for k, v in list(value.items())[:MAX_ITEMS]}}
        return {"~opaque": type(value).__name__, "repr": _safe_repr(value)}


def decode(data, arrays: list[np.ndarray], depth: int = 0):
    """The value ``data`` stands for (arrays from the message body)."""
    if depth > MAX_DEPTH + 2:
        raise ProtocolError("value nested too deeply")
    if data is None or isinstance(data, (bool, int, float, str)):
        return data
    if isinstance(data, list):
        return [decode(v, arrays, depth + 1) for v in data]
    if not isinstance(data, dict) or len(data) not in (1, 2):
        raise ProtocolError("malformed value")
    if "~array" in data or "~scalar" in data:
        index = data.get("~array", data.get("~scalar"))
        if not isinstance(index, int) or not 0 <= index < len(arrays):
            raise ProtocolError("bad array reference")
        a = arrays[index]
        return a if "~array" in data else a.reshape(-1)[0] if a.size == 1 else _bad("scalar")
    if "~float" in data:
        text = data["~float"]
        if text not in ("inf", "-inf", "nan"):
            raise ProtocolError("bad float")
        return float(text)
    if "~complex" in data:
        re_, im = data["~complex"]
        return complex(float(re_), float(im))
    if "~tuple" in data:
        return tuple(decode(v, arrays, depth + 1) for v in data["~tuple"])
    if "~dict" in data:
        return {str(k): decode(v, arrays, depth + 1) for k, v in data["~dict"].items()}
    if "~opaque" in data:
        return opaque(str(data["~opaque"])[:100], str(data.get("repr", ""))[:REPR_LIMIT + 3])
    raise ProtocolError("unknown value tag")


def _bad(what: str):
    raise ProtocolError(f"bad {what}")


def pack(message: dict) -> bytes:
    """The bytes of ``message`` (a dict of encodable values) on the wire."""
    enc = Encoder()
    body = {k: enc.encode(v) for k, v in message.items()}
    header = {"m": body, "a": [[a.dtype.str, list(a.shape)] for a in enc.arrays]}
    text = json.dumps(header, separators=(",", ":"), allow_nan=False).encode()
    if len(text) > MAX_HEADER:
        raise ProtocolError("header too large")
    return b"".join([MAGIC, struct.pack("<I", len(text)), text, *(a.tobytes() for a in enc.arrays)])


def _read_exactly(read, n: int) -> bytes:
    chunks, got = [], 0
    while got < n:
        chunk = read(n - got)
        if not chunk:
            raise EOFError("the other side closed the pipe")
        chunks.append(chunk)
        got += len(chunk)
    return b"".join(chunks)


def _nesting(raw: bytes, strings: bool = True) -> int:
    """The deepest bracket nesting of a JSON text (outside its strings)."""
    if strings:
        bound = _nesting(raw, False)  # brackets in strings counted too: an upper bound, usually enough
        if bound <= MAX_DEPTH + 8:
            return bound
        raw = _STRING.sub(b'""', raw)
    depth = deepest = 0
    for byte in raw.translate(None, _NOT_BRACKETS):
        depth += 1 if byte in (0x5B, 0x7B) else -1
        deepest = max(deepest, depth)
    return deepest


_NOT_BRACKETS = bytes(b for b in range(256) if b not in b"[]{}")
_STRING = re.compile(rb'"(?:[^"\\]|\\.)*"', re.S)


def unpack_from(read, limit: int = MAX_MESSAGE) -> dict:
    """Read one message with ``read(n)`` (returns at most n bytes, b"" at the end)."""
    head = _read_exactly(read, 8)
    if head[:4] != MAGIC:
        raise ProtocolError("not a message (bad magic)")
    (size,) = struct.unpack("<I", head[4:])
    if size > MAX_HEADER:
        raise ProtocolError("header too large")
    raw = _read_exactly(read, size)
    if _nesting(raw) > MAX_DEPTH + 8:  # before json.loads, whose recursion a deep message would exhaust
        raise ProtocolError("header nested too deeply")
    try:
        header = json.loads(raw)
        specs = header["a"]
        body = header["m"]
    except (ValueError, KeyError, TypeError, RecursionError, MemoryError) as exc:
        raise ProtocolError(f"malformed header ({type(exc).__name__})") from None
    if not isinstance(specs, list) or not isinstance(body, dict) or len(specs) > MAX_ITEMS:
        raise ProtocolError("malformed header")
    layout, total = [], 0
    for spec in specs:
        if not (isinstance(spec, list) and len(spec) == 2 and isinstance(spec[0], str) and isinstance(spec[1], list)
                and all(isinstance(n, int) and n >= 0 for n in spec[1]) and len(spec[1]) <= 32):
            raise ProtocolError("malformed array description")
        dtype = check_dtype(spec[0])
        count = math.prod(spec[1])
        total += count * dtype.itemsize
        if total > limit:
            raise ProtocolError(f"message larger than {limit} bytes")
        layout.append((dtype, tuple(spec[1]), count * dtype.itemsize))
    arrays = [np.frombuffer(bytearray(_read_exactly(read, nbytes)), dtype=dtype).reshape(shape)
              for dtype, shape, nbytes in layout]
    try:
        return {str(k): decode(v, arrays) for k, v in body.items()}
    except (TypeError, ValueError, AttributeError, RecursionError) as exc:  # e.g. {"~complex": 5}
        raise ProtocolError(f"malformed value ({type(exc).__name__})") from None


class Channel:
    """Messages over a pair of binary file objects."""

    def __init__(self, reader, writer, limit: int = MAX_MESSAGE):
        self.reader, self.writer, self.limit = reader, writer, limit

    def send(self, message: dict) -> None:
        self.writer.write(pack(message))
        self.writer.flush()

    def receive(self) -> dict:
        return unpack_from(self.reader.read, self.limit)
