"""A run named by its commands, re-executed through the compiled system.

The compiled core and the SPIN back end report a counterexample as the commands
it takes from the initial state. Neither is trusted: ``rerun`` fires each command
through ``TransitionSystem`` itself and checks that it is a successor where it is
taken, so what the user sees is a run of the one compiled system or an internal
error.
"""

from __future__ import annotations

from typing import Callable, Sequence

from ...semantics.system import TransitionSystem


def rerun(ts: TransitionSystem, commands: Sequence[int],
          canon: Callable[[tuple[int, ...]], tuple[int, ...]] | None = None) -> list[tuple[int | None, tuple[int, ...]]]:
    """The path ``commands`` take from the initial state (through orbit representatives with ``canon``)."""
    canon = canon or (lambda s: s)
    state = canon(ts.initial)
    path: list[tuple[int | None, tuple[int, ...]]] = [(None, state)]
    for c in commands:
        if not 0 <= c < len(ts.commands) or not any(k == c for k, _ in ts.successors(state)):
            name = ts.commands[c].name if 0 <= c < len(ts.commands) else f"command {c}"
            raise RuntimeError(f"a reported counterexample takes {name!r} where it is not a successor "
                               f"(step {len(path)}); please report it")
        state = canon(ts.fire(c, state))
        path.append((c, state))
    return path
