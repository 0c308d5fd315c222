"""The timed engine: every delay a window, decided on zones (difference-bound matrices).

``automata`` is the network as timed automata (one clock a pending command);
``dbm`` the zones; ``zone_graph`` the symbolic successors; ``search`` the
reachability search over them and ``ccore`` (``core.c``) the same search in C;
``modes`` names the searches both sides run; ``observers`` the properties and
bounds as observers; ``symmetry`` the leg symmetry on zones; ``concrete`` turns
a symbolic path into a run with exact times; ``digital`` is the integer-time
reference the zone search is tested against; ``checker`` puts them together
into verdicts and sup bounds; ``tchecker`` and ``uppaal`` export the same model
for those tools.
"""

__all__ = ["automata", "ccore", "checker", "concrete", "dbm", "digital", "modes", "observers", "search",
           "symmetry", "tchecker", "uppaal", "zone_graph"]
