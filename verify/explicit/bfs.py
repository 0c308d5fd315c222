"""The exhaustive checker: breadth-first search of the compiled system's untimed view.

Every reachable state of ``TransitionSystem.successors`` is visited once;
invariants are evaluated on each, and a state without successors is a
deadlock. Breadth-first order makes the first violation found for each
property a shortest counterexample; the search goes on until every property
has failed or the state space is exhausted, so one run gives every verdict.

A state is stored once, as the key of a dict mapping it to its parent and the
command that reached it, which is all a counterexample needs. Limits (states,
memory, seconds) and Ctrl-C end the search with a partial result that says so:
a property then *holds so far* (``holds`` is None) unless it already failed.
"""

from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass, field
from typing import Sequence

from ...semantics.expr import Const, Expr, Var, any_of, cmp
from ...semantics.functions import guard_function
from ...semantics.system import TransitionSystem

from ..runtime.budget import STOPPED, Deadline, interrupt_reason, poll
from ..runtime.budget import passed as limit_check
from ..properties.property import Property, PropertyKind
from ..results import (ALL_FAILED, EXHAUSTED, Limits, PropertyResult, Report, StopReason, reason_of,
                       time_limit, vacuity)
from ..runtime.progress import Progress


AUTO_HANDOFF = 50_000     # core="auto": the Python search hands a model this large to the compiled core
CORES = ("auto", "python", "compiled")


def check_bfs(ts: TransitionSystem, properties: Sequence[Property], limits: Limits | None = None,
          progress: Progress | None = None, symmetry=None, step_commands: set[int] | None = None,
          core: str = "auto", por: bool = False) -> Report:
    """Explore every reachable state of ``ts`` and decide each property.

    With ``symmetry`` (a ``verify.explicit.symmetry.LegSymmetry``) only one state per orbit is stored;
    counterexamples are then rebuilt as real runs by following the orbit path. The time and
    memory limits bound the whole call, the liveness phase after the search included.

    ``core`` chooses the state search: ``python`` (the reference), ``compiled`` (``verify/explicit/native.py``,
    the same search generated as C; it needs a C compiler) or ``auto``: Python, and a model
    that grows past ``AUTO_HANDOFF`` states is searched again from the start by the compiled
    core when a compiler is present (so small models never pay for the compiler, large ones
    never for the interpreter). Both store the same states in the same order, so verdicts,
    counts and counterexamples do not depend on the choice.

    ``por``: partial-order reduction (``verify/explicit/por.py``), searched by the Python core; it
    cannot be combined with ``symmetry``.
    """
    from . import native
    if core not in CORES:
        raise ValueError(f"unknown core {core!r}: one of {', '.join(CORES)}")
    if core == "compiled" and not native.available():
        raise RuntimeError("the compiled core needs a C compiler: install gcc (apt-get install gcc) "
                           "or set $CC, or use --core python")
    if por and symmetry is not None:
        raise ValueError("partial-order reduction and the leg symmetry are not combined; pass symmetry=None")
    if por and core == "compiled":
        raise ValueError("partial-order reduction runs in the Python core; use core='python' or 'auto'")
    limits = limits or Limits()
    progress = progress or Progress(False)
    with Deadline(limits.timeout, limits.max_memory_mb):
        plan = _Plan(ts, properties, symmetry, por)
        plan.core = core
        start = time.perf_counter()
        outcome = None
        if core == "compiled":
            from ..runtime.representable import require
            require(ts, plan.native_exprs(), "compiled")
        if core != "compiled":
            handoff = AUTO_HANDOFF if core == "auto" and native.available() and not por and \
                native.fits(ts, plan.native_exprs()) else None
            outcome = _search_python(plan, limits, progress, handoff)
        if outcome is None:
            try:
                outcome = _search_native(plan, limits, progress, start)
            except STOPPED as stop:     # stopped while the core was compiled: nothing searched in C yet
                outcome = _Outcome(0, 0, time.perf_counter() - start, 0, False, interrupt_reason(stop), core="compiled")
        progress.close()
        return _verdicts(plan, outcome, limits, step_commands)


