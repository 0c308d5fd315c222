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
  ``faults_struck``, ``faults_pending``, ``state_sha256`` and ``trace_sha256``
  (the SHA-256 of every line before it, newlines included).

A counterexample's header also carries its ``claim`` (which property it
violates, what found it, where a lasso's cycle starts) and a ``note`` derived
from the claim. Lines are written with sorted keys and no spaces, so the same
run gives the same bytes on every machine.

Replay treats a trace as evidence: it rebuilds the whole file from the header's
network, plant, options, policy and schedule and compares it byte for byte, so
an edited field, an added one, a re-encoded number or a duplicate key is a
mismatch naming the line and the field; the content hash tells a file changed
after it was written from one that was made by a different run.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable, TextIO

from ..network import Network, NetworkError, fingerprint
from ..network.fileformat import read_user_file
from ..network.document import network_from_document, network_to_document

from .compile import CompileOptions, compile_network
from .engine import INTERRUPTED, Engine, Event, RunResult
from .errors import ReplayMismatch, SemanticsError
from .plant_interface import PlantModel
from .policy import Recorded, TieBreak, make_policy
from .schedule import ScheduledFault
from .system import TransitionSystem
from .timing import DelaySource, Drawn

SCHEMA, VERSION = "gaitnet.trace", 2
FOUND_BY = {"check": "counterexample", "check --timed": "timed counterexample", "fuzz": "fuzzing counterexample"}
MAX_UNTIL_SECONDS = 10**6        # replay's horizon bound, as simulate's --seconds
MAX_EVENTS = 10**9
MAX_TRACE_BYTES = 1 << 30      # a trace of a day of walking is a few hundred MB


def dumps_line(obj: dict) -> str:
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), ensure_ascii=True)


def state_sha256(state: tuple[int, ...]) -> str:
    return hashlib.sha256(",".join(map(str, state)).encode()).hexdigest()


def content_sha256(lines: list[str]) -> str:
    """The hash the end line carries: every line before it, each with its newline."""
    return hashlib.sha256("".join(line + "\n" for line in lines).encode()).hexdigest()


def claim_note(claim: dict) -> str:
    """The human-readable note a claim gets in the header (derived, so it cannot say more)."""
    return f"{FOUND_BY.get(claim.get('found_by'), 'counterexample')} to {claim.get('violates')}"


def _end_line(lines: list[str], end: dict) -> str:
    return dumps_line({"end": {**end, "trace_sha256": content_sha256(lines)}})


@dataclass
class Run:
    """What one traced run gives back: the result, the trace text and its hash."""

    result: RunResult
    lines: list[str]
    system: TransitionSystem
    states: list[tuple[int, ...]] | None = None     # a replayed trace's states, initial first, one per event line
    interrupted: bool = False                        # Ctrl-C ended the run; the trace holds what ran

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
        "network": {"name": network.name, "variant": network.variant, "sha256": fingerprint(network),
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
               extra_delays: dict[str, int] | None = None, claim: dict | None = None,
               delays: DelaySource | None = None, stop: Callable[[], bool] | None = None) -> Run:
    """Compile (unless given ``system``), run the engine and record the run as trace lines.

    ``extra_delays`` maps command names to ticks added to their delay (the fuzzer's signal
    delays); ``on_event`` returning True stops the run there (a monitor's violation). With
    ``stop`` (polled between events; the command line passes Ctrl-C's mark), the run ends between two events and the trace records what ran
    (``Run.interrupted``), as a run with that many events.
    """
    schedule = sorted(schedule)
    system = system or compile_network(network, plant, options)
    limits = {"until": until, "events": max_events, "steps": max_steps}
    head = _header(network, plant, system, options, policy, schedule, limits, tool_version)
    extra = {name: int(t) for name, t in sorted((extra_delays or {}).items()) if t}
    if extra:
        head["extra_delays"] = extra
    if claim:
        head["claim"], head["note"] = claim, claim_note(claim)
    delays = delays if delays is not None else Drawn(0)
    if system.timed or not isinstance(delays, Drawn):
        head["timing"] = delays.describe()
    lines = [dumps_line(head)]

    engine: Engine | None = None

    def record(event: Event, state: tuple[int, ...]) -> bool | None:
        lines.append(dumps_line(event_line(system, event)))
        if stop is not None and len(lines) & 63 == 0 and stop():
            engine.interrupted = True       # the run ends before the next event: the trace stays whole
        return on_event(event, state) if on_event is not None else None

    by_index = {system.command_index[n]: t for n, t in extra.items() if n in system.command_index}
    engine = Engine(system, policy, schedule, record, list(system.facts.steps),
                    (lambda ci: by_index.get(ci, 0)) if by_index else None, delays=delays)
    if stop is not None and stop():
        engine.interrupted = True
    result = engine.run(until, max_events, max_steps)
    interrupted = result.reason == INTERRUPTED
    if interrupted:
        # what ran is a run with an event limit: say so in the header, so replay stops there too
        head["limits"] = {**limits, "events": result.events}
        lines[0] = dumps_line(head)
        result.reason = "event limit"
    lines.append(_end_line(lines, {
        "events": result.events, "t": result.time, "reason": result.reason, "steps": result.steps,
        "faults_struck": [f.as_dict() for f in result.faults_struck],
        "faults_pending": [f.as_dict() for f in result.faults_pending],
        "state_sha256": state_sha256(result.state)}))
    return Run(result, lines, system, interrupted=interrupted)


