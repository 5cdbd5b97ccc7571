"""What every ``planar3r`` command shares: the parser whose errors are one line (exit status 2),
messages that echo a value safely, ``--seed``, JSON on stdout and the progress bar."""

from __future__ import annotations

import argparse
import json
import re
import sys
from typing import Any, NoReturn

#: Exit status for bad input (as argparse uses for usage errors).
EXIT_BAD_INPUT = 2

#: Negative numbers in any float notation (``-1``, ``-.5``, ``-1e-3``, ``-inf``) are values, not
#: options: argparse's own pattern misses exponents and infinities.
_NEGATIVE_NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-(inf|infinity|nan)$",
                              re.IGNORECASE)



class Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line on stderr and exit status 2."""

    def parse_known_args(self, args=None, namespace=None):
        """argparse's, with every negative number (:data:`_NEGATIVE_NUMBER`) a value, not an
        option: such a word is handed to argparse with a space in front (so that it does not
        start with ``-``) and given back as typed in the values parsed."""
        words = sys.argv[1:] if args is None else list(args)
        words = [f" {w}" if isinstance(w, str) and _NEGATIVE_NUMBER.match(w) else w
                 for w in words]
        parsed, rest = super().parse_known_args(words, namespace)
        for name, value in vars(parsed).items():
            setattr(parsed, name, as_typed(value))
        return parsed, [as_typed(w) for w in rest]

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def as_typed(value: Any) -> Any:
    """A word (or the words of a list) that :meth:`Parser.parse_known_args` shielded, as typed.

    >>> as_typed([" -1e-3", "2", " -x"]), as_typed(" -inf"), as_typed(3)
    (['-1e-3', '2', ' -x'], '-inf', 3)
    """
    if isinstance(value, list):
        return [as_typed(v) for v in value]
    if isinstance(value, str) and value[:1] == " " and _NEGATIVE_NUMBER.match(value[1:]):
        return value[1:]
    return value



def fail(prog: str, message: str) -> NoReturn:
    sys.stderr.write(f"{prog}: error: {message}\n")
    raise SystemExit(EXIT_BAD_INPUT)


#: A seed is written with at most this many digits (far beyond any seed a person types).
MAX_SEED_DIGITS = 40


def shown_text(text: str, limit: int = 24) -> str:
    """``text`` for a message: as typed when short and plain, else quoted with escapes and cut
    (a 5000-digit value is not echoed in full)."""
    plain = text.isascii() and text.isprintable() and text.strip() == text and text
    if plain and len(text) <= limit:
        return text
    cut = text[:limit]
    return ascii(cut) + (f"... ({len(text)} characters)" if len(text) > limit else "")


def parse_seed(prog: str, text: str) -> int:
    """``--seed N``: plain ASCII digits only (no sign, space, '_' or other scripts' digits)."""
    if not (text.isascii() and text.isdigit()) or len(text) > MAX_SEED_DIGITS:
        more = (f" of at most {MAX_SEED_DIGITS} digits" if text.isascii() and text.isdigit()
                else " written with the digits 0-9 only")
        fail(prog, f"--seed: N must be a non-negative integer{more}, got {shown_text(text)}")
    return int(text)


def print_json(value: object) -> None:
    sys.stdout.write(json.dumps(value, indent=2, allow_nan=False) + "\n")



#: A progress bar is drawn for at least this many notebooks, when stderr is a terminal.
PROGRESS_MIN = 20


def progress_bar(what: str, total: int, stream=None, force: bool = False):
    """A progress callback ``(done, total)`` drawing ``what [#####.....] done/total`` on
    ``stream`` (stderr), or None for a small job or when ``stream`` is not a terminal (unless
    ``force``)."""
    stream = sys.stderr if stream is None else stream
    if not force and (total < PROGRESS_MIN or not getattr(stream, "isatty", lambda: False)()):
        return None
    width = 30

    def draw(done: int, total: int) -> None:
        filled = width * done // max(total, 1)
        stream.write(f"\r{what} [{'#' * filled}{'.' * (width - filled)}] {done}/{total}")
        if done >= total:
            stream.write("\n")
        stream.flush()

    return draw
