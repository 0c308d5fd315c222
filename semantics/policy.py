"""Tie-break policies: which of several events due at the same instant goes first.

The engine orders its queue on (time, priority, tie-break, sequence). A policy
supplies the tie-break: ``FIFO`` a constant, so events due together fire in
the order they were scheduled; ``Shuffle`` a seeded random number drawn when an
event is scheduled, so a seed names one interleaving; ``External`` is asked to
pick among all events due together (the fuzzer drives it from hypothesis data),
and its picks are written into the trace so a replay can give the same answers.
"""

from __future__ import annotations

import random
from typing import Callable, Sequence


class TieBreak:
    name = "fifo"
    external = False

    def key(self) -> int:
        return 0

    def choose(self, candidates: Sequence[str]) -> int:
        return 0

    def describe(self) -> dict:
        return {"name": self.name}


class FIFO(TieBreak):
    """Events due at the same time and priority fire in the order they were scheduled."""


class Shuffle(TieBreak):
    """A seeded random order among events due at the same time and priority."""

    name = "shuffle"

    def __init__(self, seed: int) -> None:
        self.seed = seed
        self._rng = random.Random(seed)

    def key(self) -> int:
        return self._rng.getrandbits(32)

    def describe(self) -> dict:
        return {"name": self.name, "seed": self.seed}


class External(TieBreak):
    """Asks ``chooser(names)`` for the index of the event to fire among those due together."""

    name = "external"
    external = True

    def __init__(self, chooser: Callable[[Sequence[str]], int]) -> None:
        self.chooser = chooser

    def choose(self, candidates: Sequence[str]) -> int:
        pick = int(self.chooser(candidates))
        return pick if 0 <= pick < len(candidates) else 0


class Recorded(External):
    """Gives back the picks a trace recorded, for replay; FIFO where none was recorded."""

    def __init__(self, picks: dict[int, int]) -> None:
        self.picks = picks
        self.event = 0
        super().__init__(lambda names: self.picks.get(self.event, 0))


POLICIES = ("fifo", "shuffle")


def make_policy(name: str, seed: int | None) -> TieBreak:
    if name == "fifo":
        return FIFO()
    if name == "shuffle":
        return Shuffle(0 if seed is None else seed)
    raise ValueError(name)
