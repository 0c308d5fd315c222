"""Compilation: a network and a plant become one ``TransitionSystem``.

This module is the exhibition rule. A behavior *exhibits* when it receives one
or more exhibit signals and no inhibit signal (paper, section 3.3), where a
received exhibit signal is a level held high by a sender or the behavior's
engagement latch, set by an exhibit pulse and cleared when the behavior
completes its job or receives a release pulse. While a behavior does not exhibit
it asserts no signal and issues no command; its outputs are conjoined with its
exhibition right here, so no executor can forget it.

Link modes (``CompileOptions.links``):

* ``atomic``: a receiver sees a sender's level at once; the exhibition of every
  behavior is a function of the state, inlined into guards. The level links must
  then form no cycle.
* ``delayed``: every signal link from a behavior is a variable of its own (the
  receiver's view of a level, or a pulse in flight) updated by a delivery
  command after ``latency`` seconds.

docs/semantics.md is the formal definition; this code follows it line by line.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

from gaitnet.network import Link, LinkKind, Network, Node, NodeKind, SignalMode

from gaitnet.semantics.condition import parse_condition
from gaitnet.semantics.errors import SemanticsError
from gaitnet.semantics.expr import (FALSE, TRUE, Const, Expr, Var, and_, any_of, arith, cmp, eq, evaluate,
                                    not_, or_)
from gaitnet.semantics.library import builtin_machine
from gaitnet.semantics.machine import Machine, parse_machine
from gaitnet.semantics.plant_interface import PlantModel
from gaitnet.semantics.system import BEHAVIOR, FAULT, LINK, Command, TransitionSystem, Variable
from gaitnet.semantics.timing import jittered, parse_window

TICKS_PER_SECOND = 600          # the least common multiple of 120 Hz sensing and 150 Hz servo loops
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

    def ticks(self, seconds: float) -> int:
        return max(0, round(seconds * self.options.ticks_per_second))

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
                    fault: tuple[str, int | None] | None = None) -> None:
        """``delay`` is ticks, or a window (lo, hi) of ticks."""
        lo, hi = (delay, None) if isinstance(delay, int) else (delay[0], delay[1] if delay[1] != delay[0] else None)
        items = list(assign.items()) if isinstance(assign, Mapping) else list(assign)
        taken = {c.name for c in self.commands}
        unique, k = name, 2
        while unique in taken:
            unique, k = f"{name} #{k}", k + 1
        self.commands.append(Command(unique, owner, klass, guard, tuple(items), lo, fault, hi))


class _Compiler:
    def __init__(self, network: Network, plant: PlantModel, options: CompileOptions) -> None:
        self.net, self.plant, self.opt = network, plant, options
        self.ctx = CompileContext(network, options)
        self.behaviors = network.behaviors()
        self.machines: dict[str, Machine] = {}
        self.loc: dict[str, Var | None] = {}
        self.engaged: dict[str, Var] = {}
        self.view: dict[tuple, Var] = {}
        self.pending: dict[tuple, Var] = {}
        self._exhibits: dict[str, Expr] = {}
        self._visiting: list[str] = []
        self._conditions: dict[tuple[str, str], Expr] = {}

    # --- setup ------------------------------------------------------------------------
    def machine_of(self, node: Node) -> Machine:
        node_type = self.net.types[node.type]
        entry = f"behavior {node.name} (type {node.type})"
        try:
            if node_type.machine is not None:
                return parse_machine(node_type.machine, f"types[{node.type}].machine")
            machine = builtin_machine(node.type, self.net)
        except SemanticsError as err:
            err.entry = f"{entry}: {err.entry}" if err.entry else entry
            raise
        if machine is None:
            raise SemanticsError(f"type '{node.type}' has no machine", entry=entry,
                                 fix="declare one under the type's 'machine:' (docs/semantics.md)")
        return machine

    def port_mode(self, link: Link) -> SignalMode:
        port = self.net.types[self.net.node(link.source).type].output(link.port or "")
        return port.mode if port else SignalMode.LEVEL

    def declare(self) -> None:
        self.plant.declare(self.ctx)
        pulse_targets = {l.target for l in self.net.links() if l.kind.is_signal
                         and self.port_mode(l) == SignalMode.PULSE}
        for node in self.behaviors:
            machine = self.machine_of(node)
            self.machines[node.name] = machine
            self.check_machine(node, machine)
            self.loc[node.name] = None if len(machine.locations) == 1 else self.ctx.declare(
                f"loc.{node.name}", len(machine.locations), 0, node.name, machine.locations)
        for node in self.behaviors:
            if node.name in pulse_targets or self.machines[node.name].initially_engaged:
                self.engaged[node.name] = self.ctx.declare(
                    f"engaged.{node.name}", 2, int(self.machines[node.name].initially_engaged), node.name)
        if self.opt.links == "delayed":
            for link in self.net.links():
                if not link.kind.is_signal or self.net.node(link.source).kind != NodeKind.BEHAVIOR:
                    continue
                name = f"{link.source}.{link.port}->{link.target}"
                if self.port_mode(link) == SignalMode.PULSE:
                    self.pending[link.key] = self.ctx.declare(f"pending.{name}", 2, 0, link.source)
                else:
                    self.view[link.key] = self.ctx.declare(f"view.{name}", 2, 0, link.target)

    def check_machine(self, node: Node, machine: Machine) -> None:
        node_type = self.net.types[node.type]
        entry = f"behavior {node.name} (type {node.type})"
        for out in machine.outputs:
            port = node_type.output(out.signal)
            if port is None or port.mode != SignalMode.LEVEL:
                raise SemanticsError(f"the machine asserts '{out.signal}', which is not a level signal "
                                     f"of the type", entry=entry,
                                     fix=f"level signals: {', '.join(p.name for p in node_type.outputs if p.mode == SignalMode.LEVEL) or 'none'}")
        for tr in machine.transitions:
            for emit in tr.emit:
                port = node_type.output(emit.signal)
                if port is None or port.mode != SignalMode.PULSE:
                    raise SemanticsError(f"the machine emits '{emit.signal}', which is not a pulse signal "
                                         f"of the type", entry=entry,
                                         fix=f"pulse signals: {', '.join(p.name for p in node_type.outputs if p.mode == SignalMode.PULSE) or 'none'}")
                if emit.frame is not None and emit.frame not in self.net.robot.frames:
                    raise SemanticsError(f"the machine emits to frame '{emit.frame}', which the robot lacks",
                                         entry=entry, fix=f"frames: {', '.join(self.net.robot.frames)}")
            if isinstance(tr.delay, str) and tr.delay not in self.net.params_of(node.name):
                raise SemanticsError(f"delay names '{tr.delay}', which is not a parameter of the type",
                                     entry=entry, fix="give seconds or one of the type's parameters")
        for act in machine.actions:
            if act.actuator not in node_type.commands:
                raise SemanticsError(f"the machine commands '{act.actuator}', which the type does not drive",
                                     entry=entry, fix=f"the type drives: {', '.join(node_type.commands) or 'nothing'}")
            words = self.plant.command_words(act.actuator)
            if words is not None and act.command not in words:
                raise SemanticsError(f"the plant's {act.actuator} does not understand '{act.command}'",
                                     entry=entry, fix=f"use one of: {', '.join(words)}")

    # --- the exhibition rule -------------------------------------------------------------
    def in_locations(self, name: str, locations: tuple[str, ...]) -> Expr:
        if not locations:
            return TRUE
        var, machine = self.loc[name], self.machines[name]
        if var is None:
            return TRUE if machine.locations[0] in locations else FALSE
        return any_of(eq(var, machine.locations.index(l)) for l in locations)

    def condition(self, node: Node, text: str) -> Expr:
        key = (node.name, text)
        if key not in self._conditions:
            def resolve(name: str, args: tuple[str, ...]) -> Expr:
                if name == "engaged" and not args:
                    return self.engaged.get(node.name, FALSE)
                return self.plant.predicate(self.ctx, node, name, args)
            self._conditions[key] = parse_condition(text, resolve, entry=f"behavior {node.name}")
        return self._conditions[key]

    def level(self, link: Link) -> Expr:
        """The level a receiver sees on ``link`` (pulse links carry no level)."""
        source = self.net.node(link.source)
        if source.kind == NodeKind.SUPERVISOR:
            return TRUE if link.kind == LinkKind.EXHIBIT else FALSE  # the operator enables, never halts
        if self.port_mode(link) == SignalMode.PULSE:
            return FALSE
        if self.opt.links == "delayed":
            return self.view[link.key]
        return self.asserts(link.source, link.port or "")

    def exhibits(self, name: str) -> Expr:
        if name in self._exhibits:
            return self._exhibits[name]
        if name in self._visiting:
            cycle = " -> ".join(self._visiting[self._visiting.index(name):] + [name])
            raise SemanticsError(f"level signals form a cycle ({cycle}); with atomic links a behavior's "
                                 "exhibition would depend on itself", entry=f"behavior {name}",
                                 fix="compile with --links delayed, or break the cycle")
        self._visiting.append(name)
        incoming = self.net.links_into(name)
        excited = or_(self.engaged.get(name, FALSE),
                      *(self.level(l) for l in incoming if l.kind == LinkKind.EXHIBIT))
        held = any_of(self.level(l) for l in incoming if l.kind == LinkKind.INHIBIT)
        self._visiting.pop()
        self._exhibits[name] = and_(excited, not_(held))
        return self._exhibits[name]

    def asserts(self, name: str, port: str) -> Expr:
        node = self.net.node(name)
        outputs = [o for o in self.machines[name].outputs if o.signal == port]
        return and_(self.exhibits(name), any_of(and_(self.in_locations(name, o.locations),
                                                    self.condition(node, o.when)) for o in outputs))

    # --- commands --------------------------------------------------------------------
    def actuation(self) -> None:
        for node in self.behaviors:
            for act in self.machines[node.name].actions:
                when = and_(self.exhibits(node.name), self.in_locations(node.name, act.locations),
                            self.condition(node, act.when))
                for link in self.net.links_from(node.name, LinkKind.COMMANDS):
                    if self.net.node(link.target).type == act.actuator:
                        key = (link.target, act.command)
                        self.ctx._actuation[key] = or_(self.ctx._actuation.get(key, FALSE), when)

    def deliver(self, link: Link, assign: dict[int, Expr]) -> None:
        target = self.engaged.get(link.target)
        if target is None:
            return
        assign[target.index] = Const(1 if link.kind == LinkKind.EXHIBIT else 0)

    def behavior_commands(self) -> None:
        for node in self.behaviors:
            machine = self.machines[node.name]
            for tr in machine.transitions:
                guard = and_(self.exhibits(node.name), self.in_locations(node.name, (tr.source,)),
                             self.condition(node, tr.when))
                assign: dict[int, Expr] = {}
                loc = self.loc[node.name]
                if loc is not None and tr.source != tr.target:
                    assign[loc.index] = Const(machine.locations.index(tr.target))
                if tr.consume and node.name in self.engaged:
                    assign[self.engaged[node.name].index] = Const(0)
                for emit in tr.emit:
                    for link in self.net.links_from(node.name):
                        if not link.kind.is_signal or link.port != emit.signal:
                            continue
                        if emit.frame is not None and self.net.frame_of(link.target) != emit.frame:
                            continue
                        if self.opt.links == "delayed":
                            assign[self.pending[link.key].index] = Const(1)
                        else:
                            self.deliver(link, assign)
                seconds = (self.net.params_of(node.name)[tr.delay] if isinstance(tr.delay, str)
                           else tr.delay)
                label = tr.label or (f"{tr.source} -> {tr.target}" if tr.source != tr.target else tr.source)
                self.ctx.add_command(f"{node.name}: {label}", node.name, BEHAVIOR, guard, assign,
                                     self.ctx.ticks(seconds))

    def link_windows(self) -> dict[tuple, tuple[int, int]]:
        """Each delayed link's latency window in ticks: its own timing entry, else the default
        (``--latency``, else the file's ``timing.latency``, else the compile options)."""
        tps = self.opt.ticks_per_second
        lo_s, hi_s = self.opt.latency_window
        default = (max(0, round(lo_s * tps)), max(0, round(hi_s * tps)))
        if self.net.timing.get("latency") is not None and not self.opt.latency_given:
            default = parse_window(self.net.timing["latency"], "timing.latency", ticks_per_second=tps).ticks(tps)
        windows = {}
        for link in self.net.links():
            windows[link.key] = default
        for i, item in enumerate(self.net.timing.get("links", [])):
            window = parse_window(item["latency"], f"timing.links[{i}].latency", ticks_per_second=tps).ticks(tps)
            for link in self.net.links():
                if link.source == item["from"] and link.target == item["to"] and link.kind.is_signal \
                        and item.get("signal", link.port) == link.port:
                    windows[link.key] = window
        return windows

    def link_commands(self) -> None:
        windows = self.link_windows()
        for link in self.net.links():
            latency = windows[link.key]
            if link.key in self.view:
                view, level = self.view[link.key], self.asserts(link.source, link.port or "")
                self.ctx.add_command(f"deliver {link.source}.{link.port} -> {link.target}", link.target,
                                     LINK, cmp("!=", view, level), {view.index: level}, latency)
            elif link.key in self.pending:
                pending = self.pending[link.key]
                assign = {pending.index: Const(0)}
                self.deliver(link, assign)
                self.ctx.add_command(f"deliver {link.source}.{link.port} -> {link.target}", link.target,
                                     LINK, eq(pending, 1), assign, latency)

    def fault_commands(self) -> None:
        if self.opt.faults == 0:
            return
        unknown = [k for k in self.opt.fault_kinds if k not in self.plant.fault_kinds]
        if unknown:
            raise SemanticsError(f"the plant has no fault kind '{unknown[0]}'", entry="fault kinds",
                                 fix=f"use: {', '.join(self.plant.fault_kinds)}")
        budget = self.ctx.declare(BUDGET_VARIABLE, self.opt.faults + 1, self.opt.faults, "environment")
        for spec in self.plant.faults(self.ctx, tuple(self.opt.fault_kinds)):
            assign = dict(spec.assign)
            assign[budget.index] = arith("-", budget, Const(1))
            where = f"[{spec.leg}]" if spec.leg is not None else ""
            self.ctx.add_command(f"fault {spec.kind}{where}", "environment", FAULT,
                                 and_(cmp(">", budget, Const(0)), spec.guard), assign, 0,
                                 (spec.kind, spec.leg))

    def observables(self) -> dict[str, Expr]:
        obs: dict[str, Expr] = {}
        for node in self.behaviors:
            obs[f"exhibits.{node.name}"] = self.exhibits(node.name)
        for link in self.net.links():
            if link.kind.is_signal and self.net.node(link.source).kind == NodeKind.BEHAVIOR \
                    and self.port_mode(link) == SignalMode.LEVEL:
                obs.setdefault(f"asserts.{link.source}.{link.port}", self.asserts(link.source, link.port or ""))
        for (actuator, command), expr in self.ctx._actuation.items():
            obs[f"commands.{actuator}.{command}"] = expr
        obs.update(self.plant.observables(self.ctx))
        return obs

    def initial_views(self, variables: list[Variable]) -> list[Variable]:
        """Start delayed links in agreement with their senders, as a network at rest would be."""
        if not self.view:
            return variables
        state = [v.initial for v in variables]
        for _ in range(len(self.view) + 1):
            changed = False
            for key, var in self.view.items():
                link = next(l for l in self.net.links() if l.key == key)
                value = evaluate(self.asserts(link.source, link.port or ""), tuple(state))
                if state[var.index] != value:
                    state[var.index], changed = value, True
            if not changed:
                break
        return [Variable(v.name, v.domain, state[i], v.owner, v.labels) for i, v in enumerate(variables)]

    def run(self) -> TransitionSystem:
        self.declare()
        for node in self.behaviors:
            self.exhibits(node.name)  # detects level cycles before anything else is built
        self.actuation()
        self.behavior_commands()
        self.link_commands()
        self.plant.commands(self.ctx)
        self.fault_commands()
        observables = self.observables()
        variables = self.initial_views(self.ctx.variables)
        options = {**self.opt.as_dict(), "plant": self.plant.parameters()}
        return TransitionSystem(tuple(variables), tuple(self.ctx.commands), observables, options,
                                self.net.fingerprint(), self.plant.name, self.opt.ticks_per_second)


def compile_network(network: Network, plant: PlantModel, options: CompileOptions | None = None) -> TransitionSystem:
    """The one transition system of ``network`` driving ``plant`` (see the module docstring).

    The link latency of ``options`` applies to links without a ``timing:`` entry of their own;
    a network file's ``timing.latency`` replaces it unless ``options.latency_given`` (the user
    asked for a latency on the command line)."""
    return _Compiler(network, plant, options or CompileOptions()).run()


MAX_LINT_ASSIGNMENTS = 1 << 16   # conditions over more combinations than this are not compared


def machine_warnings(network: Network, plant: PlantModel, options: CompileOptions | None = None) -> list[str]:
    """What is legal but probably unintended in the network's machine tables, one line each.

    * a location no transition leads to from the initial one (conditions ignored, so a
      location named here is unreachable on every run);
    * two transitions out of one location whose conditions can hold together: which one is
      taken then depends on the delays and the tie-break, not on the table.

    Each type is reported once, by its first behavior.
    """
    from gaitnet.semantics.expr import evaluate, reads
    compiler = _Compiler(network, plant, options or CompileOptions())
    compiler.run()
    variables = compiler.ctx.variables
    out: list[str] = []
    seen_types: set[str] = set()
    for node in compiler.behaviors:
        if node.type in seen_types:
            continue
        seen_types.add(node.type)
        machine = compiler.machines[node.name]
        where = f"type {node.type}"
        reached, frontier = {machine.locations[0]}, [machine.locations[0]]
        while frontier:
            here = frontier.pop()
            for tr in machine.transitions:
                if tr.source == here and tr.target not in reached:
                    reached.add(tr.target)
                    frontier.append(tr.target)
        for location in machine.locations:
            if location not in reached:
                out.append(f"{where}: location '{location}' is unreachable from '{machine.locations[0]}' "
                           "(no transition leads to it)")
        for i, first in enumerate(machine.transitions):
            for j in range(i + 1, len(machine.transitions)):
                second = machine.transitions[j]
                if first.source != second.source:
                    continue
                both = and_(compiler.condition(node, first.when), compiler.condition(node, second.when))
                names = sorted(reads(both))
                combos = 1
                for k in names:
                    combos *= variables[k].domain
                if combos > MAX_LINT_ASSIGNMENTS:
                    continue
                state = [v.initial for v in variables]
                overlap = False
                for combo in range(combos):
                    rest = combo
                    for k in names:
                        state[k], rest = rest % variables[k].domain, rest // variables[k].domain
                    if evaluate(both, tuple(state)):
                        overlap = True
                        break
                if overlap:
                    out.append(f"{where}: transitions {i} and {j} both leave '{first.source}' and their "
                               f"conditions ('{first.when}', '{second.when}') can hold at once: which is taken "
                               "depends on delays and tie-breaks (nondeterministic)")
    return out
