"""Traces: one engine run as JSON Lines, and replay that re-executes and compares.

Schema ``gaitnet.trace`` version 1 (docs/semantics.md, "Traces"):

* line 1, the header: ``schema``, ``version``, ``gaitnet`` (tool version),
  ``network`` (name, variant, ``sha256`` fingerprint and the whole network
  ``document``, so a trace replays with nothing else), ``plant`` (name, config,
  derived parameters), ``options`` (compile options), ``policy`` (name, seed),
  ``faults`` (the schedule), ``limits``, ``ticks_per_second``, ``system_sha256``
  and ``initial`` (every variable's initial value);
* one line per event: ``n`` (1-based), ``t`` (ticks), ``process``,
  ``transition`` (the command's name), ``changes`` (variable: new value, in
  variable order), and ``pick``/``among`` where an external chooser picked;
* the last line: ``end`` with ``events``, ``t``, ``reason``, ``steps``,
  ``faults_struck``, ``faults_pending`` and ``state_sha256``.

Lines are written with sorted keys and no spaces, so the same run gives the
same bytes on every machine.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable, TextIO

from network import Network
from network.document import network_from_document, network_to_document

from .compile import CompileOptions, compile_network
from .engine import Engine, Event, RunResult, step_commands
from .errors import ReplayMismatch, SemanticsError
from .plant_interface import PlantModel
from .policy import Recorded, TieBreak, make_policy
from .schedule import ScheduledFault
from .system import TransitionSystem
from .timing import DelaySource, Drawn

SCHEMA, VERSION = "gaitnet.trace", 1


def dumps_line(obj: dict) -> str:
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), ensure_ascii=True)


def state_sha256(state: tuple[int, ...]) -> str:
    return hashlib.sha256(",".join(map(str, state)).encode()).hexdigest()


@dataclass
class Run:
    """What one traced run gives back: the result, the trace text and its hash."""

    result: RunResult
    lines: list[str]
    system: TransitionSystem

    @property
    def text(self) -> str:
        return "".join(line + "\n" for line in self.lines)

    @property
    def sha256(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()


def _header(network: Network, plant: PlantModel, system: TransitionSystem, options: CompileOptions,
            policy: TieBreak, schedule: list[ScheduledFault], limits: dict, tool_version: str) -> dict:
    return {
        "schema": SCHEMA, "version": VERSION, "gaitnet": tool_version,
        "network": {"name": network.name, "variant": network.variant, "sha256": network.fingerprint(),
                    "document": network_to_document(network)},
        "plant": {"name": plant.name, "config": plant.config(), "parameters": plant.parameters()},
        "options": options.as_dict(),
        "policy": policy.describe(),
        "faults": [f.as_dict() for f in schedule],
        "limits": limits,
        "ticks_per_second": system.ticks_per_second,
        "system_sha256": system.fingerprint(),
        "initial": system.describe(system.initial),
    }


def event_line(system: TransitionSystem, event: Event) -> dict:
    command = system.commands[event.command]
    line = {"n": event.number, "t": event.time, "process": command.owner, "transition": command.name,
            "changes": {system.variables[i].name: system.variables[i].show(v) for i, v in event.changes}}
    if event.among > 1:
        line["pick"], line["among"] = event.pick, event.among
    return line


def run_traced(network: Network, plant: PlantModel, options: CompileOptions, policy: TieBreak,
               schedule: Iterable[ScheduledFault] = (), until: int | None = None,
               max_events: int | None = None, max_steps: int | None = None,
               tool_version: str = "0", system: TransitionSystem | None = None,
               on_event: Callable[[Event, tuple[int, ...]], bool | None] | None = None,
               extra_delays: dict[str, int] | None = None, note: str | None = None,
               delays: DelaySource | None = None) -> Run:
    """Compile (unless given ``system``), run the engine and record the run as trace lines.

    ``extra_delays`` maps command names to ticks added to their delay (the fuzzer's signal
    delays); ``on_event`` returning True stops the run there (a monitor's violation).
    """
    schedule = sorted(schedule)
    system = system or compile_network(network, plant, options)
    limits = {"until": until, "events": max_events, "steps": max_steps}
    head = _header(network, plant, system, options, policy, schedule, limits, tool_version)
    extra = {name: int(t) for name, t in sorted((extra_delays or {}).items()) if t}
    if extra:
        head["extra_delays"] = extra
    if note:
        head["note"] = note
    delays = delays if delays is not None else Drawn(0)
    if system.timed or not isinstance(delays, Drawn):
        head["timing"] = delays.describe()
    lines = [dumps_line(head)]

    def record(event: Event, state: tuple[int, ...]) -> bool | None:
        lines.append(dumps_line(event_line(system, event)))
        return on_event(event, state) if on_event is not None else None

    by_index = {system.command_index[n]: t for n, t in extra.items() if n in system.command_index}
    engine = Engine(system, policy, schedule, record, step_commands(system, network),
                    (lambda ci: by_index.get(ci, 0)) if by_index else None, delays=delays)
    result = engine.run(until, max_events, max_steps)
    lines.append(dumps_line({"end": {
        "events": result.events, "t": result.time, "reason": result.reason, "steps": result.steps,
        "faults_struck": [f.as_dict() for f in result.faults_struck],
        "faults_pending": [f.as_dict() for f in result.faults_pending],
        "state_sha256": state_sha256(result.state)}}))
    return Run(result, lines, system)


def read_trace(source: str | Path | TextIO) -> list[dict]:
    """Parse a trace file into its lines; malformed traces are a ``SemanticsError`` naming the line."""
    name = str(source) if not hasattr(source, "read") else getattr(source, "name", "<trace>")
    try:
        text = Path(source).read_text(encoding="utf-8") if not hasattr(source, "read") else source.read()
    except (OSError, UnicodeDecodeError) as err:
        raise SemanticsError(f"cannot read the trace ({err})", source=name,
                             fix="give a .jsonl trace written by gaitnet simulate") from None
    lines = []
    for number, raw in enumerate(text.splitlines(), 1):
        try:
            lines.append(json.loads(raw))
        except ValueError:
            raise SemanticsError("not a JSON line", source=name, entry=f"line {number}",
                                 fix="give a trace written by gaitnet simulate, unedited") from None
    if not lines or not isinstance(lines[0], dict) or lines[0].get("schema") != SCHEMA:
        raise SemanticsError("not a gaitnet trace (no gaitnet.trace header)", source=name, entry="line 1",
                             fix="give a trace written by gaitnet simulate")
    if lines[0].get("version") != VERSION:
        raise SemanticsError(f"trace schema version {lines[0].get('version')} is not supported", source=name,
                             entry="line 1", fix=f"this gaitnet reads version {VERSION}")
    return lines


def replay(lines: list[dict], make_plant: Callable[[str, Network, dict], PlantModel],
           tool_version: str = "0") -> Run:
    """Re-execute a trace from its header and check every line matches; raise ``ReplayMismatch``."""
    head = lines[0]
    try:
        network = network_from_document(head["network"]["document"])
        if network.fingerprint() != head["network"]["sha256"]:
            raise ReplayMismatch("the network in the header does not match its fingerprint", entry="line 1",
                                 fix="the trace was edited; re-record it")
        plant = make_plant(head["plant"]["name"], network, head["plant"]["config"])
        opt = head["options"]
        options = CompileOptions.from_dict(opt)
        policy_doc = head["policy"]
        if policy_doc["name"] == "path":
            system = compile_network(network, plant, options)
            if system.fingerprint() != head["system_sha256"]:
                raise ReplayMismatch("this gaitnet compiles the trace's network to a different system",
                                     entry="line 1", fix="replay with the gaitnet version named in the header")
            result = replay_path(lines, network, system)
            return Run(result, [dumps_line(l) for l in lines], system)
        if policy_doc["name"] == "scripted":
            from .scripted import Scripted
            system = compile_network(network, plant, options)
            script = Scripted.from_lines(lines)
            script.resolve(system.command_index)
            policy = script
            delays_given: DelaySource | None = script
        elif policy_doc["name"] == "external":
            policy: TieBreak = Recorded({l["n"]: l["pick"] for l in lines[1:] if "pick" in l})
        else:
            policy = make_policy(policy_doc["name"], policy_doc.get("seed"))
        if policy_doc["name"] != "scripted":
            delays_given = None
        schedule = [ScheduledFault(float(f["time"]), f["kind"], f["leg"]) for f in head["faults"]]
        limits = head["limits"]
        delays = delays_given or delays_from_header(head.get("timing"), lines)
    except (KeyError, TypeError, ValueError) as err:
        raise SemanticsError(f"the trace header is incomplete ({err})", entry="line 1",
                             fix="give a trace written by gaitnet simulate") from None
    run = run_traced(network, plant, options, policy, schedule, limits["until"], limits["events"],
                     limits["steps"], tool_version=head.get("gaitnet", tool_version),
                     extra_delays=head.get("extra_delays"), note=head.get("note"), delays=delays)
    again = [json.loads(line) for line in run.lines]
    if again[0]["system_sha256"] != head["system_sha256"]:
        raise ReplayMismatch("this gaitnet compiles the trace's network to a different system",
                             entry="line 1", fix="replay with the gaitnet version named in the header")
    for number, (expected, got) in enumerate(zip(lines, again), 1):
        if expected != got:
            raise ReplayMismatch(f"the re-execution differs: expected {dumps_line(expected)[:160]}, "
                                 f"got {dumps_line(got)[:160]}", entry=f"line {number}",
                                 fix="the trace was edited or made by another gaitnet version")
    if len(lines) != len(again):
        raise ReplayMismatch(f"the trace has {len(lines)} lines, the re-execution {len(again)}",
                             entry=f"line {min(len(lines), len(again)) + 1}", fix="re-record the trace")
    return run


def delays_from_header(timing: dict | None, lines: list[dict]) -> DelaySource:
    """The delay source a trace header names: drawn from a seed, or the recorded firing times."""
    if timing is None:
        return Drawn(0)
    if timing.get("name") == "drawn":
        seed = timing.get("seed", 0)
        if isinstance(seed, bool) or not isinstance(seed, int):
            raise SemanticsError(f"timing seed {seed!r} is not a whole number", entry="line 1: timing",
                                 fix="the trace was edited; re-record it")
        return Drawn(seed)
    raise SemanticsError(f"unknown timing source {timing.get('name')!r}", entry="line 1: timing",
                         fix="give a trace written by gaitnet simulate or gaitnet check --timed")


def timed_trace(network: Network, plant: PlantModel, system: TransitionSystem, options: CompileOptions,
                firings: list[tuple[int, int]], end: int, tool_version: str = "0", note: str = "",
                on_event: Callable[[Event, tuple[int, ...]], bool | None] | None = None) -> Run:
    """A run of the timed model with the given (command, tick) firings, executed by the engine."""
    from .scripted import Scripted
    script = Scripted(firings)
    run = run_traced(network, plant, options, script, (), until=end, tool_version=tool_version,
                     system=system, note=note, delays=script, on_event=on_event)
    if script.position != len(firings):
        raise ReplayMismatch(f"the engine stopped after {script.position} of {len(firings)} scripted firings",
                             entry=f"event {script.position + 1}", fix="the run is not one of the timed model's")
    return run


def path_trace(network: Network, plant: PlantModel, system: TransitionSystem, options: CompileOptions,
               path: list[tuple[int | None, tuple[int, ...]]], tool_version: str = "0",
               note: str = "") -> Run:
    """A run of the untimed view (a checker's counterexample) written as a trace.

    Its policy is ``path``: events have no time (``t`` is the step number) and
    replay re-fires each named command in turn, checking it is among the
    successors of the state reached so far and changes what the line says.
    """
    head = _header(network, plant, system, options, TieBreakPath(), [], {"until": None, "events": None,
                                                                         "steps": None}, tool_version)
    if note:
        head["note"] = note
    lines = [dumps_line(head)]
    previous = system.initial
    for n, (command, state) in enumerate(path[1:], 1):
        changes = tuple((i, state[i]) for i in system.writes[command] if state[i] != previous[i])
        lines.append(dumps_line(event_line(system, Event(n, n, command, changes))))
        previous = state
    final = path[-1][1]
    lines.append(dumps_line({"end": {"events": len(path) - 1, "t": len(path) - 1, "reason": "counterexample",
                                     "steps": 0, "faults_struck": [], "faults_pending": [],
                                     "state_sha256": state_sha256(final)}}))
    result = RunResult(final, len(path) - 1, len(path) - 1, 0, "counterexample")
    return Run(result, lines, system)


class TieBreakPath(TieBreak):
    """The policy name of a path trace: the commands themselves are the choices."""

    name = "path"


def replay_path(lines: list[dict], network: Network, system: TransitionSystem) -> RunResult:
    state = system.initial
    for number, line in enumerate(lines[1:-1], 2):
        name = line.get("transition")
        index = system.command_index.get(name)
        successors = dict(system.successors(state)) if index is not None else {}
        if index not in successors:
            raise ReplayMismatch(f"'{name}' is not a possible step here", entry=f"line {number}",
                                 fix="the trace was edited or made from another network")
        nxt = successors[index]
        changes = {system.variables[i].name: system.variables[i].show(nxt[i])
                   for i in system.writes[index] if nxt[i] != state[i]}
        if changes != line.get("changes"):
            raise ReplayMismatch(f"re-firing '{name}' changes {changes}, the trace says {line.get('changes')}",
                                 entry=f"line {number}", fix="the trace was edited; re-record it")
        state = nxt
    end = lines[-1].get("end", {})
    if end.get("state_sha256") != state_sha256(state):
        raise ReplayMismatch("the final state differs from the trace's", entry=f"line {len(lines)}",
                             fix="the trace was edited; re-record it")
    return RunResult(state, len(lines) - 2, len(lines) - 2, 0, "counterexample")
