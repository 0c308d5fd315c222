"""``gaitnet check --timed``: every property decided on the zone graph of the timed model.

How a verdict is reached (each result says which):

1. The zone graph is searched with one zone per discrete state, widened to the
   convex hull of the zones that reach it (UPPAAL's convex-hull approximation).
   It covers every timed run, so a property that holds there *holds*, exactly
   and exhaustively. A violation found there is a path; it is rechecked with the
   exact timing (``concrete.py``): if the path has integer firing times it is a
   real run and the property *fails*, with that run as the counterexample.
2. A violation the hull found but the exact timing rules out sends the property
   to the exact zone graph (zone inclusion, no widening), which decides it if it
   fits in the limits.
3. Bounds (sup) are the largest value of an observer clock: the hull gives an
   upper bound, the witness path's exact timing a lower bound; when they differ
   the exact zone graph decides.
4. walk-liveness: no cycle of the (hull) zone graph that completes no step and
   lets time diverge means it holds; a cycle found is confirmed on the exact
   zone graph.

The compiled core (``ccore``) runs the searches when a C compiler is present;
otherwise the Python search (``search.py``, exact zone inclusion) does, for
safety and bounds.
"""

from __future__ import annotations

import copy
import os
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from typing import Sequence

from ...network import Network
from ...semantics.expr import Expr, not_
from ...semantics.functions import guard_function
from ...semantics.system import TransitionSystem
from ..results import INTERRUPTED, PropertyResult, reason_of, Report, ResultKind, Stop, StopReason, vacuity
from ..properties.property import Property, PropertyKind
from ..properties.value_sets import can_hold, possible_values

from ..runtime.budget import STOPPED, Deadline, available_mb, interrupt_reason, limit_passed
from . import ccore
from .modes import Mode
from .concrete import Timed, concretize, longest
from ..properties.episode import Episode
from .observers import episodes, observer
from .search import search
from .symmetry import ZoneSymmetry
from .zone_graph import TimedView
from ..properties.evidence import TIMED_FRAME_SAFETY


def _result(name: str, doc: str, holds: bool | None, how: str, run: Timed | None = None, **more) -> PropertyResult:
    """A timed verdict or bound, in the one result type every engine answers with."""
    return PropertyResult(name, doc, holds, how=how, run=run, **more)


EVERY_SEARCH_ENDED = Stop("every search ended", StopReason.EXHAUSTED)


def latency_bound(ts: TransitionSystem) -> int:
    """One latency bound: the largest hi of any link delivery window (ticks), else one tick."""
    return max((c.window[1] for c in ts.commands if c.klass == "link"), default=1) or 1


def _real_path(ts: TransitionSystem, zsym: ZoneSymmetry | None, path: ccore.CorePath) -> list[int]:
    """Commands of a real run from a path of canonical nodes (undoing each node's leg permutation)."""
    if zsym is None or not path.perms or not path.perms[0]:
        return list(path.commands)
    sigma = {leg: path.perms[0][leg] for leg in range(len(path.perms[0]))}       # real leg -> canonical leg
    out = []
    for j, c in enumerate(path.commands, 1):
        inverse = {v: k for k, v in sigma.items()}
        out.append(zsym.command_perm(inverse)[c])
        pi = path.perms[j]
        sigma = {leg: pi[sigma[leg]] for leg in sigma}
    return out


FALLBACK_MB = 8_000     # an exact refinement never takes more than this much memory unless asked
MEMORY_SHARE = 0.8      # of the memory available at the start, what the searches side by side may take together
FALLBACK_S = 300.0      # nor longer than this
LANES = 2               # chains of searches side by side at most (each search one process; 2 × FALLBACK_MB fits)


