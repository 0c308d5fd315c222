"""What a counterexample trace claims, re-checked: replay shows the run is the model's, and
this module shows the run does what its header says it does.

A byte-identical replay proves a trace is a run of the compiled model; it does
not prove the run violates the property its header names (a claim edited from
``frame-safety`` to ``leg-exclusion`` would replay identically, since the claim
is copied). So ``confirm`` rebuilds the named property on the replayed system
and checks it against the run: an invariant fails in the last state, a
deadlock state has no successor, and a lasso's cycle closes and completes no
step. A claim that does not hold is a ``ReplayMismatch``.
"""

from __future__ import annotations

from dataclasses import dataclass

from ...semantics.errors import ReplayMismatch
from ...semantics.expr import Const, evaluate
from ...semantics.trace import FOUND_BY, Run

from ...network.property_specs import RESERVED_NAMES
from .library import LIBRARY, library_property
from .invariants import invariant
from .selection import COMMAND_LINE_NAME
from .property import PropertyKind

# which kind of run each finder records, as the trace's policy names it
POLICY_OF = {"check": "path", "check --timed": "scripted", "fuzz": "external"}
CLAIM_KEYS = ("violates", "found_by", "invariant", "loop_starts_after_step", "property", "frame_bound_ticks")
TIMED_FRAME_SAFETY = "timed-frame-safety"      # the timed checker's own: a duration, against a frame bound


def _edited(why: str) -> ReplayMismatch:
    return ReplayMismatch(f"the claim {why}", entry="line 1: claim", fix="the trace was edited; re-record it")


@dataclass(frozen=True)
class Claim:
    """What a counterexample trace claims: which property it violates and who found it.

    ``violates`` is a library property's name or, with ``invariant`` True, the text of the
    user's invariant (one or the other, never both: the header then repeats the text under
    ``invariant``, so a reader sees which). ``loop_starts_after_step`` is where a liveness
    counterexample's cycle starts. Nothing else may stand in a claim: every field is either
    recomputed by ``confirm`` or refused when a trace is read.
    """

    violates: str
    found_by: str
    invariant: bool = False
    loop_starts_after_step: int | None = None
    spec: dict | None = None        # a property of the user's language: its text, as the file writes it
    frame_bound: int | None = None  # timed-frame-safety: the ticks of unsafe motion it allows

    def as_dict(self) -> dict:
        out: dict = {"violates": self.violates, "found_by": self.found_by}
        if self.frame_bound is not None:
            out["frame_bound_ticks"] = self.frame_bound
        if self.spec is not None:
            out["property"] = self.spec
        if self.invariant:
            out["invariant"] = self.violates
        if self.loop_starts_after_step is not None:
            out["loop_starts_after_step"] = self.loop_starts_after_step
        return out

    @classmethod
    def of_counterexample(cls, name: str, user_invariants: list[str], found_by: str,
                          loop_start: int | None = None, spec=None) -> "Claim":
        """The claim a counterexample to ``name`` makes: the user's property when ``spec`` (its
        ``PropertySpec``) is given, the user's invariant when ``name`` is one of theirs (and no library
        property of that name), a library property otherwise."""
        if spec is not None:
            return cls(name, found_by, False, loop_start, spec.to_document())
        return cls(name, found_by, name in user_invariants and name not in LIBRARY, loop_start)

    @classmethod
    def of_result(cls, result, bound_ticks: int | None, user_invariants: list[str], found_by: str,
                  spec=None) -> "Claim":
        """The claim of a report's counterexample (a ``PropertyResult``): the timed checker's own
        frame-safety claims a duration against the frame bound its report proved (``bound_ticks``);
        every other property claims as ``of_counterexample`` says."""
        if result.name == TIMED_FRAME_SAFETY:
            return cls(result.name, found_by, frame_bound=bound_ticks)
        return cls.of_counterexample(result.name, user_invariants, found_by, result.loop_start, spec)

    @classmethod
    def parse(cls, raw: object) -> "Claim":
        """The claim of a trace header, checked field by field (``ReplayMismatch`` if edited)."""
        if not isinstance(raw, dict):
            raise _edited("is not a mapping")
        unknown = sorted(str(k) for k in raw if k not in CLAIM_KEYS)
        if unknown:
            raise _edited(f"has fields gaitnet never writes ({', '.join(unknown)[:80]})")
        violates, found_by = raw.get("violates"), raw.get("found_by")
        if not isinstance(violates, str) or not violates:
            raise _edited("names no property")
        if found_by not in FOUND_BY:
            raise _edited(f"says it was found by {str(found_by)[:40]!r}, which is not one of gaitnet's finders")
        text = raw.get("invariant")
        if text is not None and (not isinstance(text, str) or text != violates):
            raise _edited("names one property under 'violates' and another under 'invariant'")
        if text is not None and violates in RESERVED_NAMES:
            raise _edited(f"names the library's {violates} as an invariant's text")
        spec = raw.get("property")
        if spec is not None:
            if text is not None or not isinstance(spec, dict) or spec.get("name") != violates:
                raise _edited("names one property under 'violates' and another under 'property'")
            if violates in RESERVED_NAMES:
                raise _edited(f"names the library's {violates} but carries a text of the user's language "
                              "(a library property's meaning is the library's, never a trace's)")
        elif violates == TIMED_FRAME_SAFETY:
            bound = raw.get("frame_bound_ticks")
            if isinstance(bound, bool) or not isinstance(bound, int) or bound < 0 or text is not None:
                raise _edited("names timed-frame-safety without the frame bound it was checked against")
        elif text is None and violates not in LIBRARY:
            raise _edited(f"names {violates[:60]!r}, which is no property gaitnet knows")
        if raw.get("frame_bound_ticks") is not None and violates != TIMED_FRAME_SAFETY:
            raise _edited("gives a frame bound to a property that has none")
        loop = raw.get("loop_starts_after_step")
        if loop is not None and (isinstance(loop, bool) or not isinstance(loop, int)):
            raise _edited("gives a cycle start that is not a whole step number")
        return cls(violates, found_by, text is not None, loop, spec, raw.get("frame_bound_ticks"))


