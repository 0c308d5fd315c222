"""Behavior machines: what a behavior type does while it exhibits.

A machine has locations (the first is the initial one), level outputs it
asserts, actuator commands it issues and transitions between locations. Every
part except the locations is conditional on a *condition* (see
``semantics.condition``) over the behavior's sensed predicates. Under the
exhibition rule none of it happens while the behavior does not exhibit: no
output is asserted, no command issued, no transition taken; the location is
kept, so a behavior paused by an inhibition resumes where it stopped.

Machines are plain tables, so a network file can declare one for a type of its
own (``types[].machine``) and the built-in Dante II machines are written in the
same form (``semantics.library``). The table format is documented in
docs/semantics.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

from ..network import printable
from ..network.names import IDENT_MAX, IDENTIFIER_FIX, is_identifier, is_label

from .errors import MachineError

TABLE_KEYS = ("locations", "outputs", "actions", "transitions", "initially_engaged", "doc")
OUTPUT_KEYS = ("signal", "in", "when")
ACTION_KEYS = ("actuator", "command", "in", "when")
TRANSITION_KEYS = ("from", "to", "when", "emit", "consume", "delay", "label", "step")
MAX_DELAY = 86_400.0   # seconds: a behavior that waits longer than a day is a typo


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


@dataclass(frozen=True)
class Output:
    """A level signal asserted while exhibiting, in ``locations`` (all when empty), if ``when``."""

    signal: str
    locations: tuple[str, ...] = ()
    when: str = "true"


@dataclass(frozen=True)
class Action:
    """An actuator command issued while exhibiting, in ``locations`` (all when empty), if ``when``."""

    actuator: str
    command: str
    locations: tuple[str, ...] = ()
    when: str = "true"


@dataclass(frozen=True)
class Emit:
    """A pulse sent on every link of ``signal``; ``frame`` keeps only receivers on that frame."""

    signal: str
    frame: str | None = None


@dataclass(frozen=True)
class Transition:
    """A move between locations, taken while exhibiting once ``when`` has held for ``delay``.

    ``delay`` is seconds, or the name of one of the behavior's parameters.
    ``consume`` ends the behavior's engagement: its job is done. ``step`` says that taking it
    completes one step of the walk: walk-liveness, the step counts of simulate, fuzz and the
    co-simulation, and the report's walking figures count these, whatever the design calls them.
    """

    source: str
    target: str
    when: str = "true"
    emit: tuple[Emit, ...] = ()
    consume: bool = False
    delay: float | str = 0.0
    label: str = ""
    step: bool = False


@dataclass(frozen=True)
class Machine:
    locations: tuple[str, ...]
    outputs: tuple[Output, ...] = ()
    actions: tuple[Action, ...] = ()
    transitions: tuple[Transition, ...] = ()
    initially_engaged: bool = False


def _words(value: Any, entry: str, what: str, fix: str) -> tuple[str, ...]:
    """One non-empty string or a list of them, as a tuple."""
    if value is None:
        return ()
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list) or not all(isinstance(v, str) and v for v in value):
        raise MachineError(f"expected a {what} or a list of them", entry=entry, fix=fix)
    return tuple(value)


def _names(value: Any, entry: str) -> tuple[str, ...]:
    names = _words(value, entry, "location name", "write in: moving or in: [ready, moving]")
    for v in names:
        _identifier(v, entry, "name")
    return names


def _emits(value: Any, entry: str) -> tuple[str, ...]:
    """Signals a transition emits, each ``SIGNAL`` or ``SIGNAL@FRAME`` (the parts are checked by the caller)."""
    return _words(value, entry, "signal name", "write emit: go or emit: [go, go@front]")


def _identifier(value: Any, entry: str, what: str) -> str:
    """``value`` if it is a plain identifier (``network.names``): it reaches generated code."""
    if not is_identifier(value):
        raise MachineError(f"the {what} {printable(str(value))[:40]!r} is not a plain identifier", entry=entry,
                           fix=IDENTIFIER_FIX)
    return value


def _table(value: Any, entry: str, keys: tuple[str, ...]) -> Mapping:
    if not isinstance(value, Mapping):
        raise MachineError("expected a mapping", entry=entry, fix="write the entry as 'key: value' pairs")
    for key in value:
        if key not in keys:
            raise MachineError(f"unknown field '{key}'", entry=entry, fix=f"the fields are: {', '.join(keys)}")
    return value


def _when(value: Any, entry: str) -> str:
    if value is None:
        return "true"
    if isinstance(value, bool):
        return "true" if value else "false"
    if not isinstance(value, str):
        raise MachineError("'when' must be a condition in quotes", entry=entry,
                           fix='write when: "not loaded"')
    return value


def parse_machine(raw: Any, entry: str = "machine") -> Machine:
    """A machine from its table; every mistake is a ``MachineError`` naming the entry."""
    raw = _table(raw, entry, TABLE_KEYS)
    locations = _names(raw.get("locations"), f"{entry}.locations")
    if not locations:
        raise MachineError("a machine needs at least one location", entry=f"{entry}.locations",
                           fix="add locations: [idle]")
    if len(set(locations)) != len(locations):
        raise MachineError("a location is listed twice", entry=f"{entry}.locations", fix="list each once")
    table = _Table(raw, entry, locations)
    outputs = table.outputs()
    actions = table.actions()
    transitions = [table.transition(i, item) for i, item in enumerate(table.items("transitions"))]
    engaged = raw.get("initially_engaged", False)
    if not isinstance(engaged, bool):
        raise MachineError("'initially_engaged' must be true or false", entry=entry,
                           fix="write initially_engaged: true")
    return Machine(locations, tuple(outputs), tuple(actions), tuple(transitions), engaged)


class _Table:
    """A machine table being read: its raw entries, its name for errors, its locations."""

    def __init__(self, raw: Any, entry: str, locations: tuple[str, ...]) -> None:
        self.raw, self.entry, self.locations = raw, entry, locations

    def check_locations(self, names: tuple[str, ...], where: str) -> None:
        for name in names:
            if name not in self.locations:
                raise MachineError(f"unknown location '{name}'", entry=where,
                                   fix=f"the locations are: {', '.join(self.locations)}")

    def items(self, key: str) -> list:
        value = self.raw.get(key, []) or []
        if not isinstance(value, list):
            raise MachineError("expected a list", entry=f"{self.entry}.{key}", fix=f"write {key} as '- ...' items")
        return value

    def outputs(self) -> list[Output]:
        entry, items, check_locations = self.entry, self.items, self.check_locations
        outputs = []
        for i, item in enumerate(items("outputs")):
            where = f"{entry}.outputs[{i}]"
            item = _table(item, where, OUTPUT_KEYS)
            signal = item.get("signal")
            if not isinstance(signal, str) or not signal:
                raise MachineError("missing 'signal'", entry=where, fix="name one of the type's output signals")
            _identifier(signal, where, "signal")
            locs = _names(item.get("in"), where)
            check_locations(locs, where)
            outputs.append(Output(signal, locs, _when(item.get("when"), where)))
        return outputs

    def actions(self) -> list[Action]:
        entry, items, check_locations = self.entry, self.items, self.check_locations
        actions = []
        for i, item in enumerate(items("actions")):
            where = f"{entry}.actions[{i}]"
            item = _table(item, where, ACTION_KEYS)
            for key in ("actuator", "command"):
                if not isinstance(item.get(key), str) or not item.get(key):
                    raise MachineError(f"missing '{key}'", entry=where,
                                       fix="write e.g. {actuator: leg_servo, command: up}")
                _identifier(item[key], where, key)
            locs = _names(item.get("in"), where)
            check_locations(locs, where)
            actions.append(Action(item["actuator"], item["command"], locs, _when(item.get("when"), where)))
        return actions

    def transition(self, i: int, item: Any) -> Transition:
        entry, check_locations = self.entry, self.check_locations
        where = f"{entry}.transitions[{i}]"
        item = _table(item, where, TRANSITION_KEYS)
        source, target = item.get("from"), item.get("to")
        if not isinstance(source, str) or not isinstance(target, str):
            raise MachineError("a transition needs 'from' and 'to' locations", entry=where,
                               fix="write e.g. {from: idle, to: moving}")
        check_locations((source, target), where)
        emits = []
        for name in _emits(item.get("emit"), where):
            signal, _, frame = name.partition("@")
            _identifier(signal, where, "emitted signal")
            if frame:
                _identifier(frame, where, "frame")
            emits.append(Emit(signal, frame or None))
        delay = item.get("delay", 0.0)
        if isinstance(delay, str) and _is_number(delay):
            raise MachineError(f"'delay' is the text '{delay[:20]}', not a number", entry=where,
                               fix="write the seconds as a plain decimal, e.g. delay: 0.5 (YAML reads 1e3 as text)")
        if isinstance(delay, bool) or not isinstance(delay, (int, float, str)) or (
                isinstance(delay, (int, float)) and (not math.isfinite(delay) or not 0 <= delay <= MAX_DELAY)):
            raise MachineError(f"'delay' must be seconds (0 to {MAX_DELAY:g}) or a parameter name",
                               entry=where, fix="write delay: 0.5 or delay: duration")
        consume = item.get("consume", False)
        if not isinstance(consume, bool):
            raise MachineError("'consume' must be true or false", entry=where, fix="write consume: true")
        label = item.get("label", "")
        if label not in ("", None) and not is_label(label):
            raise MachineError(f"the label {printable(str(label))[:40]!r} is not words of identifier characters",
                               entry=where, fix=f"write words of ASCII letters, digits and '_' separated by "
                                                f"single spaces, at most {IDENT_MAX} characters")
        step = item.get("step", False)
        if not isinstance(step, bool):
            raise MachineError("'step' must be true or false", entry=where,
                               fix="write step: true on the transition that completes a step of the walk")
        return Transition(source, target, _when(item.get("when"), where), tuple(emits),
                          consume, float(delay) if not isinstance(delay, str) else delay,
                          str(item.get("label", "")), step)