class _Runner:
    def __init__(self, ts, properties, symmetry, limits, progress, step_commands) -> None:
        self.ts, self.limits, self.progress = ts, limits, progress
        if symmetry is not None and any(len(f) > ccore.MAX_FRAME_LEGS for f in symmetry.frames.values()):
            symmetry = None         # its permutation tables would grow as k! (sound without it, only slower)
        self.zsym = ZoneSymmetry(ts, symmetry) if symmetry is not None else None
        self.steps = sorted(step_commands)
        exprs = [e for p in properties for e in (p.expr, p.goal) if e is not None]
        # a model the compiled core cannot represent exactly is searched by the Python reference
        self.backend = "compiled" if ccore.available() and ccore.fits(ts, exprs) else "python"
        self.searches: list[dict] = []
        self.hull_edges = None              # the properties' hull pass when it kept its edges (liveness reuses it)
        self.stopped: str | None = None     # the limit or Ctrl-C that cut a search, once one did
        self.share_mb: int | None = None    # memory a search may take when the user gave no limit

    def lane(self) -> "_Runner":
        """A runner for searches that run beside this one's (their own process each): the same model,
        limits and symmetry, its own record of searches, merged back in plan order by ``absorb``."""
        other = copy.copy(self)
        other.searches, other.stopped, other.hull_edges = [], None, None
        return other

    def absorb(self, lanes: Sequence["_Runner"]) -> None:
        for lane in lanes:
            self.searches += lane.searches
            self.stopped = self.stopped or lane.stopped
            self.hull_edges = self.hull_edges or lane.hull_edges

    def remaining(self, start: float) -> float | None:
        if self.limits.timeout is None:
            return None
        return max(1.0, self.limits.timeout - (time.perf_counter() - start))

    def core(self, mode: Mode, invariants: Sequence[Expr], episode: Episode | Sequence[Episode] | None, start: float,
             stop: bool = False, use_sym: bool = True, fallback: bool = False,
             budget_floor: int | None = None, split: int | None = None, goal: Expr | None = None):
        """``goal``: a recurrence's state, progress for the liveness pass as a step is.
        ``fallback``: an exact search that refines a hull result; it runs within the
        user's limits or, where none is given, FALLBACK_MB of memory and FALLBACK_S seconds.
        ``split``: the search gives up once it has this many per cent more zones than discrete states.
        ``episode``: one, or several measured by the one search (``CoreResult.sups``)."""
        watched = _names(episode)
        cap = observer_cap(self.ts)
        sym = self.zsym if use_sym else None
        try:
            source = ccore.model_source(self.ts, invariants, episode, cap, sym, self.steps, windows_at_run=True,
                                        goal=goal)
            binary = ccore.build(source)
        except STOPPED as stop:     # stopped while compiling: this search and every later one report it
            self.stopped = self.stopped or interrupt_reason(stop)
            result = ccore.CoreResult(0, 0, 0, 0.0, False, interrupt_reason(stop))
            self.searches.append({"search": "compiling the model", "for": watched, "zones": 0, "discrete_states": 0,
                                  "seconds": 0.0, "complete": False, "stopped": result.reason, "sup_ticks": None})
            return result
        timeout, memory = self.remaining(start), self.limits.max_memory_mb
        if fallback:
            timeout = min(timeout, FALLBACK_S) if timeout is not None else FALLBACK_S
            memory = memory or min(FALLBACK_MB, self.share_mb or FALLBACK_MB)
        memory = memory or self.share_mb
        passed = limit_passed()
        if passed is not None:      # a limit has passed: no further search starts (each would get 1 s more)
            result = ccore.CoreResult(0, 0, 0, 0.0, False, passed)
        else:
            result = ccore.run(binary, mode, self.limits.max_states, timeout, memory,
                               sym is not None, stop, self.progress, budget_floor,
                               [c.window for c in self.ts.commands], split)
        passed = limit_passed()
        if passed is not None and not result.complete and self.stopped is None:
            self.stopped = passed   # the command's limit or Ctrl-C: the whole report says so
        what = mode.description
        if budget_floor is not None:
            what += f", runs leaving at least {budget_floor} of the fault budget"
        record = {"search": what, "for": watched, "zones": result.nodes,
                  "discrete_states": result.discrete, "seconds": result.seconds,
                  "complete": result.complete, "stopped": result.reason, "sup_ticks": result.sup}
        if isinstance(episode, (list, tuple)):      # one search, several bounds: each one's
            record["sup_ticks"] = None
            record["each_sup_ticks"] = {e.name: result.sups[k][0] if k in result.sups else None
                                        for k, e in enumerate(episode)}
        self.searches.append(record)
        return result


def check_timed(network: Network, ts: TransitionSystem, properties: Sequence[Property], limits,
                symmetry=None, step_commands: Sequence[int] = (), progress=None,
                bounds: Sequence[str] | None = None, frame_bound: int | None = None,
                verdicts_only: bool = False) -> Report:
    """Decide every property on the zone graph; the time and memory limits bound every phase
    (each core search stops itself with a partial result; the watchdog is the backstop).

    ``verdicts_only``: a bound that a verdict is drawn from (unsafe-motion for timed-frame-safety, a
    response's wait) stops refining once its range settles the verdict, and says so; the margin
    search asks for this, since it needs verdicts at many timings, not exact numbers."""
    from ..runtime.budget import Deadline
    with Deadline(limits.timeout, limits.max_memory_mb):
        return _check_timed(network, ts, properties, limits, symmetry, step_commands, progress, bounds,
                            frame_bound, verdicts_only)


@dataclass
class _Found:
    """What the searches for the properties found, gathered as they run."""

    results: dict[str, PropertyResult] = field(default_factory=dict)
    antecedent: dict[str, bool] = field(default_factory=dict)   # reached by a timed run, or never
    complete: bool = True
    reason: str = EVERY_SEARCH_ENDED
    zones: int = 0
    discrete: int = 0
    transitions: int = 0

    def cut(self, reason: str) -> None:
        self.complete, self.reason = False, reason


