"""Exit statuses shared by every command, so scripts can rely on them."""

from gaitnet.verify.results import Outcome

HOLDS = 0          # valid / every property holds / run passed
FAILS = 1          # a property fails (a counterexample was found)
BAD_INPUT = 2      # bad input or usage: the message says which entry and how to fix it
CUT_SHORT = 3      # a limit or Ctrl-C ended the work before every verdict was reached; what ran is kept
INTERNAL = 4       # a defect in gaitnet itself: the message asks for a report with the file

OUTCOME_STATUS = {Outcome.HOLDS: HOLDS, Outcome.FAILS: FAILS, Outcome.UNDECIDED: CUT_SHORT}   # a check's report
