"""Numbers as users write them, read in one place: exact, finite and in range, or refused.

Every number that reaches gaitnet from outside (a deadline, a window, a
parameter, a fault time, a rock's size, an option) passes through ``read``.
Text is read as the decimal it spells (``Fraction("0.1")`` is one tenth, not
the binary float nearest it), so arithmetic on windows is exact; a number a
file already holds as a float is read through its shortest decimal form, the
one the file wrote. NaN, the infinities, text too long to be a number, and
exponents past what any quantity here needs are refused before any arithmetic,
so no ``OverflowError`` or ``inf`` can reach a conversion to ticks.

Each layer passes its own error class (``SchemaError`` for files, the command
line's usage error, ``ReplayMismatch`` for traces), so the message keeps the
layer's form: what, where, the fix.
"""

from __future__ import annotations

import math
import re
from fractions import Fraction
from typing import Callable

from .errors import SchemaError
from .safe_text import printable

MAX_TEXT = 40                  # no quantity gaitnet reads needs more characters than this
DECIMAL = re.compile(r"^\s*(?P<value>[-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]{1,3})?)"
                     r"\s*(?P<unit>[a-z]*)\s*$")


def _fail(error: Callable[..., Exception], message: str, entry: str, source: str | None, fix: str) -> Exception:
    try:
        return error(message, entry=entry, source=source, fix=fix)
    except TypeError:                       # error classes without a source (the command line's)
        return error(message, entry=entry, fix=fix)


def split(value: object, *, what: str, entry: str, source: str | None = None, units: tuple[str, ...] = (),
          fix: str = "", error: Callable[..., Exception] = SchemaError) -> tuple[Fraction, str]:
    """The exact value and the unit written after it (``""`` where none): ``"0.5s"`` is (1/2, "s").

    A bool, NaN, an infinity, an unknown unit or unreadable text is refused with ``error``."""
    fix = fix or f"give {what}"
    shown = printable(repr(value) if not isinstance(value, str) else value)[:MAX_TEXT]
    if isinstance(value, bool):
        raise _fail(error, f"{shown} is not {what}", entry, source, fix)
    if isinstance(value, int):
        if abs(value) > 10 ** 30:
            raise _fail(error, f"{shown[:20]}... is out of range for {what}", entry, source, fix)
        return Fraction(value), ""
    if isinstance(value, float):
        if not math.isfinite(value):
            raise _fail(error, f"{shown} is not a finite number; give {what}", entry, source, fix)
        return Fraction(repr(value)), ""
    if not isinstance(value, str):
        raise _fail(error, f"cannot read {shown} as {what}", entry, source, fix)
    if len(value) > MAX_TEXT:
        raise _fail(error, f"'{shown[:20]}...' is too long to be {what}", entry, source, fix)
    m = DECIMAL.match(value)
    if not m:
        lowered = value.strip().lower().lstrip("+-")
        if lowered.startswith(("inf", "nan")):
            raise _fail(error, f"'{shown}' is not a finite number; give {what}", entry, source, fix)
        raise _fail(error, f"cannot read {what} '{shown}'", entry, source, fix)
    unit = m.group("unit")
    if unit and unit not in units:
        raise _fail(error, f"'{shown}' has the unit '{unit}', which {what} does not take", entry, source, fix)
    return Fraction(m.group("value")), unit


def show(number: Fraction) -> str:
    """A bound as a reader wants it: whole numbers in full, others in a few digits."""
    if number.denominator == 1 and abs(number) < 10 ** 20:
        return str(int(number))
    return f"{float(number):g}"


def in_range(number: Fraction, lo: Fraction | int | float, hi: Fraction | int | float, *, what: str,
             entry: str, shown: str, source: str | None = None, exclusive_lo: bool = False, whole: bool = False,
             fix: str = "", error: Callable[..., Exception] = SchemaError) -> Fraction:
    """``number`` if it lies in [lo, hi] (``(lo, hi]`` with ``exclusive_lo``) and, with ``whole``, is
    a whole number; refused with ``error`` otherwise. -0 is 0."""
    lo_f, hi_f = Fraction(lo), Fraction(hi)
    low = f"more than {show(lo_f)}" if exclusive_lo else f"at least {show(lo_f)}"
    fix = fix or f"give {what}, {low} and at most {show(hi_f)}"
    shown = printable(shown)[:MAX_TEXT]
    if number < lo_f or number > hi_f or (exclusive_lo and number == lo_f):
        raise _fail(error, f"{shown} is out of range: give {what}, {low} and at most {show(hi_f)}",
                    entry, source, fix)
    if whole and number.denominator != 1:
        raise _fail(error, f"'{shown}' is not a whole number; give {what}", entry, source, fix)
    return number


def read(value: object, lo: Fraction | int | float, hi: Fraction | int | float, *, what: str, entry: str,
         source: str | None = None, exclusive_lo: bool = False, whole: bool = False, fix: str = "",
         error: Callable[..., Exception] = SchemaError) -> Fraction:
    """A unit-less number in range, exactly: ``split`` then ``in_range``."""
    number, _ = split(value, what=what, entry=entry, source=source, fix=fix, error=error)
    shown = value if isinstance(value, str) else repr(value)
    return in_range(number, lo, hi, what=what, entry=entry, shown=shown, source=source,
                    exclusive_lo=exclusive_lo, whole=whole, fix=fix, error=error)


def exact(value: int | float | Fraction) -> Fraction:
    """A quantity gaitnet already holds, as the decimal it was written as: a float through its
    shortest round-trip form (``0.15`` is 3/20, not the binary neighbour of 0.15), so that
    ``0.15 / 0.1`` is exactly 3/2 and the windows derived from it are the ones the docs state."""
    if isinstance(value, Fraction):
        return value
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ValueError(f"{value!r} is not a finite quantity")
        return Fraction(repr(value))
    return Fraction(value)


def whole_ticks(seconds: int | float | Fraction, ticks_per_second: int) -> int:
    """Seconds to the nearest whole tick (ties to even, as Python rounds), never below 0, computed
    on the decimal value, never on a binary float product."""
    return max(0, round(exact(seconds) * ticks_per_second))
