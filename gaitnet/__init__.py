"""gaitnet: the application layer, the ``gaitnet`` command and the report.

It only composes the four packages below it (network, semantics, plant,
verify); nothing here defines semantics of its own.
"""

__version__ = "0.1.0"
