"""Expressions as Python functions over a state tuple: the Python reference's guards, values and
updates, compiled from the one printer's Python source (``printer.PythonSource``).

The source holds integers, state indices and fixed operators only (never a user's text), and is
compiled with no builtins but ``bool`` and ``int``.
"""

from __future__ import annotations

from typing import Callable

from .expr import Expr
from .printer import PythonSource


def to_python(e: Expr) -> str:
    """Python source for ``e`` over the state tuple ``s`` (values, not just truth)."""
    return PythonSource().value(e)


def compile_function(source: str, name: str) -> Callable:
    """Compile generated source (integers, indices and fixed operators only) to a function."""
    code = compile(source, f"<gaitnet {name}>", "eval")
    return eval(code, {"__builtins__": {}, "bool": bool, "int": int}, {})  # noqa: S307 - generated, never user text


def guard_function(e: Expr, name: str = "guard") -> Callable[[tuple[int, ...]], bool]:
    return compile_function(f"lambda s: bool({to_python(e)})", name)


def bits_function(exprs: list[Expr], name: str = "bits") -> Callable[[tuple[int, ...]], tuple[bool, ...]]:
    """One function evaluating many guards on a state at once (one call instead of many)."""
    return compile_function("lambda s: (" + "".join(f"bool({to_python(e)}), " for e in exprs) + ")", name)


def value_function(e: Expr, name: str = "value") -> Callable[[tuple[int, ...]], int]:
    return compile_function(f"lambda s: int({to_python(e)})", name)


def update_function(assignments: dict[int, Expr], width: int,
                    name: str = "effect") -> Callable[[tuple[int, ...]], tuple[int, ...]]:
    """A function computing the successor state: all assignments read the old state."""
    parts = [f"int({to_python(assignments[i])})" if i in assignments else f"s[{i}]"
             for i in range(width)]
    return compile_function("lambda s: (" + ", ".join(parts) + ",)", name)
