"""Text from a handed-in file, made harmless where the instructor reads it.

A student names the file they hand in, and writes its metadata: ``<img src=x
onerror=alert(1)>.ipynb``, ``[click](https:evil.example).ipynb``, a name with a line break and
``# injected heading`` after it, or one with terminal escape sequences
(``\\x1b[2J\\x1b]0;pwned\\x07`` clears the screen and retitles the window).
:func:`markdown_text` writes such text so that Markdown shows it as the characters it is (no
HTML, no link, no heading, no table cell);
:func:`terminal_text` so that a terminal prints it and obeys nothing in it.

>>> print(markdown_text("<img src=x onerror=alert(1)>"))
&lt;img src\\=x onerror\\=alert\\(1\\)&gt;
>>> print(terminal_text("\\x1b[2J\\x1b]0;pwned\\x07"))
\\x1b[2J\\x1b]0;pwned\\x07
"""

from __future__ import annotations

import re

#: Characters that mean something in Markdown (CommonMark's ASCII punctuation that can start or
#: end a construct): each is written with a backslash before it.
_MARKDOWN_SPECIAL = re.compile(r"([\\`*_{}\[\]()#+\-.!|~:=\"'])")


def visible(text: str) -> str:
    """``text`` with every character that is not printable (control characters, line breaks,
    escape, bidirectional overrides, ...) written as its Python escape (``\\x1b``, ``\\n``,
    ``\\u202e``).

    >>> print(visible("a\\nb\\u202ec"))
    a\\nb\\u202ec
    """
    return "".join(ch if ch.isprintable() else ascii(ch)[1:-1] for ch in str(text))


def terminal_text(text: str) -> str:
    """``text`` as it may reach a terminal: :func:`visible` (no escape sequence, no line break
    of its own)."""
    return visible(text)


def markdown_text(text: str) -> str:
    """``text`` as Markdown that shows it character for character: :func:`visible`, then
    ``&``, ``<`` and ``>`` as HTML entities and every Markdown punctuation character escaped
    with a backslash (so no link, image, emphasis, heading, table cell or HTML tag can start).

    >>> print(markdown_text("[click](https:evil.example)"))
    \\[click\\]\\(https\\:evil\\.example\\)
    >>> print(markdown_text("| a | b |\\n# injected heading"))
    \\| a \\| b \\|\\\\n\\# injected heading
    """
    text = visible(text).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    return _MARKDOWN_SPECIAL.sub(r"\\\1", text)
