"""``python -m gaitnet`` is the ``gaitnet`` command."""

from gaitnet.entry import run

run()