def _check_timed(network: Network, ts: TransitionSystem, properties: Sequence[Property], limits,
                 symmetry, step_commands: Sequence[int], progress,
                 bounds: Sequence[str] | None, frame_bound: int | None, verdicts_only: bool = False) -> Report:
    start = time.perf_counter()
    run = _Runner(ts, properties, symmetry, limits, progress, step_commands)
    found = _Found()

    def decide_properties(lane: _Runner) -> None:
        if lane.backend == "compiled":
            _safety_compiled(lane, ts, properties, found, start)
        else:
            _safety_python(lane, ts, properties, limits, progress, found)
        for p in properties:
            if p.kind == PropertyKind.LIVENESS:
                _walk_liveness(lane, ts, p, found, start)

    plan = _bound_plan(network, ts, bounds)
    users = [p for p in properties if p.kind in (PropertyKind.LEADS_TO, PropertyKind.BOUND)]      # the property language's
    plan += [(p.name, p.episode) for p in users]
    frame = frame_bound if frame_bound is not None else latency_bound(ts)
    enough: dict[str, int] = {}         # the threshold each bound's verdict is drawn against
    if verdicts_only:
        if "frame-safety" in [p.name for p in properties]:
            enough["unsafe-motion"] = frame
        enough.update({p.name: p.within for p in users if p.kind == PropertyKind.LEADS_TO and p.within is not None})
    groups = _groups(plan)
    workers = _lanes(run, limits, 1 + len(groups))
    free = available_mb()
    if limits.max_memory_mb is None and free is not None:
        # no limit given: each search side by side may take its share of what the machine has, so one
        # that would exhaust it stops with its partial result instead of the whole command running out
        run.share_mb = max(256, int(free * MEMORY_SHARE / workers))
    if workers > 1:
        # the properties and each group of bounds are independent chains of searches, each search a
        # process of its own: side by side on the machine's cores, every search and its result exactly
        # as one by one. The chains are started longest-first as far as that is known: branching
        # episodes (a leg's, each leg watched in turn) split the most zones
        lanes = [run.lane() for _ in range(1 + len(groups))]
        branching = [1 + g for g, group in enumerate(groups) if any(e is not None and e.branch for _, e in group)]
        order = branching + [0] + [1 + g for g in range(len(groups)) if 1 + g not in branching]
        with Deadline() as lanes_stop, ThreadPoolExecutor(workers, thread_name_prefix="timed-lane") as pool:
            try:
                futures: dict[int, object] = {}
                for chain in order:
                    futures[chain] = pool.submit(decide_properties, lanes[0]) if chain == 0 else \
                        pool.submit(_bound_group, lanes[chain], ts, groups[chain - 1], start, enough)
                outcomes = [futures[chain].result() for chain in range(1 + len(groups))]
            except BaseException:
                # a KeyboardInterrupt (a library caller's Ctrl-C, wherever it lands, submitting
                # included) or a lane's error: every lane's search stops as at a limit, and no
                # further search starts, before the pool is left
                lanes_stop.reason = INTERRUPTED
                raise
        run.absorb(lanes)
        grouped = outcomes[1:]
    else:
        decide_properties(run)
        grouped = [_bound_group(run, ts, group, start, enough) for group in groups]
    cap = observer_cap(ts)
    by_name = {name: _within_cap(result, cap)
               for group, results in zip(groups, grouped) for (name, _), result in zip(group, results)}
    bound_results = [by_name[name] for name, _ in plan]
    results = found.results
    for p in users:
        got = by_name[p.name]
        got.doc = p.doc
        results[p.name] = _leads_to(p, got) if p.kind == PropertyKind.LEADS_TO else got
    bound_results = bound_results[:len(bound_results) - len(users)]
    ordered = [results[p.name] for p in properties if p.name in results and p.kind != PropertyKind.BOUND]
    bound_results += [results[p.name] for p in users if p.kind == PropertyKind.BOUND]
    sets = possible_values(ts)      # where the search could not tell: a sound over-approximation
    for p in properties:
        if p.name in results and results[p.name].holds is not False and p.episode is None:
            seen = found.antecedent.get(p.name)
            reachable = p.antecedent is None or (seen if seen is not None else can_hold(p.antecedent, sets))
            results[p.name].vacuous = vacuity(p, reachable, exhausted=True)
    unsafe = next((b for b in bound_results if b.name == "unsafe-motion"), None)
    if unsafe is not None and "frame-safety" in [p.name for p in properties]:
        ordered.append(_timed_frame_safety(ts, unsafe, frame))
    complete, reason = found.complete, found.reason
    if run.stopped is not None:
        complete, reason = False, run.stopped if complete or reason is EVERY_SEARCH_ENDED else reason
    report = Report(ordered + bound_results, found.zones, found.transitions, time.perf_counter() - start, 0,
                    complete, reason, [run.zsym.describe()] if run.zsym else [], run.backend, timed=True,
                    discrete=found.discrete, searches=run.searches, bound_ticks=frame,
                    ticks_per_second=ts.ticks_per_second)
    if any(r.kind == ResultKind.PROPERTY and r.holds is None for r in report.results):
        report.complete = False
    return report


def _watched(properties: Sequence[Property]) -> list[Property]:
    """Properties whose antecedent the first search watches, so vacuity is decided as the
    untimed checker decides it."""
    return [p for p in properties if p.antecedent is not None and p.constant_reason() is None]


