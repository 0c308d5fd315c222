"""The ``properties:`` section of a network file, and the same four forms on the command line.

A property spec is *text*: the expressions stay unparsed here, because the names
they may use (``gaitnet check --list-names``) exist only once the network is
compiled with a plant. This module checks the shape (one kind per entry, its
fields, a readable deadline, a name that is unique and safe to print) so that a
mistake in the file is reported like any other, with the file, the entry and the
fix; ``verify.properties.language`` turns a spec into a checkable property.

The four kinds (docs/properties.md, "Your own timed properties"):

* ``always: EXPR``   EXPR holds in every reachable state (an invariant);
* ``never: EXPR``    EXPR holds in no reachable state;
* ``response: {when: P, then: Q, within: 0.5s}``  every state where P holds is
  followed by one where Q holds, within the deadline (untimed checks read
  "eventually, under weak fairness");
* ``bound: {while: P}``  the sup of how long P can hold without a break
  (``after: [slip, crumble]`` starts the measure only when one of those faults
  strikes with P true, as the built-in ``slip-stop``);
* ``recurs: EXPR``   on every weakly fair run with finitely many faults, EXPR holds
  infinitely often (walk-liveness is the library's recurrence of a step).

``[*]`` in an expression stands for each leg of the robot in turn, the same leg
in ``when`` and ``then``: ``leg.bump[*] --> not leg.bump[*]`` is one property
over every leg, its bound the worst leg's.
"""

from __future__ import annotations

import enum
import math
import re
from fractions import Fraction
from dataclasses import dataclass
from typing import Any, Mapping

from .errors import SchemaError
from .numbers import split
from .safe_text import printable, suggest
from .timing import TICKS_PER_SECOND



class SpecKind(enum.StrEnum):
    """A property's kind as the file or the command line writes it (its key: ``always: EXPR``)."""

    ALWAYS = "always"
    NEVER = "never"
    RESPONSE = "response"
    BOUND = "bound"
    RECURS = "recurs"


KINDS = tuple(SpecKind)
STATE_KINDS = (SpecKind.ALWAYS, SpecKind.NEVER, SpecKind.RECURS)     # one state expression each
RESPONSE_KEYS = ("when", "then", "within")
BOUND_KEYS = ("while", "after")
ENTRY_KEYS = ("name", "doc", *KINDS)
MAX_PROPERTIES = 256
MAX_EXPR = 4_000
MAX_DEADLINE_S = 3_600.0        # the timed core's observer clock stops counting at an hour
MIN_DEADLINE_S = Fraction(1, 10**6)   # shorter is below any tick rate's resolution, and prints as 0
NAME = re.compile(r"[a-z][a-z0-9_-]{0,63}")
NAME_FIX = "use lower-case letters, digits, '-' and '_', starting with a letter, at most 64 characters"
EACH_LEG = "[*]"
# The names the property library and the timed checker give their own properties. The file format
# reserves them, so a file's property can never share a name with one (verify's library asserts
# that each of its names is listed here).
RESERVED_NAMES = ("physical-frame-safety", "physical-leg-exclusion", "static-stability", "frame-safety",
                  "leg-exclusion", "gait-order", "no-deadlock", "walk-liveness", "bump-response",
                  "bump-clear", "unsafe-motion", "slip-stop", "timed-frame-safety")
ARROW = "-->"


@dataclass(frozen=True)
class ResponseDeadline:
    """A response's ``within``: seconds, or whole ticks where written with ``t`` (``seconds`` is then
    their length at the default tick rate; ``in_ticks`` reads the ticks as written)."""

    seconds: float
    ticks: int | None = None

    def in_ticks(self, ticks_per_second: int) -> int:
        """Whole ticks, rounded down: a deadline between two ticks is met only by the earlier one."""
        return self.ticks if self.ticks is not None else math.floor(self.seconds * ticks_per_second + 1e-9)

    def text(self) -> str:
        return f"{self.ticks}t" if self.ticks is not None else f"{self.seconds:g}s"


