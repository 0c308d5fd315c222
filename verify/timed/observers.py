"""The bounds gaitnet computes with clocks, as UPPAAL's ``sup``: what each one measures.

Each bound is an *episode* measured by an observer clock that the search adds to
the zone graph: it starts at 0 when the episode begins and the search records the
largest value it reaches while the episode lasts. An episode is a predicate over
the plant and controller state (``during``) that begins either when it becomes
true or, for ``after`` commands, when one of them fires with the predicate true
after it; it ends when the predicate is false. Per-leg episodes may overlap (two
legs bumped at once); the search then branches on which one to watch, so each is
measured. docs/properties.md defines every bound in words.
"""

from __future__ import annotations

from ...network import Network
from ...semantics.expr import Expr, Var, eq, not_
from ...semantics.system import TransitionSystem
from ..properties.episode import WHOLE_ROBOT, Episode
from ..properties.language import bound
from ..properties.library import behaviors_playing, body_motion, frame_safety

from .zone_graph import Observer


BOUND_NAMES = ("bump-clear", "unsafe-motion", "slip-stop")     # every bound ``episodes`` can define


def observer(episode: Episode, ts: TransitionSystem, cap: int) -> Observer:
    """The Python search's observer for ``episode`` (the compiled core generates the same tests)."""
    from ...semantics.functions import guard_function
    starts = {tag: guard_function(episode.starts(tag), f"{episode.name}[{tag}]") for tag in episode.during}
    ends = {tag: guard_function(episode.ends(tag), f"{episode.name}[{tag}]") for tag in episode.during}
    after = frozenset(episode.after)

    def start(before: tuple, command: int, now: tuple) -> list[int]:
        out = []
        for tag, test in starts.items():
            if after:
                if command in after and test(now):
                    out.append(tag)
            elif test(now) and not test(before):
                out.append(tag)
        return out

    def over(tag: int, now: tuple) -> bool:
        return ends[tag](now)

    def initial(now: tuple) -> list[int]:
        return [] if after else [tag for tag, test in starts.items() if test(now)]

    return Observer(episode.name, start, over, episode.branch, cap, initial)


def hazard(network: Network, ts: TransitionSystem) -> Expr:
    """The frame-safety hazard: the body is commanded to move while a supporting foot is
    unloaded or a free foot is freeing (the negation of frame-safety's invariant)."""
    return not_(frame_safety(network, ts))


def episodes(network: Network, ts: TransitionSystem) -> dict[str, Episode]:
    """The built-in bounds for a network whose plant is the abstract framewalker: each made by the
    property language's ``bound`` from the library's expressions, as a user's ``bound:`` would be."""
    out: dict[str, Episode] = {}
    legs = network.robot.legs
    bumps = {leg + 1: eq(Var(var, ts.variables[var].name), 1) for leg, var, _ in sorted(ts.facts.bumps) if leg in legs}
    if bumps and any(c.fault and c.fault[0] == "bump" for c in ts.commands):
        out["bump-clear"] = _episode(bound("bump-clear", "worst time from a bump to the leg clearing it", bumps))
    speed = None
    for mf in behaviors_playing(network, "frame-drive"):
        speed = float(network.params_of(mf.name).get("speed", 0.019))
    out["unsafe-motion"] = _episode(bound(
        "unsafe-motion", "longest time the body is commanded to move while a supporting foot is unloaded "
        "or a free foot is freeing", {WHOLE_ROBOT: hazard(network, ts)}, speed=speed))
    slips = tuple(i for i, c in enumerate(ts.commands) if c.fault and c.fault[0] in ("slip", "crumble"))
    if slips:
        out["slip-stop"] = _episode(bound("slip-stop", "worst time from a slip (or crumble) under a moving body to "
                                          "the drive stopping", {WHOLE_ROBOT: body_motion(network, ts)}, slips,
                                          speed=speed))
    return out


def _episode(p) -> Episode:
    assert p.episode is not None
    return p.episode
