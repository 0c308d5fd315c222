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

from ..network import Link, LinkKind, Network, Node, NodeKind, SignalMode, fingerprint
from .condition import parse_condition
from ..network.numbers import whole_ticks
from .context import BUDGET_VARIABLE, CompileContext, CompileOptions
from .errors import SemanticsError
from .expr import FALSE, TRUE, Const, Expr, Var, and_, any_of, arith, cmp, eq, evaluate, not_, or_
from .library import builtin_machine
from .machine import Machine, parse_machine
from .plant_interface import PlantModel
from .system import BEHAVIOR, FAULT, LINK, Facts, TransitionSystem, Variable
from .timing import parse_window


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
        self.marked_steps: list[int] = []        # commands of transitions marked step: true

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
                made = self.ctx.add_command(f"{node.name}: {label}", node.name, BEHAVIOR, guard, assign,
                                            self.ctx.ticks(seconds))
                if tr.step:
                    self.marked_steps.append(made)

    def link_windows(self) -> dict[tuple, tuple[int, int]]:
        """Each delayed link's latency window in ticks: its own timing entry, else the default
        (``--latency``, else the file's ``timing.latency``, else the compile options)."""
        tps = self.opt.ticks_per_second
        lo_s, hi_s = self.opt.latency_window
        default = (whole_ticks(lo_s, tps), whole_ticks(hi_s, tps))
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
            allowed = ",".join(self.plant.fault_kinds)
            raise SemanticsError(f"the plant of {self.net.name} does not suffer the fault '{unknown[0]}' (it allows: "
                                 f"{allowed or 'none'})", entry="--fault-kinds",
                                 fix=f"give --fault-kinds {allowed}" if allowed else "give --faults 0")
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
                                fingerprint(self.net), self.plant.name, self.opt.ticks_per_second,
                                facts=self.facts())

    def facts(self) -> Facts:
        """What later layers must know about the commands made here (``system.Facts``)."""
        commands, index = self.ctx.commands, {v.name: i for i, v in enumerate(self.ctx.variables)}
        return Facts(steps=tuple(self.step_commands()),
                     deliveries=tuple(i for i, c in enumerate(commands) if c.klass == LINK),
                     faults=tuple(i for i, c in enumerate(commands) if c.klass == FAULT),
                     bumps=tuple(self.ctx.bump_sensors), budget=index.get(BUDGET_VARIABLE))

    def step_commands(self) -> list[int]:
        """Commands that complete a step: the transitions a machine marks ``step: true``; in a
        network that marks none, a behavior playing the role ``lower`` finishing (the command of
        it that clears its engagement latch: all feet down again). Never a type's name: a design
        says what its step is, and one that says nothing has no step (walk-liveness is then not
        applicable, docs/properties.md)."""
        if self.marked_steps:
            return sorted(self.marked_steps)
        owners = {n.name for n in self.net.behaviors() if self.net.type_of(n.name).role == "lower"}
        found = []
        for i, c in enumerate(self.ctx.commands):
            if c.owner in owners and c.klass == BEHAVIOR:
                engaged = self.engaged.get(c.owner)
                if engaged is not None and any(vi == engaged.index for vi, _ in c.assign):
                    found.append(i)
        return found


def compile_network(network: Network, plant: PlantModel, options: CompileOptions | None = None) -> TransitionSystem:
    """The one transition system of ``network`` driving ``plant`` (see the module docstring).

    The link latency of ``options`` applies to links without a ``timing:`` entry of their own;
    a network file's ``timing.latency`` replaces it unless ``options.latency_given`` (the user
    asked for a latency on the command line)."""
    return _Compiler(network, plant, options or CompileOptions()).run()




def machine_warnings(network: Network, plant: PlantModel, options: CompileOptions | None = None) -> list[str]:
    """What is legal but probably unintended in the network's machine tables, one line each.

    * a location no transition leads to from the initial one (conditions ignored, so a
      location named here is unreachable on every run);
    * two transitions out of one location whose conditions can hold together: which one is
      taken then depends on the delays and the tie-break, not on the table.

    Each type is reported once, by its first behavior.
    """
    from .expr import reads
    from .satisfiable import MAX_STEPS, satisfiable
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
                overlap = satisfiable(both, [v.domain for v in variables])
                if overlap:
                    out.append(f"{where}: transitions {i} and {j} both leave '{first.source}' and their "
                               f"conditions ('{first.when}', '{second.when}') can hold at once: which is taken "
                               "depends on delays and tie-breaks (nondeterministic)")
                elif overlap is None:
                    out.append(f"{where}: could not decide whether transitions {i} and {j} out of "
                               f"'{first.source}' can both hold: their conditions read {len(reads(both))} "
                               f"variables and the search passed its {MAX_STEPS:,} steps (check them by hand)")
    return out
