"""Leg symmetry on symbolic states: permute the discrete state, the observer's tag and the zone.

The untimed checker's ``LegSymmetry`` is verified on the compiled system with every
command's window (so a per-leg latency that breaks the symmetry switches it off).
A leg permutation maps each command to its twin, hence each clock to its twin's clock;
a symbolic state's canonical form sorts each frame's legs by their variables (and the
observer's tag, which names a leg) and renames the clocks the same way. Any member of
the orbit is a sound representative, so ties between identical legs need no care.
"""

from __future__ import annotations

import re

from ...semantics.system import TransitionSystem
from ..explicit.symmetry import LegSymmetry

from . import dbm

LEG = re.compile(r"\[(\d+)\]")


class ZoneSymmetry:
    def __init__(self, ts: TransitionSystem, symmetry: LegSymmetry) -> None:
        self.ts, self.sym = ts, symmetry
        self.frames = [tuple(legs) for legs in symmetry.frames.values()]
        self.blocks = symmetry.blocks
        self._cmd_perm: dict[tuple, list[int]] = {}

    def describe(self) -> str:
        return self.sym.describe()

    def command_perm(self, pi: dict[int, int]) -> list[int]:
        key = tuple(sorted(pi.items()))
        perm = self._cmd_perm.get(key)
        if perm is None:
            index = self.ts.command_index
            perm = []
            for c in self.ts.commands:
                twin = LEG.sub(lambda m: f"[{pi.get(int(m.group(1)), int(m.group(1)))}]", c.name)
                perm.append(index[twin])
            self._cmd_perm[key] = perm
        return perm

    def canonical(self, s: tuple, tag: int, active: tuple[int, ...], zone: dbm.Zone):
        out = list(s)
        pi: dict[int, int] = {}
        watched = tag - 1 if tag > 0 else None
        for legs in self.frames:
            keyed = sorted((tuple(s[i] for i in self.blocks[leg]) + (int(leg == watched),), k)
                           for k, leg in enumerate(legs))
            for j, (values, k) in enumerate(keyed):
                pi[legs[k]] = legs[j]
                for i, v in zip(self.blocks[legs[j]], values):
                    out[i] = v
        if all(a == b for a, b in pi.items()):
            return tuple(out), tag, active, zone
        perm = self.command_perm(pi)
        renamed = sorted((perm[c], k + 1) for k, c in enumerate(active))
        new_active = tuple(c for c, _ in renamed)
        sources = [k for _, k in renamed]
        n = len(active)
        if tag:
            sources.append(n + 1)
            n += 1
            if watched is not None:
                tag = pi.get(watched, watched) + 1
        if sources != list(range(1, n + 1)):
            zone = dbm.rebuild(zone, n, sources)
        return tuple(out), tag, new_active, zone