@dataclass(frozen=True)
class PropertySpec:
    """One property as written: its kind and its expressions, still text."""

    name: str
    kind: SpecKind
    expr: str = ""                     # always, never: the state expression; bound: ``while``
    when: str = ""                     # response
    then: str = ""                     # response
    within: ResponseDeadline | None = None     # response (None: eventually)
    after: tuple[str, ...] = ()        # bound: fault kinds that begin the measure
    doc: str = ""
    entry: str = ""                    # where it was written, for errors ("properties[2] (bump-clear)")

    @property
    def each_leg(self) -> bool:
        return any(EACH_LEG in text for text in (self.expr, self.when, self.then))

    def as_text(self) -> str:
        """The spec in the command line's form (``--always``, ``--response``...)."""
        if self.kind == SpecKind.RESPONSE:
            return f"{self.when} {ARROW} {self.then}" + (f" within {self.within.text()}" if self.within else "")
        if self.kind == SpecKind.BOUND and self.after:
            return f"{self.expr} after {','.join(self.after)}"
        return self.expr

    def to_document(self) -> dict:
        out: dict[str, Any] = {"name": self.name}
        if self.doc:
            out["doc"] = self.doc
        if self.kind in STATE_KINDS:
            out[self.kind.value] = self.expr
        elif self.kind == SpecKind.RESPONSE:
            body: dict[str, Any] = {"when": self.when, "then": self.then}
            if self.within is not None:
                body["within"] = self.within.text()
            out["response"] = body
        else:
            body = {"while": self.expr}
            if self.after:
                body["after"] = list(self.after)
            out["bound"] = body
        return out


def parse_deadline(value: object, entry: str, source: str | None = None) -> ResponseDeadline:
    """``0.5s``, ``500ms``, ``300t`` (ticks) or a number of seconds; more than 0, at most an hour.

    Read exactly (``network.numbers``): ``1e400t`` is out of range, never an infinity."""
    fix = "give a time: 0.5s, 500ms, or ticks as 300t"
    if isinstance(value, str) and not value.strip():
        raise SchemaError("cannot read the deadline ''", entry=entry, source=source, fix=fix)
    if isinstance(value, str) and value.strip().startswith(("-", "+")):
        raise SchemaError(f"cannot read the deadline '{printable(value)[:40]}'", entry=entry, source=source, fix=fix)
    try:
        number, unit = split(value, what="the deadline", entry=entry, source=source, units=("ms", "s", "t"), fix=fix)
    except SchemaError:
        raise SchemaError(f"cannot read the deadline '{printable(str(value))[:40]}' (a finite time is needed)",
                          entry=entry, source=source, fix=fix) from None
    unit = unit or "s"
    shown = printable(str(value))[:40]
    in_hour = "give a deadline of at least a microsecond (or 1t) and at most an hour"
    if unit == "t":
        if not 0 < number <= MAX_DEADLINE_S * TICKS_PER_SECOND:
            raise SchemaError(f"the deadline '{shown}' is outside (0, {MAX_DEADLINE_S * TICKS_PER_SECOND:g} ticks]", entry=entry,
                              source=source, fix=in_hour)
        if number.denominator != 1:
            raise SchemaError(f"'{shown}' is not a whole number of ticks", entry=entry, source=source,
                              fix="write ticks as whole numbers, e.g. 300t")
        return ResponseDeadline(int(number) / TICKS_PER_SECOND, int(number))
    seconds = number / 1000 if unit == "ms" else number
    if not MIN_DEADLINE_S <= seconds <= MAX_DEADLINE_S:
        raise SchemaError(f"the deadline '{shown}' is outside (0, {MAX_DEADLINE_S:g} s]", entry=entry,
                          source=source, fix=in_hour)
    return ResponseDeadline(float(seconds))


