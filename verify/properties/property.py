"""A property: an expression every reachable state must satisfy, or a structural check,
with the situation it is about (so that "never arises" is reported as vacuous)."""

from __future__ import annotations

import enum
from dataclasses import dataclass

from ...semantics.errors import SemanticsError
from ...semantics.expr import Const, Expr
from ...network.property_specs import PropertySpec
from .episode import Episode


class PropertyKind(enum.StrEnum):
    """What a property asks, which decides which search can answer it."""

    INVARIANT = "invariant"      # an expression true in every reachable state
    DEADLOCK = "deadlock"        # every reachable state has a successor
    LIVENESS = "liveness"        # a step (or the goal) recurs on every fair run
    RESPONSE = "response"        # the library's bump-response: an invariant with a worst-case time
    LEADS_TO = "leads-to"        # every trigger is answered (within a deadline, in the timed model)
    BOUND = "bound"              # a sup of how long an episode lasts (timed only)


@dataclass(frozen=True)
class Property:
    """An invariant (``expr`` must hold in every reachable state), or a structural check.

    ``antecedent`` is the situation the property is about (the frame commanded to move, a
    leg bumped, a leg raised): a property whose antecedent is never reached, or whose
    expression folds to a constant, is *vacuous*, a verdict of its own, never "holds".
    ``level`` says what it speaks of: ``physical`` properties read only the plant's
    variables and the actuator commands; ``controller`` ones also read the behaviors'
    states and signals, so they state what the controller believes.
    """

    name: str
    doc: str
    expr: Expr | None = None       # None for structural properties (no-deadlock, walk-liveness)
    symmetric: bool = True         # invariant under swapping legs within a frame and the frames
    kind: PropertyKind = PropertyKind.INVARIANT
    antecedent: Expr | None = None
    level: str = "controller"      # physical, controller or structural
    needs: str = ""                # what the network must have for the property to say anything
    about: str = ""                # the antecedent in words ("a frame commanded to move")
    episode: Episode | None = None  # leads-to and bound: what the observer clock measures
    within: int | None = None      # leads-to: the deadline in ticks (None: eventually)
    source: str = ""               # where the user wrote it ("properties[2] (bump-clear)", "--response ...")
    spec: PropertySpec | None = None  # the user's text, which a counterexample's claim carries
    goal: Expr | None = None       # liveness: the state that must recur (None: a step, walk-liveness)

    def constant_reason(self) -> str | None:
        """Why the property is vacuous before any search, or None: its expression is a constant."""
        if self.expr is None or not isinstance(self.expr, Const):
            return None
        if self.expr.value:
            return "its expression is the constant true" + (f": {self.needs}" if self.needs else "")
        return None


class PropertyError(SemanticsError):
    """An unknown property name or an invariant that does not parse."""
