"""The searches the timed core runs, named once for the Python side and the generated C.

``ccore.model_source`` writes ``c_definitions()`` into every ``model.h``: ``core.c`` tests
``MODE_HULL`` and the Python side passes a ``Mode``, so the numbers live here alone and a
new mode is added here.
"""

from __future__ import annotations

import enum


class Mode(enum.IntEnum):
    EXACT_INCLUSION = 0     # the exact zone graph; a zone included in a stored one is dropped
    EXACT_EQUALITY = 1      # the exact zone graph, zones kept unless equal, with its edges (cycles)
    HULL = 2                # one zone per discrete state, widened to the convex hull
    HULL_EDGES = 3          # the hull graph with its edges (cycles)
    EXACT_IN_EPISODE = 4    # exact while an observed episode lasts, the hull before it

    @property
    def description(self) -> str:
        """How a search of this mode is listed in a report's ``searches``."""
        return DESCRIPTIONS[self]

    @property
    def c_name(self) -> str:
        return f"MODE_{self.name}"


DESCRIPTIONS = {Mode.EXACT_INCLUSION: "exact zone graph (inclusion)", Mode.EXACT_EQUALITY: "exact zone graph (equality)",
                Mode.HULL: "convex-hull zone graph", Mode.HULL_EDGES: "convex-hull zone graph with edges",
                Mode.EXACT_IN_EPISODE: "zone graph exact during the episode, convex hull before it"}


def c_definitions() -> str:
    """``#define MODE_...`` lines for model.h."""
    return "\n".join(f"#define {m.c_name} {int(m)}" for m in Mode)