def _safety_compiled(run: _Runner, ts: TransitionSystem, properties: Sequence[Property], found: _Found,
                     start: float) -> None:
    """Invariants and no-deadlock by the compiled core: the hull first, the exact graph where the
    hull's violation is not a real timed run."""
    invariants = [p for p in properties if p.expr is not None]
    watched = _watched(properties)
    want_deadlock = any(p.kind == PropertyKind.DEADLOCK for p in properties)
    results, antecedent = found.results, found.antecedent
    how_sym = f", {run.zsym.describe()}" if run.zsym is not None else ""
    # with walk-liveness to decide too, the one hull pass keeps its edges and answers both: the same
    # graph, explored in the same order, so the same zones, verdicts and counterexamples
    mode = Mode.HULL_EDGES if any(p.kind == PropertyKind.LIVENESS for p in properties) else Mode.HULL
    first = run.core(mode, [p.expr for p in invariants] + [not_(p.antecedent) for p in watched], None, start)
    run.hull_edges = first if mode == Mode.HULL_EDGES else None
    for w, p in enumerate(watched):          # an antecedent watched as the invariant "not antecedent"
        path = first.found.get(len(invariants) + w)
        if path is not None and concretize(ts, _real_path(ts, run.zsym, path)) is not None:
            antecedent[p.name] = True        # reached by a real timed run
        elif path is None and first.complete:
            antecedent[p.name] = False       # not even the over-approximation reaches it
    found.zones, found.discrete, found.transitions = first.nodes, first.discrete, first.transitions
    if not first.complete:
        found.cut(first.reason)
    undecided: list[int] = []
    for k, p in enumerate(invariants):
        if k not in first.found:
            results[p.name] = _result(p.name, p.doc, True if first.complete else None,
                                      f"exhaustive (convex-hull zone graph covers every timed run{how_sym})"
                                      if first.complete else f"search cut short: {first.reason}")
            continue
        commands = _real_path(ts, run.zsym, first.found[k])
        timed = concretize(ts, commands)
        if timed is not None:
            results[p.name] = _result(p.name, p.doc, False, "exhaustive: a timed run violates it "
                                      "(found on the hull zone graph, confirmed with exact timing)", timed)
        else:
            undecided.append(k)
    if want_deadlock:
        dl = [p for p in properties if p.kind == PropertyKind.DEADLOCK][0]
        if first.deadlock is None:
            results[dl.name] = _result(dl.name, dl.doc, True if first.complete else None,
                                       f"exhaustive (convex-hull zone graph{how_sym})" if first.complete
                                       else f"search cut short: {first.reason}")
        else:
            timed = concretize(ts, _real_path(ts, run.zsym, first.deadlock))
            if timed is not None:
                results[dl.name] = _result(dl.name, dl.doc, False, "exhaustive: a timed run ends in a "
                                           "state where nothing can happen", timed)
            else:
                undecided.append(-1)
    if undecided:
        _refine_exactly(run, ts, properties, invariants, undecided, found, start)


def _refine_exactly(run: _Runner, ts: TransitionSystem, properties: Sequence[Property], invariants: list[Property],
                    undecided: list[int], found: _Found, start: float) -> None:
    """The properties whose hull violation is no real timed run, decided on the exact zone graph
    (``-1`` stands for no-deadlock)."""
    results = found.results
    exact = run.core(Mode.EXACT_INCLUSION, [p.expr for p in invariants], None, start, stop=True, fallback=True)
    for k in undecided:
        p = invariants[k] if k >= 0 else [q for q in properties if q.kind == PropertyKind.DEADLOCK][0]
        path = exact.found.get(k) if k >= 0 else exact.deadlock
        if path is not None:
            timed = concretize(ts, _real_path(ts, run.zsym, path))
            results[p.name] = _result(p.name, p.doc, False, "exhaustive: exact zone graph", timed)
        elif exact.complete:
            results[p.name] = _result(p.name, p.doc, True, "exhaustive (exact zone graph: the hull's "
                                      "violation is ruled out by the timing)")
        else:
            results[p.name] = _result(p.name, p.doc, None, f"undecided: the hull finds a violation "
                                      f"the exact timing rules out, and the exact search was cut "
                                      f"short ({exact.reason})")
            found.cut(exact.reason)


def _safety_python(run: _Runner, ts: TransitionSystem, properties: Sequence[Property], limits, progress,
                   found: _Found) -> None:
    """Invariants and no-deadlock by the Python search of the exact zone graph."""
    invariants = [p for p in properties if p.expr is not None]
    watched = _watched(properties)
    want_deadlock = any(p.kind == PropertyKind.DEADLOCK for p in properties)
    results, antecedent = found.results, found.antecedent
    how_sym = f", {run.zsym.describe()}" if run.zsym is not None else ""
    view = TimedView(ts)
    guards = [guard_function(p.expr, p.name) for p in invariants]
    guards += [guard_function(not_(p.antecedent), p.name) for p in watched]
    res = search(view, guards, deadlock=want_deadlock, symmetry=run.zsym, max_states=limits.max_states,
                 timeout=limits.timeout, max_memory_mb=limits.max_memory_mb, progress=progress)
    run.searches.append({"search": "exact zone graph (inclusion), Python", "for": "properties",
                         "zones": len(res.nodes), "discrete_states": res.discrete, "seconds": res.seconds,
                         "complete": res.complete, "stopped": res.reason})
    found.zones, found.discrete, found.transitions = len(res.nodes), res.discrete, res.transitions
    if not res.complete:
        found.cut(res.reason)
    for w, p in enumerate(watched):          # the exact zone graph: found is reached, absent is unreachable
        if len(invariants) + w in res.found:
            antecedent[p.name] = True
        elif res.complete:
            antecedent[p.name] = False

    def real(index: int) -> list[int]:
        return _python_real_path(ts, run.zsym, res, index)

    for k, p in enumerate(invariants):
        if k in res.found:
            results[p.name] = _result(p.name, p.doc, False, "exhaustive: exact zone graph",
                                      concretize(ts, real(res.found[k])))
        else:
            results[p.name] = _result(p.name, p.doc, True if res.complete else None,
                                      f"exhaustive (exact zone graph{how_sym})" if res.complete
                                      else f"search cut short: {res.reason}")
    for p in properties:
        if p.kind == PropertyKind.DEADLOCK:
            if res.deadlock is not None:
                results[p.name] = _result(p.name, p.doc, False, "exhaustive: exact zone graph",
                                          concretize(ts, real(res.deadlock)))
            else:
                results[p.name] = _result(p.name, p.doc, True if res.complete else None,
                                          "exhaustive (exact zone graph)" if res.complete
                                          else f"search cut short: {res.reason}")


