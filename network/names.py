"""Names that reach generated code are identifiers, by construction.

Node, type, port, parameter, sensed and commanded variable, frame and machine
location names all end up in places where characters have power: Promela (whose
comments and ``c_decl`` blocks run C in SPIN's verifier), the C cores, the
TChecker and UPPAAL exports, DOT, trace keys. Rather than escaping each one for
each target, the reader accepts only plain identifiers (ASCII letters, digits
and ``_``, not starting with a digit; a node name may end in a small index such
as ``[3]``), so no generator ever holds text it did not make itself. Free text
(the network's name, descriptions, docs) is kept out of generated code.
"""

from __future__ import annotations

import re

IDENT_MAX = 64
INDEX_MAX = 999           # node[N]: N at most this (legs are numbered far below it)
IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]{0,%d}" % (IDENT_MAX - 1))
NODE_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]{0,%d}(\[(0|[1-9][0-9]{0,2})\])?" % (IDENT_MAX - 1))

LABEL = re.compile(r"[A-Za-z0-9_]+( [A-Za-z0-9_]+)*")

IDENTIFIER_FIX = (f"use ASCII letters, digits and '_' only, starting with a letter or '_', "
                  f"at most {IDENT_MAX} characters")
NODE_NAME_FIX = IDENTIFIER_FIX + f", optionally ending in an index like [3] (at most {INDEX_MAX})"


def is_identifier(name: object) -> bool:
    """A plain identifier: ``[A-Za-z_][A-Za-z0-9_]*``, at most ``IDENT_MAX`` characters."""
    return isinstance(name, str) and IDENTIFIER.fullmatch(name) is not None


def is_node_name(name: object) -> bool:
    """An identifier, optionally followed by an index ``[N]`` with N at most ``INDEX_MAX``."""
    return isinstance(name, str) and NODE_NAME.fullmatch(name) is not None


def is_label(text: object) -> bool:
    """A transition label: identifier-like words separated by single spaces (``tripod_a raised``),
    at most ``IDENT_MAX`` characters; it becomes part of a command's name."""
    return isinstance(text, str) and len(text) <= IDENT_MAX and LABEL.fullmatch(text) is not None