def _expression(value: object, entry: str, source: str | None) -> str:
    if not isinstance(value, str) or not value.strip():
        raise SchemaError(f"expected an expression as text, found {printable(repr(value))[:60]}", entry=entry,
                          source=source, fix="quote the expression, e.g. \"leg.bump[*] == 1\"")
    if len(value) > MAX_EXPR:
        raise SchemaError(f"the expression is {len(value)} characters long", entry=entry, source=source,
                          fix=f"write at most {MAX_EXPR} characters (split it into several properties)")
    return value.strip()


def _name(value: object, entry: str, source: str | None) -> str:
    if not isinstance(value, str) or not NAME.fullmatch(value):
        raise SchemaError(f"the property name {printable(repr(value))[:70]} is not allowed", entry=entry,
                          source=source, fix=NAME_FIX)
    return value


def _fields(body: object, allowed: tuple[str, ...], entry: str, source: str | None) -> Mapping:
    if not isinstance(body, Mapping):
        raise SchemaError(f"expected a mapping with {', '.join(allowed)}", entry=entry, source=source,
                          fix=f"write it as {{{', '.join(k + ': ...' for k in allowed)}}}")
    for key in body:
        if key not in allowed:
            hint = suggest(str(key), allowed) if isinstance(key, str) else ""
            raise SchemaError(f"unknown field {printable(repr(key))[:40]}", entry=entry, source=source,
                              fix=hint or f"the fields here are: {', '.join(allowed)}")
    return body


def parse_entry(raw: object, index: int, source: str | None = None) -> PropertySpec:
    """One entry of the ``properties:`` list."""
    entry = f"properties[{index}]"
    if not isinstance(raw, Mapping):
        raise SchemaError("expected a mapping (a property)", entry=entry, source=source,
                          fix="write e.g. '- never: \"moves[inner] and not loaded[4]\"'")
    _fields(raw, ENTRY_KEYS, entry, source)
    kinds = [k for k in KINDS if k in raw]
    if len(kinds) != 1:
        raise SchemaError("a property has exactly one of always, never, response, bound, recurs"
                          + (f" (found {', '.join(kinds)})" if kinds else ""), entry=entry, source=source,
                          fix="write one kind per entry, e.g. '- always: EXPR'")
    kind = SpecKind(kinds[0])
    name = _name(raw["name"], f"{entry}.name", source) if "name" in raw else f"property-{index}"
    entry = f"{entry} ({name})"
    doc = raw.get("doc", "")
    if not isinstance(doc, str):
        raise SchemaError("'doc' is text", entry=entry, source=source, fix="quote the description")
    body = raw[kind]
    if kind in STATE_KINDS:
        return PropertySpec(name, kind, expr=_expression(body, f"{entry}.{kind}", source), doc=doc, entry=entry)
    if kind == SpecKind.RESPONSE:
        body = _fields(body, RESPONSE_KEYS, f"{entry}.response", source)
        for key in ("when", "then"):
            if key not in body:
                raise SchemaError(f"a response needs '{key}'", entry=f"{entry}.response", source=source,
                                  fix="write {when: P, then: Q, within: 0.5s}")
        within = parse_deadline(body["within"], f"{entry}.response.within", source) \
            if body.get("within") is not None else None
        return PropertySpec(name, kind, when=_expression(body["when"], f"{entry}.response.when", source),
                            then=_expression(body["then"], f"{entry}.response.then", source), within=within,
                            doc=doc, entry=entry)
    body = _fields(body, BOUND_KEYS, f"{entry}.bound", source)
    if "while" not in body:
        raise SchemaError("a bound needs 'while'", entry=f"{entry}.bound", source=source,
                          fix="write {while: P}: the longest time P holds without a break")
    return PropertySpec(name, kind, expr=_expression(body["while"], f"{entry}.bound.while", source),
                        after=_after(body.get("after"), f"{entry}.bound.after", source), doc=doc, entry=entry)