def _walk_liveness(run: _Runner, ts: TransitionSystem, p: Property, found: _Found, start: float) -> None:
    """walk-liveness, or a recurrence (``p.goal``), on the zone graph over non-Zeno runs: no cycle
    of the hull graph without progress (a step, or an edge into a goal state) lets time diverge,
    or one is confirmed on the exact graph. A goal reads the legs by number, so its passes search
    without symmetry; walk-liveness reuses the properties' hull pass."""
    results = found.results
    progress = "reaches no goal state" if p.goal is not None else "completes no step"
    without = "without reaching the goal" if p.goal is not None else "without a step"
    how_sym = f", {run.zsym.describe()}" if run.zsym is not None and p.goal is None else ""
    if run.backend != "compiled":
        results[p.name] = _result(p.name, p.doc, None, "undecided: the timed liveness search needs "
                                  "the compiled core (install a C compiler, e.g. apt-get install gcc)")
        results[p.name].not_decided_by = "the timed checker"
        return
    if p.goal is not None:
        hull = run.core(Mode.HULL_EDGES, [], None, start, use_sym=False, goal=p.goal)
    else:
        hull = run.hull_edges if run.hull_edges is not None else run.core(Mode.HULL_EDGES, [], None, start)
    if hull.complete and hull.live:
        results[p.name] = _result(p.name, p.doc, True, "exhaustive: no cycle of the convex-hull zone "
                                  f"graph {progress} while time diverges{how_sym}")
        return
    exact = run.core(Mode.EXACT_EQUALITY, [], None, start, use_sym=False, fallback=True, goal=p.goal)
    if exact.complete and exact.live is None:
        results[p.name] = _result(p.name, p.doc, None, f"undecided: a cycle {without} fires only "
                                  "commands whose window starts at 0, and whether time can diverge "
                                  "around it is beyond this criterion (give those commands lo >= 1)")
        found.cut(Stop(f"{p.name} undecided", StopReason.OTHER))
    elif exact.complete and exact.live is False and exact.stem is not None:
        stem = list(exact.stem.commands)
        cycle = list(exact.cycle or [])
        timed = concretize(ts, stem + cycle)
        results[p.name] = _result(p.name, p.doc, False, "exhaustive: exact zone graph has a reachable "
                                  f"cycle {without} in which time diverges", timed,
                                  loop_start=len(stem))
    elif exact.complete and exact.live:
        results[p.name] = _result(p.name, p.doc, True, "exhaustive (exact zone graph)")
    else:
        results[p.name] = _result(p.name, p.doc, None, f"undecided: the hull zone graph has a cycle "
                                  f"{without} and the exact search was cut short ({exact.reason})")
        found.cut(exact.reason)


def _bound_plan(network: Network, ts: TransitionSystem,
                bounds: Sequence[str] | None) -> list[tuple[str, Episode | None]]:
    """The sup bounds asked for (all the network has, by default), each with its episode (None: the
    network has no such episode)."""
    found_bounds = episodes(network, ts) if bounds is None or bounds else {}     # bounds=(): none asked for
    names = list(found_bounds) if bounds is None else list(bounds)
    return [(name, found_bounds.get(name)) for name in names]


def _names(episode: Episode | Sequence[Episode] | None) -> str:
    """Whom a search is for, as its record says."""
    if episode is None:
        return "properties"
    return episode.name if isinstance(episode, Episode) else ", ".join(e.name for e in episode)


def _groups(plan: list[tuple[str, Episode | None]]) -> list[list[tuple[str, Episode | None]]]:
    """The bounds that one search measures together, in plan order: every episode that does not branch
    on a leg (a whole-robot episode adds one clock and splits hardly a zone, so measuring several at
    once costs what one costs), up to the core's MAX_EPISODES a search; each other bound alone."""
    joint = [(name, e) for name, e in plan if e is not None and not e.branch]
    groups = [joint[i:i + ccore.MAX_EPISODES] for i in range(0, len(joint), ccore.MAX_EPISODES)]
    return groups + [[(name, e)] for name, e in plan if e is None or e.branch]


def _bound_group(run: _Runner, ts: TransitionSystem, group: list[tuple[str, Episode | None]], start: float,
                 enough: dict[str, int]) -> list[PropertyResult]:
    """Each bound of ``group``: one episode-exact search measures them all, and each is then made exact
    on its own from its share of it; if its zones split, each bound is searched alone, as if never
    grouped (a search cut by a limit is each one's answer: alone, each would be as large)."""
    if len(group) < 2 or run.backend != "compiled":
        return [_bound_named(run, ts, name, episode, start, enough.get(name)) for name, episode in group]
    joint = run.core(Mode.EXACT_IN_EPISODE, [], [e for _, e in group], start, fallback=True, split=SPLIT_LIMIT)
    capped = any(value >= observer_cap(ts) for value, _ in joint.sups.values())
    if capped or (not joint.complete and reason_of(joint.reason) is StopReason.SPLIT):
        # an observer at its cap (an hour) stops time for every clock of the search, so the others'
        # shares could fall short: with no observer at its cap, the cap never cut a delay and each
        # share is the episode's own search's
        return [_bound_named(run, ts, name, episode, start, enough.get(name)) for name, episode in group]
    out = []
    for k, (name, episode) in enumerate(group):
        value, path = joint.sups.get(k, (None, None))
        out.append(_refine(run, ts, episode, start, enough.get(name), replace(joint, sup=value, sup_path=path),
                           EPISODE_EXACT, hybrid_done=True))
    return out


def observer_cap(ts: TransitionSystem) -> int:
    """Where every observer clock stops: an hour of the model's ticks."""
    return 3_600 * ts.ticks_per_second


