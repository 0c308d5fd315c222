"""The numbers the abstract plant runs on, each stated once: in the file's ``plant:`` section, by
a behavior parameter whose type says it is that quantity, or by a documented default.

The abstract framewalker (plant/framewalker.py) moves legs, drives the frames and turns them; how
long each motion takes, how far the stroke goes and which faults the environment may inject are
facts about the robot, not about any behavior type's name. A network states them in one of two
ways (docs/file-format.md, "The plant"):

- a ``plant:`` section, ``plant: {lift_height: 0.05, raise_speed: 0.05, stroke: 0.1, ...}``;
- a parameter of a behavior type declared with ``plant: QUANTITY`` (the built-in ``free_foot``'s
  ``lift_height`` is ``plant: lift_height``), so that a value a behavior is tuned with is the
  value the plant moves at, with no second copy to drift.

A quantity stated both ways, or by two behaviors with different values, is refused: the plant has
one value and the file must say which. A quantity stated nowhere takes the default listed here,
and ``validate`` lists it as defaulted, so a newcomer's file never runs on Dante II's numbers
without saying so.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Mapping

from .errors import SchemaError, ValidationError
from .numbers import exact, read

FAULT_KINDS = ("slip", "bump", "crumble", "tilt", "pitch", "sink")


@dataclass(frozen=True)
class Quantity:
    """One number of the plant: its default (Dante II's figure), unit, range and meaning."""

    name: str
    default: float
    unit: str
    lo: float
    hi: float
    doc: str
    whole: bool = False


QUANTITIES: tuple[Quantity, ...] = (
    Quantity("lift_height", 0.15, "m", 0.001, 2.0, "how far a leg moves its foot in one raise or one lower"),
    Quantity("raise_speed", 0.1, "m/s", 0.0001, 10.0, "leg speed while raising: a raise takes lift_height / raise_speed"),
    Quantity("lower_speed", 0.1, "m/s", 0.0001, 10.0, "leg speed while lowering: a lower takes lift_height / lower_speed"),
    Quantity("stroke", 1.22, "m", 0.001, 10.0, "travel of the frames relative to each other in one step"),
    Quantity("drive_speed", 0.019, "m/s", 0.0001, 10.0, "drive speed: a stroke takes stroke / drive_speed"),
    Quantity("stroke_steps", 4, "", 1, 64, "drive motions per stroke (the resolution of frame.stroke)", True),
    Quantity("turn", 0.0, "deg", -90.0, 90.0, "heading change per step; 0: the turn drive never runs"),
    Quantity("turn_rate", 0.5, "deg/s", 0.001, 90.0, "turn speed: a turn takes |turn| / turn_rate"),
    Quantity("turn_steps", 1, "", 1, 64, "turn motions per turn (the resolution of frame.turn)", True),
    Quantity("posture_seconds", 2.0, "s", 0.001, 3600.0, "time one posture correction (roll, pitch, clearance) takes"),
    Quantity("support_force", 200.0, "N", 0.001, 1e6, "co-simulation: vertical load above which a foot supports"),
    Quantity("touch_force", 50.0, "N", 0.001, 1e6, "co-simulation: vertical load that is terrain contact"),
    Quantity("bump_force", 4.4, "N", 0.001, 1e6, "co-simulation: lateral load that is a bump"),
    Quantity("roll_target", 0.0, "deg", -45.0, 45.0, "co-simulation: the body roll the posture sensing holds to"),
    Quantity("roll_tolerance", 2.0, "deg", 0.01, 45.0, "co-simulation: roll error that is sensed as a roll error"),
    Quantity("pitch_tolerance", 2.0, "deg", 0.01, 45.0, "co-simulation: pitch error that is sensed as a pitch error"),
    Quantity("pitch_max_correction", 20.0, "deg", 0.01, 90.0, "co-simulation: largest pitch change per step"),
    Quantity("clearance_min", 0.5, "m", 0.001, 10.0, "co-simulation: lowest acceptable mean extension of loaded legs"),
    Quantity("clearance_max", 1.2, "m", 0.001, 10.0, "co-simulation: highest acceptable mean extension of loaded legs"),
)
BY_NAME: dict[str, Quantity] = {q.name: q for q in QUANTITIES}
SECTION_KEYS = (*BY_NAME, "faults")


@dataclass(frozen=True)
class Stated:
    """A plant quantity's value and where it was stated (``plant.stroke``, ``move_frame.speed``, ...).

    A per-leg quantity (``PER_LEG``) may differ between legs, as each leg's reflexes may be tuned
    apart: ``by_leg`` then holds each leg's own value and ``value`` is None; ``at(leg)`` reads either."""

    value: Fraction | None
    source: str
    by_leg: tuple[tuple[int, Fraction], ...] = ()

    @property
    def defaulted(self) -> bool:
        return self.source == "default"

    def at(self, leg: int) -> Fraction:
        for one, value in self.by_leg:
            if one == leg:
                return value
        if self.value is None:
            raise KeyError(leg)
        return self.value

    def single(self, what: str) -> Fraction:
        """The one value, where a consumer (the co-simulation's sensing) has one for all legs."""
        if self.value is None:
            raise ValidationError(f"{what} takes one value for every leg; the network gives the legs "
                                  "different values", entry=self.source,
                                  fix="give every leg's behaviors the same value, or state it in the plant section")
        return self.value


PER_LEG = ("lift_height", "raise_speed", "lower_speed", "support_force", "touch_force", "bump_force")


def parse_section(raw: Any, source: str | None = None) -> dict:
    """The ``plant:`` section, checked: known quantities in range, fault kinds known."""
    if raw is None:
        return {}
    if not isinstance(raw, Mapping):
        raise SchemaError("the plant section must be a mapping of quantities", entry="plant", source=source,
                          fix="write plant: {lift_height: 0.05, stroke: 0.1}")
    out: dict = {}
    for key, value in raw.items():
        entry = f"plant.{key}"
        if key == "faults":
            if not isinstance(value, list) or not all(isinstance(k, str) for k in value):
                raise SchemaError("faults must be a list of fault kinds", entry=entry, source=source,
                                  fix=f"choose from {', '.join(FAULT_KINDS)}, e.g. faults: [slip, bump]")
            unknown = [k for k in value if k not in FAULT_KINDS]
            if unknown or len(set(value)) != len(value):
                raise SchemaError(f"unknown or repeated fault kind {(unknown or value)[0][:30]!r}", entry=entry,
                                  source=source, fix=f"list each once, from {', '.join(FAULT_KINDS)}")
            out["faults"] = [k for k in FAULT_KINDS if k in value]
            continue
        quantity = BY_NAME.get(key) if isinstance(key, str) else None
        if quantity is None:
            raise SchemaError(f"unknown plant quantity {str(key)[:40]!r}", entry=entry, source=source,
                              fix=f"the plant's quantities are: {', '.join(SECTION_KEYS)}")
        number = read(value, quantity.lo, quantity.hi, what=f"{quantity.name} in {quantity.unit or 'units'}",
                      entry=entry, source=source, whole=quantity.whole)
        out[key] = int(number) if quantity.whole else float(number)
    return out


def stated(network) -> dict[str, Stated]:
    """Every plant quantity with its value and source; ``ValidationError`` where one is stated twice.

    Precedence: the plant section; else the parameters behaviors set; else the defaults of the
    parameters their types declare as the quantity; else ``default``. Values must agree, except that
    a per-leg quantity may differ between legs (never within one). A parameter a behavior sets and a
    plant entry for the same quantity is a conflict."""
    given: dict[str, list[tuple[Fraction, str, int | None]]] = {}
    typed: dict[str, list[tuple[Fraction, str, int | None]]] = {}
    for node in network.behaviors():
        for param in network.types[node.type].parameters:
            if not param.plant:
                continue
            leg = node.leg if param.plant in PER_LEG else None
            if param.name in node.params:
                given.setdefault(param.plant, []).append((exact(node.params[param.name]),
                                                          f"{node.name}.{param.name}", leg))
            else:
                typed.setdefault(param.plant, []).append((exact(param.default),
                                                          f"the default of {node.type}.{param.name}", leg))
    out: dict[str, Stated] = {}
    for quantity in QUANTITIES:
        section = network.plant.get(quantity.name)
        if section is not None and quantity.name in given:
            raise ValidationError(f"the plant's {quantity.name} is stated twice: in the plant section and by "
                                  f"{given[quantity.name][0][1]}", entry=f"plant.{quantity.name}",
                                  fix="state it once: drop the plant entry, or the behavior's parameter")
        if section is not None:
            out[quantity.name] = Stated(exact(section), f"plant.{quantity.name}")
        elif quantity.name in given or quantity.name in typed:
            out[quantity.name] = _merged(quantity, given.get(quantity.name, []), typed.get(quantity.name, []))
        else:
            out[quantity.name] = Stated(exact(quantity.default), "default")
    return out


def _merged(quantity: Quantity, given: list, typed: list) -> Stated:
    """One value (or one per leg): what behaviors set, over their types' defaults for the legs they
    leave; two values for one leg (or, for a quantity of the whole robot, two at all) are refused."""
    legs = sorted({leg for _, _, leg in given + typed if leg is not None})
    if not legs:
        return _one(quantity, given or typed)
    by_leg = []
    for leg in legs:
        mine = [g for g in given if g[2] in (leg, None)] or [t for t in typed if t[2] in (leg, None)]
        by_leg.append((leg, _one(quantity, mine).value))
    values = {v for _, v in by_leg}
    source = (given or typed)[0][1]
    more = len(given or typed) - 1
    source += f" (and {more} more)" if more else ""
    if len(values) == 1:
        return Stated(values.pop(), source)
    return Stated(None, source, tuple(by_leg))


def _one(quantity: Quantity, sources: list) -> Stated:
    values = sorted({v for v, _, _ in sources})
    if len(values) > 1:
        first = next(s for v, s, _ in sources if v == values[0])
        other = next(s for v, s, _ in sources if v == values[1])
        raise ValidationError(f"the plant's {quantity.name} is {float(values[0]):g} by {first} and "
                              f"{float(values[1]):g} by {other}; the abstract plant has one value"
                              + (" per leg" if quantity.name in PER_LEG else ""),
                              entry=other, fix=f"give them the same {quantity.name}, or state it once in the "
                                               "plant section")
    more = f" (and {len(sources) - 1} more, equal)" if len(sources) > 1 else ""
    return Stated(values[0], sources[0][1] + more)


def fault_kinds(network) -> tuple[str, ...]:
    """The faults the environment may inject into this robot (all of ``FAULT_KINDS`` by default)."""
    return tuple(network.plant.get("faults", FAULT_KINDS))
