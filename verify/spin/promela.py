"""Promela export: the compiled transition system written for SPIN.

The model is one process whose ``do`` loop has one option per command, each an
``atomic`` block: guard, then the simultaneous assignments (through a scratch
array that is reset inside the block, so it adds nothing to SPIN's state), then
an ``assert`` of the invariants being checked. Urgency is written out: a
command that is not urgent is guarded by ``!URGENT``, the disjunction of the
urgent commands' guards, exactly as ``TransitionSystem.successors`` does. A
state with no enabled option is an invalid end state, which SPIN reports as a
deadlock. With ``-DNOREDUCE`` SPIN's stored states are then the same states
gaitnet's checker stores; tests/verify compare the counts and the verdicts.

Nothing here interprets the semantics: it prints the same IR the engine runs.
"""

from __future__ import annotations

import re
from typing import Sequence

from ...semantics.expr import Expr, any_of
from ...semantics.printer import PROMELA, Printer, named
from ...semantics.system import TransitionSystem

from ..properties.property import Property
from ..runtime.representable import require


_COMMENT_KEEP = re.compile(r"[^A-Za-z0-9_ .,:;=\[\](){}'<>+-]")


def comment_text(text: object) -> str:
    """Text for a Promela comment: only characters that cannot end the comment (no ``*`` or
    ``/``), start a preprocessor line (no newline or ``#``), or quote. Names are identifiers
    by construction already (``network.names``); this keeps any other text harmless too."""
    return _COMMENT_KEEP.sub("_", str(text))


def _ident(name: str) -> str:
    out = []
    for ch in name:
        out.append(ch if ch.isalnum() else "_")
    text = "".join(out)
    return text if text[:1].isalpha() else "v_" + text


def expression(e: Expr, names: Sequence[str]) -> str:
    return Printer(PROMELA, named(names)).value(e)


# With ``switchable``, each invariant's assertion can be switched off when pan starts
# (GAITNET_OFF=0,3 in its environment), so one compiled verifier serves every rerun of
# the SPIN back end. The test runs inside the atomic block: no state is added.
SWITCHES = """c_decl {
  static unsigned char gn_flags[4096]; static int gn_ready = 0;
  static unsigned char *gn_table(void) {
    if (!gn_ready) {
      const char *e = getenv("GAITNET_OFF");
      while (e && *e) { int v = atoi(e); if (v >= 0 && v < 4096) gn_flags[v] = 1;
                        while (*e && *e != ',') e++; if (*e) e++; }
      gn_ready = 1;
    }
    return gn_flags;
  }
#define GNOFF (gn_table())
}"""


def to_promela(ts: TransitionSystem, properties: Sequence[Property] = (), switchable: bool = False) -> str:
    """The model for SPIN; refused (``Unrepresentable``) if SPIN's 32-bit integers cannot hold it."""
    require(ts, [p.expr for p in properties if p.expr is not None], "spin")
    names = []
    taken: set[str] = set()
    for v in ts.variables:
        ident = _ident(v.name)
        while ident in taken:
            ident += "_"
        taken.add(ident)
        names.append(ident)
    widest = max((len(c.assign) for c in ts.commands), default=0)
    lines = [
        "/* gaitnet: Promela export of a compiled transition system.",
        f"   network sha256 {ts.network_fingerprint}",
        f"   system sha256  {ts.fingerprint()}",
        f"   options: {comment_text(dict(ts.options))}",
        "   Check with: spin -a model.pml && cc -O2 -DNOREDUCE -o pan pan.c && ./pan -m100000 */",
        "",
    ]
    for name, v in zip(names, ts.variables):
        kind = "byte" if v.domain <= 256 else "int"
        comment = f"  /* {comment_text(v.name)}" + (f": {comment_text(', '.join(v.labels))}" if v.labels else "") + " */"
        lines.append(f"{kind} {name} = {v.initial};{comment}")
    if widest:
        lines.append(f"int scratch[{widest}];")
    urgent = any_of(c.guard for c in ts.commands if c.urgent and c.klass != "fault")
    lines.append(f"#define URGENT {expression(urgent, names)}")
    invariants = [p for p in properties if p.expr is not None]
    if invariants:
        for i, p in enumerate(invariants):
            lines.append(f"#define INV{i} {expression(p.expr, names)}  /* {comment_text(p.name)} */")
        check = " && ".join(f"INV{i}" for i in range(len(invariants)))
        lines.append(f"#define INVARIANTS ({check})")
        if switchable:
            if len(invariants) > 4096:
                raise ValueError("at most 4,096 switchable invariants")
            lines.append(SWITCHES)
    # The invariants are asserted after every step. The initial state is not asserted here: an
    # assert before the loop would be a step of its own and add one state to SPIN's count;
    # gaitnet's checker evaluates the initial state itself.
    lines += ["", "active proctype system() {", "  do"]
    lines += [_command(c, names, len(invariants), switchable) for c in ts.commands]
    lines += ["  od", "}", ""]
    return "\n".join(lines)


def _command(c, names: Sequence[str], invariants: int, switchable: bool) -> str:
    """One command as an atomic guarded statement: its assignments through ``scratch`` (so every
    right-hand side reads the old state), then the invariants asserted."""
    guard = expression(c.guard, names)
    if not (c.urgent and c.klass != "fault"):
        guard = f"!URGENT && {guard}"
    body = []
    for k, (index, value) in enumerate(c.assign):
        body.append(f"scratch[{k}] = {expression(value, names)}")
    for k, (index, _) in enumerate(c.assign):
        body.append(f"{names[index]} = scratch[{k}]")
    for k in range(len(c.assign)):
        body.append(f"scratch[{k}] = 0")
    if invariants and switchable:
        body += [f"if :: c_expr {{ !GNOFF[{i}] }} -> assert(INV{i}) :: else -> skip fi" for i in range(invariants)]
    elif invariants:
        body.append("assert(INVARIANTS)")
    statements = "; ".join(body) if body else "skip"
    return f"  :: atomic {{ {guard} -> {statements} }}  /* {comment_text(c.name)} */"
