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

import time
from dataclasses import dataclass, field
from typing import Sequence

from gaitnet.network import Network
from gaitnet.semantics.expr import Expr, guard_function, not_
from gaitnet.semantics.system import TransitionSystem
from gaitnet.verify.results import vacuity, verdict
from gaitnet.verify.properties.property import Property
from gaitnet.verify.properties.value_sets import can_hold, possible_values

from gaitnet.verify.runtime.budget import STOPPED, interrupt_reason, limit_passed
from gaitnet.verify.timed import ccore
from gaitnet.verify.timed.concrete import Timed, concretize, longest
from gaitnet.verify.timed.observers import Episode, episodes
from gaitnet.verify.timed.search import search
from gaitnet.verify.timed.symmetry import ZoneSymmetry
from gaitnet.verify.timed.zone_graph import TimedView


@dataclass
class TimedResult:
    name: str
    doc: str
    holds: bool | None
    how: str
    run: Timed | None = None           # a counterexample or witness, with times
    loop_start: int | None = None
    value_ticks: int | None = None     # for bounds
    lower_ticks: int | None = None     # a bound known only within [lower, value]
    note: str = ""
    kind: str = "property"             # property or bound
    speed: float | None = None
    vacuous: str | None = None         # the property's expression is a constant (verify.checker.vacuity)

    @property
    def verdict(self) -> str:
        return verdict(self.holds, self.vacuous)


@dataclass
class TimedReport:
    results: list[TimedResult]
    zones: int
    discrete: int
    transitions: int
    seconds: float
    complete: bool
    reason: str
    backend: str
    searches: list[dict] = field(default_factory=list)
    reductions: list[str] = field(default_factory=list)
    bound_ticks: int | None = None
    ticks_per_second: int = 600

    @property
    def any_fails(self) -> bool:
        return any(r.holds is False for r in self.results if r.kind == "property")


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
FALLBACK_S = 300.0      # nor longer than this


class _Runner:
    def __init__(self, ts, properties, symmetry, limits, progress, step_commands) -> None:
        self.ts, self.limits, self.progress = ts, limits, progress
        if symmetry is not None and any(len(f) > ccore.MAX_FRAME_LEGS for f in symmetry.frames.values()):
            symmetry = None         # its permutation tables would grow as k! (sound without it, only slower)
        self.zsym = ZoneSymmetry(ts, symmetry) if symmetry is not None else None
        self.steps = sorted(step_commands)
        exprs = [p.expr for p in properties if p.expr is not None]
        # a model the compiled core cannot represent exactly is searched by the Python reference
        self.backend = "compiled" if ccore.available() and ccore.fits(ts, exprs) else "python"
        self.searches: list[dict] = []
        self.stopped: str | None = None     # the limit or Ctrl-C that cut a search, once one did

    def remaining(self, start: float) -> float | None:
        if self.limits.timeout is None:
            return None
        return max(1.0, self.limits.timeout - (time.perf_counter() - start))

    def core(self, mode: int, invariants: Sequence[Expr], episode: Episode | None, start: float,
             threshold: int | None = None, stop: bool = False, use_sym: bool = True, fallback: bool = False,
             budget_floor: int | None = None):
        """``fallback``: an exact search that refines a hull result; it runs within the
        user's limits or, where none is given, FALLBACK_MB of memory and FALLBACK_S seconds."""
        cap = 3_600 * self.ts.ticks_per_second
        sym = self.zsym if use_sym else None
        source = ccore.model_source(self.ts, invariants, episode, cap, sym, self.steps)
        try:
            binary = ccore.build(source)
        except STOPPED as stop:     # stopped while compiling: this search and every later one report it
            self.stopped = self.stopped or interrupt_reason(stop)
            result = ccore.CoreResult(0, 0, 0, 0.0, False, interrupt_reason(stop))
            self.searches.append({"search": "compiling the model", "for": episode.name if episode else
                                  "properties", "zones": 0, "discrete_states": 0, "seconds": 0.0,
                                  "complete": False, "stopped": result.reason, "sup_ticks": None})
            return result
        timeout, memory = self.remaining(start), self.limits.max_memory_mb
        if fallback:
            timeout = min(timeout, FALLBACK_S) if timeout is not None else FALLBACK_S
            memory = memory or FALLBACK_MB
        passed = limit_passed()
        if passed is not None:      # a limit has passed: no further search starts (each would get 1 s more)
            result = ccore.CoreResult(0, 0, 0, 0.0, False, passed)
        else:
            result = ccore.run(binary, mode, self.limits.max_states, timeout, memory,
                               sym is not None, threshold, stop, self.progress, budget_floor)
        passed = limit_passed()
        if passed is not None and not result.complete and self.stopped is None:
            self.stopped = passed   # the command's limit or Ctrl-C: the whole report says so
        what = {0: "exact zone graph (inclusion)", 1: "exact zone graph (equality)",
                2: "convex-hull zone graph", 3: "convex-hull zone graph with edges",
                4: "zone graph exact during the episode, convex hull before it"}[mode]
        if budget_floor is not None:
            what += f", runs leaving at least {budget_floor} of the fault budget"
        self.searches.append({"search": what,
                              "for": episode.name if episode else "properties", "zones": result.nodes,
                              "discrete_states": result.discrete, "seconds": result.seconds,
                              "complete": result.complete, "stopped": result.reason, "sup_ticks": result.sup})
        return result


