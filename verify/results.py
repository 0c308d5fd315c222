"""What every engine answers with: limits in, verdicts out.

A check is asked with ``Limits`` and answers a ``CheckReport`` of one
``PropertyResult`` per property, whichever engine searched (the breadth-first
or depth-first search, the compiled core, SPIN); the timed checker's results
carry the same verdict vocabulary. A verdict is one of fails, vacuous, holds or
undecided, and it is decided here, once: a property whose situation never
arises is vacuous, never "holds", and a search cut short leaves "undecided".
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Protocol, Sequence

from gaitnet.verify.runtime.budget import limit_passed, resident_mb


class Asked(Protocol):
    """What a result needs of the property it answers (``verify.properties.Property`` has it);
    results sit below the properties, so they name the shape, not the class."""

    name: str
    doc: str
    level: str
    antecedent: object | None
    about: str

    def constant_reason(self) -> str | None: ...


@dataclass
class Limits:
    max_states: int | None = None
    max_memory_mb: int | None = None
    timeout: float | None = None

    def passed(self, states: int, start: float) -> str | None:
        """Which limit a search that began at ``start`` (perf_counter) and holds ``states`` has
        passed, in words, or None."""
        passed = limit_passed()         # Ctrl-C's mark, or an open deadline (the whole command's)
        if passed is not None:
            return passed
        if self.max_states is not None and states >= self.max_states:
            return f"state limit ({self.max_states:,}) reached"
        if self.timeout is not None and time.perf_counter() - start > self.timeout:
            return f"time limit ({self.timeout:g} s) reached"
        if self.max_memory_mb is not None and resident_mb() > self.max_memory_mb:
            return f"memory limit ({self.max_memory_mb} MB) reached"
        return None


def verdict(holds: bool | None, vacuous: str | None) -> str:
    """fails, vacuous, holds or undecided: a vacuous property is never reported as holding."""
    if holds is False:
        return "fails"
    if vacuous is not None:
        return "vacuous"
    return "holds" if holds else "undecided"


@dataclass
class PropertyResult:
    name: str
    doc: str
    holds: bool | None                       # None: not violated, but the search was cut short
    path: list[tuple[int | None, tuple[int, ...]]] | None = None  # (command, state) from the initial state
    loop_start: int | None = None            # liveness: the path from this index on repeats forever
    worst_seconds: float | None = None       # response: the worst-case time (as UPPAAL's sup)
    witness: list[tuple[int | None, tuple[int, ...]]] | None = None  # response: a run attaining it
    note: str = ""                           # why a verdict is missing, where it is
    vacuous: str | None = None               # why the property says nothing about this network
    antecedent_depth: int | None = None      # the first depth at which its antecedent held
    level: str = ""                          # physical, controller or structural

    @property
    def depth(self) -> int | None:
        return None if self.path is None else len(self.path) - 1

    @property
    def verdict(self) -> str:
        return verdict(self.holds, self.vacuous)


@dataclass
class CheckReport:
    results: list[PropertyResult]
    states: int
    transitions: int
    seconds: float
    depth: int
    complete: bool
    reason: str
    reductions: list[str] = field(default_factory=list)
    core: str = "python"                     # which state search ran: python or compiled
    store_bytes: int | None = None           # the compiled core: bytes its state store allocated

    @property
    def all_hold(self) -> bool:
        return all(r.holds is True for r in self.results)

    @property
    def any_fails(self) -> bool:
        return any(r.holds is False for r in self.results)

    @property
    def all_fail(self) -> bool:
        return all(r.holds is False for r in self.results)

    @property
    def vacuous(self) -> list[PropertyResult]:
        return [r for r in self.results if r.verdict == "vacuous"]


def stopped_report(properties: Sequence[Asked], reason: str, core: str = "python") -> CheckReport:
    """The report of a check that a limit or Ctrl-C stopped before its search reported anything
    (say, while the compiled core was being compiled): every verdict undecided, with the reason."""
    results = [PropertyResult(p.name, p.doc, None, note=f"undecided: {reason}", level=p.level) for p in properties]
    return CheckReport(results, 0, 0, 0.0, 0, False, reason, [], core)


def vacuity(prop: Asked, antecedent_reached: bool, exhausted: bool) -> str | None:
    """Why ``prop`` says nothing about this network, or None: its expression is a constant, or
    (after an exhaustive search) no reachable state meets the situation it is about."""
    reason = prop.constant_reason()
    if reason is not None:
        return reason
    if prop.antecedent is not None and exhausted and not antecedent_reached:
        return f"its antecedent{f' ({prop.about})' if prop.about else ''} holds in no reachable state"
    return None
