"""A handed-in notebook's JSON, scanned without parsing it: the top levels of its structure, with
where each cell's members lie in the file, so that the grader parses only the parts it reads
(answer cells' sources, check cells' outputs, small metadata), each within its size limit.

Parsing a whole notebook with :func:`json.loads` takes memory and time in proportion to what it
holds: ten million pairs in one output are twenty million Python numbers (gigabytes), a 60 MB
string is decoded twice over. :func:`scan` instead walks the file's bytes in chunks of
:data:`CHUNK_BYTES` with numpy: it finds the strings (quotes not escaped) and the structural
characters ``{ } [ ] : ,`` outside them, follows the nesting depth, and keeps only what lies in
the top :data:`SHALLOW_DEPTH` levels -- the notebook object, its ``cells`` list, each cell's
members, and the top ``metadata``. Everything deeper (a cell's source lines, its outputs, their
data) is known only by its extent, a :class:`Node` whose content is parsed later if it is small
enough. Work and memory are then bounded by the file's size (at most
:data:`~planar3r.practice.reading.MAX_NOTEBOOK_BYTES`), whatever it holds: a chunk's temporary
arrays, and at most :data:`TOKEN_BUDGET` items kept from the top levels.

>>> raw = b'{"cells": [{"source": ["r1 = 0.25"], "outputs": []}], "nbformat": 4}'
>>> source = scan(raw).members["cells"].items[0].members["source"]
>>> source.kind, source.size, parse_json(raw, source)
('array', 13, ['r1 = 0.25'])
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field

import numpy as np

#: The file is scanned this many bytes at a time (each chunk's temporary arrays are a few
#: times as large).
CHUNK_BYTES = 1 << 20

#: Containers opened at a depth below this are followed member by member; deeper ones are
#: kept whole, by their extent: depth 0 is the notebook, 1 its members (the cells list, the
#: metadata), 2 each cell and each metadata entry, 3 a cell's members (source, outputs, ...).
SHALLOW_DEPTH = 3

#: At most this many items (strings, brackets, commas, colons) of the top levels are kept; a
#: notebook with more (a million cells, a cell of a million members) is not read.
TOKEN_BUDGET = 200_000

#: A number, ``true``, ``false`` or ``null`` of the top levels longer than this is not read.
MAX_SCALAR_BYTES = 64

_STRUCTURAL = bytes(int(chr(b) in "{}[]:,") for b in range(256))  # bytes.translate: 1 or 0
_DELTA = np.zeros(256, dtype=np.int8)
_DELTA[[ord("{"), ord("[")]] = 1
_DELTA[[ord("}"), ord("]")]] = -1
_QUOTE, _BACKSLASH = 34, 92
_NOT_SPACE = re.compile(rb"[^ \t\r\n]")
_SPACE = re.compile(rb"[ \t\r\n]")


class ScanError(ValueError):
    """A file whose top levels are not JSON, or hold more than the budget: says why."""


@dataclass
class Node:
    """One value of the top levels: its kind (``'object'``, ``'array'``, ``'string'``,
    ``'scalar'``) and extent ``raw[start:end]``; an object or array opened above
    :data:`SHALLOW_DEPTH` also has its members or items (None when kept whole)."""

    kind: str
    start: int
    end: int
    members: dict[str, Node] | None = None
    items: list[Node] | None = field(default=None, repr=False)

    @property
    def size(self) -> int:
        """Its length in the file, in bytes."""
        return self.end - self.start


def _tokens(raw: bytes) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The top levels' items, in file order: their positions, kinds (the byte; ``"`` for a
    string) and ends (one past the closing quote of a string)."""
    positions, kinds, ends = [], [], []
    kept = 0
    depth = 0  # outside strings, at the start of the chunk
    in_string = False
    open_string: tuple[int, int] | None = None  # (start, depth) of a string the chunk began in
    carry = False  # the last chunk ended in an odd run of backslashes: this one's first byte
    for offset in range(0, len(raw), CHUNK_BYTES):
        chunk = raw[offset:offset + CHUNK_BYTES]
        if carry:
            chunk = b"\0" + chunk[1:]  # escaped by the backslash before it
        chunk = chunk.replace(b"\\\\", b"\0\0")  # escaped backslashes can escape nothing
        carry = chunk.endswith(b"\\")
        a = np.frombuffer(chunk, dtype=np.uint8)
        quotes = np.flatnonzero(a == _QUOTE)
        if len(quotes) and (chunk.find(b'\\"') >= 0):  # drop the escaped ones
            quotes = quotes[a[np.maximum(quotes - 1, 0)] != _BACKSLASH]  # (one at 0 is kept)
        if in_string and not len(quotes):
            continue  # the whole chunk is inside one string
        structural = np.flatnonzero(np.frombuffer(chunk.translate(_STRUCTURAL), dtype=bool))
        if len(quotes):  # outside strings: an even number of quotes before (with the carry)
            structural = structural[(np.searchsorted(quotes, structural) & 1) == in_string]
        delta = _DELTA[a[structural]]
        after = depth + np.cumsum(delta, dtype=np.int64)
        low = min(depth, int(after.min())) if len(after) else depth
        # strings: each unescaped quote opens or closes one, alternately
        starts, stops = quotes[int(in_string)::2], quotes[1 - int(in_string)::2]
        if open_string is not None and len(stops):  # the string the chunk began in ends
            start, its_depth = open_string
            if its_depth <= SHALLOW_DEPTH:
                positions.append(np.array([start]))
                kinds.append(np.array([_QUOTE], dtype=np.uint8))
                ends.append(np.array([offset + stops[0] + 1]))
                kept += 1
            stops = stops[1:]
            open_string = None
        if low > SHALLOW_DEPTH:  # nothing of the top levels here (deep in an output, say)
            if len(starts) > len(stops):
                open_string = (offset + int(starts[-1]), low)
        else:
            deepest = np.minimum(after, after - delta)  # an opening's depth before, a close's after
            keep = deepest <= SHALLOW_DEPTH
            at = np.searchsorted(structural, starts) - 1
            string_depth = after[np.maximum(at, 0)] if len(after) else np.full(len(at), depth)
            string_depth = np.where(at >= 0, string_depth, depth)
            if len(starts) > len(stops):  # the last string goes on into the next chunk
                open_string = (offset + int(starts[-1]), int(string_depth[-1]))
                starts, string_depth = starts[:-1], string_depth[:-1]
            shallow = string_depth <= SHALLOW_DEPTH
            positions += [offset + structural[keep], offset + starts[shallow]]
            kinds += [a[structural[keep]], np.full(int(shallow.sum()), _QUOTE, dtype=np.uint8)]
            ends += [offset + structural[keep] + 1, offset + stops[shallow] + 1]
            kept += int(keep.sum()) + int(shallow.sum())
            if kept > TOKEN_BUDGET:
                raise ScanError(f"more than {TOKEN_BUDGET:,} items in its top levels (cells and "
                                f"their members): not read")
        depth = int(after[-1]) if len(after) else depth
        in_string = bool((in_string + len(quotes)) % 2)
    if in_string or depth != 0:
        raise ScanError("its JSON is broken or truncated (a string or a bracket is not closed)")
    if not positions:
        return np.zeros(0, np.int64), np.zeros(0, np.uint8), np.zeros(0, np.int64)
    position, kind, end = (np.concatenate(p) for p in (positions, kinds, ends))
    order = np.argsort(position, kind="stable")
    return position[order], kind[order], end[order]