def read_trace(source: str | Path | TextIO) -> list[dict]:
    """Parse a trace file into its lines; malformed traces are a ``SemanticsError`` naming the line."""
    return read_trace_file(source)[1]


def read_trace_file(source: str | Path | TextIO) -> tuple[str, list[dict]]:
    """The trace's text and its parsed lines. A line with a duplicate key is a ``ReplayMismatch``:
    a JSON reader would silently keep the last value, so it can only be an edit."""
    name = str(source) if not hasattr(source, "read") else getattr(source, "name", "<trace>")
    try:
        text = (read_user_file(source, "trace (.jsonl)", MAX_TRACE_BYTES).decode("utf-8")
                if not hasattr(source, "read") else source.read())
    except NetworkError as err:
        raise SemanticsError(err.message, source=name, fix=err.fix) from None
    except (OSError, UnicodeDecodeError) as err:
        raise SemanticsError(f"cannot read the trace ({err})", source=name,
                             fix="give a .jsonl trace written by gaitnet simulate") from None
    lines = []
    for number, raw in enumerate(_text_lines(text), 1):
        try:
            item = json.loads(raw, object_pairs_hook=_unique_keys)
        except _DuplicateKey as err:
            raise ReplayMismatch(f"the key '{err.key}' appears twice", source=name, entry=f"line {number}",
                                 fix="the trace was edited; re-record it") from None
        except (ValueError, RecursionError):
            raise SemanticsError("not a JSON line", source=name, entry=f"line {number}",
                                 fix="give a trace written by gaitnet simulate, unedited") from None
        if not isinstance(item, dict):
            raise SemanticsError("not a JSON object", source=name, entry=f"line {number}",
                                 fix="give a trace written by gaitnet simulate, unedited")
        lines.append(item)
    if not lines or lines[0].get("schema") != SCHEMA:
        raise SemanticsError("not a gaitnet trace (no gaitnet.trace header)", source=name, entry="line 1",
                             fix="give a trace written by gaitnet simulate")
    if lines[0].get("version") != VERSION:
        raise SemanticsError(f"trace schema version {lines[0].get('version')!r} is not supported", source=name,
                             entry="line 1", fix=f"this gaitnet reads version {VERSION}; re-record the trace")
    return text, lines


def _text_lines(text: str) -> list[str]:
    """A trace's lines as written: split at newlines, the final newline ending the last line."""
    lines = text.split("\n")
    if text.endswith("\n"):
        lines.pop()
    return lines


class _DuplicateKey(ValueError):
    def __init__(self, key: str) -> None:
        super().__init__(key)
        self.key = key


def _unique_keys(pairs: list) -> dict:
    out: dict = {}
    for key, value in pairs:
        if key in out:
            raise _DuplicateKey(key)
        out[key] = value
    return out


def _whole(value, entry: str, most: int, allow_none: bool = True) -> int | None:
    """A header number as gaitnet writes it: a whole number in range (or null where allowed)."""
    if value is None and allow_none:
        return None
    if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= most:
        raise SemanticsError(f"{entry} is {value!r}, not a whole number 0..{most}", entry=f"line 1: {entry}",
                             fix="give a trace written by gaitnet, unedited")
    return value


