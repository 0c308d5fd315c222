"""Generated C, compiled once per model: the toolchain the compiled cores share.

Both compiled cores (the untimed state search, ``verify/explicit/native.py``, and the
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
import signal
import stat
import tempfile
import threading
from pathlib import Path
from typing import Sequence

from ...network import NetworkError, printable
from ...semantics.expr import Expr
from ...semantics.printer import C, Printer, slot

from ..results import Stop, StopReason, reason_of
from . import processes
from .budget import LimitReached


OPTIMIZE = "-O3"        # the cores' optimisation; tests that build hundreds of tiny models use -O0
# this machine's instruction set: the zone loops (closure, inclusion, the hull's join) vectorize, a
# third off the timed search (47 s to 31 s on one pass of Dante II at fault budget 2). The binary is
# cached under a digest that names the host's processor, so a shared cache never runs it elsewhere;
# a compiler without the flag builds without it.
TUNE = "-march=native"


def host() -> str:
    """What the tuned binary depends on: the machine and its processor's instruction-set flags."""
    import platform
    flags = ""
    try:
        with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as info:
            flags = next((line for line in info if line.startswith(("flags", "Features"))), "")
    except OSError:
        flags = platform.processor()
    return platform.machine() + "\0" + flags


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
    return Printer(C, slot(s)).value(e)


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


class ToolchainError(NetworkError):
    """The C compiler (or another tool gaitnet builds with) failed or is missing: exit 2, with its message."""


class CompileStopped(LimitReached):
    """A limit or Ctrl-C passed while a core was being compiled: the phase reports it like any limit."""

    def __init__(self, limit: str) -> None:
        super().__init__(Stop(f"{limit} while compiling the model (the compile was stopped; a compiled core is "
                         "cached once its compile finishes, and later runs then start searching at once)",
                              reason_of(limit) or StopReason.OTHER))
        self.limit = limit


def cache_root() -> Path:
    """Where compiled cores and pan binaries are kept: ``$GAITNET_CACHE`` if set and not empty,
    else ~/.cache/gaitnet. Created private (0700); a folder owned by someone else, or writable by
    others, is refused, since whatever it holds would be executed."""
    given = os.environ.get("GAITNET_CACHE", "")
    root = Path(given).expanduser() if given.strip() else Path.home() / ".cache" / "gaitnet"
    root = root.absolute()
    return root


def private_dir(path: Path) -> Path:
    """``path`` as a folder only this user can write: created 0700 if missing, refused otherwise.

    An existing folder is never loosened or tightened (``GAITNET_CACHE=/tmp`` must not change
    /tmp): one that is a link, belongs to someone else or is writable by others is refused,
    since whatever it holds would be executed."""
    try:
        path.mkdir(mode=0o700, parents=True)
    except FileExistsError:
        pass
    info = os.lstat(path)
    fix = f"point GAITNET_CACHE at a folder of your own, or make this one yours alone (chmod 700 {path})"
    if stat.S_ISLNK(info.st_mode) or not stat.S_ISDIR(info.st_mode):
        raise ToolchainError(f"the cache folder {path} is not a plain folder", entry="GAITNET_CACHE", fix=fix)
    if info.st_uid != os.getuid():
        raise ToolchainError(f"the cache folder {path} belongs to another user", entry="GAITNET_CACHE", fix=fix)
    if info.st_mode & 0o022:
        raise ToolchainError(f"the cache folder {path} is writable by others", entry="GAITNET_CACHE", fix=fix)
    return path