def check_timed(network: Network, ts: TransitionSystem, properties: Sequence[Property], limits,
                symmetry=None, step_commands: Sequence[int] = (), progress=None,
                bounds: Sequence[str] | None = None, frame_bound: int | None = None) -> TimedReport:
    """Decide every property on the zone graph; the time and memory limits bound every phase
    (each core search stops itself with a partial result; the watchdog is the backstop)."""
    from gaitnet.verify.runtime.budget import Deadline
    with Deadline(limits.timeout, limits.max_memory_mb):
        return _check_timed(network, ts, properties, limits, symmetry, step_commands, progress, bounds,
                            frame_bound)


def _check_timed(network: Network, ts: TransitionSystem, properties: Sequence[Property], limits,
                 symmetry, step_commands: Sequence[int], progress,
                 bounds: Sequence[str] | None, frame_bound: int | None) -> TimedReport:
    start = time.perf_counter()
    run = _Runner(ts, properties, symmetry, limits, progress, step_commands)
    invariants = [p for p in properties if p.expr is not None]
    # antecedents are watched by the first search, so vacuity is decided as the untimed checker decides it
    watched = [p for p in properties if p.antecedent is not None and p.constant_reason() is None]
    antecedent: dict[str, bool] = {}
    want_deadlock = any(p.kind == "deadlock" for p in properties)
    results: dict[str, TimedResult] = {}
    how_sym = f", {run.zsym.describe()}" if run.zsym is not None else ""
    complete, reason = True, "every search ended"
    zones = discrete = transitions = 0

    if run.backend == "compiled":
        first = run.core(2, [p.expr for p in invariants] + [not_(p.antecedent) for p in watched], None, start)
        for w, p in enumerate(watched):          # an antecedent watched as the invariant "not antecedent"
            path = first.found.get(len(invariants) + w)
            if path is not None and concretize(ts, _real_path(ts, run.zsym, path)) is not None:
                antecedent[p.name] = True        # reached by a real timed run
            elif path is None and first.complete:
                antecedent[p.name] = False       # not even the over-approximation reaches it
        zones, discrete, transitions = first.nodes, first.discrete, first.transitions
        if not first.complete:
            complete, reason = False, first.reason
        undecided: list[int] = []
        for k, p in enumerate(invariants):
            if k not in first.found:
                results[p.name] = TimedResult(p.name, p.doc, True if first.complete else None,
                                              f"exhaustive (convex-hull zone graph covers every timed run{how_sym})"
                                              if first.complete else f"search cut short: {first.reason}")
                continue
            commands = _real_path(ts, run.zsym, first.found[k])
            timed = concretize(ts, commands)
            if timed is not None:
                results[p.name] = TimedResult(p.name, p.doc, False, "exhaustive: a timed run violates it "
                                              "(found on the hull zone graph, confirmed with exact timing)", timed)
            else:
                undecided.append(k)
        if want_deadlock:
            dl = [p for p in properties if p.kind == "deadlock"][0]
            if first.deadlock is None:
                results[dl.name] = TimedResult(dl.name, dl.doc, True if first.complete else None,
                                               f"exhaustive (convex-hull zone graph{how_sym})" if first.complete
                                               else f"search cut short: {first.reason}")
            else:
                timed = concretize(ts, _real_path(ts, run.zsym, first.deadlock))
                if timed is not None:
                    results[dl.name] = TimedResult(dl.name, dl.doc, False, "exhaustive: a timed run ends in a "
                                                   "state where nothing can happen", timed)
                else:
                    undecided.append(-1)
        if undecided:
            exact = run.core(0, [p.expr for p in invariants], None, start, stop=True, fallback=True)
            for k in undecided:
                p = invariants[k] if k >= 0 else [q for q in properties if q.kind == "deadlock"][0]
                path = exact.found.get(k) if k >= 0 else exact.deadlock
                if path is not None:
                    timed = concretize(ts, _real_path(ts, run.zsym, path))
                    results[p.name] = TimedResult(p.name, p.doc, False, "exhaustive: exact zone graph", timed)
                elif exact.complete:
                    results[p.name] = TimedResult(p.name, p.doc, True, "exhaustive (exact zone graph: the hull's "
                                                  "violation is ruled out by the timing)")
                else:
                    results[p.name] = TimedResult(p.name, p.doc, None, f"undecided: the hull finds a violation "
                                                  f"the exact timing rules out, and the exact search was cut "
                                                  f"short ({exact.reason})")
                    complete, reason = False, exact.reason
    else:
        view = TimedView(ts)
        guards = [guard_function(p.expr, p.name) for p in invariants]
        guards += [guard_function(not_(p.antecedent), p.name) for p in watched]
        res = search(view, guards, deadlock=want_deadlock, symmetry=run.zsym, max_states=limits.max_states,
                     timeout=limits.timeout, max_memory_mb=limits.max_memory_mb, progress=progress)
        run.searches.append({"search": "exact zone graph (inclusion), Python", "for": "properties",
                             "zones": len(res.nodes), "discrete_states": res.discrete, "seconds": res.seconds,
                             "complete": res.complete, "stopped": res.reason})
        zones, discrete, transitions = len(res.nodes), res.discrete, res.transitions
        if not res.complete:
            complete, reason = False, res.reason
        for w, p in enumerate(watched):          # the exact zone graph: found is reached, absent is unreachable
            if len(invariants) + w in res.found:
                antecedent[p.name] = True
            elif res.complete:
                antecedent[p.name] = False

        def real(index: int) -> list[int]:
            return _python_real_path(ts, run.zsym, res, index)

        for k, p in enumerate(invariants):
            if k in res.found:
                results[p.name] = TimedResult(p.name, p.doc, False, "exhaustive: exact zone graph",
                                              concretize(ts, real(res.found[k])))
            else:
                results[p.name] = TimedResult(p.name, p.doc, True if res.complete else None,
                                              f"exhaustive (exact zone graph{how_sym})" if res.complete
                                              else f"search cut short: {res.reason}")
        for p in properties:
            if p.kind == "deadlock":
                if res.deadlock is not None:
                    results[p.name] = TimedResult(p.name, p.doc, False, "exhaustive: exact zone graph",
                                                  concretize(ts, real(res.deadlock)))
                else:
                    results[p.name] = TimedResult(p.name, p.doc, True if res.complete else None,
                                                  "exhaustive (exact zone graph)" if res.complete
                                                  else f"search cut short: {res.reason}")

    # walk-liveness on the zone graph, over non-Zeno runs
    for p in properties:
        if p.kind != "liveness":
            continue
        if run.backend != "compiled":
            results[p.name] = TimedResult(p.name, p.doc, None, "undecided: the timed liveness search needs "
                                          "the compiled core (install a C compiler, e.g. apt-get install gcc)")
            continue
        hull = run.core(3, [], None, start)
        if hull.complete and hull.live:
            results[p.name] = TimedResult(p.name, p.doc, True, "exhaustive: no cycle of the convex-hull zone "
                                          f"graph completes no step while time diverges{how_sym}")
            continue
        exact = run.core(1, [], None, start, use_sym=False, fallback=True)
        if exact.complete and exact.live is None:
            results[p.name] = TimedResult(p.name, p.doc, None, "undecided: a cycle without a step fires only "
                                          "commands whose window starts at 0, and whether time can diverge "
                                          "around it is beyond this criterion (give those commands lo >= 1)")
            complete, reason = False, "walk-liveness undecided"
        elif exact.complete and exact.live is False and exact.stem is not None:
            stem = list(exact.stem.commands)
            cycle = list(exact.cycle or [])
            timed = concretize(ts, stem + cycle)
            results[p.name] = TimedResult(p.name, p.doc, False, "exhaustive: exact zone graph has a reachable "
                                          "cycle without a step in which time diverges", timed,
                                          loop_start=len(stem))
        elif exact.complete and exact.live:
            results[p.name] = TimedResult(p.name, p.doc, True, "exhaustive (exact zone graph)")
        else:
            results[p.name] = TimedResult(p.name, p.doc, None, f"undecided: the hull zone graph has a cycle "
                                          f"without a step and the exact search was cut short ({exact.reason})")
            complete, reason = False, exact.reason

    # bounds
    found_bounds = episodes(network, ts) if bounds is None or bounds else {}     # bounds=(): none asked for
    names = list(found_bounds) if bounds is None else list(bounds)
    bound_results = []
    frame = frame_bound if frame_bound is not None else latency_bound(ts)
    for name in names:
        episode = found_bounds.get(name)
        if episode is None:
            bound_results.append(TimedResult(name, "", None, "not defined for this network", kind="bound",
                                             note="the network has no such episode"))
            continue
        bound_results.append(_bound(run, ts, episode, start))
    ordered = [results[p.name] for p in properties if p.name in results]
    sets = possible_values(ts)      # where the search could not tell: a sound over-approximation
    for p in properties:
        if p.name in results and results[p.name].holds is not False:
            seen = antecedent.get(p.name)
            reachable = p.antecedent is None or (seen if seen is not None else can_hold(p.antecedent, sets))
            results[p.name].vacuous = vacuity(p, reachable, exhausted=True)
    unsafe = next((b for b in bound_results if b.name == "unsafe-motion"), None)
    if unsafe is not None and "frame-safety" in [p.name for p in properties]:
        ordered.append(_timed_frame_safety(ts, unsafe, frame))
    if run.stopped is not None:
        complete, reason = False, run.stopped if complete or reason == "every search ended" else reason
    report = TimedReport(ordered + bound_results, zones, discrete, transitions, time.perf_counter() - start,
                         complete, reason, run.backend,
                         run.searches, [run.zsym.describe()] if run.zsym else [], frame, ts.ticks_per_second)
    if any(r.kind == "property" and r.holds is None for r in report.results):
        report.complete = False
    return report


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
    tests = {g: guard_function(e, "episode") for g, e in episode.during.items()}
    after = set(episode.after)
    candidates = [tag] if tag else list(tests)
    best = None
    for g in candidates:
        test = tests.get(g)
        if test is None or not test(states[-1]):
            continue
        j = len(states) - 1
        begin = None
        while j >= 1:
            if after:
                if commands[j - 1] in after and test(states[j]):
                    begin = j
                    break
            elif test(states[j]) and not test(states[j - 1]):
                begin = j
                break
            if not test(states[j - 1]):
                break
            j -= 1
        if begin is None and test(states[0]) and not after:
            begin = 0
        if begin is not None and (best is None or begin < best):
            best = begin
    return best


