"""Both C cores compile as strict C99 (``-std=c99 -pedantic -Wall -Wextra -Werror``) with the model
headers gaitnet generates: with and without invariants, episodes, leg symmetry, a recurrence's goal
and windows read at run time, for Dante II, the example networks and a model with no episode at all.
A warning here is a portability bug in the generated or the fixed C."""

from __future__ import annotations

import shutil
import subprocess

import pytest

from gaitnet.network import dante2, load_network
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.semantics.expr import Cmp, Const, Var
from gaitnet.verify.explicit import native
from gaitnet.verify.explicit.symmetry import leg_symmetry
from gaitnet.verify.properties.library import DEFAULT, library_property
from gaitnet.verify.runtime import cbuild
from gaitnet.verify.timed import ccore
from gaitnet.verify.timed.modes import Mode
from gaitnet.verify.timed.checker import observer_cap
from gaitnet.verify.timed.observers import episodes
from gaitnet.verify.timed.symmetry import ZoneSymmetry

from conftest import ROOT, need_binary

STRICT = ["-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", "-fsyntax-only"]
NETWORKS = {"dante": lambda: dante2(), "hexapod": lambda: load_network(ROOT / "examples" / "hexapod.yaml"),
            "shuffler": lambda: load_network(ROOT / "examples" / "guide" / "shuffler.yaml")}


def _compile(core, source: str, tmp_path) -> None:
    cc = shutil.which("cc") or shutil.which("gcc")
    (tmp_path / "model.h").write_text(source)
    (tmp_path / core.name).write_text(core.read_text())
    done = subprocess.run([cc, *STRICT, str(tmp_path / core.name)], capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]


def _models(name: str):
    net = NETWORKS[name]()
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=1, jitter=0.1))
    props = [p for p in (library_property(n, net, ts) for n in DEFAULT) if p is not None]
    return net, ts, props


@pytest.fixture(autouse=True)
def _compiler():
    if not cbuild.available():
        need_binary("cc", "gcc")


@pytest.mark.parametrize("name", list(NETWORKS))
def test_the_timed_core_is_strict_c99(name, tmp_path):
    net, ts, props = _models(name)
    invariants = [p.expr for p in props if p.expr is not None]
    observed = [e for e in episodes(net, ts).values() if e is not None]
    symmetry = leg_symmetry(net, ts, props)
    zsym = ZoneSymmetry(ts, symmetry) if symmetry is not None else None
    goal = Cmp(">", Var(0, ts.variables[0].name), Const(0))
    variants = [ccore.model_source(ts, [], None, 0, None),
                ccore.model_source(ts, invariants, observed[:1] or None, observer_cap(ts), zsym, sorted(ts.facts.steps)),
                ccore.model_source(ts, invariants, observed[:3] or None, observer_cap(ts), None, (), windows_at_run=True,
                                   goal=goal)]
    for k, source in enumerate(variants):
        folder = tmp_path / str(k)
        folder.mkdir()
        _compile(ccore.CORE, source, folder)


@pytest.mark.parametrize("name", list(NETWORKS))
def test_the_untimed_core_is_strict_c99(name, tmp_path):
    net, ts, props = _models(name)
    invariants = [p.expr for p in props if p.expr is not None]
    symmetry = leg_symmetry(net, ts, props)
    goal = Cmp(">", Var(0, ts.variables[0].name), Const(0))
    variants = [native.model_source(ts, [], []),
                native.model_source(ts, invariants, invariants[:1], symmetry, sorted(ts.facts.steps)),
                native.model_source(ts, [], [], None, (), goal)]
    for k, source in enumerate(variants):
        folder = tmp_path / str(k)
        folder.mkdir()
        _compile(native.CORE, source, folder)


def test_a_core_refusal_reaches_the_caller_as_unrepresentable():
    """The one reader of the cores' line protocol: the timed core's 'error clocks' (exit 5) is a model
    it cannot hold, refused with the reason, never a crash or a MemoryError."""
    from gaitnet.semantics.system import BEHAVIOR, Command, TransitionSystem, Variable
    from gaitnet.verify.runtime.representable import Unrepresentable
    variables = tuple(Variable(f"v{i}", 2, 0, "p") for i in range(64))
    commands = tuple(Command(f"c{i}", "p", BEHAVIOR, Cmp("==", Var(i), Const(0)), ((i, Const(1)),), 1, None, 2)
                     for i in range(64))
    ts = TransitionSystem(variables, commands, {}, {}, "many-clocks", "none", 10)
    with pytest.raises(Unrepresentable, match="more than 62 clocks active at once"):
        ccore.run(ccore.build(ccore.model_source(ts, [], None, 0, None)), Mode.EXACT_INCLUSION, None, None, None, False)
