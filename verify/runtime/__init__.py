"""What every engine runs on: limits the work polls, the child processes it starts, the C toolchain.

``budget`` holds the deadlines and the Ctrl-C mark that every search polls (no
limit is ever raised into running code); ``processes`` starts each child (gcc,
the compiled cores, SPIN's pan, TChecker) in its own process group and stops it
by pid; ``cbuild`` compiles generated C into a private cache; ``representable``
says which integers a back end's fixed-width state can hold, so that a model it
cannot represent is refused rather than truncated; ``progress`` is the one-line
display of a long search.
"""

from .budget import STOPPED, CtrlCMarks, Deadline, LimitReached, interrupt_reason, poll
from .processes import kill_all

__all__ = ["STOPPED", "CtrlCMarks", "Deadline", "LimitReached", "interrupt_reason", "kill_all", "poll"]
