"""Which properties a check runs, under which names: the rule lives here, not in the command line.

A check runs the library's properties it is asked for (every default one when
nothing is named), the file's ``properties:`` (all of them, or those
``--property`` names), the ``--invariant`` texts and the command line's own
``--always/--never/--response/--bound``. Every property has one name, and a name
means one property: the library's names are reserved by the file format, a
file's names are unique within it, and the command line's are numbered per
kind (``always-1``, ``always-2``) past any name the file already uses, so a
counterexample's claim always names the property whose text it carries.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Sequence

from ...network import Network
from ...network.property_specs import KINDS, RESERVED_NAMES, PropertySpec, parse_option
from ...semantics.system import TransitionSystem
from .invariants import invariant
from .language import from_spec
from .library import DEFAULT, LIBRARY, library_property
from .property import Property, PropertyError

COMMAND_LINE_NAME = re.compile(r"^(?P<kind>always|never|response|bound|recurs)-[1-9][0-9]{0,5}$")


@dataclass(frozen=True)
class Asked:
    """What a check was asked for, as the command line (or a library caller) says it."""

    names: tuple[str, ...] = ()                    # --property: library or file names
    invariants: tuple[str, ...] = ()               # --invariant TEXT
    given: tuple[tuple[str, str], ...] = ()        # (kind, text) of --always/--never/--response/--bound
    everything: bool = False                       # --all: every default library property as well

    @property
    def defaults(self) -> bool:
        """Does the check run the library's default properties? When nothing else is named, or with --all."""
        return self.everything or not (self.names or self.invariants or self.given)


def command_line_specs(asked: Asked, taken: Sequence[str] = ()) -> list[PropertySpec]:
    """The command line's own properties as specs, named ``KIND-N`` with the smallest numbers that are
    neither reserved nor ``taken`` (the file's names), in the order given."""
    used = set(RESERVED_NAMES) | set(taken)
    next_number = {kind: 1 for kind in KINDS}
    specs = []
    for kind, text in asked.given:
        n = next_number[kind]
        while f"{kind}-{n}" in used:
            n += 1
        next_number[kind] = n + 1
        used.add(f"{kind}-{n}")
        specs.append(parse_option(kind, text, n))
    return specs


def planned_names(asked: Asked, own: Sequence[str] = ()) -> list[str]:
    """The names a check will report, in order (what a check stopped before its report lists)."""
    library = [n for n in asked.names if n not in own]
    if asked.defaults:
        library = [n for n in DEFAULT if n not in library] + library
    chosen = [n for n in asked.names if n in own] if asked.names else list(own)
    return list(dict.fromkeys([*library, *asked.invariants, *chosen,
                               *(spec.name for spec in command_line_specs(asked, own))]))


def select(network: Network, ts: TransitionSystem, asked: Asked) -> list[Property]:
    """The properties a check runs, each resolved against ``ts``; every name once (``PropertyError``
    naming both places where two properties would share one)."""
    own = {spec.name: spec for spec in network.properties}
    library = [n for n in asked.names if n not in own]
    if asked.defaults:
        library = [n for n in DEFAULT if n not in library] + library
    properties = [library_property(n, network, ts) for n in dict.fromkeys(library)]
    properties += [invariant(text, network, ts) for text in dict.fromkeys(asked.invariants)]
    specs = [own[n] for n in dict.fromkeys(asked.names) if n in own] if asked.names else list(own.values())
    specs += command_line_specs(asked, tuple(own))
    properties += [from_spec(spec, network, ts, RESERVED_NAMES) for spec in specs]
    _unique(properties)
    return properties


def _unique(properties: Sequence[Property]) -> None:
    seen: dict[str, str] = {}
    for prop in properties:
        where = prop.source or ("the library" if prop.name in LIBRARY else "--invariant")
        if prop.name in seen:
            raise PropertyError(f"two properties are named '{prop.name}': {seen[prop.name]} and {where}",
                                entry=where, fix="give every property its own name")
        seen[prop.name] = where
