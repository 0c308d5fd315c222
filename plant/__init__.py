"""The plant: the interface between controller and robot, the abstract framewalker
used for checking, and (later) the pybullet framewalker with its terrains,
sensors and actuators used for co-simulation.

Imports ``network`` and ``semantics`` only.
"""

from gaitnet.plant.framewalker import FAULT_KINDS, AbstractFramewalker, FramewalkerParameters, make_plant

__all__ = ["AbstractFramewalker", "FAULT_KINDS", "FramewalkerParameters", "make_plant"]
