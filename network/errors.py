"""The typed errors of the network layer.

Every error a user can cause with a network file is a ``NetworkError``. It
carries the file, the entry (a node name, a link, a YAML path) and the fix as
separate fields, so the command line can print one line that tells the user
where to look and what to do, and tests can assert on the parts.
"""

from __future__ import annotations

from .safe_text import printable


class NetworkError(Exception):
    """A network, or the file it came from, is not acceptable."""

    def __init__(self, message: str, *, entry: str | None = None,
                 fix: str | None = None, source: str | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.entry = entry
        self.fix = fix
        self.source = source

    def with_source(self, source: str) -> "NetworkError":
        """Attach the file name once the loader knows it (validation does not)."""
        if self.source is None:
            self.source = source
        return self

    def __str__(self) -> str:
        parts = []
        if self.source:
            parts.append(self.source)
        if self.entry:
            parts.append(self.entry)
        head = ": ".join(parts)
        text = f"{head}: {self.message}" if head else self.message
        if self.fix:
            text += f" (fix: {self.fix})"
        return printable(text)          # a name from the file cannot break the line or reach the terminal raw


class FileFormatError(NetworkError):
    """The file cannot be read as a network document at all (syntax, encoding, shape)."""


class SchemaError(NetworkError):
    """The document is well-formed YAML but an entry is missing, mistyped or unknown."""


class ValidationError(NetworkError):
    """The entries are well-formed but the network they describe is inconsistent."""
