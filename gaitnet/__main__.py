"""``python -m gaitnet`` is the ``gaitnet`` command."""

import sys

from .cli import main

sys.exit(main())
