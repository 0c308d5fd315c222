"""What each back end can represent, checked before it runs: refused, never truncated.

The Python reference computes with unbounded integers. The fast back ends do
not: the compiled core evaluates guards, effects and invariants in 32-bit C
``int`` (``native.c``), the timed core likewise (its states stored in the
narrowest unsigned type that holds every domain), and SPIN stores ``byte`` or
``int`` variables and evaluates in C ``int`` too. A literal past 2^31, or a sum
of two large values, would silently wrap or be cut by the compiler, and the
back end would then decide a different model: "holds" where the reference
fails. So every expression a back end is given is bounded first by interval
arithmetic over the variables' domains (each subexpression's least and
greatest value), and a model whose values do not fit is refused with the
reason (``Unrepresentable``, exit 2), naming the expression and the back end
that can decide it.
"""

from __future__ import annotations

from typing import Iterable, Sequence

from ...network import NetworkError
from ...semantics.expr import And, Arith, Cmp, Const, Expr, Ite, Not, Or, Var
from ...semantics.system import TransitionSystem

INT32 = (-(2**31), 2**31 - 1)
# SPIN reads "-2147483648" as minus the literal 2147483648, which its int cannot hold: one less
SPIN_INT = (-(2**31 - 1), 2**31 - 1)
# the values every expression (and every variable's domain) must stay within, per back end
RANGES: dict[str, tuple[int, int] | None] = {"python": None, "compiled": INT32, "timed": INT32, "spin": SPIN_INT}
NAMES = {"compiled": "the compiled core (--core compiled)", "timed": "the compiled timed core",
         "spin": "SPIN (--backend spin)", "python": "the Python reference"}
WHO_CAN = {"compiled": "--core python decides it", "timed": "the Python timed search decides it",
           "spin": "--backend gaitnet decides it"}
MAX_DOMAIN = {"compiled": 2**31, "timed": 2**31, "spin": 2**31}
# ticks a delay window or the timed core's one-hour observer may reach: its zones hold 32-bit entries
# with 10^9 as infinity, and a sum of two bounds plus infinity must stay inside 32 bits
TIMED_MAX_TICKS = 2**28


def window_problem(windows: Sequence[tuple[int, int]], cap: int = 0) -> str | None:
    """Why the timed core's zones could not hold these windows or an observer's ``cap``, or None."""
    widest = max((hi for _, hi in windows), default=0)
    if widest > TIMED_MAX_TICKS:
        return f"a delay window reaching {widest:,} ticks (at most {TIMED_MAX_TICKS:,})"
    if cap > TIMED_MAX_TICKS:
        return f"an observer reaching {cap:,} ticks, an hour at this tick rate (at most {TIMED_MAX_TICKS:,})"
    return None


class Unrepresentable(NetworkError):
    """A model a back end cannot represent exactly; it refuses to decide it."""


def interval(e: Expr, domains: Sequence[int], worst: list[int] | None = None) -> tuple[int, int]:
    """The least and greatest value ``e`` can take when each variable ranges over its domain.

    ``worst`` (if given) collects the widest bounds of every subexpression on the way, since
    a back end must represent each intermediate value, not only the result."""
    if isinstance(e, Const):
        lo = hi = int(e.value)
    elif isinstance(e, Var):
        lo, hi = 0, max(int(domains[e.index]) - 1, 0)
    elif isinstance(e, Not):
        interval(e.arg, domains, worst)
        lo, hi = 0, 1
    elif isinstance(e, (And, Or)):
        for a in e.args:
            interval(a, domains, worst)
        lo, hi = 0, 1
    elif isinstance(e, Cmp):
        interval(e.left, domains, worst)
        interval(e.right, domains, worst)
        lo, hi = 0, 1
    elif isinstance(e, Arith):
        a, b = interval(e.left, domains, worst), interval(e.right, domains, worst)
        lo, hi = (a[0] + b[0], a[1] + b[1]) if e.op == "+" else (a[0] - b[1], a[1] - b[0])
    elif isinstance(e, Ite):
        interval(e.cond, domains, worst)
        t, o = interval(e.then, domains, worst), interval(e.other, domains, worst)
        lo, hi = min(t[0], o[0]), max(t[1], o[1])
    else:
        raise TypeError(f"not an expression: {e!r}")
    if worst is not None:
        worst[0], worst[1] = min(worst[0], lo), max(worst[1], hi)
    return lo, hi


def _model_exprs(ts: TransitionSystem) -> Iterable[tuple[str, Expr]]:
    for c in ts.commands:
        yield f"the guard of {c.name}", c.guard
        for index, value in c.assign:
            yield f"{c.name}'s assignment to {ts.variables[index].name}", value


def problem(ts: TransitionSystem, exprs: Sequence[Expr], backend: str) -> str | None:
    """Why ``backend`` cannot represent ``ts`` with ``exprs`` (invariants, watches), or None."""
    bounds = RANGES[backend]
    if bounds is None:
        return None
    lo, hi = bounds
    domains = [v.domain for v in ts.variables]
    for v in ts.variables:
        if v.domain > MAX_DOMAIN[backend]:
            return f"variable {v.name} has {v.domain:,} values, more than {NAMES[backend]} stores"
    if backend == "timed":
        why = window_problem([c.window for c in ts.commands], 3_600 * ts.ticks_per_second)
        if why is not None:
            return why
    for k, e in enumerate(exprs):
        yield_ = _outside(e, domains, lo, hi)
        if yield_ is not None:
            return f"property expression {k + 1} takes values up to {yield_} ({NAMES[backend]} computes in 32 bits)"
    for where, e in _model_exprs(ts):
        yield_ = _outside(e, domains, lo, hi)
        if yield_ is not None:
            return f"{where} takes values up to {yield_} ({NAMES[backend]} computes in 32 bits)"
    return None


def _outside(e: Expr, domains: Sequence[int], lo: int, hi: int) -> str | None:
    worst = [0, 0]
    interval(e, domains, worst)
    if worst[0] < lo:
        return f"{worst[0]:,}"
    if worst[1] > hi:
        return f"{worst[1]:,}"
    return None


def fits(ts: TransitionSystem, exprs: Sequence[Expr], backend: str) -> bool:
    return problem(ts, exprs, backend) is None


def require(ts: TransitionSystem, exprs: Sequence[Expr], backend: str) -> None:
    """Raise ``Unrepresentable`` if ``backend`` cannot represent the model exactly."""
    why = problem(ts, exprs, backend)
    if why is not None:
        raise Unrepresentable(f"{NAMES[backend]} cannot represent this model exactly: {why}",
                              entry="--backend/--core", fix=WHO_CAN.get(backend, "use another back end"))