class _Plan:
    """What a search looks for: the properties sorted by how they are decided."""

    def __init__(self, ts: TransitionSystem, properties: Sequence[Property], symmetry, por: bool = False) -> None:
        self.ts, self.properties, self.symmetry = ts, list(properties), symmetry
        self.core = "python"            # set by check(): which core the phases after the search may use
        self.canon = symmetry.canonical if symmetry is not None else (lambda s: s)
        self.invariants = [i for i, p in enumerate(properties) if p.expr is not None]
        self.deadlock = [i for i, p in enumerate(properties) if p.kind == PropertyKind.DEADLOCK]
        self.liveness = [i for i, p in enumerate(properties) if p.kind == PropertyKind.LIVENESS]
        self.response = [i for i, p in enumerate(properties) if p.kind == PropertyKind.RESPONSE]
        self.leads_to = [i for i, p in enumerate(properties) if p.kind == PropertyKind.LEADS_TO]    # decided on the full graph
        self.bounds = [i for i, p in enumerate(properties) if p.kind == PropertyKind.BOUND]         # need clocks
        # each property's antecedent, watched until some state satisfies it (then its depth is kept)
        self.antecedents = [i for i, p in enumerate(properties)
                            if p.antecedent is not None and p.constant_reason() is None]
        self.bump_vars = [var for _, var, _ in ts.facts.bumps]     # the compiler says which they are
        self.wanted = len(properties) - len(self.liveness) - len(self.leads_to) - len(self.bounds)
        # the search may stop early once every property it decides has failed
        self.stop_all = bool(self.wanted) and not self.liveness and not self.leads_to and \
            self.wanted == len(self.invariants) + len(self.deadlock)
        self.por = None
        if por:
            from .por import StubbornSets, visible_variables
            seen = [p.expr for p in properties] + [p.antecedent for p in properties]
            self.por = StubbornSets(ts, visible_variables(ts, seen, self.bump_vars if self.response else ()))

    def native_exprs(self) -> list[Expr]:
        """Every expression the compiled core would be given: invariants and watches."""
        exprs = [self.properties[i].expr for i in self.invariants]
        exprs += [self.properties[i].antecedent for i in self.antecedents]
        bump = self.bump_watch()
        return exprs + ([bump] if bump is not None else [])

    def bump_watch(self) -> Expr | None:
        """The first bump is watched only when a response property needs its run."""
        if not self.response or not self.bump_vars:
            return None
        return any_of(cmp("!=", Var(v), Const(0)) for v in self.bump_vars)

    def real_path(self, orbit: list[tuple[int | None, tuple[int, ...]]]) -> list[tuple[int | None, tuple[int, ...]]]:
        """A run of ``ts`` through the orbits of a representatives' path (itself without symmetry)."""
        if self.symmetry is None:
            return orbit
        ts, canon = self.ts, self.canon
        real = [(None, ts.initial)]
        for _, representative in orbit[1:]:
            here = real[-1][1]
            real.append(next((c, t) for c, t in ts.successors(here) if canon(t) == representative))
        return real


@dataclass
class _Outcome:
    """What a search found: representatives' paths to the first violations, antecedent depths."""

    states: int
    transitions: int
    seconds: float
    depth: int
    exhausted: bool
    reason: str
    failed: dict = field(default_factory=dict)       # property index -> a function giving its orbit path
    reached: dict = field(default_factory=dict)      # property index -> depth its antecedent first held
    first_bump: object = None                        # a function giving the orbit path to the first bump
    core: str = "python"
    store_bytes: int | None = None                   # the compiled core: what its store allocated


