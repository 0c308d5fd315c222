"""What the compiler offers while it compiles: the options, and the context a plant declares into.

``CompileOptions`` is how a network is compiled (link mode, latency, fault budget,
jitter), recorded in every trace header; ``CompileContext`` is the one object a
plant model (``plant_interface.PlantModel``) receives: it declares variables,
reads what the behaviors command, and adds its own commands. Both live below the
compiler and the plant interface, so neither has to import the other.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

from ..network import Node, NodeKind, Network
from .errors import SemanticsError
from .expr import FALSE, Expr, Var, any_of
from .system import Command, Variable
from ..network.numbers import whole_ticks
from ..network.timing import TICKS_PER_SECOND
from .timing import jittered


SENSING_HZ, SERVO_HZ = 120, 150
LINK_MODES = ("atomic", "delayed")
BUDGET_VARIABLE = "env.faults"  # the faults the environment may still inject (absent with no budget)


@dataclass(frozen=True)
class CompileOptions:
    """How a network is compiled; recorded in every trace header."""

    links: str = "atomic"
    latency: float = 1.0 / SENSING_HZ   # seconds, for delayed links: one sensing period (the window's hi)
    faults: int = 0                     # the fault budget: how many faults the environment may inject
    fault_kinds: tuple[str, ...] = ("slip", "bump", "crumble")
    ticks_per_second: int = TICKS_PER_SECOND
    latency_min: float | None = None    # the latency window's lo (None: a point window at ``latency``)
    jitter: float = 0.0                 # relative tolerance of plant motion times (0.1: +-10 %)
    latency_given: bool = False         # the latency was asked for (command line): it replaces the file's

    def __post_init__(self) -> None:
        for name, value, kind in (("--faults", self.faults, int), ("ticks_per_second", self.ticks_per_second, int),
                                  ("--latency", self.latency, (int, float)), ("--jitter", self.jitter, (int, float)),
                                  ("--latency", 0 if self.latency_min is None else self.latency_min, (int, float))):
            if isinstance(value, bool) or not isinstance(value, kind) or value != value:
                raise SemanticsError(f"{name} is {value!r}, not a number of the right kind", entry=name,
                                     fix="give a plain number (a trace header must be as gaitnet wrote it)")
        if not 1 <= self.ticks_per_second <= 1_000_000:
            raise SemanticsError(f"{self.ticks_per_second} ticks a second is outside 1..1000000",
                                 entry="ticks_per_second", fix=f"gaitnet runs at {TICKS_PER_SECOND} ticks a second")
        if not isinstance(self.fault_kinds, tuple) or not all(isinstance(k, str) for k in self.fault_kinds):
            raise SemanticsError("fault kinds must be names", entry="--fault-kinds", fix="e.g. slip,bump")
        if self.links not in LINK_MODES:
            raise SemanticsError(f"unknown link mode '{self.links}'", entry="--links",
                                 fix=f"use one of: {', '.join(LINK_MODES)}")
        if self.faults < 0 or self.faults > 1_000_000:
            raise SemanticsError(f"fault budget {self.faults} is outside 0..1000000", entry="--faults",
                                 fix="give a small whole number of faults")
        if not (0 <= self.latency <= 86_400):
            raise SemanticsError("latency must be between 0 seconds and a day", entry="--latency",
                                 fix="give a latency in seconds, e.g. 0.008")
        if self.latency_min is not None and not (0 <= self.latency_min <= self.latency + 1e-12):
            raise SemanticsError(f"the latency window {self.latency_min:g}:{self.latency:g} has lo > hi "
                                 "or is negative", entry="--latency", fix="write LO:HI with 0 <= LO <= HI")
        if not (0 <= self.jitter < 1):
            raise SemanticsError(f"jitter {self.jitter} is outside 0..1", entry="--jitter",
                                 fix="give a fraction of the nominal time, e.g. 0.1 for +-10 %")

    @property
    def latency_window(self) -> tuple[float, float]:
        return (self.latency if self.latency_min is None else self.latency_min, self.latency)

    def as_dict(self) -> dict:
        out = {"links": self.links, "latency": self.latency, "faults": self.faults,
               "fault_kinds": list(self.fault_kinds), "ticks_per_second": self.ticks_per_second}
        if self.latency_min is not None:
            out["latency_min"] = self.latency_min
        if self.jitter:
            out["jitter"] = self.jitter
        if self.latency_given:
            out["latency_given"] = True
        return out

    @classmethod
    def from_dict(cls, doc: Mapping) -> "CompileOptions":
        """The options a trace header records (``as_dict``), rebuilt."""
        return cls(links=doc["links"], latency=doc["latency"], faults=doc["faults"],
                   fault_kinds=tuple(doc["fault_kinds"]), ticks_per_second=doc["ticks_per_second"],
                   latency_min=doc.get("latency_min"), jitter=doc.get("jitter", 0.0),
                   latency_given=bool(doc.get("latency_given", False)))


@dataclass
class CompileContext:
    """What the compiler offers a plant while compiling: variables, actuation, commands."""

    network: Network
    options: CompileOptions
    variables: list[Variable] = field(default_factory=list)
    commands: list[Command] = field(default_factory=list)
    _by_name: dict[str, int] = field(default_factory=dict)
    _actuation: dict[tuple[str, str], Expr] = field(default_factory=dict)
    bump_sensors: list[tuple[int, int, int | None]] = field(default_factory=list)

    def ticks(self, seconds: float) -> int:
        return whole_ticks(seconds, self.options.ticks_per_second)

    def motion(self, seconds: float) -> tuple[int, int]:
        """The window of a plant motion of nominal ``seconds``: servo-rounded, widened by the jitter."""
        return jittered(self.servo_ticks(seconds), seconds, self.options.jitter, self.options.ticks_per_second)

    def servo_ticks(self, seconds: float) -> int:
        """A motion's duration rounded up to whole servo periods (at least one)."""
        period = self.options.ticks_per_second // SERVO_HZ
        ticks = self.ticks(seconds)
        return max(period, -(-ticks // period) * period)

    def declare(self, name: str, domain: int, initial: int, owner: str,
                labels: tuple[str, ...] = ()) -> Var:
        if name in self._by_name:
            raise SemanticsError(f"variable '{name}' declared twice", entry=name, fix="report this as a bug")
        if not 0 <= initial < domain:
            raise SemanticsError(f"initial value {initial} of '{name}' outside 0..{domain - 1}", entry=name,
                                 fix="report this as a bug")
        self._by_name[name] = len(self.variables)
        self.variables.append(Variable(name, domain, initial, owner, labels))
        return Var(self._by_name[name], name)

    def var(self, name: str) -> Var:
        return Var(self._by_name[name], name)

    def has(self, name: str) -> bool:
        return name in self._by_name

    def actuators(self, actuator_type: str, leg: int | None = None) -> list[Node]:
        return [n for n in self.network.nodes(NodeKind.ACTUATOR)
                if n.type == actuator_type and (leg is None or n.leg == leg)]

    def commanded(self, actuator: str, command: str) -> Expr:
        """True while some exhibiting behavior commands ``actuator`` (a node name) to ``command``."""
        return self._actuation.get((actuator, command), FALSE)

    def commanded_any(self, actuator_type: str, command: str, leg: int | None = None) -> Expr:
        return any_of(self.commanded(a.name, command) for a in self.actuators(actuator_type, leg))

    def add_command(self, name: str, owner: str, klass: str, guard: Expr,
                    assign: Mapping[int, Expr] | list[tuple[int, Expr]], delay: int | tuple[int, int] = 0,
                    fault: tuple[str, int | None] | None = None) -> int:
        """``delay`` is ticks, or a window (lo, hi) of ticks; returns the command's index."""
        lo, hi = (delay, None) if isinstance(delay, int) else (delay[0], delay[1] if delay[1] != delay[0] else None)
        items = list(assign.items()) if isinstance(assign, Mapping) else list(assign)
        taken = {c.name for c in self.commands}
        unique, k = name, 2
        while unique in taken:
            unique, k = f"{name} #{k}", k + 1
        self.commands.append(Command(unique, owner, klass, guard, tuple(items), lo, fault, hi))
        return len(self.commands) - 1

    def note_bump_sensor(self, leg: int, sensor: Var, raise_command: int | None) -> None:
        """The plant tells the compiler which variable is ``leg``'s bump sensor and which of its
        commands raises that leg, so that a response to a bump is found without reading names."""
        self.bump_sensors.append((leg, sensor.index, raise_command))
