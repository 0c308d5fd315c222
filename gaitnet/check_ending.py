"""The one ending of ``gaitnet check``, untimed and timed: the counterexample written, the
verdicts printed, the exit status.

Both paths end here so that ``--strict``, an unwritable ``--counterexample`` and the exit
status cannot differ between them: the verdicts are printed first whatever happens to the
file, a file that cannot be written is then named on stderr (and under ``errors`` in the
JSON) with exit 2, and otherwise the report's ``outcome`` decides the status.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Callable

from gaitnet.exitcodes import BAD_INPUT, OUTCOME_STATUS
from gaitnet.network import printable, write_atomic
from gaitnet.verify.results import Report


def end_check(args: argparse.Namespace, report: Report, trace_text: Callable[[], str] | None,
              document: Callable[[str | None], dict], text: Callable[[str | None], None]) -> int:
    """Write ``trace_text()`` to ``--counterexample`` (when asked, and there is one), then print
    ``document(path)`` as JSON or ``text(path)``, ``path`` being the file written or None."""
    written, errors = None, []
    if args.counterexample and trace_text is not None:
        try:
            write_atomic(args.counterexample, trace_text())
            written = args.counterexample
        except OSError as err:      # the verdict is still printed; the missing file is reported after it
            errors.append(f"cannot write the counterexample {args.counterexample}: {err.strerror or err} "
                          "(fix: check the path and its permissions)")
    if args.json:
        info = document(written)
        if errors:
            info["errors"] = errors
        print(json.dumps(info, indent=2))
    else:
        text(written)
    if errors:
        print(f"gaitnet check: {printable(errors[0])}", file=sys.stderr)
        return BAD_INPUT
    return OUTCOME_STATUS[report.outcome(bool(getattr(args, "strict", False)))]
