"""Typed errors of the semantics layer.

They extend ``network.NetworkError`` so the command line reports them in the
same one-line form (file, entry, fix) and exits 2: a machine table or a
condition that cannot be compiled is bad input, like a dangling link.
"""

from __future__ import annotations

from ..network.errors import NetworkError


class SemanticsError(NetworkError):
    """A network cannot be compiled into a transition system."""


class ConditionError(SemanticsError):
    """A condition text does not parse or names something unknown; ``column`` is 1-based."""

    def __init__(self, message: str, *, text: str, column: int, entry: str | None = None,
                 fix: str | None = None) -> None:
        pointer = f"{text}\n{' ' * (column - 1)}^"
        shown = text if len(text) <= 80 else text[:77] + "..."
        super().__init__(f"{message} at column {column} of '{shown}'", entry=entry, fix=fix)
        self.text, self.column, self.pointer = text, column, pointer


class MachineError(SemanticsError):
    """A behavior machine table is malformed."""


class ScheduleError(SemanticsError):
    """A fault schedule entry is malformed (unknown kind, leg out of range, negative time)."""


class ReplayMismatch(SemanticsError):
    """Re-executing a trace gave a different event than the trace records."""
