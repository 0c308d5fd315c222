"""``python -m gaitnet`` is the ``gaitnet`` command."""

from .entry import run

run()
