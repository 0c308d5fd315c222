"""The plant: the interface between controller and robot, the abstract framewalker
used for checking, and the pybullet framewalker with its terrains, sensors and
actuators used for co-simulation.

Imports ``network`` and ``semantics`` only.
"""
