"""The compiled untimed core: the checker's breadth-first search generated as C and run.

Why: the Python search spends most of its time in the interpreter (a 47-element
tuple built per successor, a dict entry and a parent triple per state: about
500 bytes a state). Here a state is packed by its variables' domains into one
or two 64-bit words, the store is one array in breadth-first order with a
32-bit parent index and a 16-bit command per state, and the hash set is a table
of 32-bit indices (``native.c``). The model part (guards, effects, domains,
packing, invariants, antecedents, symmetry blocks) is generated from the
compiled system's IR, as ``semantics/successors.py`` generates the Python
successor function: one transition system, two executors. The Python search is
the reference; ``tests/verify/explicit/test_native.py`` checks that both store the same
states and give the same verdicts and counterexamples on every model the suite
uses. Without a C compiler, ``available()`` is False and the checker searches in
Python.

What comes back is a list of commands per counterexample; ``verify.runs.rerun``
re-executes them through ``TransitionSystem`` itself, so a path the core reports
is a run of the one compiled system or an internal error, never trusted as is.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

from ...semantics.expr import Expr
from ...semantics.system import FAULT, TransitionSystem

from ..results import ALL_FAILED, EXHAUSTED, NO_STEP, Stop, StopReason, memory_limit, state_limit, time_limit
from ..runtime import cbuild, representable
from ..runtime.budget import LimitReached

CORE = Path(__file__).with_name("native.c")
WHY = {"exhausted": EXHAUSTED, "failed": ALL_FAILED, "interrupted": Stop("interrupted", StopReason.INTERRUPTED)}


def available() -> bool:
    return cbuild.available()


def _layout(ts: TransitionSystem) -> list[tuple[int, int, int]]:
    """(word, bit offset, width) per variable: packed by domain, never across a word."""
    out, word, offset = [], 0, 0
    for v in ts.variables:
        width = max(1, (max(v.domain, 1) - 1).bit_length())
        if offset + width > 64:
            word, offset = word + 1, 0
        out.append((word, offset, width))
        offset += width
    return out


def model_source(ts: TransitionSystem, invariants: Sequence[Expr], watches: Sequence[Expr],
                 symmetry=None, steps: Sequence[int] = (), goal: Expr | None = None) -> str:
    """model.h for ``native.c``, every part generated from the IR of ``ts``; ``goal``, a
    recurrence's state, is progress for the liveness mode as a step command is."""
    if len(ts.commands) >= 0xFFFF:
        raise ValueError(f"{len(ts.commands):,} commands: the compiled core numbers them in 16 bits")
    layout = _layout(ts)
    words = layout[-1][0] + 1 if layout else 1
    w = len(ts.variables)
    out = [f"#define W {max(w, 1)}", f"#define NC {len(ts.commands)}", f"#define WORDS {words}",
           f"#define NINV {len(invariants)}", f"#define NWATCH {len(watches)}",
           cbuild.c_array("V", "INIT", ts.initial or (0,)),
           cbuild.c_array("uint32_t", "DOM", [v.domain for v in ts.variables] or (1,)),
           cbuild.c_array("unsigned char", "STEP", [k in set(steps) for k in range(len(ts.commands))] or (0,)),
           # faults are the environment's: exempt from weak fairness (a run may keep one unused for ever)
           cbuild.c_array("unsigned char", "FAIR", [c.klass != FAULT for c in ts.commands] or (0,))]
    out.append("static inline void pack(const V *s, uint64_t *p) {")
    for k in range(words):
        parts = [f"((uint64_t)s[{i}] << {off})" for i, (word, off, _) in enumerate(layout) if word == k]
        out.append(f"    p[{k}] = " + (" | ".join(parts) or "0") + ";")
    out.append("}")
    out.append("static inline void unpack(const uint64_t *p, V *s) {")
    for i, (word, off, width) in enumerate(layout):
        out.append(f"    s[{i}] = (V)((p[{word}] >> {off}) & {(1 << width) - 1}ULL);")
    out.append("}")
    out.append("static inline int in_domain(const V *t) {\n    for (int i = 0; i < W; i++)\n"
               "        if ((uint32_t)t[i] >= DOM[i]) return 0;\n    return 1;\n}")
    out.append("static int successors(const V *s, int16_t *out) {\n    int n = 0;")
    for urgent_pass in (True, False):
        for k, c in enumerate(ts.commands):
            if ts.urgent[k] == urgent_pass:
                out.append(f"    if ({cbuild.c_expr(c.guard)}) out[n++] = {k};")
        if urgent_pass:
            out.append("    if (n) return n;")
    out.append("    return n;\n}")
    out.append(cbuild.c_effect(ts))
    out.append(cbuild.c_cases("invariant", invariants, 1))
    out.append(cbuild.c_cases("watch", watches, 0))
    out.append(cbuild.c_cases("goal_case", [goal] if goal is not None else [], 0))
    out.append(f"#define HAS_GOAL {int(goal is not None)}")
    if symmetry is not None:
        frames = list(symmetry.frames.values())
        blen = len(next(iter(symmetry.blocks.values())))
        maxk = max(len(f) for f in frames)
        nlegs = max(symmetry.blocks) + 1
        out += [f"#define NFRAMES {len(frames)}", f"#define MAXK {maxk}", f"#define BLOCKLEN {blen}",
                cbuild.c_array("int", "FRAME_K", [len(f) for f in frames])]
        rows = ", ".join("{" + ", ".join(str(x) for x in list(f) + [0] * (maxk - len(f))) + "}" for f in frames)
        out.append(f"static const int FRAME_LEGS[][{maxk}] = {{{rows}}};")
        block_rows = ", ".join("{" + ", ".join(str(x) for x in symmetry.blocks.get(leg, (0,) * blen)) + "}"
                               for leg in range(nlegs))
        out.append(f"static const int BLOCK[][{blen}] = {{{block_rows}}};")
    else:
        out.append("#define NFRAMES 0")
    return "\n".join(out) + "\n"


