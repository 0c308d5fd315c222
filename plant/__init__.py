"""The plant: the abstract framewalker used for checking, and the parts of the
pybullet framewalker used for co-simulation (the robot, its terrains, servos,
sensing map, posture estimate and tether).

Imports ``gaitnet.network`` and ``gaitnet.semantics`` only.
"""

from .framewalker import FAULT_KINDS, AbstractFramewalker, FramewalkerParameters, make_plant

__all__ = ["AbstractFramewalker", "FAULT_KINDS", "FramewalkerParameters", "make_plant"]