def _bound(run: _Runner, ts: TransitionSystem, episode: Episode, start: float) -> TimedResult:
    tps = ts.ticks_per_second
    cap = 3_600 * tps
    if run.backend != "compiled":
        view = TimedView(ts, episode.observer(ts, cap))
        res = search(view, (), symmetry=run.zsym, max_states=run.limits.max_states, timeout=run.limits.timeout)
        run.searches.append({"search": "exact zone graph (inclusion), Python", "for": episode.name,
                             "zones": len(res.nodes), "discrete_states": res.discrete, "seconds": res.seconds,
                             "complete": res.complete, "stopped": res.reason})
        if res.sup is None:
            return TimedResult(episode.name, episode.doc, None, "exhaustive: the episode never happens"
                               if res.complete else f"cut short: {res.reason}", kind="bound", speed=episode.speed,
                               note="never happens" if res.complete else res.reason)
        commands = _python_real_path(ts, run.zsym, res, res.sup_node)
        timed = _witness(ts, episode, commands, res.nodes[res.sup_node].tag, res.sup)
        return TimedResult(episode.name, episode.doc, None, "exact zone graph" if res.complete else
                           f"at least, search cut short ({res.reason})", timed, value_ticks=res.sup,
                           kind="bound", speed=episode.speed)
    hull = run.core(2, [], episode, start)
    if hull.sup is None:
        return TimedResult(episode.name, episode.doc, None, "exhaustive: the episode never happens in any timed "
                           "run" if hull.complete else f"cut short: {hull.reason}", kind="bound",
                           speed=episode.speed, note="never happens" if hull.complete else hull.reason)
    upper = hull.sup
    commands = _real_path(ts, run.zsym, hull.sup_path)
    timed = _witness(ts, episode, commands, None, upper)
    lower = _held(timed)
    if not hull.complete:
        return TimedResult(episode.name, episode.doc, None, f"undecided: the search was cut short "
                           f"({hull.reason}); a timed run attains {lower or 0} ticks", timed, value_ticks=None,
                           lower_ticks=lower or 0, kind="bound", speed=episode.speed, note=hull.reason)
    if timed is not None and lower is not None and lower >= upper and hull.complete:
        return TimedResult(episode.name, episode.doc, None, "exact: the convex-hull zone graph's bound is "
                           "attained by a timed run", timed, value_ticks=upper, kind="bound", speed=episode.speed)
    # the hull before the episode, exact zones while it lasts: still an over-approximation
    # (so its bound is an upper bound), usually as tight as the exact graph at a fraction of its size
    hybrid = run.core(4, [], episode, start, fallback=True)
    if hybrid.complete and hybrid.sup is not None and hybrid.sup <= upper:
        upper = hybrid.sup
        attempt, got = _attempt(run, ts, episode, hybrid.sup_path, upper)
        if got is not None and got >= upper:
            return TimedResult(episode.name, episode.doc, None, "exact: the bound of the zone graph that is exact "
                               "during the episode (convex hull before it) is attained by a timed run", attempt,
                               value_ticks=upper, kind="bound", speed=episode.speed)
        if got is not None and (lower is None or got > lower):
            timed, lower = attempt, got
    # a witness among the runs that use fewer faults (each a run of this model): the same search
    # on the sub-model where the budget never falls below a floor, largest sub-model first
    budget = ts.facts.budget
    for floor in range(1, ts.initial[budget] + 1) if budget is not None else ():
        sub = run.core(4, [], episode, start, fallback=True, budget_floor=floor)
        if not sub.complete or sub.sup is None:
            continue
        attempt, got = _attempt(run, ts, episode, sub.sup_path, upper)
        if got is not None and got >= upper:
            used = ts.initial[budget] - floor
            return TimedResult(episode.name, episode.doc, None, f"exact: the upper bound is attained by a timed run "
                               f"that uses {used} fault{'s' if used != 1 else ''}", attempt, value_ticks=upper,
                               kind="bound", speed=episode.speed)
        if got is not None and (lower is None or got > lower):
            timed, lower = attempt, got
        break           # the largest sub-model that fits gives the best lower bound
    exact = run.core(0, [], episode, start, fallback=True)
    if exact.complete and exact.sup is not None:
        commands = _real_path(ts, run.zsym, exact.sup_path)
        return TimedResult(episode.name, episode.doc, None, "exact zone graph",
                           _witness(ts, episode, commands, None, exact.sup), value_ticks=exact.sup,
                           kind="bound", speed=episode.speed)
    if lower is None:
        return TimedResult(episode.name, episode.doc, None, f"at most {upper} ticks (the convex-hull zone graph's "
                           f"bound; the exact search that would attain it was cut short: {exact.reason})", None,
                           value_ticks=upper, lower_ticks=0, kind="bound", speed=episode.speed)
    return TimedResult(episode.name, episode.doc, None, f"between {lower} and {upper} ticks: the exact search "
                       f"was cut short ({exact.reason})", timed, value_ticks=upper, lower_ticks=lower,
                       kind="bound", speed=episode.speed)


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