def verify_content_hash(text: str) -> None:
    """The end line's ``trace_sha256`` must be the hash of the lines before it."""
    lines = _text_lines(text)
    try:
        end = json.loads(lines[-1]).get("end", {})
    except (ValueError, AttributeError, IndexError):
        return      # no end line: the byte comparison reports the missing line
    claimed = end.get("trace_sha256") if isinstance(end, dict) else None
    if claimed is None:
        raise ReplayMismatch("the last line carries no content hash (trace_sha256)", entry=f"line {len(lines)}",
                             fix="the trace was cut or edited; re-record it")
    if claimed != content_sha256(lines[:-1]):
        raise ReplayMismatch("tampered: the content hash in the last line does not match the lines before it, "
                             "so the file was changed after gaitnet wrote it", entry=f"line {len(lines)}",
                             fix="re-record the trace; do not edit traces by hand")


def replay(lines: list[dict], make_plant: Callable[[str, Network, dict], PlantModel],
           tool_version: str | None = None, text: str | None = None) -> Run:
    """Re-execute a trace from its header and check the file is exactly what that run writes.

    With ``text`` (the file as read) the comparison is byte for byte and the content hash is
    checked first; without it, line by line on the parsed values. ``tool_version``: the
    gaitnet that replays; a trace made by another one is a mismatch (None: any). Raises
    ``ReplayMismatch`` naming the line and the field, ``SemanticsError`` for a header that
    cannot be read at all.
    """
    if text is not None:
        verify_content_hash(text)
    head = lines[0]
    if tool_version is not None and head.get("gaitnet") != tool_version:
        raise ReplayMismatch(f"the trace was made by gaitnet {head.get('gaitnet')!r}, this is gaitnet "
                             f"{tool_version}", entry="line 1: gaitnet",
                             fix="replay with the gaitnet version named in the header, or re-record the trace")
    try:
        network, plant, options, policy_doc, claim = _header_parts(head, make_plant)
        version = head.get("gaitnet", tool_version or "0")
        if policy_doc["name"] == "path":
            return _replay_path_trace(lines, network, plant, options, claim, version, text)
        policy, delays_given = _policy(policy_doc, lines, network, plant, options)
        schedule, until, events, steps, extra = _limits(head, options, policy_doc["name"])
        delays = delays_given or delays_from_header(head.get("timing"), lines)
    except (KeyError, TypeError, ValueError, AttributeError) as err:
        raise SemanticsError(f"the trace header is incomplete or malformed ({err})", entry="line 1",
                             fix="give a trace written by gaitnet simulate") from None
    visited: list[tuple[int, ...]] = []
    run = run_traced(network, plant, options, policy, schedule, until, events, steps,
                     tool_version=version, extra_delays=extra, claim=claim, delays=delays,
                     on_event=lambda event, state: visited.append(state) and None)
    run.states = [run.system.initial, *visited]         # initial first, then after each event line
    again = [json.loads(line) for line in run.lines]
    if again[0]["system_sha256"] != head.get("system_sha256"):
        raise ReplayMismatch("this gaitnet compiles the trace's network to a different system",
                             entry="line 1", fix="replay with the gaitnet version named in the header")
    _compare(lines, run.lines, text)
    return run


def _header_parts(head: dict, make_plant: Callable[[str, Network, dict], PlantModel]):
    """The network (checked against its fingerprint), plant, options, policy and claim a header names."""
    network = network_from_document(head["network"]["document"])
    if fingerprint(network) != head["network"]["sha256"]:
        raise ReplayMismatch("the network in the header does not match its fingerprint",
                             entry="line 1: network", fix="the trace was edited; re-record it")
    plant = make_plant(head["plant"]["name"], network, head["plant"]["config"])
    options = CompileOptions.from_dict(head["options"])
    policy_doc = head["policy"]
    claim = head.get("claim")
    if claim is not None and (not isinstance(claim, dict) or not isinstance(claim.get("violates"), str)):
        raise SemanticsError("the claim is not a gaitnet claim", entry="line 1: claim",
                             fix="give a trace written by gaitnet, unedited")
    return network, plant, options, policy_doc, claim


