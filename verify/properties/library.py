"""The property library: the named properties, built for any network from its roles.

A property here is a state invariant written in the IR of ``semantics.expr``
over the compiled system's variables and observables, so the checker, the
fuzzer, the co-simulation's monitors and the Promela export all evaluate the
same expression. ``no-deadlock`` is structural (every reachable state has a
successor) and is decided by the checker itself. Each entry finds what it speaks
of by the roles the network's behaviors play, never by Dante II's names, so a
network without a role makes the property vacuous rather than wrong.
docs/properties.md defines every property exactly; the user's own invariants
are in ``invariants``.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass
from typing import Callable

from ...network import Network
from ...network.kinds import NodeKind
from ...plant.framewalker import STROKE
from ...semantics.expr import FALSE, Const, Expr, Var, and_, any_of, cmp, eq, not_, or_
from ...semantics.system import TransitionSystem
from .property import Property, PropertyError, PropertyKind


def observed(ts: TransitionSystem, name: str) -> Expr:
    """An observable or variable as an expression (FALSE where the network lacks it)."""
    if name in ts.index:
        return Var(ts.index[name], name)
    if name in ts.observables:
        return ts.observables[name]
    return FALSE


def behaviors_playing(network: Network, role: str) -> list:
    """The behaviors whose type plays ``role`` (``network.types.ROLES``), in the network's order."""
    return [b for b in network.behaviors() if network.type_of(b.name).role == role]


def _actuators(network: Network, *types: str, leg: int | None = None) -> list:
    return [a for a in network.nodes(NodeKind.ACTUATOR) if network.type_of(a.name).name in types
            and (leg is None or a.leg == leg)]


# --- the plant's vocabulary: actuator commands and the abstract framewalker's variables ----------
def frame_motion(network: Network, ts: TransitionSystem, frame: str) -> Expr:
    """``frame`` really moves: a drive or turn drive is commanded to advance it and is not held at
    the end of its travel (the plant's own ``moves[F]``, the guard of its drive motions)."""
    return observed(ts, f"moves[{frame}]")


def body_motion(network: Network, ts: TransitionSystem) -> Expr:
    """Some frame is commanded to move or turn."""
    return any_of(frame_motion(network, ts, f) for f in network.robot.frames)


def _servo(network: Network, ts: TransitionSystem, leg: int, word: str) -> Expr:
    return any_of(observed(ts, f"commands.{a.name}.{word}") for a in _actuators(network, "leg_servo", leg=leg))


def physical_frame_safety(network: Network, ts: TransitionSystem) -> Expr:
    """No frame is commanded to move while a leg of another (supporting) frame is not loaded, or
    while a leg of the moving frame is in contact or bumped. Plant variables and commands only."""
    frames = network.robot.frames
    hazards = []
    for frame, legs in frames.items():
        support = [leg for other, ls in frames.items() if other != frame for leg in ls]
        bad = or_(*(not_(observed(ts, f"loaded[{leg}]")) for leg in support),
                  *(observed(ts, f"contact[{leg}]") for leg in legs))
        hazards.append(and_(frame_motion(network, ts, frame), bad))
    return not_(any_of(hazards))


def physical_leg_exclusion(network: Network, ts: TransitionSystem) -> Expr:
    """No leg's servo is commanded up and down at once."""
    return and_(*(not_(and_(_servo(network, ts, leg, "up"), _servo(network, ts, leg, "down")))
                  for leg in network.robot.legs))


def _any_servo(network: Network, ts: TransitionSystem, word: str) -> Expr:
    return any_of(_servo(network, ts, leg, word) for leg in network.robot.legs)


def _any_raised(network: Network, ts: TransitionSystem) -> Expr:
    return any_of(cmp(">", observed(ts, f"leg.h[{leg}]"), Const(0)) for leg in network.robot.legs)


# --- the controller's vocabulary: behaviors found by their role ------------------------------------
def frame_safety(network: Network, ts: TransitionSystem) -> Expr:
    motion = body_motion(network, ts)
    hazards = []
    for ff in behaviors_playing(network, "step-reflex"):
        leg = ff.leg
        supporting_unloaded = and_(not_(observed(ts, f"exhibits.{ff.name}")), not_(observed(ts, f"loaded[{leg}]")))
        hazards.append(or_(supporting_unloaded, observed(ts, f"asserts.{ff.name}.freeing")))
    return not_(and_(motion, any_of(hazards)))


