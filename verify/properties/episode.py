"""An episode: the stretch of a run a bound measures, as a predicate over states.

Every timed measure gaitnet computes (UPPAAL's ``sup``) is the longest episode of
some kind: the built-in ``bump-clear``, ``unsafe-motion`` and ``slip-stop``, a
user's ``bound: {while: P}`` and a user's ``response: {when: P, then: Q}``, whose
episode is "P happened and Q has not come yet". The episode is stated here, in the
IR every back end reads; ``verify.timed`` measures it with an observer clock.

* ``during`` only: the episode is the predicate holding without a break; it
  begins when the predicate becomes true (or, with ``after``, when one of those
  commands fires with it true) and ends when it is false.
* ``until`` (a response): the episode begins in a state where ``during`` (the
  trigger P) holds and ``until`` (the answer Q) does not, and ends in the first
  state where Q holds. ``during`` is P there, not "P and not Q".

Tags: -1 is the whole robot, leg + 1 one leg's episode (a ``[*]`` property);
episodes of several legs may overlap, and the search then branches on which one
it watches (``branch``), so each is measured.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

from ...semantics.expr import Expr, and_, not_

WHOLE_ROBOT = -1


@dataclass(frozen=True)
class Episode:
    name: str
    doc: str
    during: Mapping[int, Expr]              # tag -> predicate (the trigger, for a response)
    after: tuple[int, ...] = ()             # commands that begin an episode (empty: the predicate rising)
    branch: bool = False
    speed: float | None = None              # metres a second of the motion the episode measures, if any
    until: Mapping[int, Expr] | None = None  # tag -> the answer that ends it (a response), else None

    def starts(self, tag: int) -> Expr:
        """The predicate whose rising begins the episode."""
        if self.until is None:
            return self.during[tag]
        return and_(self.during[tag], not_(self.until[tag]))

    def ends(self, tag: int) -> Expr:
        """The predicate whose truth ends the episode."""
        return not_(self.during[tag]) if self.until is None else self.until[tag]

    def running(self, tag: int) -> Expr:
        """What holds in every state of the episode but its last (the witness keeps it)."""
        return self.starts(tag) if self.until is None else not_(self.until[tag])