def _digest_file(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def trusted(binary: Path) -> bool:
    """May this cached binary be executed? Ours, a regular file, writable by nobody else, and its
    content what was recorded when it was built (``NAME.sha256`` beside it)."""
    try:
        info = os.lstat(binary)
        record = binary.with_name(binary.name + ".sha256")
        rinfo = os.lstat(record)
    except OSError:
        return False
    for i in (info, rinfo):
        if not stat.S_ISREG(i.st_mode) or i.st_uid != os.getuid() or i.st_mode & 0o022:
            return False
    try:
        return record.read_text().strip() == _digest_file(binary)
    except OSError:
        return False


def install(built: Path, binary: Path) -> None:
    """Move a freshly built binary into the cache with the record of its content (both atomically)."""
    digest = _digest_file(built)
    fd, tmp = tempfile.mkstemp(prefix=f".{binary.name}.", suffix=".sha256", dir=binary.parent)
    with os.fdopen(fd, "w") as handle:
        handle.write(digest + "\n")
    os.chmod(built, 0o700)
    os.replace(built, binary)           # atomic: a concurrent build of the same model is harmless
    os.replace(tmp, binary.with_name(binary.name + ".sha256"))


def compile_c(args: Sequence[str], what: str, cwd: str | os.PathLike | None = None) -> None:
    """Run the compiler; a failure is a ``ToolchainError`` with its message, a limit ``CompileStopped``."""
    try:
        done = processes.run(list(args), cwd=cwd, stop_signal=signal.SIGKILL, grace=0.5)
    except OSError as err:
        raise ToolchainError(f"the C compiler {args[0]} could not be started: {err.strerror or err}",
                             entry="CC", fix="install gcc (apt-get install gcc) or set $CC to a working compiler") \
            from None
    if done.stopped is not None:
        raise CompileStopped(done.stopped)
    if done.returncode != 0:
        message = printable((done.stderr or done.stdout).strip()[-1500:]) or f"exit status {done.returncode}"
        raise ToolchainError(f"{what} did not compile with {args[0]}: {message}", entry="CC",
                             fix="check that $CC names a working C compiler (unset it to use cc)")


LARGE_SOURCE = 1 << 20      # bytes of model.h past which -O3 no longer compiles in seconds (docs/verification.md)
CHEAP = "-O1"
_NOTES: list[str] = []
_NOTES_LOCK = threading.Lock()


def optimisation(source: str) -> tuple[str, str | None]:
    """The optimisation a model.h of this size is compiled with, and the sentence that says so when it
    is the cheaper one (a large model compiled at -O3 can take longer than its search)."""
    if len(source) <= LARGE_SOURCE or OPTIMIZE in ("-O0", CHEAP):
        return OPTIMIZE, None
    return CHEAP, (f"compiled at {CHEAP}, not {OPTIMIZE}: its generated C is {len(source) / 1e6:.1f} MB, past the "
                   f"{LARGE_SOURCE / 1e6:.1f} MB that {OPTIMIZE} compiles in seconds")


def take_notes() -> list[str]:
    """The sentences builds left since the last call (each once): what a command prints about how its
    cores were compiled."""
    with _NOTES_LOCK:
        notes = list(dict.fromkeys(_NOTES))
        _NOTES.clear()
    return notes


def build(core: Path, source: str, kind: str) -> Path:
    """Compile ``core`` with ``source`` as its model.h; cached under the cache root by both hashes.
    A cached binary that fails ``trusted`` is built again."""
    text = core.read_text()
    optimize, note = optimisation(source)
    if note is not None:
        with _NOTES_LOCK:
            _NOTES.append(f"the {kind} core was {note}")
    digest = hashlib.sha256((text + "\0" + source + "\0" + optimize + "\0" + TUNE + "\0" + host())
                            .encode()).hexdigest()[:24]
    root = private_dir(private_dir(cache_root()) / kind)
    binary = root / f"core-{digest}"
    if trusted(binary):
        return binary
    cc = compiler()
    if cc is None:
        raise ToolchainError("no C compiler", entry="CC", fix="install gcc (apt-get install gcc) or set $CC")
    with tempfile.TemporaryDirectory(dir=root) as work:
        Path(work, "model.h").write_text(source)
        Path(work, core.name).write_text(text)
        out = Path(work, "core")
        args = [cc, optimize, "-std=c99", "-o", str(out), str(Path(work, core.name))]
        try:
            compile_c(args[:2] + ([TUNE] if TUNE else []) + args[2:], f"the {kind} core")
        except ToolchainError:
            if not TUNE:
                raise
            compile_c(args, f"the {kind} core")     # a compiler that does not know the flag
        install(out, binary)
    return binary


def core_records(out: str, status: int | None, what: str, refusal=None):
    """A compiled core's output lines as word lists: the one reader of the line protocol both cores
    speak (``stats``, ``found``, ... and ``error``). An ``error`` line ends the reading: exit status
    3 is memory (``MemoryError``), 5 a model past what the core holds (``refusal(words)`` gives the
    caller's ``Unrepresentable``), any other a ``RuntimeError`` with the status."""
    for line in out.splitlines():
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "error":
            words = " ".join(parts[1:])
            if status == 3:
                raise MemoryError(f"{what}: {words}")
            if status == 5 and refusal is not None:
                raise refusal(words)
            raise RuntimeError(f"{what}: {words} (exit {status})")
        yield parts


def no_result(what: str, status: int | None, cut, err: str = ""):
    """Why a core that printed no result line ended: the limit that cut it (``LimitReached``), the
    kernel's out-of-memory killer (``MemoryError``), or a failure with its exit status."""
    if cut is not None:
        raise LimitReached(cut)
    if status == -9:                # killed from outside with no word: the kernel's out-of-memory killer
        raise MemoryError(f"{what} was killed (signal 9), most likely out of memory")
    raise RuntimeError(f"{what} gave no result (exit {status})" + (f": {err[-500:]}" if err else ""))


def run_core(args: Sequence[str], progress=None) -> tuple[str, str, int | None, str | None]:
    """Run a compiled core: (stdout, stderr, exit status, the limit that stopped it or None).

    ``progress N DEPTH`` lines on stderr feed ``progress`` as they come. Ctrl-C or a
    limit sends the core SIGINT (by its process id), and the core then prints what it has,
    so a cut-short search still reports its partial result.
    """
    def on_line(line: str) -> bool:
        parts = line.split()
        if len(parts) >= 3 and parts[0] == "progress":
            if progress is not None:
                progress.update(int(parts[1]), int(parts[2]))
            return True
        return False

    done = processes.run(list(args), on_stderr_line=on_line)
    return done.stdout, done.stderr, done.returncode, done.stopped