def confirm(network, run: Run, claim: dict | Claim, step_commands: set[int], policy: str | None = None) -> str:
    """Check ``claim`` against the replayed ``run``; return one line saying what was confirmed.

    The property is rebuilt from the network (the library's, or the invariant's text), never
    taken from the trace; ``policy`` (the header's policy name) must be the kind of run the
    claimed finder records."""
    claim = claim if isinstance(claim, Claim) else Claim.parse(claim)
    ts = run.system
    name = claim.violates
    if claim.violates == TIMED_FRAME_SAFETY:
        if policy is not None and POLICY_OF.get(claim.found_by) != policy:
            raise _edited(f"says it was found by {claim.found_by}, whose runs are not {policy} runs")
        return _confirm_unsafe_motion(network, run, claim.frame_bound)
    if claim.spec is not None:
        _same_text_as_named(claim, network)
        prop = _users(claim.spec, network, ts)
    else:
        prop = invariant(name, network, ts, name=name) if claim.invariant else library_property(name, network, ts)
    if policy is not None and POLICY_OF.get(claim.found_by) != policy:
        raise _edited(f"says it was found by {claim.found_by}, whose runs are not {policy} runs")
    final = run.result.state
    wrong = lambda why: ReplayMismatch(f"the trace claims a counterexample to {name}, but {why}",
                                       entry="line 1: claim", fix="the trace was edited; re-record it")
    if prop.kind == PropertyKind.LEADS_TO:
        return _confirm_unanswered(prop, run, claim.loop_starts_after_step, wrong)
    if claim.loop_starts_after_step is not None and prop.kind != PropertyKind.LIVENESS:
        raise wrong("a cycle start belongs to a liveness counterexample only")
    if claim.loop_starts_after_step is None and prop.kind == PropertyKind.LIVENESS:
        raise wrong("it does not say where its cycle starts (a liveness counterexample is a stem and a cycle)")
    if prop.kind == PropertyKind.DEADLOCK:
        if ts.successors(final):
            raise wrong("its last state has successors (it is not a deadlock)")
        return f"its last state has no successor: {name} fails"
    if prop.kind == PropertyKind.LIVENESS:
        start = claim.loop_starts_after_step
        states = run.states
        if states is None or not 0 <= start < len(states) - 1:
            raise wrong("it does not say where its cycle starts")
        if states[start] != states[-1]:
            raise wrong(f"the state after step {start} is not its last state (no cycle)")
        if prop.goal is not None:
            if any(evaluate(prop.goal, s) for s in states[start + 1:]):
                raise wrong("a state of its cycle satisfies what must recur")
            return (f"steps {start + 1}..{len(states) - 1} form a cycle in no state of which it holds: {name} "
                    "fails (the cycle's weak fairness is the checker's verdict, not re-checked here)")
        commands = [ts.command_index[line["transition"]] for line in _event_lines(run)][start:]
        if any(c in step_commands for c in commands):
            raise wrong("its cycle completes a step")
        return (f"steps {start + 1}..{len(states) - 1} form a cycle that completes no step: {name} fails "
                "(the cycle's weak fairness is the checker's verdict, not re-checked here)")
    if prop.expr is None:
        raise wrong("it has no expression to re-check")
    if isinstance(prop.expr, Const):
        raise wrong("its property is a constant, which no run is a counterexample to")
    if evaluate(prop.expr, final):
        raise wrong("the property holds in its last state")
    return f"its last state violates {name}"


