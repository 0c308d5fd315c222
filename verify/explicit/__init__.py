"""Explicit-state engines: every reachable state of the untimed view, one at a time.

``bfs`` is the reference breadth-first search (shortest counterexamples, every
verdict in one run), ``native`` the same search generated as C (``native.c``),
``dfs`` the depth-first search for bugs too deep for breadth-first, ``por`` and
``symmetry`` the reductions (stubborn sets; the legs of a frame and the frames),
``liveness`` the fair-cycle search of walk-liveness, ``runs`` the re-execution of
a found path through the transition system, and ``mutation`` the analysis of
which properties catch which removed link.
"""

from .bfs import AUTO_HANDOFF, CORES, check_bfs
from .dfs import check_dfs
from .symmetry import LegSymmetry, leg_symmetry

__all__ = ["AUTO_HANDOFF", "CORES", "LegSymmetry", "check_bfs", "check_dfs", "leg_symmetry"]