def _replay_path_trace(lines: list[dict], network: Network, plant: PlantModel, options: CompileOptions,
                       claim, version: str, text: str | None) -> Run:
    """A checker's counterexample: its path re-executed through the compiled system."""
    system = compile_network(network, plant, options)
    if system.fingerprint() != lines[0]["system_sha256"]:
        raise ReplayMismatch("this gaitnet compiles the trace's network to a different system",
                             entry="line 1", fix="replay with the gaitnet version named in the header")
    states = replay_path(lines, network, system)
    path = [(None, states[0])] + [(system.command_index[l["transition"]], st)
                                  for l, st in zip(lines[1:-1], states[1:])]
    run = path_trace(network, plant, system, options, path, version, claim=claim)
    run.states = states
    _compare(lines, run.lines, text)
    return run


def _policy(policy_doc: dict, lines: list[dict], network: Network, plant: PlantModel,
            options: CompileOptions) -> tuple[TieBreak, DelaySource | None]:
    """The tie-break policy the trace recorded, and the delays a scripted run gives."""
    if policy_doc["name"] == "scripted":
        from .scripted import Scripted
        system = compile_network(network, plant, options)
        script = Scripted.from_lines(lines)
        script.resolve(system.command_index)
        return script, script
    if policy_doc["name"] == "external":
        return Recorded({l["n"]: l["pick"] for l in lines[1:] if "pick" in l}), None
    return make_policy(policy_doc["name"], policy_doc.get("seed")), None


def _limits(head: dict, options: CompileOptions, policy: str):
    """The fault schedule, the run's limits and the fuzzer's extra delays, each bounded."""
    if not isinstance(head["faults"], list):
        raise TypeError("faults")
    schedule = [_fault(f, k) for k, f in enumerate(head["faults"])]
    limits = head["limits"]
    tps = options.ticks_per_second
    until = _whole(limits["until"], "limits.until", MAX_UNTIL_SECONDS * tps)
    events = _whole(limits["events"], "limits.events", MAX_EVENTS)
    steps = _whole(limits["steps"], "limits.steps", MAX_EVENTS)
    if until is None and events is None and steps is None and policy != "scripted":
        raise SemanticsError("the trace sets no limit (until, events or steps)", entry="line 1: limits",
                             fix="give a trace written by gaitnet simulate, unedited")
    extra = head.get("extra_delays")
    if extra is not None and (not isinstance(extra, dict) or not all(
            isinstance(k, str) and _whole(v, f"extra_delays.{k}", MAX_UNTIL_SECONDS * tps) is not None
            for k, v in extra.items())):
        raise TypeError("extra_delays")
    return schedule, until, events, steps, extra


def _fault(doc, k: int) -> ScheduledFault:
    if not isinstance(doc, dict) or set(doc) != {"kind", "leg", "time"}:
        raise TypeError(f"faults[{k}]")
    time = doc["time"]
    if isinstance(time, bool) or not isinstance(time, (int, float)) or not 0 <= time <= MAX_UNTIL_SECONDS:
        raise SemanticsError(f"fault time {time!r} is not a time in seconds", entry=f"line 1: faults[{k}].time",
                             fix="give a trace written by gaitnet, unedited")
    leg = doc["leg"]
    if leg is not None and (isinstance(leg, bool) or not isinstance(leg, int)):
        raise TypeError(f"faults[{k}].leg")
    if not isinstance(doc["kind"], str):
        raise TypeError(f"faults[{k}].kind")
    return ScheduledFault(float(time), doc["kind"], leg)


def _compare(lines: list[dict], regenerated: list[str], text: str | None) -> None:
    """The file must be exactly the regenerated lines: the first difference names line and field."""
    given = _text_lines(text) if text is not None else [dumps_line(l) for l in lines]
    for number, (raw, fresh) in enumerate(zip(given, regenerated), 1):
        if raw != fresh:
            field = _first_difference(lines[number - 1], json.loads(fresh))
            raise ReplayMismatch(f"the re-execution differs in {field}: the trace has {_short(raw)}, the "
                                 f"re-execution writes {_short(fresh)}", entry=f"line {number}",
                                 fix="the trace was edited or made by another gaitnet version; re-record it")
    if len(given) != len(regenerated):
        extra = len(given) > len(regenerated)
        raise ReplayMismatch(f"the trace has {len(given)} lines, the re-execution {len(regenerated)}"
                             + (" (lines were added)" if extra else " (lines are missing)"),
                             entry=f"line {min(len(given), len(regenerated)) + 1}", fix="re-record the trace")
    if text is not None and not text.endswith("\n"):
        raise ReplayMismatch("the last line has no newline", entry=f"line {len(given)}",
                             fix="the trace was edited; re-record it")


