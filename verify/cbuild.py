"""Generated C, compiled once per model: the toolchain the compiled cores share.

Both compiled cores (the untimed state search, ``verify/native.py``, and the
zone-graph search, ``verify/timed/ccore.py``) are a fixed C file plus a
``model.h`` generated from the compiled system's IR. This module turns IR
expressions into C, finds the compiler, and builds a binary cached by the hash
of both files, so the compiler's cost is paid once per model and a changed core
or model can never reuse a stale binary.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
from pathlib import Path
from typing import Sequence

from semantics.expr import And, Arith, Cmp, Const, Expr, Ite, Not, Or, Var

from .budget import interruptible


def compiler() -> str | None:
    """The C compiler gaitnet uses: ``$CC``, else the first of cc, gcc, clang on the PATH."""
    for name in (os.environ.get("CC"), "cc", "gcc", "clang"):
        if name and shutil.which(name):
            return shutil.which(name)
    return None


def available() -> bool:
    return compiler() is not None


def c_expr(e: Expr, s: str = "s") -> str:
    """An IR expression as a C expression over the array ``s`` (the IR has no other names)."""
    if isinstance(e, Const):
        return str(int(e.value))
    if isinstance(e, Var):
        return f"{s}[{e.index}]"
    if isinstance(e, Not):
        return f"!({c_expr(e.arg, s)})"
    if isinstance(e, And):
        return "(" + " && ".join(c_expr(a, s) for a in e.args) + ")"
    if isinstance(e, Or):
        return "(" + " || ".join(c_expr(a, s) for a in e.args) + ")"
    if isinstance(e, (Cmp, Arith)):
        return f"({c_expr(e.left, s)} {e.op} {c_expr(e.right, s)})"
    if isinstance(e, Ite):
        return f"({c_expr(e.cond, s)} ? {c_expr(e.then, s)} : {c_expr(e.other, s)})"
    raise TypeError(f"not an expression: {e!r}")


def c_array(ctype: str, name: str, values: Sequence[int]) -> str:
    body = ", ".join(str(int(v)) for v in values) or "0"
    return f"static const {ctype} {name}[] = {{{body}}};"


def c_effect(ts) -> str:
    """``effect(c, s, t)``: t is s after command c; every right-hand side reads the old state s."""
    out = ["static void effect(int c, const V *s, V *t) {\n    memcpy(t, s, sizeof(V) * W);\n    switch (c) {"]
    for k, c in enumerate(ts.commands):
        assigns = " ".join(f"t[{v}] = (V)({c_expr(e)});" for v, e in c.assign)
        out.append(f"    case {k}: {assigns} break;")
    out.append("    }\n}")
    return "\n".join(out)


def c_cases(name: str, exprs: Sequence[Expr], default: int) -> str:
    """``name(k, s)``: the value of the k-th expression in state s (``default`` past the last)."""
    out = [f"static int {name}(int k, const V *s) {{\n    (void)s;\n    switch (k) {{"]
    out += [f"    case {k}: return {c_expr(e)};" for k, e in enumerate(exprs)]
    out.append(f"    }}\n    return {default};\n}}")
    return "\n".join(out)


def cache_root() -> Path:
    return Path(os.environ.get("GAITNET_CACHE", Path.home() / ".cache" / "gaitnet"))


def build(core: Path, source: str, kind: str) -> Path:
    """Compile ``core`` with ``source`` as its model.h; cached under the cache root by both hashes."""
    text = core.read_text()
    digest = hashlib.sha256((text + "\0" + source).encode()).hexdigest()[:24]
    root = cache_root() / kind
    binary = root / f"core-{digest}"
    if binary.exists():
        return binary
    root.mkdir(parents=True, exist_ok=True)
    cc = compiler()
    if cc is None:
        raise RuntimeError("no C compiler: install gcc (apt-get install gcc) or set $CC")
    with tempfile.TemporaryDirectory(dir=root) as work:
        Path(work, "model.h").write_text(source)
        Path(work, core.name).write_text(text)
        out = Path(work, "core")
        done = subprocess.run([cc, "-O2", "-std=c99", "-o", str(out), str(Path(work, core.name))],
                              capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"the {kind} core did not compile ({cc}): {done.stderr[:2000]}")
        os.replace(out, binary)          # atomic: a concurrent build of the same model is harmless
    return binary


def run_core(args: Sequence[str], progress=None) -> tuple[str, str, int | None, BaseException | None]:
    """Run a compiled core: (stdout, stderr, exit status, the interrupt that cut it or None).

    ``progress N DEPTH`` lines on stderr feed ``progress`` as they come. Ctrl-C or a
    limit (the watchdog) sends the core SIGINT, and the core then prints what it has,
    so a cut-short search still reports its partial result.
    """
    proc = subprocess.Popen(list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    cut: BaseException | None = None
    seen: list[str] = []
    try:
        with interruptible():
            for line in proc.stderr:
                parts = line.split()
                if progress is not None and len(parts) >= 3 and parts[0] == "progress":
                    progress.update(int(parts[1]), int(parts[2]))
                else:
                    seen.append(line)
            out, err = proc.communicate()
    except KeyboardInterrupt as stop:
        cut = stop
        proc.send_signal(2)
        out, err = proc.communicate()
    return out, "".join(seen) + (err or ""), proc.returncode, cut