def _within_cap(result: PropertyResult, cap: int) -> PropertyResult:
    """A bound at the observer's cap is not a value: the clock stops there (an hour), so every run that
    keeps the episode longer was measured as lasting exactly the cap. It says "at least the cap", an
    attained value with no upper bound, so no deadline past an hour is ever said to be met."""
    if result.value_ticks is None or result.value_ticks < cap:
        return result
    attained = cap if result.lower_ticks is None else result.lower_ticks     # exact: the cap is attained
    return replace(result, how=f"at least {attained} ticks; no upper bound (an hour, where the observer's clock "
                   f"stops, was reached): {result.how}", value_ticks=None, lower_ticks=attained,
                   note=result.note or "reaches the observer's one-hour cap")


def _bound_named(run: _Runner, ts: TransitionSystem, name: str, episode: Episode | None,
                 start: float, enough: int | None = None) -> PropertyResult:
    if episode is None:
        return _result(name, "", None, "not defined for this network", kind=ResultKind.BOUND,
                       note="the network has no such episode")
    return _bound(run, ts, episode, start, enough)


def _lanes(run: _Runner, limits, chains: int) -> int:
    """How many chains of searches run side by side: one per core, up to LANES, when the compiled core
    runs them and no memory limit is given (a limit bounds every search, and two at once could pass
    it together); one otherwise."""
    if run.backend != "compiled" or limits.max_memory_mb is not None or chains < 2:
        return 1
    return max(1, min(LANES, os.cpu_count() or 1, chains))


def _python_real_path(ts, zsym, res, index: int) -> list[int]:
    """Real commands along a Python search path (canonical states): follow the orbits."""
    path = res.path(index)
    if zsym is None:
        return [n.command for n in path[1:]]
    real = ts.initial
    out = []
    for node in path[1:]:
        for c, t in ts.successors(real):
            if zsym.sym.canonical(t) == node.state and c in _candidates(ts, zsym, node.command):
                out.append(c)
                real = t
                break
        else:
            for c, t in ts.successors(real):
                if zsym.sym.canonical(t) == node.state:
                    out.append(c)
                    real = t
                    break
    return out


def _candidates(ts, zsym, command: int) -> set[int]:
    name = ts.commands[command].name
    import re
    base = re.sub(r"\[\d+\]", "[*]", name)
    return {i for i, c in enumerate(ts.commands) if re.sub(r"\[\d+\]", "[*]", c.name) == base}


def _episode_start(ts: TransitionSystem, episode: Episode, commands: list[int], states: list[tuple],
                   tag: int | None) -> int | None:
    """The event that began the episode still running at the end of the path (0: the start)."""
    found = episode.began(states, commands, tag, lambda e: guard_function(e, "episode"))
    return None if found is None else found[0]


def _measured(episode: Episode, how: str, run: Timed | None = None, upper: int | None = None,
              lower: int | None = None, **more) -> PropertyResult:
    """A bound's result. ``upper``: what no timed run exceeds (None: not known, as when the search that
    would show it was cut); ``lower``: what a timed run is known to attain, when below ``upper``
    (None with an upper: the upper is attained, the bound exact). Every verdict drawn from a bound
    reads these two, so a cut search's largest value is a lower bound here, never an upper one."""
    return _result(episode.name, episode.doc, None, how, run, value_ticks=upper, lower_ticks=lower,
                   kind=ResultKind.BOUND, speed=episode.speed, **more)


def _cut(episode: Episode, reason: str, run: Timed | None, attained: int | None) -> PropertyResult:
    """A bound whose search was cut before it showed an upper bound: what a timed run attains."""
    return _measured(episode, f"undecided: the search was cut short ({reason}); a timed run attains "
                     f"{attained or 0} ticks", run, None, attained or 0, note=reason)


def _range(episode: Episode, lower: int | None, upper: int, why: str, run: Timed | None) -> PropertyResult:
    """A bound known between a witness's value and an over-approximation's."""
    span = f"at most {upper}" if not lower else f"between {lower} and {upper}"
    return _measured(episode, f"{span} ticks{why}", run if lower else None, upper, lower or 0)


def _settled(episode: Episode, enough: int | None, lower: int | None, upper: int, timed) -> PropertyResult | None:
    """A range that already settles the verdict against ``enough`` (verdicts_only), or None."""
    if enough is None or not (upper <= enough or (lower is not None and lower > enough)):
        return None
    side = f"at most {upper}" if upper <= enough else f"at least {lower}"
    return _measured(episode, f"{side} ticks, which settles it against {enough} (between {lower or 0} and "
                     f"{upper}; the exact value was not asked for)", timed if lower else None, upper, lower or 0)


# per cent more zones than discrete states past which the exact-during-episode search is put off: where
# the episode's exact part hardly splits (unsafe-motion, slip-stop: 0.2 %) it costs what the hull does;
# where it splits (bump-clear at fault budget 2: 25 % at 0.66 M zones, 6.6 times at 5.5 M, past 8 GB)
# the hull and the runs with fewer faults come first
SPLIT_LIMIT = 25
EPISODE_EXACT = "the zone graph that is exact during the episode (convex hull before it)"