def leg_exclusion(network: Network, ts: TransitionSystem) -> Expr:
    clauses = []
    for ff in behaviors_playing(network, "step-reflex"):
        for cf in behaviors_playing(network, "stance-reflex"):
            if cf.leg == ff.leg:
                clauses.append(not_(and_(observed(ts, f"exhibits.{cf.name}"), observed(ts, f"exhibits.{ff.name}"))))
    return and_(*clauses)


def static_stability(network: Network, ts: TransitionSystem) -> Expr:
    planted = []
    for legs in network.robot.frames.values():
        planted.append(and_(*(eq(observed(ts, f"leg.h[{leg}]"), 0) for leg in legs)))
    return any_of(planted)


def _engaged(ts: TransitionSystem, name: str) -> Expr:
    return observed(ts, f"engaged.{name}")


def _at(ts: TransitionSystem, behavior: str, location: str) -> Expr:
    var = ts.index.get(f"loc.{behavior}")
    if var is None:
        return FALSE
    labels = ts.variables[var].labels
    return eq(Var(var, f"loc.{behavior}"), labels.index(location)) if location in labels else FALSE


def gait_order(network: Network, ts: TransitionSystem) -> Expr:
    """The walk cycle's phase token is unique and the recovering frame is the one raise_legs took."""
    phases = []
    for role in ("sit", "raise"):
        phases += [_engaged(ts, b.name) for b in behaviors_playing(network, role)]
    moving = any_of(_engaged(ts, b.name) for role in ("frame-drive", "turn-drive") for b in behaviors_playing(network, role))
    lowering = any_of(_at(ts, b.name, "lowering") for b in behaviors_playing(network, "lower"))
    phases += [or_(moving, lowering)]
    at_most_one = and_(*(not_(and_(a, b)) for k, a in enumerate(phases) for b in phases[k + 1:]))
    # lower_legs acts on the sensed end of the stroke, so it may start in the instant move_frame
    # signals done; before the end of the stroke the two never overlap
    stroke = ts.index.get(STROKE)
    if stroke is not None:
        end = ts.variables[stroke].domain - 1
        var = Var(stroke, STROKE)
        at_end = or_(eq(var, 0), eq(var, end))
        at_most_one = and_(at_most_one, or_(not_(and_(moving, lowering)), at_end))
    frames = list(network.robot.frames)
    alternation = []
    for rl in behaviors_playing(network, "raise"):
        for k, frame in enumerate(frames):
            following = frames[(k + 1) % len(frames)]
            took = or_(_at(ts, rl.name, f"raising_{frame}"), _at(ts, rl.name, f"idle_{following}"))
            legs = network.robot.frames[frame]
            engaged = any_of(_engaged(ts, ff.name) for ff in behaviors_playing(network, "step-reflex") if ff.leg in legs)
            alternation.append(or_(not_(engaged), took))
    return and_(at_most_one, *alternation)


def bump_response(network: Network, ts: TransitionSystem) -> Expr:
    """In the state a recovering leg is bumped, its free foot is freeing, the leg is commanded up
    and the body is not commanded to move: the reaction starts at once."""
    motion = body_motion(network, ts)
    clauses = []
    for ff in behaviors_playing(network, "step-reflex"):
        up = _servo(network, ts, ff.leg, "up")
        clauses.append(or_(not_(_bumped(ts, ff)), and_(observed(ts, f"asserts.{ff.name}.freeing"), up, not_(motion))))
    return and_(*clauses)


def _bumped(ts: TransitionSystem, ff) -> Expr:
    """Step reflex ``ff``'s leg is bumped while it exhibits."""
    return and_(eq(observed(ts, f"leg.bump[{ff.leg}]"), 1), observed(ts, f"exhibits.{ff.name}"))


