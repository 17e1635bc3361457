"""The grader <-> worker wire format: plain data only, bounded, never pickle."""
import io
import json
import pickle
import struct

import numpy as np
import pytest

from massspring.grader.worker.protocol import MAGIC, Channel, Opaque, ProtocolError, pack, unpack_from


def roundtrip(message, limit=None):
    data = pack(message)
    kwargs = {} if limit is None else {"limit": limit}
    return unpack_from(io.BytesIO(data).read, **kwargs)


def test_values_survive_a_round_trip():
    x = np.arange(6.0).reshape(2, 3)
    got = roundtrip({"a": x, "b": (1, 2.5, "s"), "c": [None, True], "d": np.float64(0.1), "e": np.int64(3),
                     "f": 1 + 2j, "g": float("nan"), "h": float("-inf"), "i": {"k": np.zeros(2, bool)}})
    assert np.array_equal(got["a"], x) and got["a"].dtype == np.float64 and got["a"].flags.writeable
    assert got["b"] == (1, 2.5, "s") and isinstance(got["b"], tuple)
    assert got["c"] == [None, True]
    assert type(got["d"]) is np.float64 and got["d"] == 0.1 and type(got["e"]) is np.int64
    assert got["f"] == 1 + 2j and np.isnan(got["g"]) and got["h"] == -np.inf
    assert got["i"]["k"].dtype == bool


def test_other_objects_arrive_as_named_stand_ins():
    class Weird:
        def __repr__(self):
            return "<weird thing>"
    got = roundtrip({"v": Weird(), "o": np.array([object()], dtype=object)})
    assert isinstance(got["v"], Opaque) and type(got["v"]).__name__ == "Weird" and repr(got["v"]) == "<weird thing>"
    assert type(got["o"]).__name__ == "ndarray" and not isinstance(got["o"], np.ndarray)


def test_a_hostile_repr_does_not_break_encoding():
    class Hostile:
        def __repr__(self):
            raise RuntimeError("no")
    assert "Hostile" in repr(roundtrip({"v": Hostile()})["v"])


def test_object_and_structured_dtypes_are_refused():
    header = json.dumps({"m": {"a": {"~array": 0}}, "a": [["|O", [1]]]}).encode()
    with pytest.raises(ProtocolError, match="plain numeric"):
        unpack_from(io.BytesIO(MAGIC + struct.pack("<I", len(header)) + header + b"\0" * 8).read)
    header = json.dumps({"m": {}, "a": [[[["f", "<f8"]], [1]]]}).encode()
    with pytest.raises(ProtocolError):
        unpack_from(io.BytesIO(MAGIC + struct.pack("<I", len(header)) + header).read)


def test_a_pickle_is_never_loaded():
    payload = pickle.dumps({"op": "call"})
    with pytest.raises(ProtocolError):
        unpack_from(io.BytesIO(payload).read)
    with pytest.raises(ProtocolError):  # a pickle where the JSON header should be
        unpack_from(io.BytesIO(MAGIC + struct.pack("<I", len(payload)) + payload).read)


def test_sizes_are_checked_before_anything_is_allocated():
    header = json.dumps({"m": {}, "a": [["<f8", [10 ** 9, 10 ** 9]]]}).encode()
    with pytest.raises(ProtocolError, match="larger than"):
        unpack_from(io.BytesIO(MAGIC + struct.pack("<I", len(header)) + header).read)
    with pytest.raises(ProtocolError, match="header too large"):
        unpack_from(io.BytesIO(MAGIC + struct.pack("<I", 1 << 30)).read)
    with pytest.raises(ProtocolError, match="larger than"):
        roundtrip({"a": np.zeros(1000)}, limit=100)


def test_a_cut_message_is_an_end_of_stream():
    data = pack({"a": np.zeros(10)})
    with pytest.raises(EOFError):
        unpack_from(io.BytesIO(data[:-3]).read)


def test_bad_references_and_tags_are_errors():
    for body in ({"a": {"~array": 5}}, {"a": {"~nope": 1}}, {"a": {"~float": "1e400"}}):
        header = json.dumps({"m": body, "a": []}).encode()
        with pytest.raises(ProtocolError):
            unpack_from(io.BytesIO(MAGIC + struct.pack("<I", len(header)) + header).read)


def test_channel_sends_and_receives_in_order():
    buffer = io.BytesIO()
    channel = Channel(buffer, buffer)
    channel.send({"n": 1})
    channel.send({"n": 2, "x": np.ones(3)})
    buffer.seek(0)
    assert channel.receive() == {"n": 1}
    assert channel.receive()["x"].tolist() == [1.0, 1.0, 1.0]


def test_a_deeply_nested_message_is_a_protocol_error_not_a_recursion_error():
    for header in (b"[" * 200000 + b"]" * 200000, json.dumps({"m": {"a": [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[
        ]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]}, "a": []}).encode()):
        with pytest.raises(ProtocolError, match="nested too deeply"):
            unpack_from(io.BytesIO(MAGIC + struct.pack("<I", len(header)) + header).read)
    deep_text = {"s": "[" * 5000}  # brackets inside a string are not nesting
    assert roundtrip(deep_text) == deep_text


def test_a_value_of_the_wrong_shape_is_a_protocol_error():
    for body in ({"a": {"~complex": 5}}, {"a": {"~tuple": 3}}, {"a": {"~dict": [1]}}):
        header = json.dumps({"m": body, "a": []}).encode()
        with pytest.raises(ProtocolError):
            unpack_from(io.BytesIO(MAGIC + struct.pack("<I", len(header)) + header).read)


def test_replies_of_the_wrong_shape_are_refused():
    from massspring.grader.sandbox.remote import valid_loaded, valid_reply
    good_error = {"type": "ValueError", "message": "m", "where": "", "family": "exception"}
    assert valid_reply({"ok": True, "value": 1.0, "output": "", "dropped": 0})
    assert valid_reply({"ok": False, "error": good_error})
    for bad in ({"ok": "yes"}, {"ok": False, "error": ["not", "a", "dict"]}, {"ok": False, "error": {"family": "evil"}},
                {"ok": True, "session": "1"}, {"ok": True, "output": 5}, {"ok": True, "value_is_arg": True},
                {"ok": True, "failure": {"exc": "x"}}, {"ok": True, "after": 3}):
        assert not valid_reply(bad), bad
    assert valid_loaded({"component": "SpringForce", "ok": True, "error": "", "output": "", "family": ""})
    assert not valid_loaded({"component": "Nope", "ok": True}) and not valid_loaded({"component": "SpringForce", "ok": 1})
