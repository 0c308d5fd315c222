"""SPIN as a back end: the model as Promela, SPIN's verifier built and run, its trails read back.

``promela`` writes the compiled system (every name an identifier by construction,
every comment made safe); ``runner`` runs spin and pan for the export's own
checks; ``backend`` builds pan once per model (cached), runs it under the check's
limits, and re-executes every trail through the compiled system, so that a SPIN
verdict is reported only when gaitnet's own semantics confirms it.
"""

from .backend import SpinOptions, check_spin
from .promela import to_promela

__all__ = ["SpinOptions", "check_spin", "to_promela"]