def _bound(run: _Runner, ts: TransitionSystem, episode: Episode, start: float,
           enough: int | None = None) -> PropertyResult:
    """The sup of an episode's clock, exact where a timed run attains an upper bound.

    The upper bounds come from over-approximations, cheapest-to-exact first: the zone graph exact
    during the episode and convex hull before it (usually as tight as the exact graph, and where
    the episode's exact part splits few zones about as cheap as the hull alone, so it runs first);
    if its zones split past SPLIT_LIMIT, the hull gives the bound instead and the
    split search waits until the runs with fewer faults have been tried. Lower bounds are witness
    runs, each a sup path timed to hold the episode as long as it can."""
    if run.backend != "compiled":
        return _bound_python(run, ts, episode, observer_cap(ts))
    first = run.core(Mode.EXACT_IN_EPISODE, [], episode, start, fallback=True, split=SPLIT_LIMIT)
    if first.complete or reason_of(first.reason) is not StopReason.SPLIT:
        # complete, or cut by a limit while it hardly split: the hull is nearly as large, so no hull
        return _refine(run, ts, episode, start, enough, first, EPISODE_EXACT, hybrid_done=True)
    hull = run.core(Mode.HULL, [], episode, start)
    return _refine(run, ts, episode, start, enough, hull, "the convex-hull zone graph", hybrid_done=False)


def _refine(run: _Runner, ts: TransitionSystem, episode: Episode, start: float, enough: int | None,
            over: ccore.CoreResult, graph: str, hybrid_done: bool) -> PropertyResult:
    """From an over-approximation's bound to an exact one: its own witness, then (unless it was the
    exact-during-episode search) that search's, then the runs with fewer faults, then the exact graph."""
    if over.sup is None and not over.complete:
        return _measured(episode, f"cut short: {over.reason}", note=over.reason)
    if over.sup is None:
        return _measured(episode, "exhaustive: the episode never happens in any timed run", note="never happens",
                         never_happens=True)
    upper = over.sup
    timed = _witness(ts, episode, _real_path(ts, run.zsym, over.sup_path), None, upper)
    lower = _held(timed)
    if not over.complete:
        return _cut(episode, over.reason, timed, lower)
    if timed is not None and lower is not None and lower >= upper:
        return _measured(episode, f"exact: the bound of {graph} is attained by a timed run", timed, upper)
    settled = _settled(episode, enough, lower, upper, timed)
    if settled is not None:
        return settled
    exact_by_fewer, attempt, got = _with_fewer_faults(run, ts, episode, start, upper)
    if exact_by_fewer is not None:
        return exact_by_fewer
    if got is not None and (lower is None or got > lower):
        timed, lower = attempt, got
    if not hybrid_done:
        # the hull before the episode, exact zones while it lasts: still an over-approximation
        # (so its bound is an upper bound), usually as tight as the exact graph at a fraction of its size
        hybrid = run.core(Mode.EXACT_IN_EPISODE, [], episode, start, fallback=True)
        if hybrid.complete and hybrid.sup is not None and hybrid.sup <= upper:
            upper = hybrid.sup
            attempt, got = _attempt(run, ts, episode, hybrid.sup_path, upper)
            if got is not None and got >= upper:
                return _measured(episode, f"exact: the bound of {EPISODE_EXACT} is attained by a timed run",
                                 attempt, upper)
            if got is not None and (lower is None or got > lower):
                timed, lower = attempt, got
        settled = _settled(episode, enough, lower, upper, timed)
        if settled is not None:
            return settled
    exact = run.core(Mode.EXACT_INCLUSION, [], episode, start, fallback=True)
    if exact.complete and exact.sup is not None:
        commands = _real_path(ts, run.zsym, exact.sup_path)
        return _measured(episode, "exact zone graph", _witness(ts, episode, commands, None, exact.sup), exact.sup)
    if lower is None:
        return _range(episode, None, upper, f" ({graph}'s bound; the exact search that would attain it was cut "
                      f"short: {exact.reason})", None)
    return _range(episode, lower, upper, f": the exact search was cut short ({exact.reason})", timed)


def _with_fewer_faults(run: _Runner, ts: TransitionSystem, episode: Episode, start: float,
                       upper: int) -> tuple[PropertyResult | None, Timed | None, int | None]:
    """A witness among the runs that use fewer faults (each a run of this model): the same search
    on the sub-model where the budget never falls below a floor, largest sub-model first. The
    bound made exact by it, or None with the best witness found and how long it holds."""
    budget = ts.facts.budget
    for floor in range(1, ts.initial[budget] + 1) if budget is not None else ():
        sub = run.core(Mode.EXACT_IN_EPISODE, [], episode, start, fallback=True, budget_floor=floor)
        if not sub.complete or sub.sup is None:
            continue
        attempt, got = _attempt(run, ts, episode, sub.sup_path, upper)
        if got is not None and got >= upper:
            used = ts.initial[budget] - floor
            return _measured(episode, f"exact: the upper bound is attained by a timed run that uses {used} "
                             f"fault{'s' if used != 1 else ''}", attempt, upper), None, None
        return None, attempt, got   # the largest sub-model that fits gives the best lower bound
    return None, None, None


