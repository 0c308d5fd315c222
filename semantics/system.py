"""The transition system: the one executable meaning of a network with its plant.

A state is a tuple of small non-negative integers, one per ``Variable``
(process locations, engagement latches, link views, plant variables, the fault
budget). A ``Command`` is a guarded assignment owned by one process, with a
delay in ticks: the engine fires it once its guard has held for that long; the
checker and the fuzzer fire any enabled command, except that commands with no
delay are *urgent*: while one is enabled, only urgent commands may fire
(docs/semantics.md, "Untimed view").

Guards and assignments are IR expressions (``semantics.expr``); they are turned
into Python functions once, here, and every executor calls the same functions.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from typing import Callable, Mapping, Sequence

from .expr import Expr, reads
from .functions import guard_function, update_function, value_function

BEHAVIOR, LINK, PLANT, FAULT = "behavior", "link", "plant", "fault"
PRIORITY = {BEHAVIOR: 0, LINK: 1, PLANT: 2, FAULT: 3}


@dataclass(frozen=True)
class Variable:
    name: str
    domain: int            # values 0 .. domain-1
    initial: int
    owner: str             # the process the variable belongs to
    labels: tuple[str, ...] = ()  # names of the values, where they have names (locations)

    def show(self, value: int) -> str | int:
        return self.labels[value] if self.labels and 0 <= value < len(self.labels) else value


@dataclass(frozen=True)
class Command:
    name: str              # unique and stable: traces name transitions by it
    owner: str             # the process that takes it
    klass: str             # behavior, link, plant or fault
    guard: Expr
    assign: tuple[tuple[int, Expr], ...]
    delay: int = 0         # ticks the guard must hold before the command fires (the window's lo)
    fault: tuple[str, int | None] | None = None  # (kind, leg) for environment faults
    hi: int | None = None  # the window's hi where it is an interval; None: a point window [delay, delay]

    @property
    def priority(self) -> int:
        return PRIORITY[self.klass]

    @property
    def window(self) -> tuple[int, int]:
        """[lo, hi]: the command fires once its guard has held for some time in this window."""
        return (self.delay, self.delay if self.hi is None else self.hi)

    @property
    def urgent(self) -> bool:
        return self.delay == 0 and not self.hi


@dataclass(frozen=True)
class Facts:
    """What the compiler knows about the commands and variables it made, so that nothing later
    has to recognise them by name: which commands complete a walking step, deliver a delayed
    link, or inject a fault; which variable is each leg's bump sensor (with the plant command
    that raises that leg); which variable counts the faults the environment may still inject.

    Indices into ``TransitionSystem.commands`` and ``variables``. A system built by hand (a test's
    model) has none of them unless it says so.
    """

    steps: tuple[int, ...] = ()                          # commands that complete a step
    deliveries: tuple[int, ...] = ()                     # delayed links' delivery commands
    faults: tuple[int, ...] = ()                         # environment faults
    bumps: tuple[tuple[int, int, int | None], ...] = ()  # (leg, bump variable, the leg's raise command)
    budget: int | None = None                            # the fault budget's variable


@dataclass
class TransitionSystem:
    """Variables, initial state, commands and named observables; see the module docstring."""

    variables: tuple[Variable, ...]
    commands: tuple[Command, ...]
    observables: Mapping[str, Expr]
    options: Mapping[str, object]
    network_fingerprint: str
    plant: str
    ticks_per_second: int
    _compiled: dict = field(default_factory=dict, repr=False)
    facts: Facts = field(default_factory=Facts)

    def __post_init__(self) -> None:
        self.index = {v.name: i for i, v in enumerate(self.variables)}
        self.initial: tuple[int, ...] = tuple(v.initial for v in self.variables)
        self.command_index = {c.name: i for i, c in enumerate(self.commands)}
        width = len(self.variables)
        self.guards: list[Callable[[tuple], bool]] = [guard_function(c.guard, c.name) for c in self.commands]
        self.effects: list[Callable[[tuple], tuple]] = [
            update_function(dict(c.assign), width, c.name) for c in self.commands]
        self.writes: list[tuple[int, ...]] = [tuple(sorted({i for i, _ in c.assign})) for c in self.commands]
        self.reads: list[frozenset[int]] = [reads(c.guard) for c in self.commands]
        readers: list[list[int]] = [[] for _ in range(width)]
        for ci, rs in enumerate(self.reads):
            for vi in sorted(rs):
                readers[vi].append(ci)
        self.readers: list[tuple[int, ...]] = [tuple(r) for r in readers]
        # faults are the environment's free choices, never forced: they are not urgent
        self.urgent = [c.urgent and c.klass != FAULT for c in self.commands]
        self.spontaneous = [c.klass == FAULT for c in self.commands]
        self._observers = {name: value_function(e, name) for name, e in self.observables.items()}
        self._successors = None

    # --- the untimed view (checker, fuzzer, Promela) -------------------------------------
    def enabled(self, state: Sequence[int]) -> list[int]:
        return [i for i, g in enumerate(self.guards) if g(state)]

    def fire(self, command: int, state: tuple[int, ...]) -> tuple[int, ...]:
        return self.effects[command](state)

    def successors_reference(self, state: tuple[int, ...]) -> list[tuple[int, tuple[int, ...]]]:
        """Every (command, next state) of the untimed view: urgent commands, if any is enabled, else all.

        This is the definition; ``successors`` computes the same list with one generated function.
        """
        enabled = self.enabled(state)
        urgent = [i for i in enabled if self.urgent[i]]
        chosen = urgent or enabled
        return [(i, self.effects[i](state)) for i in chosen]

    @property
    def successors(self) -> Callable[[tuple[int, ...]], list[tuple[int, tuple[int, ...]]]]:
        """The successor relation as one generated function (built on first use)."""
        if self._successors is None:
            from .successors import successor_function
            self._successors = successor_function([c.guard for c in self.commands],
                                                  [dict(c.assign) for c in self.commands],
                                                  self.urgent, len(self.variables))
        return self._successors

    # --- reading states ----------------------------------------------------------------
    @property
    def timed(self) -> bool:
        """Does any command have an interval window (not a point)?"""
        return any(c.hi is not None for c in self.commands)

    def observe(self, name: str, state: Sequence[int]) -> int:
        return self._observers[name](state)

    def describe(self, state: Sequence[int]) -> dict[str, str | int]:
        return {v.name: v.show(state[i]) for i, v in enumerate(self.variables)}

    def value(self, name: str, state: Sequence[int]) -> int:
        return state[self.index[name]]

    def fingerprint(self) -> str:
        """Hash of the compiled system (variables, commands, options): what a trace was made from."""
        text = json.dumps({"vars": [(v.name, v.domain, v.initial) for v in self.variables],
                           "cmds": [(c.name, c.klass, c.delay, repr(c.guard), repr(c.assign))
                                    + ((c.hi,) if c.hi is not None else ()) for c in self.commands],
                           "net": self.network_fingerprint, "plant": self.plant,
                           "options": {k: str(v) for k, v in sorted(self.options.items())}},
                          sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()

    def __repr__(self) -> str:
        return (f"TransitionSystem({len(self.variables)} variables, {len(self.commands)} commands, "
                f"plant {self.plant!r})")
