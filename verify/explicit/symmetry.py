"""Symmetry reduction: legs within a frame that the network cannot tell apart.

Where it comes from. A candidate symmetry is a swap of two legs of one frame
that is an automorphism of the typed graph: every node on one leg has a twin of
the same type and parameters on the other, and swapping the twins maps the
links onto themselves. Such a swap is then *verified* on the compiled system:
renaming the two legs' variables must map every command (guard and
assignments) onto a command, the initial state onto itself, and every property
being checked onto itself. Only verified swaps are used, so a machine table or
property that treats one leg specially switches the reduction off rather than
making it wrong. (Swapping the two frames is never a symmetry of Dante II's
compiled system: the stroke runs one way for the inner frame and the other way
for the outer, and raise_legs takes the inner frame first.)

How it is used. When every pair of legs of a frame can be swapped, the legs of
that frame may be permuted freely; a state's canonical form sorts the frame's
per-leg blocks of variables. The checker stores canonical forms only, which is
sound for properties the swaps leave unchanged: a state violates one exactly
when its canonical form does.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Sequence

from ...network import Network
from ...semantics.expr import And, Arith, Cmp, Const, Expr, Ite, Not, Or, Var
from ...semantics.system import TransitionSystem

from ..properties.property import Property

LEG_INDEX = re.compile(r"\[(\d+)\]")


def _graph_swap_ok(network: Network, a: int, b: int) -> bool:
    by_key = {}
    for node in network.nodes():
        if node.leg is not None:
            by_key[(node.type, node.leg)] = node
    mapping = {}
    for node in network.nodes():
        if node.leg in (a, b):
            twin = by_key.get((node.type, b if node.leg == a else a))
            if twin is None or dict(network.params_of(node.name)) != dict(network.params_of(twin.name)):
                return False
            mapping[node.name] = twin.name
    links = {l.key for l in network.links()}
    for link in network.links():
        mapped = (mapping.get(link.source, link.source), mapping.get(link.target, link.target),
                  link.kind.value, link.port or "")
        if mapped not in links:
            return False
    return True


def _rename(name: str, a: int, b: int) -> str:
    return LEG_INDEX.sub(lambda m: f"[{b}]" if int(m.group(1)) == a else f"[{a}]" if int(m.group(1)) == b
                         else m.group(0), name)


def _normal(e: Expr, perm: Sequence[int] | None = None) -> tuple:
    """A canonical, order-insensitive form of an expression, with variables renamed by ``perm``."""
    if isinstance(e, Const):
        return ("c", e.value)
    if isinstance(e, Var):
        return ("v", perm[e.index] if perm is not None else e.index)
    if isinstance(e, Not):
        return ("not", _normal(e.arg, perm))
    if isinstance(e, (And, Or)):
        return ("and" if isinstance(e, And) else "or",
                tuple(sorted((_normal(x, perm) for x in e.args), key=repr)))
    if isinstance(e, Cmp):
        return ("cmp", e.op, _normal(e.left, perm), _normal(e.right, perm))
    if isinstance(e, Arith):
        return ("arith", e.op, _normal(e.left, perm), _normal(e.right, perm))
    if isinstance(e, Ite):
        return ("ite", _normal(e.cond, perm), _normal(e.then, perm), _normal(e.other, perm))
    raise TypeError(repr(e))


def _command_forms(ts: TransitionSystem, perm: Sequence[int] | None) -> list:
    forms = []
    for c in ts.commands:
        assign = tuple(sorted(((perm[i] if perm else i), repr(_normal(v, perm))) for i, v in c.assign))
        forms.append((c.klass, c.window, repr(_normal(c.guard, perm)), assign))
    return sorted(forms)


def _system_swap_ok(ts: TransitionSystem, a: int, b: int, properties: Sequence[Property]) -> list[int] | None:
    perm = []
    for v in ts.variables:
        twin = _rename(v.name, a, b)
        if twin not in ts.index:
            return None
        perm.append(ts.index[twin])
    if any(ts.initial[perm[i]] != ts.initial[i] for i in range(len(perm))):
        return None
    if _command_forms(ts, perm) != _command_forms(ts, None):
        return None
    for p in properties:
        if p.expr is not None and repr(_normal(p.expr, perm)) != repr(_normal(p.expr)):
            return None
        if p.episode is not None and not _episode_swap_ok(ts, p.episode, a, b, perm):
            return None
    return perm


def _episode_swap_ok(ts: TransitionSystem, episode, a: int, b: int, perm: Sequence[int]) -> bool:
    """The swap maps a measured episode onto itself: leg a's episode onto leg b's and back (tag leg + 1),
    every other tag onto itself, and the commands that begin it onto such commands."""
    def twin(tag: int) -> int:
        return b + 1 if tag == a + 1 else a + 1 if tag == b + 1 else tag

    for exprs in (episode.during, episode.until or {}):
        for tag, e in exprs.items():
            other = exprs.get(twin(tag))
            if other is None or repr(_normal(e, perm)) != repr(_normal(other)):
                return False
    names = {ts.commands[c].name for c in episode.after}
    return {_rename(n, a, b) for n in names} == names


@dataclass
class LegSymmetry:
    """Free permutation of the legs of each listed frame; ``canonical`` picks one state per orbit."""

    frames: dict[str, tuple[int, ...]]
    blocks: dict[int, tuple[int, ...]]   # leg -> its variables, in the same order for every leg

    def describe(self) -> str:
        return "symmetry: legs within " + ", ".join(f"the {f} frame ({len(l)}!)" for f, l in self.frames.items())

    def canonical(self, state: tuple[int, ...]) -> tuple[int, ...]:
        out = list(state)
        for legs in self.frames.values():
            values = sorted(tuple(state[i] for i in self.blocks[leg]) for leg in legs)
            for leg, block in zip(legs, values):
                for i, v in zip(self.blocks[leg], block):
                    out[i] = v
        return tuple(out)


def leg_symmetry(network: Network, ts: TransitionSystem, properties: Sequence[Property]) -> LegSymmetry | None:
    """The verified leg symmetry of ``ts`` for ``properties``, or None when there is none."""
    frames = {}
    for frame, legs in network.robot.frames.items():
        legs = tuple(legs)
        if len(legs) < 2:
            continue
        if all(_graph_swap_ok(network, legs[k], legs[k + 1]) and
               _system_swap_ok(ts, legs[k], legs[k + 1], properties) is not None for k in range(len(legs) - 1)):
            frames[frame] = legs
    if not frames:
        return None
    for v in ts.variables:
        if len({int(x) for x in LEG_INDEX.findall(v.name)}) > 1:
            return None  # a variable shared by two legs: blocks would overlap
    blocks: dict[int, tuple[int, ...]] = {}
    for legs in frames.values():
        templates = None
        for leg in legs:
            owned = sorted((LEG_INDEX.sub(lambda m: "[*]" if int(m.group(1)) == leg else m.group(0), v.name), i)
                           for i, v in enumerate(ts.variables)
                           if any(int(x) == leg for x in LEG_INDEX.findall(v.name)))
            names = [t for t, _ in owned]
            if templates is None:
                templates = names
            elif names != templates:
                return None
            blocks[leg] = tuple(i for _, i in owned)
    return LegSymmetry(frames, blocks)