def _same_text_as_named(claim: Claim, network) -> None:
    """A claimed property of the file must carry the file's text for that name, word for word; one
    of the command line's carries its own text, under a name of the command line's form and kind."""
    own = {spec.name: spec for spec in network.properties}
    named = own.get(claim.violates)
    if named is not None:
        if named.to_document() != claim.spec:
            raise _edited(f"names the file's property {claim.violates} but carries another text than the file's")
        return
    form = COMMAND_LINE_NAME.match(claim.violates)
    if form is None or form.group("kind") not in claim.spec:
        raise _edited(f"names {claim.violates[:60]!r}, which is neither a property of the trace's network nor "
                      "one of the command line's (always-N, never-N, response-N, bound-N) of its kind")


def _event_lines(run: Run) -> list[dict]:
    import json
    return [json.loads(line) for line in run.lines[1:-1]]


def _users(spec: dict, network, ts):
    """A claimed property of the user's language, rebuilt from its text (a malformed text is an edit)."""
    from ...network.errors import NetworkError
    from ...network.property_specs import parse_entry
    from ...semantics.errors import SemanticsError
    from .language import from_spec
    try:
        return from_spec(parse_entry(spec, 0), network, ts)
    except (NetworkError, SemanticsError) as err:
        raise _edited(f"carries a property that does not read: {err}") from None


def _confirm_unanswered(prop, run: Run, loop: int | None, wrong) -> str:
    """A response's counterexample: a trigger, then no answer to the end of the run, and either a
    wait longer than the deadline (timed), a cycle that closes (a lasso) or a dead end."""
    ts = run.system
    states, times, end = _timeline(run)
    episode = prop.episode
    best = episode.began(states)
    if best is None:
        raise wrong("no trigger stays unanswered to its end")
    begin, tag = best
    leg = f" (leg {tag - 1})" if tag > 0 else ""
    if loop is not None:
        if not begin <= loop < len(states) - 1 or states[loop] != states[-1]:
            raise wrong(f"the state after step {loop} is not its last state, or the trigger comes after it")
        return (f"the trigger{leg} after step {begin} is never answered: steps {loop + 1}..{len(states) - 1} "
                f"repeat forever without it (the cycle's weak fairness is the checker's verdict, not re-checked here)")
    if prop.within is not None and end is not None and end - times[begin] > prop.within:
        return (f"the trigger{leg} at t={times[begin]} is not answered by the end, t={end}: a wait of "
                f"{end - times[begin]} ticks, more than the {prop.within} its deadline allows")
    if not ts.successors(states[-1]):
        return f"the trigger{leg} after step {begin} is never answered: the run ends where nothing can happen"
    raise wrong("its trigger is answered, or within the deadline")


def _timeline(run: Run) -> tuple[list, list[int], int | None]:
    """The replayed run's states, the time each began, and the time the run ended."""
    ts = run.system
    events = _event_lines(run)
    states = [ts.initial]
    for line in events:
        states.append(ts.effects[ts.command_index[line["transition"]]](states[-1]))
    return states, [0] + [int(line.get("t", 0)) for line in events], json_end(run)


def _confirm_unsafe_motion(network, run: Run, frame_bound: int) -> str:
    """timed-frame-safety's counterexample: frame-safety's hazard (the body driven while a supporting
    foot is unloaded or a free foot freeing) holds without a break for longer than the frame bound."""
    from ...semantics.expr import not_
    from .library import frame_safety
    hazard = not_(frame_safety(network, run.system))
    states, times, end = _timeline(run)
    if end is None or not evaluate(hazard, states[-1]):
        raise ReplayMismatch("the trace claims a counterexample to timed-frame-safety, but its last state is "
                             "not unsafe motion", entry="line 1: claim", fix="the trace was edited; re-record it")
    from .episode import WHOLE_ROBOT, Episode
    first = Episode("unsafe-motion", "", {WHOLE_ROBOT: hazard}).began(states)[0]
    lasted = end - times[first]
    if lasted <= frame_bound:
        raise ReplayMismatch(f"the trace claims a counterexample to timed-frame-safety, but its unsafe motion lasts "
                             f"{lasted} ticks, within the frame bound of {frame_bound}", entry="line 1: claim",
                             fix="the trace was edited; re-record it")
    return (f"the body is driven on an unloaded or freeing foot from t={times[first]} to t={end}: {lasted} ticks, "
            f"more than the frame bound of {frame_bound}: timed-frame-safety fails")


def json_end(run: Run) -> int | None:
    """The time a run ended at (its trace's last line)."""
    import json
    last = json.loads(run.lines[-1]).get("end", {})
    return last.get("t") if isinstance(last.get("t"), int) else None
