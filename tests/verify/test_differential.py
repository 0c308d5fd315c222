"""Every fast back end against the Python reference, on models hypothesis makes up.

The suite's own networks exercise the back ends on what Dante II and the
hexapod look like; a user brings other things: machines with hundreds of
locations, literals past 2^31 or 2^64, sums that overflow a C ``int``. Here
hypothesis builds transition systems directly (variables with domains from 2 to
70,000 values, guarded commands with delay windows, invariants with literals
near every limit) and each back end must give the reference's verdicts or
refuse the model (``Unrepresentable``) for a reason ``verify.runtime.representable``
names. A back end that answers a model it cannot represent fails here.
"""

from __future__ import annotations

import shutil

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from conftest import scaled
from gaitnet.semantics.expr import Arith, Cmp, Const, Var, and_, not_, or_
from gaitnet.semantics.functions import guard_function
from gaitnet.semantics.system import BEHAVIOR, Command, TransitionSystem, Variable
from gaitnet.verify.runtime import cbuild, representable
from gaitnet.verify.explicit import native
from gaitnet.verify.results import Limits, StopReason
from gaitnet.verify.explicit.bfs import check_bfs
from gaitnet.verify.properties.property import Property
from gaitnet.verify.runtime.representable import Unrepresentable
from gaitnet.verify.timed import ccore
from gaitnet.verify.timed.modes import Mode
from gaitnet.verify.timed.search import search
from gaitnet.verify.timed.zone_graph import TimedView

needs_cc = pytest.mark.skipif(not cbuild.available(), reason="no C compiler for the compiled cores")
EDGES = [0, 1, 2**31 - 1, 2**31, -(2**31), -(2**31) - 1, 2**32, 2**63 - 1, 2**63, 2**64 + 5, -(2**64)]


@st.composite
def models(draw):
    """A small transition system: big variables take a few constants, small ones count."""
    variables, commands = [], []
    n_big, n_small = draw(st.integers(0, 2)), draw(st.integers(1, 3))
    for i in range(n_big):
        domain = draw(st.sampled_from([257, 300, 1000, 3000, 65536, 65537, 70000]))
        variables.append(Variable(f"big{i}", domain, 0, "p"))
    for i in range(n_small):
        variables.append(Variable(f"small{i}", draw(st.integers(2, 5)), 0, "p"))
    width = len(variables)
    for i, v in enumerate(variables):
        x = Var(i, v.name)
        if v.name.startswith("big"):
            for k, value in enumerate(draw(st.lists(st.integers(1, v.domain - 1), min_size=1, max_size=3))):
                other = draw(st.integers(0, width - 1))
                guard = Cmp("==", Var(other, variables[other].name), Const(draw(st.integers(0, 2))))
                commands.append(_command(f"set{i}_{k}", guard, ((i, Const(value)),), draw))
            commands.append(_command(f"top{i}", Cmp("==", x, Const(v.domain - 1)), ((i, Const(0)),), draw))
        else:
            commands.append(_command(f"inc{i}", Cmp("<", x, Const(v.domain - 1)),
                                     ((i, Arith("+", x, Const(1))),), draw))
            if draw(st.booleans()):
                commands.append(_command(f"dec{i}", Cmp(">", x, Const(0)), ((i, Arith("-", x, Const(1))),), draw))
    return TransitionSystem(tuple(variables), tuple(commands), {}, {}, "differential", "none", 10)


def _command(name: str, guard, assign, draw) -> Command:
    lo = draw(st.integers(0, 2))
    hi = draw(st.one_of(st.none(), st.integers(lo, lo + 2)))
    return Command(name, "p", BEHAVIOR, guard, assign, lo, None, None if hi == lo or (lo == 0 and not hi) else hi)