def _bumped_while_stepping(network: Network, ts: TransitionSystem) -> Expr:
    return any_of(_bumped(ts, ff) for ff in behaviors_playing(network, "step-reflex"))


def _stepping(network: Network, ts: TransitionSystem) -> Expr:
    return any_of(observed(ts, f"exhibits.{ff.name}") for ff in behaviors_playing(network, "step-reflex"))


def _raising(network: Network, ts: TransitionSystem) -> Expr:
    return any_of(_engaged(ts, b.name) for b in behaviors_playing(network, "raise"))


Builder = Callable[[Network, TransitionSystem], Expr]


@dataclass(frozen=True)
class Entry:
    """A library property: its meaning, its expression, the situation it is about, its level."""

    doc: str
    build: Builder | None
    antecedent: Builder | None = None
    level: str = "controller"
    needs: str = ""
    about: str = ""


MOTION = "the network commands no frame motion (no actuator of type drive or turn_drive moves a frame)"
LIBRARY: dict[str, Entry] = {
    "physical-frame-safety": Entry(
        "no frame is commanded to move or turn while a leg of the other frame is not loaded, or a leg of the "
        "moving frame is in contact or bumped (plant variables and actuator commands only)",
        physical_frame_safety, body_motion, "physical", MOTION, "a frame commanded to move"),
    "physical-leg-exclusion": Entry("no leg's servo is commanded up and down at once", physical_leg_exclusion,
                                    lambda n, ts: _any_servo(n, ts, "up"), "physical",
                                    "no leg servo is ever commanded up", "a leg servo commanded up"),
    "static-stability": Entry("at every moment some frame has all its legs down (none raised)", static_stability,
                              _any_raised, "physical", "no leg is ever raised", "a leg raised"),
    "frame-safety": Entry("the controller never commands frame motion while it believes a supporting foot unloaded "
                          "or a step reflex is freeing its leg", frame_safety, body_motion, "controller",
                          "no behavior plays the role step-reflex, or " + MOTION, "a frame commanded to move"),
    "leg-exclusion": Entry("a leg's stance reflex and step reflex never exhibit at once", leg_exclusion,
                           _stepping, "controller", "no leg has both a stance-reflex and a step-reflex behavior",
                           "a step reflex exhibiting"),
    "gait-order": Entry("one walk phase at a time (sit, raise, move/turn, lower), and the recovering frame is "
                        "the one raise_legs took, alternating", gait_order, _raising, "controller",
                        "no behaviors play the roles sit, raise, frame-drive, lower and step-reflex",
                        "raise engaged"),
    "no-deadlock": Entry("every reachable state has a successor", None, level="structural"),
    "walk-liveness": Entry("under weak fairness and finitely many faults, steps complete infinitely often", None,
                           level="structural"),
    "bump-response": Entry("a bumped recovering leg is commanded up and the body paused in the same state; "
                           "the worst-case time to clear the bump is reported", bump_response,
                           _bumped_while_stepping, "controller", "no behavior plays the role step-reflex",
                           "a leg bumped while its step reflex exhibits"),
}
KINDS = {"no-deadlock": PropertyKind.DEADLOCK, "walk-liveness": PropertyKind.LIVENESS,
         "bump-response": PropertyKind.RESPONSE}
DEFAULT = ("physical-frame-safety", "physical-leg-exclusion", "static-stability", "frame-safety", "leg-exclusion",
           "gait-order", "no-deadlock", "walk-liveness", "bump-response")


def library_property(name: str, network: Network, ts: TransitionSystem) -> Property:
    if name not in LIBRARY:
        close = difflib.get_close_matches(name, list(LIBRARY), n=1)
        raise PropertyError(f"unknown property '{name}'", entry="--property",
                            fix=(f"did you mean '{close[0]}'? " if close else "") +
                            f"known: {', '.join(LIBRARY)}; or write --invariant 'EXPR'")
    entry = LIBRARY[name]
    return Property(name, entry.doc, None if entry.build is None else entry.build(network, ts),
                    kind=KINDS.get(name, PropertyKind.INVARIANT),
                    antecedent=None if entry.antecedent is None else entry.antecedent(network, ts),
                    level=entry.level, needs=entry.needs, about=entry.about)


