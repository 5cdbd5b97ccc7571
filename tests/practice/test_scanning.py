"""The bounded scan of a notebook's JSON (practice/scanning.py) against Python's own parser: for any
JSON document -- strings with quotes, backslashes and any character, any whitespace, any
nesting -- the top levels it finds, and each part parsed from its extent, are what json.loads
gives; a broken or truncated document is refused; and so on every chunk boundary (the chunk made
a few bytes small, so that escapes, strings and brackets fall across it)."""

from __future__ import annotations

import json
from unittest.mock import patch

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planar3r.practice import scanning
from planar3r.practice.scanning import ScanError, parse_json, scan

TEXT = st.text(alphabet=st.sampled_from('a"\\/\n\t é😀{}[]:,\x00\u2028'), max_size=12)
JSON = st.recursive(
    st.none() | st.booleans() | st.integers(-10**6, 10**6)
    | st.floats(allow_nan=False, allow_infinity=False) | TEXT,
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(TEXT, inner, max_size=4),
    max_leaves=25)


def rebuilt(raw: bytes, node) -> object:
    """The value the scan describes: its top levels as found, each deeper part parsed from its
    extent."""
    if node.members is not None:
        return {key: rebuilt(raw, value) for key, value in node.members.items()}
    if node.items is not None:
        return [rebuilt(raw, value) for value in node.items]
    return parse_json(raw, node)


CHUNKS = pytest.mark.parametrize("chunk", [1 << 20, 7, 2, 1],
                                 ids=["1 MB chunks", "7 B", "2 B", "1 B"])


@CHUNKS
@settings(max_examples=100, deadline=None)
@given(value=JSON, indent=st.sampled_from([None, 0, 1, 2]), ascii_only=st.booleans(),
       windows=st.booleans())
def test_the_scan_finds_what_json_loads_finds(chunk, value, indent, ascii_only, windows):
    raw = json.dumps(value, indent=indent, ensure_ascii=ascii_only).encode()
    if windows:  # tabs and CRLF between the items (a JSON string holds no raw line break), a BOM
        raw = b"\xef\xbb\xbf" + raw.replace(b"\n", b"\r\n\t")
    with patch.object(scanning, "CHUNK_BYTES", chunk):
        assert rebuilt(raw, scan(raw)) == json.loads(raw.decode("utf-8-sig"))


@CHUNKS
@settings(max_examples=100, deadline=None)
@given(value=JSON, cut=st.floats(0, 1, exclude_max=True))
def test_a_truncated_document_is_refused_as_json_loads_refuses_it(chunk, value, cut):
    raw = json.dumps({"cells": [value, value]}).encode()
    truncated = raw[:int(cut * len(raw))]
    with pytest.raises((ScanError, ValueError)):
        json.loads(truncated)
    with patch.object(scanning, "CHUNK_BYTES", chunk), pytest.raises((ScanError, ValueError)):
        rebuilt(truncated, scan(truncated))


@CHUNKS
@pytest.mark.parametrize("raw", [b'{"a": 1 2}', b'{"a" 1}', b'{"a": [1,]}', b'{"a": }',
                                 b'{"a": 1}x', b'{"a": "\\"}', b"[" * 1000, b'{"a": 1,}',
                                 b'{1: 2}', b'{"a": [1 [2]]}'])
def test_what_is_not_json_is_refused(chunk, raw):
    with patch.object(scanning, "CHUNK_BYTES", chunk), pytest.raises((ScanError, ValueError)):
        rebuilt(raw, scan(raw))


def test_parts_deeper_than_the_top_levels_are_known_by_their_extent_only():
    raw = json.dumps({"cells": [{"source": ["x = 1\n"], "outputs": [{"data": {"a": [[0] * 5]}}]}],
                      "metadata": {"planar3r": {"practice": {"student": "s1"}}}}).encode()
    top = scan(raw)
    cell = top.members["cells"].items[0]
    assert cell.members["outputs"].members is None and cell.members["outputs"].items is None
    assert parse_json(raw, cell.members["outputs"]) == [{"data": {"a": [[0] * 5]}}]
    practice = top.members["metadata"].members["planar3r"].members["practice"]
    assert parse_json(raw, practice) == {"student": "s1"}
    assert raw[cell.members["source"].start:cell.members["source"].end] == b'["x = 1\\n"]'
