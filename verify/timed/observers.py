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

from dataclasses import dataclass
from typing import Mapping

from ...network import Network
from ...semantics.expr import Expr, Var, eq, not_
from ...semantics.system import TransitionSystem
from ..properties.library import behaviors_playing, body_motion, frame_safety

from .zone_graph import Observer


BOUND_NAMES = ("bump-clear", "unsafe-motion", "slip-stop")     # every bound ``episodes`` can define


@dataclass(frozen=True)
class Episode:
    name: str
    doc: str
    during: Mapping[int, Expr]        # tag -> predicate (tag -1: the whole robot; leg + 1: one leg)
    after: tuple[int, ...] = ()       # commands that begin an episode (empty: the predicate rising)
    branch: bool = False
    speed: float | None = None        # metres a second of the motion the episode measures, if any

    def observer(self, ts: TransitionSystem, cap: int) -> Observer:
        from ...semantics.expr import guard_function
        tests = {tag: guard_function(e, f"{self.name}[{tag}]") for tag, e in self.during.items()}
        after = frozenset(self.after)

        def start(before: tuple, command: int, now: tuple) -> list[int]:
            out = []
            for tag, test in tests.items():
                if after:
                    if command in after and test(now):
                        out.append(tag)
                elif test(now) and not test(before):
                    out.append(tag)
            return out

        def ends(tag: int, now: tuple) -> bool:
            return not tests[tag](now)

        return Observer(self.name, start, ends, self.branch, cap)


def hazard(network: Network, ts: TransitionSystem) -> Expr:
    """The frame-safety hazard: the body is commanded to move while a supporting foot is
    unloaded or a free foot is freeing (the negation of frame-safety's invariant)."""
    return not_(frame_safety(network, ts))


def episodes(network: Network, ts: TransitionSystem) -> dict[str, Episode]:
    """The built-in bounds for a network whose plant is the abstract framewalker."""
    out: dict[str, Episode] = {}
    legs = network.robot.legs
    bumps = {leg + 1: eq(Var(var, ts.variables[var].name), 1) for leg, var, _ in sorted(ts.facts.bumps) if leg in legs}
    if bumps and any(c.fault and c.fault[0] == "bump" for c in ts.commands):
        out["bump-clear"] = Episode("bump-clear", "worst time from a bump to the leg clearing it", bumps,
                                    branch=True)
    speed = None
    for mf in behaviors_playing(network, "frame-drive"):
        speed = float(network.params_of(mf.name).get("speed", 0.019))
    out["unsafe-motion"] = Episode(
        "unsafe-motion", "longest time the body is commanded to move while a supporting foot is unloaded "
        "or a free foot is freeing", {-1: hazard(network, ts)}, speed=speed)
    slips = tuple(i for i, c in enumerate(ts.commands) if c.fault and c.fault[0] in ("slip", "crumble"))
    if slips:
        out["slip-stop"] = Episode("slip-stop", "worst time from a slip (or crumble) under a moving body to "
                                   "the drive stopping", {-1: body_motion(network, ts)}, after=slips, speed=speed)
    return out
