"""Verification of a compiled network: one front door over engines in layers.

    from gaitnet.verify import check, CheckOptions, Checker, Limits
    report = check(network, ts, properties, Limits(timeout=60), CheckOptions(checker=Checker.TIMED))

The layers, each a sub-package that imports only from the ones before it:

* ``results``: what every engine answers with (``Report``, ``PropertyResult``,
  ``StopReason``, ``Limits``, vacuity);
* ``runtime/``: what every engine runs on (deadlines the work polls, child
  processes stopped by pid, the C toolchain and its cache, the integer domains a
  back end can represent, progress);
* ``properties/``: what is checked (the library, the user's invariants, value
  sets, the typed ``Claim`` of a counterexample and its confirmation);
* the engines: ``explicit/`` (breadth-first and depth-first search, the
  compiled core, partial-order and symmetry reduction, walk-liveness, mutation
  analysis), ``spin/`` (Promela, SPIN's verifier), ``timed/`` (the zone graph,
  its C core, TChecker and UPPAAL exports), ``fuzz/`` (hypothesis campaigns),
  ``cosim/`` (the network driving the pybullet framewalker);
* ``front_door``: ``check``, which picks the engine and decides which options
  combine.

Imports ``gaitnet.network``, ``gaitnet.semantics`` and ``gaitnet.plant`` only.
"""

from .front_door import CheckOptions, Checker, check
from .results import Limits, PropertyResult, Report, Stop, StopReason, verdict

__all__ = ["CheckOptions", "Checker", "Limits", "PropertyResult", "Report", "Stop", "StopReason", "check", "verdict"]