def _first_difference(given, fresh, where: str = "") -> str:
    """The dotted path of the first field that differs (or the encoding, if the values agree)."""
    if isinstance(given, dict) and isinstance(fresh, dict):
        for key in sorted(set(given) | set(fresh)):
            if key not in fresh:
                return f"field '{where}{key}' (not written by gaitnet)"
            if key not in given:
                return f"field '{where}{key}' (missing)"
            if given[key] != fresh[key] or type(given[key]) is not type(fresh[key]):
                return _first_difference(given[key], fresh[key], f"{where}{key}.")
        return "the encoding (same values, other bytes: spacing, key order or number format)"
    if isinstance(given, list) and isinstance(fresh, list) and len(given) == len(fresh):
        for k, (a, b) in enumerate(zip(given, fresh)):
            if a != b or type(a) is not type(b):
                return _first_difference(a, b, f"{where.rstrip('.')}[{k}].")
    name = where.rstrip(".")
    return f"field '{name}'" if name else "the line"


def _short(text: str, most: int = 160) -> str:
    return text if len(text) <= most else text[:most] + "..."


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
                firings: list[tuple[int, int]], end: int, tool_version: str = "0", claim: dict | None = None,
                on_event: Callable[[Event, tuple[int, ...]], bool | None] | None = None) -> Run:
    """A run of the timed model with the given (command, tick) firings, executed by the engine."""
    from .scripted import Scripted
    script = Scripted(firings)
    run = run_traced(network, plant, options, script, (), until=end, tool_version=tool_version,
                     system=system, claim=claim, delays=script, on_event=on_event)
    if script.position != len(firings):
        raise ReplayMismatch(f"the engine stopped after {script.position} of {len(firings)} scripted firings",
                             entry=f"event {script.position + 1}", fix="the run is not one of the timed model's")
    return run


def path_trace(network: Network, plant: PlantModel, system: TransitionSystem, options: CompileOptions,
               path: list[tuple[int | None, tuple[int, ...]]], tool_version: str = "0",
               claim: dict | None = None) -> Run:
    """A run of the untimed view (a checker's counterexample) written as a trace.

    Its policy is ``path``: events have no time (``t`` is the step number) and
    replay re-fires each named command in turn, checking it is among the
    successors of the state reached so far and changes what the line says.
    """
    head = _header(network, plant, system, options, TieBreakPath(), [], {"until": None, "events": None,
                                                                         "steps": None}, tool_version)
    if claim:
        head["claim"], head["note"] = claim, claim_note(claim)
    lines = [dumps_line(head)]
    previous = system.initial
    for n, (command, state) in enumerate(path[1:], 1):
        changes = tuple((i, state[i]) for i in system.writes[command] if state[i] != previous[i])
        lines.append(dumps_line(event_line(system, Event(n, n, command, changes))))
        previous = state
    final = path[-1][1]
    lines.append(_end_line(lines, {"events": len(path) - 1, "t": len(path) - 1, "reason": "counterexample",
                                   "steps": 0, "faults_struck": [], "faults_pending": [],
                                   "state_sha256": state_sha256(final)}))
    result = RunResult(final, len(path) - 1, len(path) - 1, 0, "counterexample")
    return Run(result, lines, system, [state for _, state in path])


class TieBreakPath(TieBreak):
    """The policy name of a path trace: the commands themselves are the choices."""

    name = "path"


def replay_path(lines: list[dict], network: Network, system: TransitionSystem) -> list[tuple[int, ...]]:
    """Re-fire a path trace's commands in turn; the states visited, initial first."""
    state = system.initial
    states = [state]
    for number, line in enumerate(lines[1:-1], 2):
        name = line.get("transition")
        index = system.command_index.get(name) if isinstance(name, str) else None
        successors = dict(system.successors(state)) if index is not None else {}
        if index not in successors:
            raise ReplayMismatch(f"'{name}' is not a possible step here", entry=f"line {number}",
                                 fix="the trace was edited or made from another network")
        state = successors[index]
        states.append(state)
    end = lines[-1].get("end", {}) if len(lines) > 1 else {}
    if not isinstance(end, dict) or end.get("state_sha256") != state_sha256(state):
        raise ReplayMismatch("the final state differs from the trace's", entry=f"line {len(lines)}",
                             fix="the trace was edited; re-record it")
    return states