def _search_python(plan: _Plan, limits: Limits, progress: Progress, handoff: int | None) -> _Outcome | None:
    """The reference breadth-first search; None if it handed the model over at ``handoff`` states."""
    ts, canon, symmetry = plan.ts, plan.canon, plan.symmetry
    deadlock = plan.deadlock
    reached: dict[int, int] = {}
    first_bump: list[tuple[int, ...]] = []
    failed: dict[int, tuple[int, ...]] = {}
    look, looking = _looker(plan, failed, reached, first_bump)
    start = time.perf_counter()
    initial = canon(ts.initial)
    parents: dict[tuple[int, ...], tuple[tuple[int, ...] | None, int | None, int]] = {initial: (None, None, 0)}
    frontier: deque[tuple[int, ...]] = deque([initial])
    transitions, depth, popped = 0, 0, 0
    complete, reason = True, EXHAUSTED
    successors = ts.successors
    wanted = plan.wanted
    por = plan.por

    look(initial, 0)
    try:
        poll()
        while frontier:
            if plan.stop_all and len(failed) == wanted:
                complete, reason = False, ALL_FAILED
                break
            state = frontier.popleft()
            d = parents[state][2]
            if d > depth:
                depth = d
            succ = successors(state)
            if not succ:
                for i in deadlock:
                    failed.setdefault(i, state)
            elif por is not None and len(succ) > 1:
                succ = _ample(por, state, succ, parents, canon, d)
            transitions += len(succ)
            for command, nxt in succ:
                if symmetry is not None:
                    nxt = canon(nxt)
                if nxt not in parents:
                    parents[nxt] = (state, command, d + 1)
                    frontier.append(nxt)
                    if looking():
                        look(nxt, d + 1)
            n = len(parents)
            popped += 1
            # time, memory and Ctrl-C even while no state is new; the state limit after every expansion
            if n & 1023 == 0 or popped & 255 == 0 or (limits.max_states is not None and n >= limits.max_states):
                if handoff is not None and n >= handoff:
                    return None
                passed = _checkpoint(progress, limits, n, depth, start, popped)
                if passed:
                    complete, reason = False, passed
                    break
    except STOPPED as stop:
        complete, reason = False, interrupt_reason(stop)
    progress.update(len(parents), depth, force=True)
    return _Outcome(len(parents), transitions, time.perf_counter() - start, depth, complete and not frontier,
                    reason, {i: _orbit_to(parents, s) for i, s in failed.items()}, reached,
                    _orbit_to(parents, first_bump[0]) if first_bump else None)


def _checkpoint(progress: Progress, limits: Limits, n: int, depth: int, start: float, popped: int):
    """Progress every 1,024 stored states; every limit. An expansion stores any number of states, so a
    count of stored states can step over every multiple of 1,024: the caller polls by popped states
    and checks the state limit after each expansion. The limit passed, or None."""
    if n & 1023 == 0:
        progress.update(n, depth)
    return limit_check(limits, n, start)


def _looker(plan: _Plan, failed: dict, reached: dict, first_bump: list):
    """``look(state, depth)``, which records in the three what a newly stored state shows (the
    invariants it violates, the first bump, the antecedents it reaches), and ``looking()``: is
    anything still looked for."""
    props = plan.properties
    invariants = [(i, guard_function(props[i].expr, props[i].name)) for i in plan.invariants]
    watching = {i: guard_function(props[i].antecedent, f"{props[i].name} antecedent") for i in plan.antecedents}
    response, bump_vars = plan.response, plan.bump_vars

    def look(state: tuple[int, ...], depth: int) -> None:
        for i, inv in invariants:
            if i not in failed and not inv(state):
                failed[i] = state
        if response and not first_bump and any(state[v] for v in bump_vars):
            first_bump.append(state)
        if watching:
            for i, holds in list(watching.items()):
                if holds(state):
                    reached[i] = depth
                    del watching[i]

    return look, lambda: bool(invariants) or bool(watching)


def _ample(por, state: tuple[int, ...], succ: list, parents: dict, canon, d: int) -> list:
    """The successors partial-order reduction keeps: a stubborn set's, if the cycle proviso allows
    it (every cycle has an edge to a state no deeper than its source, and breadth-first depths
    cannot rise all the way round), else all of them."""
    chosen = por.ample(state, [c for c, _ in succ])
    if chosen is None:
        return succ
    reduced = [(c, t) for c, t in succ if c in chosen]
    if all(parents.get(canon(t), (None, None, d + 1))[2] > d for _, t in reduced):
        por.reduced += 1
        return reduced
    return succ


def _orbit_to(parents: dict, state: tuple[int, ...]):
    """A function giving the path of representatives from the initial state to ``state``."""
    def path() -> list[tuple[int | None, tuple[int, ...]]]:
        orbit = []
        cursor: tuple[int, ...] | None = state
        while cursor is not None:
            parent, command, _ = parents[cursor]
            orbit.append((command, cursor))
            cursor = parent
        orbit.reverse()
        return orbit
    return path


