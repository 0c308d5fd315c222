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
from typing import Callable, Mapping, Sequence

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

    def began(self, states: Sequence[tuple], commands: Sequence[int] = (), tag: int | None = None,
              test: Callable[[Expr], Callable[[tuple], object]] | None = None) -> tuple[int, int] | None:
        """(index of the state that began the episode still running in the last state, its tag), or None.

        Within the last stretch of states the episode runs through, the first rise of its start
        predicate (a response's trigger may rise again while it waits: the clock runs from the first);
        for ``after`` episodes, the last of those commands fired with it true. ``test`` compiles a
        predicate (the checker's ``guard_function``); by default the IR is evaluated."""
        if test is None:
            from ...semantics.expr import evaluate
            test = lambda e: (lambda s: evaluate(e, s))      # noqa: E731
        after = set(self.after)
        best = None
        for g in [tag] if tag else list(self.during):
            if g not in self.during:
                continue
            runs, starts = test(self.running(g)), test(self.starts(g))
            if not runs(states[-1]):
                continue
            first = len(states) - 1
            while first >= 1 and runs(states[first - 1]):
                first -= 1
            begin = None
            if after:
                begin = next((j for j in range(len(states) - 1, max(first, 1) - 1, -1)
                              if commands[j - 1] in after and starts(states[j])), None)
            else:
                begin = next((j for j in range(first, len(states))
                              if starts(states[j]) and (j == 0 or not starts(states[j - 1]))), None)
            if begin is not None and (best is None or begin < best[0]):
                best = (begin, g)
        return best
