"""The compiled timed core: the zone-graph search of ``search.py`` generated as C and run.

Why C: the zone graph of Dante II with delayed links and two faults has millions of
symbolic states, each a 20 x 20 matrix; Python's interpreter costs a hundred times
more per matrix entry than the arithmetic. The model part (guards, effects, windows,
invariants, the observer, the symmetry tables) is generated here from the compiled
system's IR, as ``semantics/successors.py`` generates the Python successor function:
one transition system, two executors, and tests check they give the same counts and
verdicts. The fixed part is ``core.c``. A binary is built once per model (cached by
the hash of its source) with the C compiler on the PATH (``cc``, or ``$CC``); without
one, ``available()`` is False and the checker uses the Python search.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import permutations
from pathlib import Path
from typing import Sequence

from ...semantics.expr import Expr, reads
from ...semantics.system import FAULT, TransitionSystem

from ..results import Stop, StopReason
from .modes import Mode, c_definitions
from ..runtime import cbuild
from ..runtime.representable import Unrepresentable, require, window_problem
from ..runtime.budget import poll
from ..runtime.cbuild import available, c_array, c_expr, compiler  # noqa: F401 - the names callers use
from ..properties.episode import Episode
from .symmetry import LEG

SPLIT = "zones split past the limit"       # a search given up by design (``run``'s split_limit)
# the sentences core.c ends a search with (its protocol), and what each means
CORE_REASONS = {"zone graph exhausted": StopReason.EXHAUSTED, "interrupted (Ctrl-C)": StopReason.INTERRUPTED,
                "every watched property failed; search stopped": StopReason.ALL_FAILED,
                "state limit reached": StopReason.STATE_LIMIT, "time limit reached": StopReason.TIME_LIMIT,
                "memory limit reached": StopReason.MEMORY_LIMIT, SPLIT: StopReason.SPLIT}
CORE = Path(__file__).with_name("core.c")


def model_source(ts: TransitionSystem, invariants: Sequence[Expr], episode: Episode | Sequence[Episode] | None,
                 cap: int, symmetry, step_commands: Sequence[int] = (), windows_at_run: bool = False,
                 goal: Expr | None = None) -> str:
    """model.h for ``core.c``: every part generated from the IR of ``ts``.

    ``goal``: for a recurrence (``recurs``), the state whose reaching counts as progress in the
    liveness pass, as a step command's firing does.

    ``episode``: one episode to observe, or several (one search then measures each: ``CoreResult.sups``).

    ``windows_at_run``: the commands' windows are read when the core starts (``run``'s
    ``windows``) instead of being compiled in, so models that differ only in their windows
    (a margin search's probes) share one binary."""
    n, w = len(ts.commands), len(ts.variables)
    refuse(ts, invariants, symmetry)
    widest = max((v.domain for v in ts.variables), default=1)
    storage = "uint8_t" if widest <= 1 << 8 else "uint16_t" if widest <= 1 << 16 else "uint32_t"
    out = [f"typedef {storage} V;", f"#define W {w}", f"#define NC {n}", f"#define NINV {len(invariants)}",
           c_definitions()]
    out.append(c_array("int", "INIT", ts.initial))
    out.append(f"#define BUDGET {-1 if ts.facts.budget is None else ts.facts.budget}")
    if windows_at_run:
        out += ["#define WINDOWS_AT_RUN 1", "static int LO[NC > 0 ? NC : 1], HI[NC > 0 ? NC : 1];"]
    else:
        out += ["#define WINDOWS_AT_RUN 0", c_array("int", "LO", [c.window[0] for c in ts.commands]),
                c_array("int", "HI", [c.window[1] for c in ts.commands])]
    urgent = list(ts.urgent)
    out.append(c_array("unsigned char", "URG", urgent))
    out.append(c_array("unsigned char", "CLK", [not urgent[i] and c.klass != FAULT for i, c in enumerate(ts.commands)]))
    steps = set(step_commands)
    out.append(c_array("unsigned char", "STEP", [i in steps for i in range(n)]))
    out.append(cbuild.c_cases("goal_case", [goal] if goal is not None else [], 0))
    out.append(f"#define HAS_GOAL {int(goal is not None)}")
    # the enabled commands as bits, 64 a word: a state enables a few of the model's commands, and the
    # list of them is read a word at a time
    out.append("#define NCW ((NC + 63) / 64 > 0 ? (NC + 63) / 64 : 1)")
    out.append("#define SETBIT(w, k, on) ((w)[(k) >> 6] = ((w)[(k) >> 6] & ~(1ULL << ((k) & 63))) "
               "| ((uint64_t)((on) != 0) << ((k) & 63)))")
    out += _guards(ts)
    out += _guards_after(ts)
    out.append(cbuild.c_effect(ts))
    out.append(cbuild.c_cases("invariant", invariants, 1))
    observed = [] if episode is None else [episode] if isinstance(episode, Episode) else list(episode)
    if len(observed) > MAX_EPISODES:
        raise ValueError(f"one timed search observes at most {MAX_EPISODES} episodes, not {len(observed)}")
    wide = [tag for e in observed for tag in e.during if not -128 <= tag <= 127]
    if wide:        # a node stores each episode's tag (leg + 1) in a signed byte
        raise Unrepresentable(f"the compiled timed core cannot represent this model: an episode of leg {wide[0] - 1} "
                              "(tags are stored in a byte: legs up to 126)", entry="--timed",
                              fix="number the legs from 0 (the Python timed search decides it)")
    out += _observer_source(observed, cap)
    legs = list(ts_legs(ts))
    out.append(f"#define NLEGS {max(legs) + 1 if legs else 0}")
    out += _symmetry_source(symmetry, legs, ts)
    return "\n".join(out) + "\n"


def _guards(ts: TransitionSystem) -> list[str]:
    """``guard(k, s)``, each command's guard written once (one case of one switch), and ``guards``,
    every guard of a state. Each guard appears once in the source, so its size (and the compile's
    time) grows with the model, never with the product of its commands and their readers."""
    out = ["static int guard(int k, const V *s) {", "    (void)s;", "    switch (k) {"]
    for i, c in enumerate(ts.commands):
        poll()
        out.append(f"    case {i}: return {c_expr(c.guard)};")
    out += ["    }", "    return 0;", "}",
            "static void guards(const V *s, uint64_t *en) {",
            "    memset(en, 0, sizeof(uint64_t) * NCW);",
            "    for (int k = 0; k < NC; k++) SETBIT(en, k, guard(k, s));", "}"]
    return out


def _guards_after(ts: TransitionSystem) -> list[str]:
    """``guards_after(c, s, en, ent)``: the guards after command ``c`` fired, from those before it (``en``)
    by evaluating again only the guards that read a variable ``c`` assigns (a firing changes a few
    variables, and evaluating every guard of every successor was a tenth of the search). Two tables
    say which: the variables each command assigns, and the guards that read each variable, so the
    source grows with the model (a guard reading two assigned variables is evaluated twice, to the
    same bit)."""
    readers: list[list[int]] = [[] for _ in ts.variables]
    for k, c in enumerate(ts.commands):
        for var in sorted(reads(c.guard)):
            readers[var].append(k)
    assigns, assign_at, reader, reader_at = [], [0], [], [0]
    for c in ts.commands:
        poll()
        assigns += sorted({var for var, _ in c.assign if readers[var]})
        assign_at.append(len(assigns))
    for guards in readers:
        reader += guards
        reader_at.append(len(reader))
    return [c_array("int", "ASSIGNS", assigns or [0]), c_array("int", "ASSIGN_AT", assign_at),
            c_array("int", "READERS", reader or [0]), c_array("int", "READER_AT", reader_at),
            "static void guards_after(int c, const V *s, const uint64_t *en, uint64_t *ent) {",
            "    memcpy(ent, en, sizeof(uint64_t) * NCW);",
            "    for (int a = ASSIGN_AT[c]; a < ASSIGN_AT[c + 1]; a++)",
            "        for (int j = READER_AT[ASSIGNS[a]]; j < READER_AT[ASSIGNS[a] + 1]; j++)",
            "            SETBIT(ent, READERS[j], guard(READERS[j], s));",
            "}"]


MAX_EPISODES = 8          # episodes one search observes at once (their legs are a bit each in a byte)


def _observer_source(episodes: Sequence[Episode], cap: int) -> list[str]:
    """The episode observers: for each episode, which tags it has, when one starts and ends."""
    width = max([len(e.during) for e in episodes] + [1])
    out = [f"#define NEP {len(episodes)}", f"#define MAXTAGS {width}", f"#define OBS_CAP {cap}"]
    rows = [list(e.during) + [0] * (width - len(e.during)) for e in episodes] or [[0] * width]
    out.append(c_array("int", "NOBS_TAGS", [len(e.during) for e in episodes] or [0]))
    out.append(f"static const int OBS_TAGS[][{width}] = {{"
               + ", ".join("{" + ", ".join(str(x) for x in r) + "}" for r in rows) + "};")
    out.append(c_array("int", "OBS_BRANCH", [int(e.branch) for e in episodes] or [0]))
    starts, ends = [], []
    for k, episode in enumerate(episodes):
        for tag in episode.during:
            starts.append(f"    case {k * 1024 + tag + 512}: return {c_expr(episode.starts(tag), 'a')};")
            ends.append(f"    case {k * 1024 + tag + 512}: return {c_expr(episode.ends(tag), 'a')};")
    # the predicate whose rising begins an episode, and the one whose truth ends it (for an
    # ``until`` episode, its answer), by (episode, tag)
    out.append("static int obs_p(int e, int tag, const V *a) {\n    (void)a; switch (e * 1024 + tag + 512) {")
    out += starts
    out.append("    }\n    return 0;\n}")
    out.append("static int obs_ends(int e, int tag, const V *a) {\n    (void)a; switch (e * 1024 + tag + 512) {")
    out += ends
    out.append("    }\n    return 1;\n}")
    out.append("static int obs_start(int e, int tag, int c, const V *b, const V *a) {\n"
               "    (void)e; (void)tag; (void)c; (void)b; (void)a;\n    switch (e) {")
    for k, episode in enumerate(episodes):
        after = sorted(episode.after)
        if after:
            cases = " ".join(f"case {c}:" for c in after)
            out.append(f"    case {k}: switch (c) {{ {cases} return obs_p(e, tag, a); }} return 0;")
        else:
            out.append(f"    case {k}: return obs_p(e, tag, a) && !obs_p(e, tag, b);")
    out.append("    }\n    return 0;\n}")
    # an episode under way in the initial state: its start holds there (one begun by a command never is)
    out.append("static int obs_init(int e, int tag, const V *a) {\n    (void)tag; (void)a; switch (e) {")
    for k, episode in enumerate(episodes):
        out.append(f"    case {k}: return {'0' if episode.after else 'obs_p(e, tag, a)'};")
    out.append("    }\n    return 0;\n}")
    return out


def _symmetry_source(symmetry, legs: list[int], ts: TransitionSystem) -> list[str]:
    """The leg symmetry's tables: frames, each leg's variable block, every command permutation, and
    which frames each command can change (a frame it writes no variable of stays sorted: its legs
    need no sorting after the firing)."""
    out: list[str] = []
    if symmetry is not None:
        frames = symmetry.frames
        out.append(f"#define NFRAMES {len(frames)}")
        out.append(f"#define BLOCKLEN {len(next(iter(symmetry.blocks.values())))}")
        out.append(c_array("int", "FRAME_K", [len(f) for f in frames]))
        width = max(len(f) for f in frames)
        rows = ", ".join("{" + ", ".join(str(x) for x in list(f) + [0] * (width - len(f))) + "}" for f in frames)
        out.append(f"static const int FRAME_LEGS[][{width}] = {{{rows}}};")
        nlegs = max(legs) + 1
        blen = len(next(iter(symmetry.blocks.values())))
        block_rows = []
        for leg in range(nlegs):
            b = symmetry.blocks.get(leg, (0,) * blen)
            block_rows.append("{" + ", ".join(str(x) for x in b) + "}")
        out.append(f"static const int BLOCK[][{blen}] = {{{', '.join(block_rows)}}};")
        tables = []
        for f in frames:
            perms = []
            for pos_of in permutations(range(len(f))):
                # pos_of[i] = new position of the leg at position i
                pi = {f[i]: f[pos_of[i]] for i in range(len(f))}
                perms.extend(symmetry.command_perm(pi))
            tables.append(c_array("int16_t", f"CPERM_{len(tables)}", perms))
        out += tables
        out.append("static const int16_t *CPERM[] = {" + ", ".join(f"CPERM_{i}" for i in range(len(frames))) + "};")
        frame_of = {leg: k for k, f in enumerate(frames) for leg in f}
        var_frame = {var: frame_of[leg] for leg, block in symmetry.blocks.items() if leg in frame_of for var in block}
        every = (1 << len(frames)) - 1 if len(frames) < 64 else (1 << 64) - 1
        masks = []
        for c in ts.commands:
            if len(frames) >= 64:
                masks.append(every)     # more frames than mask bits: every frame is sorted again
                continue
            mask = 0
            for var, _ in c.assign:
                if var in var_frame:
                    mask |= 1 << var_frame[var]
            masks.append(mask)
        out.append("static const uint64_t FRAME_TOUCH[] = {" + ", ".join(f"{m}ULL" for m in masks or [0]) + "};")
        out.append(c_array("int", "LEG_FRAME", [frame_of.get(leg, -1) for leg in range(nlegs)]))
    else:
        out.append("#define NFRAMES 0")
    return out


MAX_COMMANDS = 32_000      # commands are numbered in 16 bits
MAX_LEGS = 127             # an episode of a leg is tagged leg + 1 in a signed byte (permutations: a byte a leg)
MAX_FRAME_LEGS = 6         # symmetry tables hold k! permutations per frame of k legs


def refuse(ts: TransitionSystem, invariants: Sequence[Expr], symmetry=None) -> None:
    """Raise ``Unrepresentable`` for a model the timed core's fixed layout cannot hold exactly."""
    require(ts, list(invariants), "timed")
    why = None
    if len(ts.commands) > MAX_COMMANDS:
        why = f"{len(ts.commands):,} commands (at most {MAX_COMMANDS:,})"
    legs = ts_legs(ts)
    if legs and max(legs) + 1 > MAX_LEGS:
        why = f"legs numbered up to {max(legs)} (at most {MAX_LEGS - 1})"
    if symmetry is not None and any(len(f) > MAX_FRAME_LEGS for f in symmetry.frames):
        why = f"a frame of more than {MAX_FRAME_LEGS} legs under the leg symmetry"
    if why is not None:
        raise Unrepresentable(f"the compiled timed core cannot represent this model: {why}", entry="--timed",
                              fix="the Python timed search decides it (no C compiler, or a smaller model)")


def fits(ts: TransitionSystem, invariants: Sequence[Expr]) -> bool:
    try:
        refuse(ts, invariants)
    except Unrepresentable:
        return False
    return True


def ts_legs(ts: TransitionSystem) -> list[int]:
    found = set()
    for v in ts.variables:
        for m in LEG.finditer(v.name):
            found.add(int(m.group(1)))
    for c in ts.commands:
        for m in LEG.finditer(c.name):
            found.add(int(m.group(1)))
    return sorted(found)


def build(source: str) -> Path:
    """Compile core.c with ``source`` as model.h; cached by the hash of both."""
    return cbuild.build(CORE, source, "timed")


@dataclass
class CorePath:
    commands: list[int]
    perms: list[tuple[int, ...]]      # per node on the path: leg -> leg of its canonicalization


@dataclass
class CoreResult:
    nodes: int
    discrete: int
    transitions: int
    seconds: float
    complete: bool
    reason: str
    found: dict[int, CorePath] = field(default_factory=dict)
    deadlock: CorePath | None = None
    sup: int | None = None              # the first (or only) episode's bound and the path to it
    sup_path: CorePath | None = None
    sups: dict[int, tuple[int, CorePath]] = field(default_factory=dict)   # every episode's, by its index
    live: bool | None = None
    stem: CorePath | None = None
    cycle: list[int] | None = None


def _path(fields: list[str]) -> CorePath:
    count = int(fields[0])
    commands = [int(x) for x in fields[1:1 + count]]
    bar = fields.index("|")
    perms = [tuple(int(x) for x in p.split(",")) if p != "-" else () for p in fields[bar + 1:]]
    return CorePath(commands, perms)


def run(binary: Path, mode: Mode, max_states: int | None, timeout: float | None, max_memory_mb: int | None,
        symmetry: bool, stop_when_found: bool = False,
        progress=None, budget_floor: int | None = None,
        windows: Sequence[tuple[int, int]] | None = None, split_limit: int | None = None) -> CoreResult:
    """Run a built core; ``windows`` (every command's [lo, hi]) for a core built with ``windows_at_run``.

    ``split_limit`` K: the search gives up (reason ``SPLIT``) once it has K % more zones than
    discrete states, past a quarter million zones; a caller with a cheaper way to the answer asks."""
    args = [str(binary), str(int(mode)), str(max_states or 0), str(timeout or 0), str(max_memory_mb or 0),
            str(int(symmetry)), str(int(stop_when_found)),
            str(-1 if budget_floor is None else budget_floor)]
    held = None
    if windows is not None:
        too_long = window_problem(windows)
        if too_long is not None:        # a probe's windows (a margin search) past what the zones hold
            raise Unrepresentable(f"the compiled timed core cannot represent these windows: {too_long}",
                                  entry="--timed", fix="shorter delay windows")
        import os
        import tempfile
        fd, held = tempfile.mkstemp(prefix="windows-", suffix=".txt", dir=binary.parent)
        with os.fdopen(fd, "w") as f:
            f.write(" ".join(f"{lo} {hi}" for lo, hi in windows) + "\n")
        args.append(held)
    if split_limit:
        args += [] if windows is not None else ["-"]
        args.append(str(split_limit))
    try:
        out, err, status, cut = cbuild.run_core(args, progress)
    finally:
        if held is not None:
            Path(held).unlink(missing_ok=True)
    result = None

    def refusal(words: str) -> Unrepresentable:         # "clocks more than N clocks active at once"
        return Unrepresentable(f"the compiled timed core cannot represent this model: {words.partition(' ')[2]}",
                               entry="--timed", fix="fewer commands with a delay window enabled at once")
    for parts in cbuild.core_records(out, status, "the timed core", refusal):
        if parts[0] == "stats":
            said = " ".join(parts[6:])
            result = CoreResult(int(parts[1]), int(parts[2]), int(parts[3]), float(parts[4]), parts[5] == "1",
                                Stop(said, CORE_REASONS.get(said, StopReason.OTHER)))
        elif parts[0] == "found":
            result.found[int(parts[1])] = _path(parts[2:])
        elif parts[0] == "deadlock":
            result.deadlock = _path(parts[2:])
        elif parts[0] == "sup":             # sup EPISODE VALUE PATH
            result.sups[int(parts[1])] = (int(parts[2]), _path(parts[3:]))
            if parts[1] == "0":
                result.sup, result.sup_path = result.sups[0]
        elif parts[0] == "stem":
            result.stem = _path(parts[2:])
        elif parts[0] == "cycle":
            result.cycle = [int(x.split(":")[0]) for x in parts[2:]]
        elif parts[0] == "live":
            result.live = {"0": False, "1": True}.get(parts[1])     # 2: undecided (lo = 0 commands)
    if result is None:
        cbuild.no_result("the timed core", status, cut, err)
    if cut is not None and not result.complete:
        result.reason = cut
    return result
