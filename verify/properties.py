"""Named properties and the user's own invariants.

A property here is a state invariant written in the IR of ``semantics.expr``
over the compiled system's variables and observables, so the checker, the
fuzzer, the co-simulation's monitors and the Promela export all evaluate the
same expression. ``no-deadlock`` is structural (every reachable state has a
successor) and is decided by the checker itself.

Users write invariants in the condition language of docs/semantics.md; names
are the system's variables (``leg.h[3]``, ``engaged.raise_legs``) and
observables (``exhibits.move_frame``, ``loaded[3]``, ``commands.drive.advance_inner``),
and ``at(BEHAVIOR, LOCATION)`` tests a behavior's location. Text is parsed,
never evaluated. docs/properties.md defines every property exactly.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass
from typing import Callable

from network import Network
from semantics.condition import parse_condition
from semantics.errors import SemanticsError
from semantics.expr import FALSE, Expr, Var, and_, any_of, eq, not_, or_
from semantics.system import TransitionSystem


@dataclass(frozen=True)
class Property:
    """An invariant (``expr`` must hold in every reachable state), or a structural check."""

    name: str
    doc: str
    expr: Expr | None = None       # None for structural properties (no-deadlock, walk-liveness)
    symmetric: bool = True         # invariant under swapping legs within a frame and the frames
    kind: str = "invariant"        # invariant, deadlock, liveness or response


class PropertyError(SemanticsError):
    """An unknown property name or an invariant that does not parse."""


def _obs(ts: TransitionSystem, name: str) -> Expr:
    """An observable or variable as an expression (FALSE where the network lacks it)."""
    if name in ts.index:
        return Var(ts.index[name], name)
    if name in ts.observables:
        return ts.observables[name]
    return FALSE


def _behaviors(network: Network, type_name: str) -> list:
    return [b for b in network.behaviors() if b.type == type_name]


def body_motion(ts: TransitionSystem) -> Expr:
    """Some behavior commands the drive or the turn drive to move a frame."""
    return any_of(e for n, e in ts.observables.items()
                  if n.startswith(("commands.drive.advance_", "commands.turn_drive.advance_")))


def frame_safety(network: Network, ts: TransitionSystem) -> Expr:
    motion = body_motion(ts)
    hazards = []
    for ff in _behaviors(network, "free_foot"):
        leg = ff.leg
        supporting_unloaded = and_(not_(_obs(ts, f"exhibits.{ff.name}")), not_(_obs(ts, f"loaded[{leg}]")))
        hazards.append(or_(supporting_unloaded, _obs(ts, f"asserts.{ff.name}.freeing")))
    return not_(and_(motion, any_of(hazards)))


def leg_exclusion(network: Network, ts: TransitionSystem) -> Expr:
    clauses = []
    for ff in _behaviors(network, "free_foot"):
        for cf in _behaviors(network, "contact_foot"):
            if cf.leg == ff.leg:
                clauses.append(not_(and_(_obs(ts, f"exhibits.{cf.name}"), _obs(ts, f"exhibits.{ff.name}"))))
    return and_(*clauses)


def static_stability(network: Network, ts: TransitionSystem) -> Expr:
    planted = []
    for legs in network.robot.frames.values():
        planted.append(and_(*(eq(_obs(ts, f"leg.h[{leg}]"), 0) for leg in legs)))
    return any_of(planted)


def _engaged(ts: TransitionSystem, name: str) -> Expr:
    return _obs(ts, f"engaged.{name}")


def _at(ts: TransitionSystem, behavior: str, location: str) -> Expr:
    var = ts.index.get(f"loc.{behavior}")
    if var is None:
        return FALSE
    labels = ts.variables[var].labels
    return eq(Var(var, f"loc.{behavior}"), labels.index(location)) if location in labels else FALSE


def gait_order(network: Network, ts: TransitionSystem) -> Expr:
    """The walk cycle's phase token is unique and the recovering frame is the one raise_legs took."""
    phases = []
    for kind in ("sit_still", "raise_legs"):
        phases += [_engaged(ts, b.name) for b in _behaviors(network, kind)]
    moving = any_of(_engaged(ts, b.name) for kind in ("move_frame", "turn_frame") for b in _behaviors(network, kind))
    lowering = any_of(_at(ts, b.name, "lowering") for b in _behaviors(network, "lower_legs"))
    phases += [or_(moving, lowering)]
    at_most_one = and_(*(not_(and_(a, b)) for k, a in enumerate(phases) for b in phases[k + 1:]))
    # lower_legs acts on the sensed end of the stroke, so it may start in the instant move_frame
    # signals done; before the end of the stroke the two never overlap
    stroke = ts.index.get("frame.stroke")
    if stroke is not None:
        end = ts.variables[stroke].domain - 1
        var = Var(stroke, "frame.stroke")
        at_end = or_(eq(var, 0), eq(var, end))
        at_most_one = and_(at_most_one, or_(not_(and_(moving, lowering)), at_end))
    frames = list(network.robot.frames)
    alternation = []
    for rl in _behaviors(network, "raise_legs"):
        for k, frame in enumerate(frames):
            following = frames[(k + 1) % len(frames)]
            took = or_(_at(ts, rl.name, f"raising_{frame}"), _at(ts, rl.name, f"idle_{following}"))
            legs = network.robot.frames[frame]
            engaged = any_of(_engaged(ts, ff.name) for ff in _behaviors(network, "free_foot") if ff.leg in legs)
            alternation.append(or_(not_(engaged), took))
    return and_(at_most_one, *alternation)


