"""The interface between the controller and a plant, as the compiler sees it.

A plant model contributes, in the same formalism as the behaviors: its state
variables, its processes (guarded commands that read the actuator commands the
behaviors issue), the sensed predicates behaviors' conditions name, and the
environment faults it can suffer. The abstract framewalker in
``plant.framewalker`` implements it; a co-simulated plant replaces only the
values behind the predicates.

The protocol lives here, below ``plant``, so that the compiler can call any
plant without importing one.
"""

from __future__ import annotations

from typing import Mapping, Protocol

from ..network import Node
from .context import CompileContext
from .expr import Expr


class FaultSpec:
    """An environment fault the plant can suffer: its kind, leg, when it can strike, what it does."""

    __slots__ = ("kind", "leg", "guard", "assign", "doc")

    def __init__(self, kind: str, leg: int | None, guard: Expr, assign: Mapping[int, Expr], doc: str = ""):
        self.kind, self.leg, self.guard, self.assign, self.doc = kind, leg, guard, dict(assign), doc


class PlantModel(Protocol):
    name: str
    fault_kinds: tuple[str, ...]

    def command_words(self, actuator_type: str) -> tuple[str, ...] | None:
        """The commands an actuator type understands, or None if the plant does not model it."""

    def declare(self, ctx: CompileContext) -> None:
        """Declare the plant's state variables."""

    def predicate(self, ctx: CompileContext, node: Node, name: str, args: tuple[str, ...]) -> Expr:
        """A sensed predicate as seen by behavior ``node``; raise KeyError(hint) if unknown."""

    def commands(self, ctx: CompileContext) -> None:
        """Add the plant's processes (ctx.add_command) reading ctx.commanded(...)."""

    def faults(self, ctx: CompileContext, kinds: tuple[str, ...]) -> list[FaultSpec]:
        """The faults of the given kinds, for every place they can strike."""

    def observables(self, ctx: CompileContext) -> dict[str, Expr]:
        """Named plant quantities for traces and plots (e.g. foot heights)."""

    def config(self) -> dict[str, object]:
        """The constructor's parameters, recorded in trace headers to rebuild the plant."""

    def parameters(self) -> dict[str, object]:
        """Parameters derived from the network (durations), recorded in trace headers."""
