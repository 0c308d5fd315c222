"""What is checked, and what a counterexample claims.

``property`` is the one property type (an expression over the compiled system, or a
structural check, with the situation it is about); ``library`` builds the named
properties for any network from the roles its behaviors play; ``invariants``
parses the user's own; ``value_sets`` over-approximates the values each variable
can take (so a condition that can never hold is seen before a search); ``evidence``
is the typed ``Claim`` a counterexample trace carries and the check that a replay
confirms exactly what it claims.
"""

from .evidence import Claim, confirm
from .invariants import invariant, names_for_invariants
from .library import DEFAULT, LIBRARY, library_property
from .property import Property, PropertyError

__all__ = ["DEFAULT", "LIBRARY", "Claim", "Property", "PropertyError", "confirm", "invariant", "library_property",
           "names_for_invariants"]
