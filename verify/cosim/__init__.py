"""Co-simulation: the compiled network walking the pybullet framewalker.

The public surface: ``CoSimulation`` (one run), ``CosimResult`` (its
metrics), ``SCENARIOS`` and ``Scenario`` (the named terrains), ``trace_text``
(a run as JSON lines). Inside: ``master`` (the sensing/decide/actuate loop),
``record`` (the controller-side account of a run), ``truth`` (monitors computed
from the physics alone, with ``actuators``, ``collision``, ``bumps``, ``tipping``
and ``settling``, each reporting ``findings``), ``faults`` (equipment faults
such as ``tether@T``), ``scenarios``, ``sweep`` (many runs in processes or on
a Dask cluster) and ``regression`` (goldens and tolerances). What the robot
itself senses and estimates (the sensing map, the posture plane fit, the
tether) lives in ``plant``.
"""

from .faults import TetherCut, parse_fault
from .findings import Finding
from .master import SENSING_HZ, CoSimulation, CosimResult, trace_text
from .scenarios import SCENARIOS, Scenario, parse_rock, with_rocks

__all__ = ["SCENARIOS", "SENSING_HZ", "CoSimulation", "CosimResult", "Finding", "Scenario", "TetherCut",
           "parse_fault", "parse_rock", "trace_text", "with_rocks"]