def _bound_python(run: _Runner, ts: TransitionSystem, episode: Episode, cap: int) -> PropertyResult:
    """A bound by the Python search of the exact zone graph (no compiled core)."""
    view = TimedView(ts, observer(episode, ts, cap))
    res = search(view, (), symmetry=run.zsym, max_states=run.limits.max_states, timeout=run.limits.timeout)
    run.searches.append({"search": "exact zone graph (inclusion), Python", "for": episode.name,
                         "zones": len(res.nodes), "discrete_states": res.discrete, "seconds": res.seconds,
                         "complete": res.complete, "stopped": res.reason})
    if res.sup is None:
        if res.complete:
            return _measured(episode, "exhaustive: the episode never happens", note="never happens",
                             never_happens=True)
        return _measured(episode, f"cut short: {res.reason}", note=res.reason)
    commands = _python_real_path(ts, run.zsym, res, res.sup_node)
    timed = _witness(ts, episode, commands, res.nodes[res.sup_node].tag, res.sup)
    if not res.complete:        # the largest value so far: what a run attains, not what none exceeds
        return _cut(episode, res.reason, timed, _held(timed))
    return _measured(episode, "exact zone graph", timed, res.sup)


def _attempt(run: _Runner, ts: TransitionSystem, episode: Episode, path: ccore.CorePath,
             target: int) -> tuple[Timed | None, int | None]:
    """A search's sup path as a timed witness held toward ``target``, and how long it holds."""
    attempt = _witness(ts, episode, _real_path(ts, run.zsym, path), None, target)
    return attempt, _held(attempt)


def _held(timed: Timed | None) -> int | None:
    """How long a witness run keeps its episode going (ticks), or None without a witness."""
    if timed is None:
        return None
    return timed.end - timed.times[timed.start - 1] if timed.start else timed.end


def _witness(ts: TransitionSystem, episode: Episode, commands: list[int], tag: int | None,
             target: int) -> Timed | None:
    probe = concretize(ts, commands)
    if probe is None:
        return None
    begin = _episode_start(ts, episode, commands, probe.states, tag)
    if begin is None:
        return None
    most = longest(ts, commands, begin)
    hold = min(target, most) if most is not None else target
    timed = concretize(ts, commands, hold=(begin, hold))
    if timed is not None:
        timed.start = begin
    return timed


def _leads_to(p: Property, wait: PropertyResult) -> PropertyResult:
    """A response's verdict from the sup of its wait (the episode "triggered, not yet answered"):
    it holds when every timed run's wait is at most the deadline, fails when a timed run waits
    longer (that run is the counterexample), and is undecided when the bound is a range across it.
    A wait at the observer's cap has no upper bound here (``_within_cap``)."""
    hi, lo = wait.value_ticks, wait.lower_ticks
    common = dict(kind=ResultKind.PROPERTY, value_ticks=hi, lower_ticks=lo, level=p.level)
    if wait.never_happens:
        return _result(p.name, p.doc, True, "exhaustive: the trigger never holds unanswered in any timed run",
                       vacuous="its trigger never holds without its answer in any timed run", **common)
    if p.within is None:
        if hi is not None and lo is None:
            return _result(p.name, p.doc, True, f"exhaustive: every trigger is answered, after at most {hi} ticks "
                           f"({wait.how})", wait.run, **common)
        return _result(p.name, p.doc, None, f"undecided: {wait.how} (without a deadline the timed check "
                       "decides only waits shorter than its one-hour observer; the untimed check decides "
                       "'eventually')", wait.run, **common)
    if hi is not None and hi <= p.within:
        return _result(p.name, p.doc, True, f"exhaustive: the longest wait is {hi} ticks, within {p.within} "
                       f"({wait.how})", **common)
    attained = lo if lo is not None else hi
    if attained is not None and attained > p.within and wait.run is not None:
        # a counterexample is one run: a search cut before its end still found it, and says so
        how = "exhaustive" if hi is not None else "found before the search was cut"
        return _result(p.name, p.doc, False, f"{how}: a timed run waits {attained} ticks, more than "
                       f"{p.within} ({wait.how})", wait.run, **common)
    if hi is None:
        return _result(p.name, p.doc, None, f"undecided: a timed run waits {lo or 0} ticks, within the deadline of "
                       f"{p.within}, and no longest wait is known ({wait.how})", wait.run, **common)
    return _result(p.name, p.doc, None, f"undecided: the longest wait is between {lo} and {hi} ticks, across the "
                   f"deadline of {p.within} ({wait.how})", wait.run, **common)


def _timed_frame_safety(ts: TransitionSystem, unsafe: PropertyResult, bound: int) -> PropertyResult:
    tps = ts.ticks_per_second
    doc = (f"the body is never commanded to move for longer than {bound} ticks ({bound / tps * 1000:g} ms, one "
           "latency bound) while a supporting foot is unloaded or a free foot is freeing")
    if unsafe.value_ticks is None:
        if unsafe.never_happens:
            return _result(TIMED_FRAME_SAFETY, doc, True, "exhaustive: the hazard never occurs")
        return _result(TIMED_FRAME_SAFETY, doc, None, f"undecided: {unsafe.how}")
    if unsafe.lower_ticks is not None and unsafe.lower_ticks <= bound < unsafe.value_ticks:
        return _result(TIMED_FRAME_SAFETY, doc, None, f"undecided: the hazard lasts between "
                       f"{unsafe.lower_ticks} and {unsafe.value_ticks} ticks")
    if unsafe.value_ticks <= bound:
        return _result(TIMED_FRAME_SAFETY, doc, True, f"exhaustive: the hazard lasts at most "
                       f"{unsafe.value_ticks} ticks in every timed run ({unsafe.how})",
                       value_ticks=unsafe.value_ticks)
    held = unsafe.lower_ticks if unsafe.lower_ticks else unsafe.value_ticks
    return _result(TIMED_FRAME_SAFETY, doc, False, f"exhaustive: a timed run keeps the hazard for "
                   f"{held} ticks", unsafe.run, value_ticks=unsafe.value_ticks)
