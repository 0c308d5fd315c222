"""The user's own invariants: text in the condition language, parsed (never evaluated) into
the same IR as the library's properties, over the names ``check --list-names`` prints."""

from __future__ import annotations

import difflib

from ...network import Network
from ...semantics.condition import is_name, parse_condition
from ...semantics.expr import Expr, Var, eq
from ...semantics.system import TransitionSystem
from .property import Property


def invariant(text: str, network: Network, ts: TransitionSystem, name: str | None = None) -> Property:
    """A user invariant in the condition language over variables and observables."""
    expr = expression(text, ts, "--invariant")
    return Property(name or text, f"user invariant: {text}", expr, symmetric=False)


def expression(text: str, ts: TransitionSystem, entry: str) -> Expr:
    """Text in the condition language over the system's variables and observables, as IR."""
    locations = {v.name[4:]: v for v in ts.variables if v.name.startswith("loc.")}

    def resolve(ident: str, args: tuple[str, ...]) -> Expr:
        if ident == "at" and len(args) == 2:
            var = locations.get(args[0])
            if var is None or args[1] not in var.labels:
                raise KeyError("at(B, L) needs a behavior with locations and one of its locations")
            return eq(Var(ts.index[var.name], var.name), var.labels.index(args[1]))
        if args:
            raise KeyError("only at(BEHAVIOR, LOCATION) takes arguments")
        if ident in ts.index:
            return Var(ts.index[ident], ident)
        if ident in ts.observables:
            return ts.observables[ident]
        close = difflib.get_close_matches(ident, list(ts.index) + list(ts.observables), n=1)
        raise KeyError(f"did you mean '{close[0]}'?" if close else "see gaitnet check --list-names")

    return parse_condition(text, resolve, entry=entry)


def names_for_invariants(ts: TransitionSystem) -> list[str]:
    """Every variable and observable an invariant can name (a name the condition language cannot
    spell, from a behavior named outside it, is left out rather than listed and then refused)."""
    names = list(ts.index) + [n for n in ts.observables if n not in ts.index]
    return [n for n in names if is_name(n)]