class _Parser:
    """Recursive descent over the top levels' items (a few per cell)."""

    def __init__(self, raw: bytes, tokens: tuple[np.ndarray, np.ndarray, np.ndarray]):
        self.raw = raw
        self.position, self.kind, self.end = (t.tolist() for t in tokens)
        self.i = 0
        self.cursor = 0

    def fail(self, why: str) -> ScanError:
        return ScanError(f"its JSON is broken or truncated ({why} at byte {self.cursor})")

    def scalar_before(self, stop: int) -> Node | None:
        """The scalar between the cursor and ``stop``, if anything but whitespace is there."""
        first = _NOT_SPACE.search(self.raw, self.cursor, stop)
        if first is None:
            return None
        # its end: the next whitespace, looked for no farther than a scalar may be long
        space = _SPACE.search(self.raw, first.start(),
                              min(stop, first.start() + MAX_SCALAR_BYTES + 1))
        last = min(stop, first.start() + MAX_SCALAR_BYTES + 1) if space is None \
            else space.start()
        if space is not None and _NOT_SPACE.search(self.raw, last, stop):
            raise self.fail("two values without a comma")
        if last - first.start() > MAX_SCALAR_BYTES:
            raise self.fail("a number or literal too long")
        self.cursor = last
        return Node("scalar", first.start(), last)

    def peek(self) -> tuple[int, int, int] | None:
        if self.i >= len(self.position):
            return None
        return self.position[self.i], self.kind[self.i], self.end[self.i]

    def expect(self, kinds: bytes) -> int:
        token = self.peek()
        if token is None or token[1] not in kinds:
            raise self.fail(f"expected one of {kinds.decode()}")
        if self.scalar_before(token[0]) is not None:
            raise self.fail("a value where none belongs")
        self.i += 1
        self.cursor = token[2]
        return token[1]

    def value(self, depth: int) -> Node:
        token = self.peek()
        if token is None or token[1] not in b'{["':
            node = self.scalar_before(token[0] if token else len(self.raw))
            if node is None:
                raise self.fail("a value is missing")
            return node
        position, kind, end = token
        if self.scalar_before(position) is not None:
            raise self.fail("two values without a comma")
        self.i += 1
        self.cursor = end
        if kind == _QUOTE:
            return Node("string", position, end)
        closing = ord("}") if kind == ord("{") else ord("]")
        name = "object" if kind == ord("{") else "array"
        if depth >= SHALLOW_DEPTH:  # kept whole: the next item is its closing bracket
            token = self.peek()
            if token is None or token[1] != closing:
                raise self.fail("a bracket not closed")
            self.i += 1
            self.cursor = token[2]
            return Node(name, position, self.cursor)
        members: dict[str, Node] = {}
        items: list[Node] = []
        node = Node(name, position, position, members if name == "object" else None,
                    items if name == "array" else None)
        after = self.peek()
        if after is not None and after[1] == closing and \
                _NOT_SPACE.search(self.raw, self.cursor, after[0]) is None:
            self.i += 1
            self.cursor = after[2]
            node.end = self.cursor
            return node
        while True:
            if name == "object":
                key = self.value(depth + 1)
                if key.kind != "string":
                    raise self.fail("a key that is not a string")
                self.expect(b":")
                members[self._key(key)] = self.value(depth + 1)
            else:
                items.append(self.value(depth + 1))
            if self.expect(bytes([ord(","), closing])) == closing:
                node.end = self.cursor
                return node

    def _key(self, key: Node) -> str:
        if key.size > 1024:
            return "\0long key"
        try:
            return json.loads(self.raw[key.start:key.end].decode("utf-8"))
        except (UnicodeDecodeError, ValueError):
            raise self.fail("a key that is not a JSON string") from None


def scan(raw: bytes) -> Node:
    """The top levels of the JSON document ``raw`` (see the module's docstring).

    Raises
    ------
    ScanError
        If they are not JSON (broken, truncated, two values, ...) or hold more than
        :data:`TOKEN_BUDGET` items.
    """
    start = 3 if raw.startswith(b"\xef\xbb\xbf") else 0  # a byte-order mark (utf-8-sig)
    tokens = _tokens(raw)
    parser = _Parser(raw, tokens)
    parser.cursor = start
    node = parser.value(0)
    if parser.i != len(parser.position) or _NOT_SPACE.search(raw, parser.cursor) is not None:
        raise parser.fail("something after the end of the document")
    return node


def parse_json(raw: bytes, node: Node):
    """The value of ``node``, parsed (only call it for a node of a size the caller accepts).

    Raises
    ------
    ValueError
        If it is not JSON, or not UTF-8 text (``UnicodeDecodeError``).
    """
    return json.loads(raw[node.start:node.end].decode("utf-8"))
