"""The one printer of the IR: every language's text means what the IR means.

Expressions hypothesis makes up (every node kind, nested, booleans used as integers and integers
as conditions) are printed in Python and in C and evaluated on random states; both must give
``evaluate``'s value (the interpreter that shares no code with any printer). Promela and UPPAAL
share C's table but for ``?:``, TChecker is checked by tck-reach in the timed suite."""

from __future__ import annotations

import random
import shutil
import subprocess

import pytest
from hypothesis import given, settings, strategies as st

from gaitnet.semantics.expr import And, Arith, Cmp, Const, Ite, Not, Or, Var, evaluate
from gaitnet.semantics.printer import C, PROMELA, TCHECKER, Printer, PythonSource, named, slot

WIDTH = 3


def exprs(depth: int = 0):
    leaves = st.one_of(st.builds(Const, st.integers(-3, 3)), st.builds(Var, st.integers(0, WIDTH - 1)))
    if depth >= 3:
        return leaves
    sub = st.deferred(lambda: exprs(depth + 1))
    return st.one_of(
        leaves, st.builds(Not, sub),
        st.builds(lambda a, b: And((a, b)), sub, sub), st.builds(lambda a, b, c: Or((a, b, c)), sub, sub, sub),
        st.builds(Cmp, st.sampled_from(["==", "!=", "<", "<=", ">", ">="]), sub, sub),
        st.builds(Arith, st.sampled_from(["+", "-"]), sub, sub), st.builds(Ite, sub, sub, sub))


STATES = [tuple(random.Random(k).randint(-2, 3) for _ in range(WIDTH)) for k in range(12)]


@settings(max_examples=400, deadline=None, database=None, derandomize=True)
@given(exprs())
def test_python_text_means_what_the_ir_means(e):
    value, truth = PythonSource().value(e), PythonSource().truth(e)
    for s in STATES:
        assert int(eval(value, {}, {"s": s})) == evaluate(e, s)          # noqa: S307 - generated from the IR
        assert eval(truth, {}, {"s": s}) is bool(evaluate(e, s))        # noqa: S307


def test_c_text_means_what_the_ir_means(tmp_path):
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler")
    found: list = []

    @settings(max_examples=200, deadline=None, database=None, derandomize=True)
    @given(exprs())
    def collect(e):
        found.append(e)
    collect()
    printer = Printer(C, slot("s"))
    lines = ["#include <stdio.h>", "int main(void) {", "    int s[%d];" % WIDTH]
    for state in STATES:
        lines.append("    " + " ".join(f"s[{i}] = {v};" for i, v in enumerate(state)))
        lines += [f'    printf("%d\\n", (int)({printer.value(e)}));' for e in found]
    lines += ["    return 0;", "}"]
    (tmp_path / "t.c").write_text("\n".join(lines))
    subprocess.run([cc, "-std=c99", "-O0", "-o", str(tmp_path / "t"), str(tmp_path / "t.c")], check=True)
    got = subprocess.run([str(tmp_path / "t")], capture_output=True, text=True, check=True).stdout.split()
    want = [str(evaluate(e, s)) for s in STATES for e in found]
    assert got == want


def test_each_language_writes_a_condition_and_a_value_as_it_must():
    x, y = Var(0, "x"), Var(1, "y")
    either = Or((Cmp("<", x, Const(1)), y))
    assert Printer(C, slot("s")).value(either) == "((s[0] < 1) || s[1])"
    assert Printer(PROMELA, named(["x", "y"])).value(Ite(y, x, Const(0))) == "(y -> x : 0)"
    tck = Printer(TCHECKER, named(["x", "y"]))
    assert tck.test(either) == "(if x < 1 then 1 else (if y != 0 then 1 else 0)) != 0"    # no || in TChecker
    assert tck.value(Cmp("<", x, y)) == "(if x < y then 1 else 0)"                         # no boolean in a term
    assert tck.test(Const(1)) == "1 == 1" and tck.test(Not(y)) == "y == 0"