def _search_native(plan: _Plan, limits: Limits, progress: Progress, start: float) -> _Outcome:
    """The same search by the compiled core (the limits count from ``start``, the whole check's)."""
    from . import native
    from .runs import rerun
    ts, props = plan.ts, plan.properties
    watches = [props[i].antecedent for i in plan.antecedents]
    bump = plan.bump_watch()
    if bump is not None:
        watches.append(bump)
    left = Limits(limits.max_states, limits.max_memory_mb,
                  None if limits.timeout is None else max(0.001, limits.timeout - (time.perf_counter() - start)))
    got = native.search(ts, [props[i].expr for i in plan.invariants], watches, bool(plan.deadlock),
                        plan.symmetry, left, plan.stop_all, progress)
    if reason_of(got.reason) is StopReason.TIME_LIMIT:   # the user's limit, not what was left of it
        got.reason = time_limit(limits.timeout)
    progress.update(got.states, got.depth, force=True)

    def orbit(commands: list[int]):
        return lambda: rerun(ts, commands, plan.canon if plan.symmetry is not None else None)

    failed = {plan.invariants[k]: orbit(cmds) for k, cmds in got.found.items()}
    if got.deadlock is not None:
        for i in plan.deadlock:
            failed[i] = orbit(got.deadlock)
    reached = {plan.antecedents[k]: depth for k, (depth, _) in got.watched.items() if k < len(plan.antecedents)}
    first_bump = None
    if bump is not None and len(plan.antecedents) in got.watched:
        first_bump = orbit(got.watched[len(plan.antecedents)][1])
    return _Outcome(got.states, got.transitions, got.seconds, got.depth, got.exhausted, got.reason,
                    failed, reached, first_bump, "compiled", got.store_bytes)


def _verdicts(plan: _Plan, outcome: _Outcome, limits: Limits, step_commands: set[int] | None) -> Report:
    ts, properties = plan.ts, plan.properties
    exhausted = outcome.exhausted
    complete, reason = outcome.exhausted, outcome.reason
    results = []
    for i, prop in enumerate(properties):
        if i in plan.liveness:
            try:
                if exhausted:               # a cut search leaves liveness undecided for the search's reason
                    poll()
                result = _liveness(ts, prop, step_commands or set(), limits, exhausted, plan.core)
            except STOPPED as stop:
                stopped = interrupt_reason(stop)
                complete, reason = False, stopped.then(f"{stopped} in the liveness phase")
                result = PropertyResult(prop.name, prop.doc, None, note=f"undecided: {reason}")
        elif i in plan.bounds:
            result = PropertyResult(prop.name, prop.doc, None, note="a bound is a sup of time: the untimed checker "
                                    "does not decide it (add --timed)", not_decided_by="the untimed checker")
        elif i in plan.leads_to:
            try:
                result = _leads_to(ts, prop, limits, exhausted)
            except STOPPED as stop:
                stopped = interrupt_reason(stop)
                complete, reason = False, stopped.then(f"{stopped} in the response phase")
                result = PropertyResult(prop.name, prop.doc, None, note=f"undecided: {reason}")
        elif i in outcome.failed:
            result = PropertyResult(prop.name, prop.doc, False, plan.real_path(outcome.failed[i]()))
        else:
            result = PropertyResult(prop.name, prop.doc, True if exhausted else None)
            if i in plan.response and result.holds:
                to_bump = plan.real_path(outcome.first_bump()) if outcome.first_bump else None
                _worst_bump_response(ts, result, to_bump)
        result.level = prop.level
        result.antecedent_depth = outcome.reached.get(i)
        if result.holds is not False:
            result.vacuous = vacuity(prop, i in outcome.reached, exhausted)
            if result.vacuous is None and prop.antecedent is not None and i not in outcome.reached:
                result.note = result.note or "its antecedent is not reached so far"
        results.append(result)
    reductions = [plan.symmetry.describe()] if plan.symmetry is not None else []
    if plan.por is not None:
        reductions.append(f"partial-order reduction (stubborn sets; {plan.por.reduced:,} of "
                          f"{outcome.states:,} states expanded in part)")
    return Report(results, outcome.states, outcome.transitions, outcome.seconds, outcome.depth,
                       complete, reason, reductions, outcome.core, outcome.store_bytes)