def bump_response(network: Network, ts: TransitionSystem) -> Expr:
    """In the state a recovering leg is bumped, its free foot is freeing, the leg is commanded up
    and the body is not commanded to move: the reaction starts at once."""
    motion = body_motion(ts)
    clauses = []
    for ff in _behaviors(network, "free_foot"):
        leg = ff.leg
        bumped = and_(eq(_obs(ts, f"leg.bump[{leg}]"), 1), _obs(ts, f"exhibits.{ff.name}"))
        up = any_of(e for n, e in ts.observables.items() if n.startswith("commands.") and n.endswith(".up")
                    and f"[{leg}]." in n)
        clauses.append(or_(not_(bumped), and_(_obs(ts, f"asserts.{ff.name}.freeing"), up, not_(motion))))
    return and_(*clauses)


LIBRARY: dict[str, tuple[str, Callable[[Network, TransitionSystem], Expr] | None]] = {
    "frame-safety": ("the frame is never moved or turned while a supporting foot is unloaded "
                     "or a free foot is freeing", frame_safety),
    "leg-exclusion": ("contact_foot[i] and free_foot[i] never exhibit at once", leg_exclusion),
    "static-stability": ("at every moment some frame has all its legs down (none raised)", static_stability),
    "gait-order": ("one walk phase at a time (sit, raise, move/turn, lower), and the recovering frame is "
                   "the one raise_legs took, alternating", gait_order),
    "no-deadlock": ("every reachable state has a successor", None),
    "walk-liveness": ("under weak fairness and finitely many faults, steps complete infinitely often", None),
    "bump-response": ("a bumped recovering leg is commanded up and the body paused in the same state; "
                      "the worst-case time to clear the bump is reported", bump_response),
}
KINDS = {"no-deadlock": "deadlock", "walk-liveness": "liveness", "bump-response": "response"}
DEFAULT = ("frame-safety", "leg-exclusion", "static-stability", "gait-order", "no-deadlock",
           "walk-liveness", "bump-response")


def library_property(name: str, network: Network, ts: TransitionSystem) -> Property:
    if name not in LIBRARY:
        close = difflib.get_close_matches(name, list(LIBRARY), n=1)
        raise PropertyError(f"unknown property '{name}'", entry="--property",
                            fix=(f"did you mean '{close[0]}'? " if close else "") +
                            f"known: {', '.join(LIBRARY)}; or write --invariant 'EXPR'")
    doc, build = LIBRARY[name]
    return Property(name, doc, None if build is None else build(network, ts), kind=KINDS.get(name, "invariant"))


def invariant(text: str, network: Network, ts: TransitionSystem, name: str | None = None) -> Property:
    """A user invariant in the condition language over variables and observables."""
    locations = {v.name[4:]: v for v in ts.variables if v.name.startswith("loc.")}

    def resolve(ident: str, args: tuple[str, ...]) -> Expr:
        if ident == "at" and len(args) == 2:
            var = locations.get(args[0])
            if var is None or args[1] not in var.labels:
                raise KeyError("at(B, L) needs a behavior with locations and one of its locations")
            return eq(Var(ts.index[var.name], var.name), var.labels.index(args[1]))
        if args:
            raise KeyError("only at(BEHAVIOR, LOCATION) takes arguments")
        if ident in ts.index:
            return Var(ts.index[ident], ident)
        if ident in ts.observables:
            return ts.observables[ident]
        close = difflib.get_close_matches(ident, list(ts.index) + list(ts.observables), n=1)
        raise KeyError(f"did you mean '{close[0]}'?" if close else "see gaitnet check --list-names")

    expr = parse_condition(text, resolve, entry="--invariant")
    return Property(name or text, f"user invariant: {text}", expr, symmetric=False)


def names_for_invariants(ts: TransitionSystem) -> list[str]:
    return list(ts.index) + [n for n in ts.observables if n not in ts.index]