@dataclass
class NativeResult:
    states: int
    transitions: int
    seconds: float
    depth: int
    exhausted: bool
    reason: str
    peak_kb: int                        # the core's peak resident memory
    store_bytes: int                    # what its state store and hash table hold allocated
    found: dict[int, list[int]] = field(default_factory=dict)      # invariant -> commands from the start
    deadlock: list[int] | None = None
    watched: dict[int, tuple[int, list[int]]] = field(default_factory=dict)   # watch -> (depth, commands)


def fits(ts: TransitionSystem, exprs: Sequence[Expr] = ()) -> bool:
    """Can the compiled core represent this model (and these invariants and watches) exactly?"""
    return len(ts.commands) < 0xFFFF and representable.fits(ts, list(exprs), "compiled")


def build(ts: TransitionSystem, invariants: Sequence[Expr], watches: Sequence[Expr], symmetry=None,
          steps: Sequence[int] = (), goal: Expr | None = None) -> Path:
    """The core's binary for this model (compiled once; cached by the hash of its source); a model
    whose values the core's 32-bit arithmetic cannot hold is refused (``Unrepresentable``)."""
    representable.require(ts, list(invariants) + list(watches) + ([goal] if goal is not None else []), "compiled")
    return cbuild.build(CORE, model_source(ts, invariants, watches, symmetry, steps, goal), "native")


def search(ts: TransitionSystem, invariants: Sequence[Expr], watches: Sequence[Expr], deadlock: bool,
           symmetry=None, limits=None, stop_all: bool = False, progress=None) -> NativeResult:
    """Run the compiled breadth-first search; ``limits`` as ``verify.results.Limits``."""
    binary = build(ts, invariants, watches, symmetry)
    max_states = getattr(limits, "max_states", None)
    timeout = getattr(limits, "timeout", None)
    memory = getattr(limits, "max_memory_mb", None)
    args = [str(binary), str(max_states or 0), repr(float(timeout or 0)), str(int(memory or 0)),
            str(int(symmetry is not None)), str(int(deadlock)), str(int(stop_all))]
    out, _, status, cut = cbuild.run_core(args, progress)
    return _parse(out, status, limits, cut)


def _records(out: str, status: int | None):
    return cbuild.core_records(out, status, "the compiled core")


def _parse(out: str, status: int | None, limits, cut: str | None) -> NativeResult:
    result = None
    for parts in _records(out, status):
        if parts[0] == "stats":
            why = parts[6]
            reason = WHY.get(why)
            if why in ("states", "time", "memory"):
                reason = {"states": lambda: state_limit(getattr(limits, 'max_states', 0) or 0),
                          "time": lambda: time_limit(getattr(limits, 'timeout', 0) or 0),
                          "memory": lambda: memory_limit(getattr(limits, 'max_memory_mb', 0), exact=True)}[why]()
            if why == "interrupted" and cut is not None:
                reason = cut
            result = NativeResult(int(parts[1]), int(parts[2]), float(parts[3]), int(parts[4]),
                                  parts[5] == "1", reason or Stop(why, StopReason.OTHER), int(parts[7]), int(parts[8]))
        elif parts[0] == "found":
            result.found[int(parts[1])] = [int(x) for x in parts[3:]]
        elif parts[0] == "deadlock":
            result.deadlock = [int(x) for x in parts[2:]]
        elif parts[0] == "watch":
            result.watched[int(parts[1])] = (int(parts[2]), [int(x) for x in parts[4:]])
    if result is None:
        cbuild.no_result("the compiled core", status, cut)
    return result


@dataclass
class NativeLiveness:
    holds: bool | None
    states: int
    stem: list[int] | None = None        # commands from the initial state to the cycle's first state
    cycle: list[int] | None = None       # commands around the cycle, back to that state
    reason: str = ""


def walk_liveness(ts: TransitionSystem, step_commands: Sequence[int], limits=None,
                  goal: Expr | None = None) -> NativeLiveness:
    """``verify.liveness.check_walk_liveness`` by the compiled core (the full graph, no symmetry):
    steps recur, or with ``goal`` a goal state does."""
    if not step_commands and goal is None:
        return NativeLiveness(None, 0, reason=NO_STEP)
    binary = build(ts, [], [], None, sorted(step_commands), goal)
    max_states = getattr(limits, "max_states", None)
    timeout = getattr(limits, "timeout", None)
    memory = getattr(limits, "max_memory_mb", None)
    args = [str(binary), str(max_states or 0), repr(float(timeout or 0)), str(int(memory or 0)), "0", "0", "0", "1"]
    out, _, status, cut = cbuild.run_core(args)
    if cut is not None:
        raise LimitReached(cut)  # the liveness phase reports the limit; a partial graph decides nothing
    result = NativeLiveness(None, 0)
    for parts in _records(out, status):
        if parts[0] == "live":
            result.holds = {"0": False, "1": True}.get(parts[1])
            if parts[1] == "2":
                result.states = int(parts[3])
                made = {"states": lambda: state_limit(max_states or 0), "time": lambda: time_limit(timeout or 0),
                        "memory": lambda: memory_limit(memory, exact=True)}.get(parts[2])
                result.reason = made() if made else Stop(parts[2], StopReason.OTHER)
        elif parts[0] == "stem":
            result.stem = [int(x) for x in parts[2:]]
        elif parts[0] == "cycle":
            result.cycle = [int(x) for x in parts[2:]]
        elif parts[0] == "states":
            result.states = int(parts[1])
    return result