def _after(value: object, entry: str, source: str | None) -> tuple[str, ...]:
    if value is None:
        return ()
    items = value.split(",") if isinstance(value, str) else value
    if not isinstance(items, list | tuple) or not items or not all(isinstance(v, str) and v.strip() for v in items):
        raise SchemaError("'after' lists fault kinds", entry=entry, source=source,
                          fix="write after: [slip, crumble]")
    out = tuple(v.strip() for v in items)
    for v in out:
        if not re.fullmatch(r"[a-z][a-z_]{0,31}", v):
            raise SchemaError(f"{printable(repr(v))[:40]} is not a fault kind", entry=entry, source=source,
                              fix="name fault kinds, e.g. after: [slip, crumble]")
    return out


def parse_properties(raw: object, source: str | None = None,
                     taken: tuple[str, ...] = RESERVED_NAMES) -> tuple[PropertySpec, ...]:
    """The whole ``properties:`` list: each entry checked, every name used once (and not one of
    ``taken``, the library's names)."""
    if raw is None:
        return ()
    if not isinstance(raw, list):
        raise SchemaError("expected a list of properties", entry="properties", source=source,
                          fix="write one '- always: EXPR' (or never, response, bound) per line")
    if len(raw) > MAX_PROPERTIES:
        raise SchemaError(f"{len(raw)} properties, more than {MAX_PROPERTIES}", entry="properties", source=source,
                          fix="split them over several files")
    specs = tuple(parse_entry(item, i, source) for i, item in enumerate(raw))
    seen: dict[str, str] = {}
    for spec in specs:
        if spec.name in taken:
            raise SchemaError(f"'{spec.name}' is the name of a built-in property (the library's {spec.name})",
                              entry=spec.entry, source=source, fix="give your property a name of its own")
        if spec.name in seen:
            raise SchemaError(f"the name '{spec.name}' is used by {seen[spec.name]}", entry=spec.entry,
                              source=source, fix="give every property its own name")
        seen[spec.name] = spec.entry
    return specs


def parse_option(kind: str, text: str, index: int) -> PropertySpec:
    """A property from the command line: ``--always EXPR``, ``--never EXPR``,
    ``--response 'P --> Q [within 0.5s]'`` or ``--bound 'P [after slip,crumble]'``."""
    entry = f"--{kind}"
    name = f"{kind}-{index}"
    if kind not in KINDS:
        raise SchemaError(f"unknown property kind {kind!r}", entry=entry, fix=f"use one of {', '.join(KINDS)}")
    kind = SpecKind(kind)
    if not isinstance(text, str) or not text.strip():
        raise SchemaError("an empty property", entry=entry, fix="give an expression in quotes")
    if kind in STATE_KINDS:
        return PropertySpec(name, kind, expr=_expression(text, entry, None), entry=f"{entry} {printable(text)[:60]!r}")
    if kind == SpecKind.RESPONSE:
        if text.count(ARROW) != 1:
            raise SchemaError(f"a response is written 'P {ARROW} Q within 0.5s'", entry=entry,
                              fix=f"separate the trigger and the answer with '{ARROW}' (once)")
        when, rest = text.split(ARROW)
        within = None
        m = re.search(r"\s+within\s+(\S+)\s*$", rest)
        if m:
            within = parse_deadline(m.group(1), entry)
            rest = rest[:m.start()]
        return PropertySpec(name, kind, when=_expression(when, entry, None), then=_expression(rest, entry, None),
                            within=within, entry=f"{entry} {printable(text)[:60]!r}")
    after: tuple[str, ...] = ()          # the kind left is a bound
    m = re.search(r"\s+after\s+([a-z_,\s]+)$", text)
    if m:
        after = _after(m.group(1), entry, None)
        text = text[:m.start()]
    return PropertySpec(name, kind, expr=_expression(text, entry, None), after=after,
                        entry=f"{entry} {printable(text)[:60]!r}")
