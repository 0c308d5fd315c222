"""Mutation analysis: remove one signal link at a time and see which properties break.

A property library is only as good as the wiring faults it catches. Removing
each exhibit and inhibit link of a network in turn, and checking the mutant,
shows which links each property depends on; ``docs/verification.md`` holds the
table for Dante II and ``tests/verify/explicit/test_mutation.py`` pins the links that
must be caught.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Iterable, Sequence

from ...network import Link, Network
from ...network.edits import without_link

from ..results import Limits
from .bfs import check_bfs
from ..properties.library import library_property
from .symmetry import leg_symmetry
from ..properties.property import PropertyKind


@dataclass
class MutantResult:
    link: Link
    broken: list[str]            # properties that fail on the mutant
    unknown: list[str]           # properties the search could not decide within its limit
    states: int


def mutants(network: Network, compile_system: Callable, names: Sequence[str],
            links: Iterable[Link] | None = None, max_states: int | None = 500_000) -> list[MutantResult]:
    results = []
    for link in (links if links is not None else [l for l in network.links() if l.kind.is_signal]):
        mutant = without_link(network, link)
        ts = compile_system(mutant)
        props = [library_property(n, mutant, ts) for n in names]
        symmetry = leg_symmetry(mutant, ts, [p for p in props if p.kind != PropertyKind.LIVENESS])
        report = check_bfs(ts, props, Limits(max_states=max_states), None, symmetry, set(ts.facts.steps))
        results.append(MutantResult(link, [r.name for r in report.results if r.holds is False],
                                    [r.name for r in report.results if r.holds is None], report.states))
    return results
