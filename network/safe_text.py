"""Text from a network file, made safe for the places it ends up, and the suggestions errors offer.

A network file is untrusted data, and its free text (the network's name, a
description, a type's doc) reaches three places where characters have power:
a path (a ``/`` or ``..`` in a name would choose where output goes), a terminal
(a newline forges a verdict line, an escape code clears the screen) and a
diagram (DOT, quoted by ``network.render``). These helpers are the one place
that decides how such text looks in the first two.
"""

from __future__ import annotations

import difflib
import re
import unicodedata
from typing import Iterable

SLUG_MAX = 64
_MAYBE_UNSAFE = re.compile(r"[\x00-\x1f\x7f-\x9f]|[^\x00-\x7f]")     # ASCII text outside this is printable
_SLUG_DROP = re.compile(r"[^A-Za-z0-9._-]+")


def slug(name: str, fallback: str = "network") -> str:
    """A file-name stem from ``name``: letters, digits, ``.``, ``_`` and ``-`` only,
    no leading dot (so never ``..`` or a hidden file), at most ``SLUG_MAX`` characters.

    Whatever the name says, the result is one path component: default output names
    built from it stay in the folder the command writes to.
    """
    text = unicodedata.normalize("NFKD", str(name)).encode("ascii", "ignore").decode("ascii")
    text = _SLUG_DROP.sub("-", text).strip("-.")
    text = re.sub(r"\.{2,}", ".", text)[:SLUG_MAX].strip("-.")
    return text or fallback


def printable(text: object) -> str:
    """``text`` with every control or formatting character shown as an escape (``\\n``, ``\\x1b``,
    ``\\u202e``), so a name printed to a terminal is one line of visible characters."""
    text = str(text)
    if text.isprintable():
        return text
    out = []
    for ch in text:
        if ch.isprintable():
            out.append(ch)
        elif ch in "\n\r\t":
            out.append({"\n": "\\n", "\r": "\\r", "\t": "\\t"}[ch])
        elif ord(ch) < 0x100:
            out.append(f"\\x{ord(ch):02x}")
        elif ord(ch) < 0x10000:
            out.append(f"\\u{ord(ch):04x}")
        else:
            out.append(f"\\U{ord(ch):08x}")
    return "".join(out)


def printable_lines(text: str, keep: str = "\n") -> str:
    """``text`` with every control character escaped as ``printable`` does, except those in ``keep``
    (the newlines that end a command's own lines): the last guard on what reaches a terminal."""
    if text.isprintable():
        return text
    return _MAYBE_UNSAFE.sub(lambda m: m.group() if m.group() in keep else printable(m.group()), text)


def suggest(word: str, known: Iterable[str]) -> str:
    """"did you mean 'X'?" for the closest known name, or "" when nothing is close: the hint
    every one-line error offers for a misspelt name."""
    close = difflib.get_close_matches(word, list(known), n=1)
    return f"did you mean '{close[0]}'?" if close else ""