def _liveness(ts: TransitionSystem, prop: Property, step_commands: set[int], limits: Limits,
              exhausted: bool, core: str = "python") -> PropertyResult:
    """walk-liveness (steps recur) or a recurrence (``prop.goal``: a goal state recurs) on the full
    graph; with core auto a graph past AUTO_HANDOFF states (or any, with core compiled) is built by
    the compiled core, which gives the same verdict."""
    from . import native
    from .liveness import check_walk_liveness
    if not exhausted:
        return PropertyResult(prop.name, prop.doc, None)
    goal = prop.goal
    steps = set() if goal is not None else step_commands
    exprs = [goal] if goal is not None else []
    use_native = native.fits(ts, exprs) and (core == "compiled" or (core == "auto" and native.available()))
    found = None
    if (steps or goal is not None) and use_native:
        if core == "auto":
            cap = AUTO_HANDOFF if limits.max_states is None else min(AUTO_HANDOFF, limits.max_states)
            found = check_walk_liveness(ts, steps, cap, goal=goal)
            if found.holds is None and (limits.max_states is None or limits.max_states > cap):
                found = None                        # too big for the interpreter: hand it over
        if found is None:
            got = native.walk_liveness(ts, sorted(steps), limits, goal=goal)
            if got.holds is False:
                from .runs import rerun
                path = rerun(ts, got.stem + got.cycle)
                return PropertyResult(prop.name, prop.doc, False, path, loop_start=len(got.stem))
            return PropertyResult(prop.name, prop.doc, got.holds, note=got.reason)
    if found is None:
        found = check_walk_liveness(ts, steps, limits.max_states, goal=goal)
    if found.holds is False:
        path = found.stem + found.cycle
        return PropertyResult(prop.name, prop.doc, False, path, loop_start=len(found.stem) - 1)
    return PropertyResult(prop.name, prop.doc, found.holds, note=found.reason)


def _leads_to(ts: TransitionSystem, prop: Property, limits: Limits, exhausted: bool) -> PropertyResult:
    """A response as "eventually, under weak fairness" on the full untimed graph (no symmetry)."""
    from .leads_to import check_leads_to
    deadline = " (its deadline needs --timed)" if prop.within is not None else ""
    if not exhausted:
        return PropertyResult(prop.name, prop.doc, None, note="undecided: the search was cut short")
    found = check_leads_to(ts, prop, limits.max_states)
    if found.holds is False:
        where = f" (leg {found.leg})" if found.leg is not None else ""
        what = "a fair cycle" if found.loop_start is not None else "a dead end"
        return PropertyResult(prop.name, prop.doc, False, found.path, loop_start=found.loop_start,
                              note=f"untimed: a trigger{where} is never answered ({what}){deadline}")
    if found.holds:
        return PropertyResult(prop.name, prop.doc, True, note=f"untimed: every trigger is eventually answered, "
                              f"under weak fairness{deadline}")
    return PropertyResult(prop.name, prop.doc, None, note=f"undecided: {found.reason}")


def _worst_bump_response(ts: TransitionSystem, result: PropertyResult,
                         to_bump: list[tuple[int | None, tuple[int, ...]]] | None) -> None:
    """The worst-case time from a bump to the leg clearing it.

    The invariant guarantees that in the bumped state the leg is commanded up and the body
    paused. The leg's raise command is then enabled, and nothing but its own firing clears the
    bump or withdraws the command while the free foot exhibits, so it fires exactly its delay
    after the bump: that delay is both the bound and, on the run that reaches the first bump,
    the time attained.
    """
    if to_bump is None:
        result.worst_seconds = None
        return
    bumped = to_bump[-1][1]
    raise_cmd = next(raised for _, var, raised in ts.facts.bumps if bumped[var])
    delays = [ts.commands[raised].delay for _, _, raised in ts.facts.bumps if raised is not None]
    if raise_cmd is None or not delays:
        return
    result.worst_seconds = max(delays) / ts.ticks_per_second
    witness = list(to_bump)
    if ts.guards[raise_cmd](bumped):
        witness.append((raise_cmd, ts.fire(raise_cmd, bumped)))
    result.witness = witness