@st.composite
def invariants(draw, ts: TransitionSystem):
    """A random condition over the variables with literals near the limits of every back end."""
    def leaf():
        i = draw(st.integers(0, len(ts.variables) - 1))
        v = ts.variables[i]
        literal = draw(st.one_of(st.sampled_from(EDGES), st.integers(0, v.domain), st.just(v.domain - 1)))
        left = Var(i, v.name)
        if draw(st.integers(0, 4)) == 0:            # a sum: an intermediate value the back end must hold
            j = draw(st.integers(0, len(ts.variables) - 1))
            left = Arith(draw(st.sampled_from("+-")), left, Var(j, ts.variables[j].name))
            if draw(st.booleans()):
                left = Arith("+", left, Const(draw(st.sampled_from(EDGES))))
        return Cmp(draw(st.sampled_from(["==", "!=", "<", "<=", ">", ">="])), left, Const(literal))

    e = leaf()
    for _ in range(draw(st.integers(0, 2))):
        e = draw(st.sampled_from([and_, or_]))(e, leaf())
    return not_(e) if draw(st.booleans()) else e


def _props(exprs):
    return [Property(f"inv{k}", "", e) for k, e in enumerate(exprs)] + \
        [Property("no-deadlock", "", None, kind="deadlock", level="structural")]


def _drawn(data):
    """A model, its invariants (and no-deadlock) and the Python reference's report on them."""
    ts = data.draw(models())
    exprs = data.draw(st.lists(invariants(ts), min_size=1, max_size=3))
    props = _props(exprs)
    return ts, exprs, props, check_bfs(ts, props, core="python")


def _answered(ts, exprs, backend: str, run):
    """The back end's answer, or None where it refused: refusing is right exactly when
    ``verify.runtime.representable`` names a reason."""
    why = representable.problem(ts, exprs, backend)
    try:
        got = run()
    except Unrepresentable:
        assert why is not None, f"{backend} refused a model it can represent"
        return None
    assert why is None, f"{backend} answered a model it cannot represent: {why}"
    return got


def _verdicts(report):
    return [(r.name, r.holds) for r in report.results]


@pytest.fixture(autouse=True)
def quick_builds(monkeypatch, tmp_path_factory):
    monkeypatch.setattr(cbuild, "OPTIMIZE", "-O0")        # hundreds of tiny models: build fast
    monkeypatch.setenv("GAITNET_CACHE", str(tmp_path_factory.getbasetemp() / "differential-cache"))