def _timed_frame_safety(ts: TransitionSystem, unsafe: TimedResult, bound: int) -> TimedResult:
    tps = ts.ticks_per_second
    doc = (f"the body is never commanded to move for longer than {bound} ticks ({bound / tps * 1000:g} ms, one "
           "latency bound) while a supporting foot is unloaded or a free foot is freeing")
    if unsafe.value_ticks is None:
        if unsafe.note == "never happens":
            return TimedResult("timed-frame-safety", doc, True, "exhaustive: the hazard never occurs")
        return TimedResult("timed-frame-safety", doc, None, f"undecided: {unsafe.how}")
    if unsafe.lower_ticks is not None and unsafe.lower_ticks <= bound < unsafe.value_ticks:
        return TimedResult("timed-frame-safety", doc, None, f"undecided: the hazard lasts between "
                           f"{unsafe.lower_ticks} and {unsafe.value_ticks} ticks")
    if unsafe.value_ticks <= bound:
        return TimedResult("timed-frame-safety", doc, True, f"exhaustive: the hazard lasts at most "
                           f"{unsafe.value_ticks} ticks in every timed run ({unsafe.how})",
                           value_ticks=unsafe.value_ticks)
    return TimedResult("timed-frame-safety", doc, False, f"exhaustive: a timed run keeps the hazard for "
                       f"{unsafe.value_ticks} ticks", unsafe.run, value_ticks=unsafe.value_ticks)
