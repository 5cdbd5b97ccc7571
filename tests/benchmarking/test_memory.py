"""The memory rows' measure (``benchmarks/memory.py``): a process's PSS and its own (anonymous)
part, against memory of a known size."""

from __future__ import annotations

from pathlib import Path

import pytest

from benchmarks import memory

pytestmark = pytest.mark.skipif(not Path("/proc/self/smaps_rollup").exists(),
                                reason="PSS is read from Linux's /proc")


def test_a_plain_python_process_measures_the_memory_it_holds_as_its_own():
    bare, bare_own = memory.plain_python("pass")
    # 48 MiB of bytes, every page written (b"x" * n fills them): the process's own pages, which
    # it shares with none, grow by as much, and so does its PSS
    held, held_own = memory.plain_python("data = b'x' * (48 * 2**20)")
    assert 0 < bare_own < bare < 40
    assert held - bare == pytest.approx(48.0, abs=2.0)  # MiB
    assert held_own - bare_own == pytest.approx(48.0, abs=2.0)


def test_the_libraries_alone_take_more_than_the_interpreter():
    bare, _ = memory.plain_python("pass")
    numpy, _ = memory.plain_python("import numpy")
    assert numpy > bare + 5