@needs_cc
@pytest.mark.slow
@settings(max_examples=300, deadline=None, database=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
@given(st.data())
def test_compiled_cores_agree_with_the_python_reference_or_refuse(data):
    ts, exprs, props, reference = _drawn(data)
    got = _answered(ts, exprs, "compiled", lambda: check_bfs(ts, props, core="compiled"))
    if got is not None:
        assert _verdicts(got) == _verdicts(reference)
        assert (got.states, got.complete) == (reference.states, reference.complete)
    # the timed core against the Python zone search (exact, with inclusion)
    reference = search(TimedView(ts), [guard_function(e) for e in exprs], deadlock=True)
    assert reference.complete
    got = _answered(ts, exprs, "timed", lambda: ccore.run(ccore.build(ccore.model_source(ts, exprs, None, 0, None)),
                                                          Mode.EXACT_INCLUSION, None, None, None, False))
    if got is not None:
        assert sorted(got.found) == sorted(reference.found)
        assert (got.deadlock is None) == (reference.deadlock is None)
        assert (got.nodes, got.discrete) == (len(reference.nodes), reference.discrete)


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("spin") is None or not cbuild.available(), reason="SPIN and a C compiler needed")
@settings(max_examples=40, deadline=None, database=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
@given(st.data())
def test_spin_agrees_with_the_python_reference_or_refuses(data):
    from gaitnet.verify.spin.backend import SpinOptions, check_spin
    ts, exprs, props, reference = _drawn(data)
    got = _answered(ts, exprs, "spin", lambda: check_spin(ts, props, options=SpinOptions(optimize="-O0")))
    if got is not None:
        assert got.complete or not reference.complete
        assert _verdicts(got) == _verdicts(reference)


def test_a_literal_past_64_bits_is_refused_by_every_fast_back_end():
    ts = TransitionSystem((Variable("x", 3, 0, "p"),),
                          (Command("inc", "p", BEHAVIOR, Cmp("<", Var(0, "x"), Const(2)),
                                   ((0, Arith("+", Var(0, "x"), Const(1))),), 1),), {}, {}, "t", "none", 10)
    huge = Cmp("!=", Var(0, "x"), Const(2**64 + 2))      # truncated to 64 bits it would read x != 2
    assert check_bfs(ts, _props([huge]), core="python").results[0].holds is True
    for backend in ("compiled", "timed", "spin"):
        assert representable.problem(ts, [huge], backend) is not None
    if cbuild.available():
        with pytest.raises(Unrepresentable):
            check_bfs(ts, _props([huge]), core="compiled")
        with pytest.raises(Unrepresentable):
            ccore.model_source(ts, [huge], None, 0, None)
    assert native.fits(ts, []) and not native.fits(ts, [huge])
    # SPIN reads -2147483648 as minus a literal its int cannot hold (found by the SPIN test below)
    lowest = Cmp(">", Var(0, "x"), Const(-(2**31)))
    assert representable.problem(ts, [lowest], "spin") is not None
    assert representable.problem(ts, [lowest], "compiled") is None


@needs_cc
def test_a_machine_of_300_locations_is_stored_wide_enough_by_the_timed_core():
    """One byte per variable held 256 values: location 299 read as 43 and a failing invariant held."""
    ts = TransitionSystem((Variable("loc", 300, 0, "p"),),
                          (Command("next", "p", BEHAVIOR, Cmp("<", Var(0, "loc"), Const(299)),
                                   ((0, Arith("+", Var(0, "loc"), Const(1))),), 1),), {}, {}, "t", "none", 10)
    never_299 = Cmp("!=", Var(0, "loc"), Const(299))
    got = ccore.run(ccore.build(ccore.model_source(ts, [never_299], None, 0, None)), Mode.EXACT_INCLUSION, None, None, None, False)
    assert 0 in got.found
    assert "typedef uint16_t V;" in ccore.model_source(ts, [never_299], None, 0, None)


def test_vacuity_is_the_same_whichever_checker_searched():
    """An antecedent the value-set analysis cannot rule out (y can be set, but only when x is 1, and
    nothing sets x) is unreachable: the untimed, the timed and SPIN's searches all say vacuous."""
    from gaitnet.verify.timed.checker import check_timed
    x, y = Var(0, "x"), Var(1, "y")
    ts = TransitionSystem((Variable("x", 2, 0, "p"), Variable("y", 2, 0, "p")),
                          (Command("set_y", "p", BEHAVIOR, Cmp("==", x, Const(1)), ((1, Const(1)),), 1, None, 2),
                           Command("idle", "p", BEHAVIOR, Cmp("==", y, Const(0)), ((1, Const(0)),), 1, None, 2)),
                          {}, {}, "t", "none", 10)
    prop = Property("y-stays", "", Cmp("!=", y, Const(2)), antecedent=Cmp("==", y, Const(1)))
    assert check_bfs(ts, [prop], core="python").results[0].verdict == "vacuous"
    timed = check_timed(None, ts, [prop], Limits(), bounds=())
    assert [r.verdict for r in timed.results if r.kind == "property"] == ["vacuous"]
    if shutil.which("spin") and cbuild.available():
        from gaitnet.verify.spin.backend import SpinOptions, check_spin
        assert check_spin(ts, [prop], options=SpinOptions(optimize="-O0")).results[0].verdict == "vacuous"


@st.composite
def small_condition(draw, ts: TransitionSystem):
    """A comparison of one small variable with a value of its domain."""
    small = [i for i, v in enumerate(ts.variables) if v.name.startswith("small")]
    i = draw(st.sampled_from(small))
    return Cmp(draw(st.sampled_from(["==", "!=", ">", "<"])), Var(i, ts.variables[i].name),
               Const(draw(st.integers(0, ts.variables[i].domain - 1))))


@needs_cc
@pytest.mark.slow
@settings(max_examples=150, deadline=None, database=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
@given(st.data())
def test_the_timed_core_measures_a_response_and_a_bound_as_the_python_reference(data):
    """The property language's episodes (a response's wait, a bound's stretch) measured by the timed
    core, built with its windows compiled in and read at run time, equal the Python zone search's sup."""
    from gaitnet.verify.properties.language import bound, response
    from gaitnet.verify.timed.modes import Mode
    from gaitnet.verify.timed.observers import observer
    ts = data.draw(models())
    trigger, answer = data.draw(small_condition(ts)), data.draw(small_condition(ts))
    cap = 500
    for prop in (response("r", "", {-1: trigger}, {-1: answer}), bound("b", "", {-1: trigger})):
        reference = search(TimedView(ts, observer(prop.episode, ts, cap)), ())
        assert reference.complete
        source = ccore.model_source(ts, [], prop.episode, cap, None)
        at_run = ccore.model_source(ts, [], prop.episode, cap, None, windows_at_run=True)
        got = _answered(ts, [], "timed", lambda: ccore.run(ccore.build(source), Mode.EXACT_INCLUSION, None, None,
                                                           None, False))
        if got is None:
            continue
        late = ccore.run(ccore.build(at_run), Mode.EXACT_INCLUSION, None, None, None, False,
                         windows=[c.window for c in ts.commands])
        assert got.sup == reference.sup == late.sup, prop.kind
        assert (got.nodes, late.nodes) == (len(reference.nodes), len(reference.nodes))


JOINT_STATES = 20_000     # a joint search past this is cut; the core polls its limits every 4096 units of work
POLL_EVERY = 4096


@needs_cc
@pytest.mark.slow
@settings(max_examples=100, deadline=None, database=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
@given(st.data())
def test_one_search_measuring_a_response_and_a_bound_gives_each_the_python_references_sup(data):
    """The joint search (one observer clock per episode, the key holding every tag) against the Python
    reference's search of each episode alone: where no observer reaches its cap (which stops time for
    every clock, and the checker then searches each bound alone), each share is the episode's own sup;
    where one does, it reaches the cap alone too, and no share exceeds its own.
    The state limit stops the search within one poll of it even where chains of zones grow long."""
    from gaitnet.verify.properties.language import bound, response
    from gaitnet.verify.timed.modes import Mode
    from gaitnet.verify.timed.observers import observer
    ts = data.draw(models())
    trigger, answer = data.draw(small_condition(ts)), data.draw(small_condition(ts))
    other = data.draw(small_condition(ts))
    cap = 500
    props = (response("r", "", {-1: trigger}, {-1: answer}), bound("b", "", {-1: other}))
    source = ccore.model_source(ts, [], [p.episode for p in props], cap, None)
    joint = _answered(ts, [], "timed", lambda: ccore.run(ccore.build(source), Mode.EXACT_INCLUSION, JOINT_STATES,
                                                         None, None, False))
    if joint is None:
        return
    if not joint.complete:
        assert joint.reason.reason is StopReason.STATE_LIMIT
        assert joint.nodes <= JOINT_STATES + POLL_EVERY
        return
    shares = [joint.sups.get(k, (None,))[0] for k in range(len(props))]
    capped = any(share is not None and share >= cap for share in shares)
    for prop, share in zip(props, shares):
        reference = search(TimedView(ts, observer(prop.episode, ts, cap)), ())
        assert reference.complete
        if not capped:
            assert share == reference.sup, prop.kind
        elif share is not None:     # at a cap time stops for every clock: the others may fall short, never over
            assert reference.sup is not None and share <= reference.sup, prop.kind
            assert share < cap or reference.sup == cap, prop.kind


@needs_cc
@pytest.mark.slow
@settings(max_examples=60, deadline=None, database=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
@given(st.data())
def test_a_timed_check_cut_by_its_state_limit_never_decides_against_the_complete_one(data):
    """Both timed back ends (the compiled core, the Python zone search) under a state limit drawn small
    enough to cut them: a response's verdict is undecided or the complete check's, never the other;
    a bound's (and a wait's) upper value is never below the episode's sup, its attained value never above."""
    from gaitnet.verify.properties.language import bound, response
    from gaitnet.verify.timed.checker import check_timed
    from gaitnet.verify.timed.observers import observer
    ts = data.draw(models())
    trigger, answer, other = (data.draw(small_condition(ts)) for _ in range(3))
    within = data.draw(st.integers(0, 8))
    props = [response("r", "", {-1: trigger}, {-1: answer}, within=within), bound("b", "", {-1: other})]
    cap = 3_600 * ts.ticks_per_second
    truth = {}
    for prop in props:
        reference = search(TimedView(ts, observer(prop.episode, ts, cap)), (), max_states=3_000)
        if not reference.complete:
            return      # an hour's observer over drifting clocks: too large a reference for one example
        truth[prop.name] = reference
    complete = check_timed(None, ts, props, Limits(), bounds=())
    decided = {r.name: r.holds for r in complete.results if r.kind == "property"}
    assert None not in decided.values()
    states = data.draw(st.integers(1, max(len(t.nodes) for t in truth.values())))
    for backend in ("compiled", "python"):
        with pytest.MonkeyPatch.context() as patch:
            if backend == "python":
                patch.setattr(ccore, "available", lambda: False)
            cut = check_timed(None, ts, props, Limits(max_states=states), bounds=())
        for r in cut.results:
            if r.name not in truth:
                continue
            if r.kind == "property":
                assert r.holds is None or r.holds == decided[r.name], (backend, states, r.how)
            sup = truth[r.name].sup
            if sup is None:
                assert r.value_ticks is None and not r.lower_ticks, (backend, states, r.how)
                continue
            if r.value_ticks is not None:
                assert r.value_ticks >= sup, (backend, states, r.how)
            if r.lower_ticks is not None:
                assert r.lower_ticks <= sup, (backend, states, r.how)


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("tck-reach") is None or not cbuild.available(),
                    reason="tck-reach (TChecker) and a C compiler needed")
@settings(max_examples=120, deadline=None, database=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
@given(st.data())
def test_tchecker_reaches_a_late_wait_exactly_when_the_timed_core_measures_one(data):
    """The export's watcher (a process in every update chain, ``late_K`` past the deadline) against the
    timed core's sup of the same response: tck-reach reaches ``late_0`` iff the longest wait exceeds it."""
    from gaitnet.verify.properties.language import response
    from gaitnet.verify.timed.automata import Watch
    from gaitnet.verify.timed.modes import Mode
    from gaitnet.verify.timed.tchecker import reach, to_tchecker
    ts = data.draw(models())
    trigger, answer = data.draw(small_condition(ts)), data.draw(small_condition(ts))
    prop = response("r", "", {-1: trigger}, {-1: answer})
    cap = 500
    got = _answered(ts, [], "timed", lambda: ccore.run(ccore.build(ccore.model_source(ts, [], prop.episode, cap, None)),
                                                       Mode.EXACT_INCLUSION, None, None, None, False))
    if got is None or got.sup is None or got.sup >= cap:
        return      # no wait, or one without end (the core's cap): nothing finite to compare
    for deadline in sorted({max(got.sup - 1, 0), got.sup}):
        model = to_tchecker(ts, [], False, watches=[Watch("r", trigger, answer, deadline)])
        late, _ = reach(model, ["late_0"], timeout=scaled(120))
        assert late == (got.sup > deadline), (deadline, got.sup)


@needs_cc
def test_a_window_past_what_the_zones_hold_is_refused_by_the_timed_core_and_decided_in_python():
    """A delay window of 2^29 ticks (a timeout of days at a fine tick rate) would wrap the core's
    32-bit zones: the core refuses the model, and the check answers from the Python zone search: a
    deadline under the observer's hour fails; one past it is undecided (the observer stops at an hour)."""
    from dataclasses import replace
    from gaitnet.verify.properties.language import response
    from gaitnet.verify.timed.checker import check_timed
    from gaitnet.verify.timed.modes import Mode
    x = Var(0, "x")
    long = 2**29
    ts = TransitionSystem((Variable("x", 2, 0, "p"),),
                          (Command("finish", "p", BEHAVIOR, Cmp("==", x, Const(0)), ((0, Const(1)),), long, None,
                                   long),), {}, {}, "long", "none", 10)
    assert representable.problem(ts, [], "timed") is not None
    with pytest.raises(Unrepresentable, match="delay window"):
        ccore.model_source(ts, [], None, 0, None)
    short = replace(ts, commands=tuple(replace(c, delay=1, hi=None) for c in ts.commands))
    binary = ccore.build(ccore.model_source(short, [], None, 0, None, windows_at_run=True))
    with pytest.raises(Unrepresentable, match="windows"):     # a margin probe's windows, given at run time
        ccore.run(binary, Mode.EXACT_INCLUSION, None, None, None, False, windows=[(long, long)])
    soon = response("soon", "", {-1: Cmp("==", x, Const(0))}, {-1: Cmp("==", x, Const(1))}, within=100)
    late = response("late", "", {-1: Cmp("==", x, Const(0))}, {-1: Cmp("==", x, Const(1))}, within=long - 1)
    report = check_timed(None, ts, [soon, late], Limits(), bounds=())
    got = {r.name: r for r in report.results}
    assert got["soon"].holds is False, got["soon"].how
    # past the observer's hour no timed back end measures: undecided, never "within the deadline"
    assert got["late"].holds is None and got["late"].value_ticks is None, got["late"].how
    assert got["late"].lower_ticks == 36_000, got["late"].how


@needs_cc
def test_a_zone_with_every_command_clock_and_eight_episodes_fits_the_core():
    """62 command clocks (the most a zone holds) and eight episodes under way from the start: a
    zone of 70 clocks, which the core's buffers hold; the search runs to its state limit."""
    from gaitnet.verify.properties.language import bound
    from gaitnet.verify.timed.modes import Mode
    variables = tuple(Variable(f"v{i}", 2, 0, "p") for i in range(62))
    commands = tuple(Command(f"flip{i}", "p", BEHAVIOR, Cmp("==", Var(i, f"v{i}"), Const(0)), ((i, Const(1)),), 1,
                             None, 3) for i in range(62))
    ts = TransitionSystem(variables, commands, {}, {}, "wide", "none", 10)
    episodes = [bound(f"b{k}", "", {-1: Cmp("==", Var(k, f"v{k}"), Const(0))}).episode for k in range(8)]
    got = ccore.run(ccore.build(ccore.model_source(ts, [], episodes, 500, None)), Mode.EXACT_INCLUSION, 2_000,
                    None, None, False)
    assert got.nodes >= 2_000 and not got.complete
    assert sorted(got.sups) == list(range(8)) and all(value <= 3 for value, _ in got.sups.values())


@needs_cc
@pytest.mark.slow
@settings(max_examples=120, deadline=None, database=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
@given(st.data())
def test_the_compiled_core_decides_a_recurrence_as_the_python_reference(data):
    """``recurs``: the compiled core's lasso search over the full graph, with an edge into a goal state
    as progress, gives the reference's verdict, state count and the same stem and cycle."""
    from gaitnet.verify.explicit.liveness import check_walk_liveness
    ts = data.draw(models())
    goal = data.draw(small_condition(ts))
    reference = check_walk_liveness(ts, set(), goal=goal)
    got = native.walk_liveness(ts, [], goal=goal)
    assert (got.holds, got.states) == (reference.holds, reference.states)
    if reference.holds is False:
        assert got.stem == [c for c, _ in reference.stem[1:]] and got.cycle == [c for c, _ in reference.cycle]
        holds = guard_function(goal)
        assert not any(holds(s) for _, s in reference.cycle)


@needs_cc
@pytest.mark.slow
@settings(max_examples=80, deadline=None, database=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
@given(st.data())
def test_a_timed_recurrence_counterexample_is_a_timed_lasso_that_misses_the_goal(data):
    """The timed core's recurrence: a violation is a run of the timed model (concretized with exact
    delays by the Python reference) whose repeated part never reaches the goal, closes on the state
    it left and takes time, so that it can repeat for ever without Zeno behaviour."""
    from gaitnet.verify.timed.concrete import concretize
    from gaitnet.verify.timed.modes import Mode
    ts = data.draw(models())
    goal = data.draw(small_condition(ts))
    source = ccore.model_source(ts, [], None, 0, None, goal=goal)
    got = _answered(ts, [goal], "timed", lambda: ccore.run(ccore.build(source), Mode.EXACT_EQUALITY, None, None,
                                                           None, False))
    if got is None or got.live is not False:
        return
    stem, cycle = list(got.stem.commands), list(got.cycle or [])
    timed = concretize(ts, stem + cycle)
    assert timed is not None and cycle
    holds = guard_function(goal)
    assert not any(holds(s) for s in timed.states[len(stem) + 1:])
    assert timed.states[len(stem)] == timed.states[-1]
    lap_start = timed.times[len(stem) - 1] if stem else 0
    assert timed.times[-1] > lap_start or any(ts.commands[c].window[0] >= 1 for c in cycle)
