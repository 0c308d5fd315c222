"""The property language: a ``PropertySpec`` (file or command line) as a checkable ``Property``.

``always`` and ``never`` are invariants, decided by every checker. ``response`` is
a leads-to with an optional deadline: the timed checker measures the longest wait
from its trigger to its answer with an observer clock and compares it with the
deadline; the untimed breadth-first checker decides "eventually, under weak
fairness" on the full graph (the deadline needs clocks). ``bound`` is a sup the
timed checker computes. The built-in bounds (``bump-clear``, ``unsafe-motion``,
``slip-stop``) are made by the same two constructors, ``response`` and ``bound``,
from the library's expressions, so a user's text and a built-in share one meaning.

``[*]`` in an expression is each leg in turn: an ``always``/``never`` becomes the
conjunction over the legs, a ``response`` or ``bound`` one episode per leg (the
worst leg's wait is the answer).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Mapping, Sequence

from ...network import Network
from ...network.property_specs import EACH_LEG, PropertySpec, SpecKind
from ...semantics.expr import Expr, and_, not_
from ...semantics.system import TransitionSystem
from .episode import WHOLE_ROBOT, Episode
from .invariants import expression
from .property import Property, PropertyError, PropertyKind

LEVEL = "user"


def per_leg(text: str, network: Network, ts: TransitionSystem, entry: str) -> dict[int, Expr]:
    """The expression for each tag: the whole robot's, or one per leg where it says ``[*]``."""
    if EACH_LEG not in text:
        return {WHOLE_ROBOT: expression(text, ts, entry)}
    legs = network.robot.legs
    if not legs:
        raise PropertyError("'[*]' stands for each leg, and the network has none", entry=entry,
                            fix="write the leg's number, or give the robot frames with legs")
    return {leg + 1: expression(text.replace(EACH_LEG, f"[{leg}]"), ts, f"{entry}, leg {leg}") for leg in legs}


def response(name: str, doc: str, trigger: Mapping[int, Expr], answer: Mapping[int, Expr],
             within: int | None = None, source: str = "", speed: float | None = None) -> Property:
    """Every state where ``trigger`` holds is followed by one where ``answer`` holds (within
    ``within`` ticks): a leads-to, measured as the episode "triggered, not yet answered"."""
    episode = Episode(name, doc, dict(trigger), branch=len(trigger) > 1, speed=speed, until=dict(answer))
    return Property(name, doc, None, kind=PropertyKind.LEADS_TO, level=LEVEL, episode=episode, within=within, source=source,
                    symmetric=False)


def bound(name: str, doc: str, during: Mapping[int, Expr], after: Sequence[int] = (), source: str = "",
          speed: float | None = None, level: str = LEVEL) -> Property:
    """The sup of how long ``during`` holds without a break (from one of ``after``'s firings, if given)."""
    episode = Episode(name, doc, dict(during), tuple(after), branch=len(during) > 1, speed=speed)
    return Property(name, doc, None, kind=PropertyKind.BOUND, level=level, episode=episode, source=source, symmetric=False)


def fault_commands(ts: TransitionSystem, kinds: Sequence[str], entry: str) -> tuple[int, ...]:
    """The fault commands of the named kinds (a kind the plant has no fault of is an error)."""
    known = sorted({c.fault[0] for c in ts.commands if c.fault})
    for kind in kinds:
        if kind not in known:
            raise PropertyError(f"no fault of kind '{kind}' in this model", entry=entry,
                                fix=f"name one of {', '.join(known)}" if known else
                                "give a fault budget (--faults 1) and the kind in --fault-kinds")
    return tuple(i for i, c in enumerate(ts.commands) if c.fault and c.fault[0] in kinds)


def from_spec(spec: PropertySpec, network: Network, ts: TransitionSystem, taken: Sequence[str] = ()) -> Property:
    """A spec as a property of the compiled system ``ts``; names are resolved here."""
    return replace(_from_spec(spec, network, ts, taken), spec=spec)


def _from_spec(spec: PropertySpec, network: Network, ts: TransitionSystem, taken: Sequence[str]) -> Property:
    entry = spec.entry or spec.name
    if spec.name in taken:
        raise PropertyError(f"'{spec.name}' is the name of a built-in property or bound", entry=entry,
                            fix="give your property a name of its own")
    words = spec.doc or f"{spec.kind}: {spec.as_text()}"

    def at(field: str) -> str:          # a file's entry names the field; an option is its own entry
        return entry if entry.startswith("--") else f"{entry}.{field}"

    if spec.kind in (SpecKind.ALWAYS, SpecKind.NEVER):
        parts = per_leg(spec.expr, network, ts, at(spec.kind))
        body = and_(*parts.values())
        expr = body if spec.kind == SpecKind.ALWAYS else and_(*(not_(e) for e in parts.values()))
        return Property(spec.name, words, expr, level=LEVEL, source=entry, symmetric=False)
    if spec.kind == SpecKind.RESPONSE:
        trigger = per_leg(spec.when, network, ts, at("response.when"))
        answer = per_leg(spec.then, network, ts, at("response.then"))
        if set(trigger) != set(answer):
            answer = {tag: answer.get(tag, answer.get(WHOLE_ROBOT)) for tag in trigger} \
                if WHOLE_ROBOT in answer else answer
            if set(trigger) != set(answer):
                raise PropertyError("'when' and 'then' must both say [*] or both name the whole robot",
                                    entry=entry, fix="write [*] in 'when' (and in 'then' where it is about the leg)")
        within = spec.within.in_ticks(ts.ticks_per_second) if spec.within is not None else None
        return response(spec.name, words, trigger, answer, within, entry)
    if spec.kind == SpecKind.BOUND:
        during = per_leg(spec.expr, network, ts, at("bound.while"))
        if spec.after and not any(c.fault for c in ts.commands):
            # no fault can strike (budget 0): the measure never starts, as the built-in slip-stop's
            return Property(spec.name, words, None, kind=PropertyKind.BOUND, level=LEVEL, source=entry, symmetric=False)
        after = fault_commands(ts, spec.after, at("bound.after")) if spec.after else ()
        return bound(spec.name, words, during, after, entry)
    if spec.kind == SpecKind.RECURS:
        parts = per_leg(spec.expr, network, ts, at("recurs"))
        if WHOLE_ROBOT not in parts:
            raise PropertyError("a recurrence is about the whole robot: [*] would ask each leg's in turn",
                                entry=at("recurs"), fix="name the legs, e.g. recurs: \"leg.h[0] > 0\"")
        return Property(spec.name, words, None, kind=PropertyKind.LIVENESS, level=LEVEL, source=entry, symmetric=False,
                        goal=parts[WHOLE_ROBOT])
    raise PropertyError(f"unknown property kind '{spec.kind}'", entry=entry,
                        fix="use always, never, response, bound or recurs")
