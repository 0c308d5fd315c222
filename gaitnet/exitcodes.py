"""Exit statuses shared by every command, so scripts can rely on them."""

HOLDS = 0          # valid / every property holds / run passed
FAILS = 1          # a property fails (a counterexample was found)
BAD_INPUT = 2      # bad input or usage: the message says which entry and how to fix it
