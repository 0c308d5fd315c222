"""Fingerprints of everything the back ends generate and print, for a refactor to be shown byte-identical.

Not a benchmark: a before/after check. Run it on the commit before a change and on the change,
and compare the two files (``diff``): every line is one artefact's hash.

  python bench/fingerprints.py before.json            # on the old commit
  python bench/fingerprints.py after.json             # on the new one
  python bench/fingerprints.py after.json --quick     # exports and sources only (seconds)

What it hashes, for four networks (Dante II, the hexapod, the guide's shuffler, the Brooks walker)
at atomic and delayed links and fault budgets 0 and 1 (with jitter 0.1): the Promela export
(plain and switchable), the TChecker and UPPAAL exports, both cores' generated model.h, the Python
reference's successor source, 300 generated expressions in every printing; and, without
``--quick``, the raw output of both C cores (timings and memory blanked) in every timed mode,
with and without the leg symmetry and with no, one and three observed episodes, and the untimed
core's search and liveness modes.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import random
import re
import sys

from gaitnet.network import dante2, load_network
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics import successors
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.semantics.expr import And, Arith, Cmp, Const, Ite, Not, Or, Var
from gaitnet.semantics.printer import C, PROMELA, PYTHON, TCHECKER, UPPAAL, Printer, PythonSource, named, slot
from gaitnet.verify.explicit import native
from gaitnet.verify.explicit.bfs import check_bfs
from gaitnet.verify.explicit.symmetry import leg_symmetry
from gaitnet.verify.properties.library import DEFAULT, library_property
from gaitnet.verify.results import Limits
from gaitnet.verify.runtime import cbuild
from gaitnet.verify.spin.promela import to_promela
from gaitnet.verify.timed import ccore
from gaitnet.verify.timed.checker import observer_cap
from gaitnet.verify.timed.modes import Mode
from gaitnet.verify.timed.observers import episodes
from gaitnet.verify.timed.symmetry import ZoneSymmetry
from gaitnet.verify.timed.tchecker import to_tchecker
from gaitnet.verify.timed.uppaal import to_uppaal

ROOT = __import__("pathlib").Path(__file__).resolve().parents[1]


def digest(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def networks() -> dict:
    return {"dante": dante2(), "hexapod": load_network(ROOT / "examples" / "hexapod.yaml"),
            "shuffler": load_network(ROOT / "examples" / "guide" / "shuffler.yaml"),
            "brooks": load_network(ROOT / "examples" / "brooks-walker.yaml")}


def random_expr(rng: random.Random, depth: int = 0):
    kind = rng.randint(0, 7 if depth < 3 else 1)
    sub = lambda: random_expr(rng, depth + 1)   # noqa: E731
    if kind == 0:
        return Const(rng.randint(-3, 3))
    if kind == 1:
        return Var(rng.randint(0, 2))
    return [None, None, lambda: Not(sub()), lambda: And((sub(), sub())), lambda: Or((sub(), sub(), sub())),
            lambda: Cmp(rng.choice(["==", "<", ">="]), sub(), sub()), lambda: Arith(rng.choice("+-"), sub(), sub()),
            lambda: Ite(sub(), sub(), sub())][kind]()


class _Captured:
    """The raw output of every core run, its timings and memory blanked."""

    def __init__(self) -> None:
        self.texts: list[str] = []
        self.run_core = cbuild.run_core

    def __call__(self, args, progress=None):
        got = self.run_core(args, progress)
        text = got[0]
        if "native" in str(args[0]):
            text = re.sub(r"^stats (\S+) (\S+) \S+ (\S+) (\S+) (.*) \S+ (\S+)$", r"stats \1 \2 T \3 \4 \5 P \6", text,
                          flags=re.M)
        else:
            text = re.sub(r"^stats (\S+ \S+ \S+) \S+", r"stats \1 T", text, flags=re.M)
        self.texts.append(text)
        return got

    def take(self) -> str:
        out, self.texts = "".join(self.texts), []
        return digest(out)


def sources(out: dict) -> None:
    for name, net in networks().items():
        for links in ("atomic", "delayed"):
            for faults in (0, 1):
                ts = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=faults, links=links, jitter=0.1))
                key = f"{name}/{links}/{faults}"
                props = [p for p in (library_property(n, net, ts) for n in DEFAULT) if p is not None]
                inv = [p.expr for p in props if p.expr is not None]
                eps = [e for e in episodes(net, ts).values() if e is not None]
                guards = [c.guard for c in ts.commands]
                assigns = [dict(c.assign) for c in ts.commands]
                em = PythonSource(successors._shared(guards + [v for a in assigns for v in a.values()]))
                out[key + "/python"] = digest("|".join(em.truth(g) for g in guards) + "#" + "".join(em.lines))
                out[key + "/promela"] = digest(to_promela(ts, props) + to_promela(ts, props, switchable=True))
                out[key + "/tchecker"] = digest(to_tchecker(ts, inv, steps=sorted(ts.facts.steps)))
                out[key + "/uppaal"] = digest("".join(to_uppaal(ts, inv)))
                out[key + "/ccore"] = digest(ccore.model_source(ts, inv, eps[:3] or None, observer_cap(ts), None,
                                                                sorted(ts.facts.steps)))
                out[key + "/native"] = digest(native.model_source(ts, inv, inv[:2], None, sorted(ts.facts.steps)))
    rng, texts, names = random.Random(0), [], ["a", "b", "c"]
    for _ in range(300):
        e = random_expr(rng)
        for syntax, var in ((C, slot("s")), (PROMELA, named(names)), (UPPAAL, named(names)),
                            (TCHECKER, named(names)), (PYTHON, slot("s"))):
            printer = Printer(syntax, var)
            texts += [printer.value(e), printer.test(e)]
    out["generated-expressions"] = digest("\n".join(texts))


def core_outputs(out: dict) -> None:
    captured = _Captured()
    cbuild.run_core = captured
    try:
        for name, net in networks().items():
            for links in ("atomic", "delayed"):
                for faults in (0, 1):
                    if name == "brooks" and faults == 1 and links == "delayed":
                        continue            # minutes of searching, and nothing the other cases lack
                    _timed(out, captured, f"{name}/{links}/{faults}", net, links, faults)
                    _untimed(out, captured, f"{name}/{links}/{faults}", net, links, faults)
                print(name, file=sys.stderr)
    finally:
        cbuild.run_core = captured.run_core


def _timed(out: dict, captured: _Captured, key: str, net, links: str, faults: int) -> None:
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=faults, links=links, jitter=0.1,
                                                                       latency_min=1 / 600))
    props = [p for p in (library_property(n, net, ts) for n in DEFAULT if n != "walk-liveness") if p is not None]
    inv = [p.expr for p in props if p.expr is not None]
    eps = [e for e in episodes(net, ts).values() if e is not None][:3]
    symmetry = leg_symmetry(net, ts, props)
    for mode in Mode:
        for sym in ([None] + ([ZoneSymmetry(ts, symmetry)] if symmetry is not None else [])):
            for ep in [None] + eps[:1] + ([eps] if len(eps) > 1 else []):
                source = ccore.model_source(ts, inv, ep, observer_cap(ts), sym, sorted(ts.facts.steps))
                ccore.run(ccore.build(source), mode, 200_000, None, None, sym is not None)
                label = "none" if ep is None else len(ep) if isinstance(ep, list) else ep.name
                out[f"timed/{key}/{mode.name}/{sym is not None}/{label}"] = captured.take()


def _untimed(out: dict, captured: _Captured, key: str, net, links: str, faults: int) -> None:
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=faults, links=links))
    props = [p for p in (library_property(n, net, ts) for n in DEFAULT if n != "walk-liveness") if p is not None]
    for reduce in (False, True):
        symmetry = leg_symmetry(net, ts, props) if reduce else None
        if reduce and symmetry is None:
            continue
        check_bfs(ts, props, Limits(max_states=300_000), None, symmetry, set(ts.facts.steps), core="compiled")
        out[f"native/{key}/{reduce}"] = captured.take()
    if ts.facts.steps:
        try:
            native.walk_liveness(ts, sorted(ts.facts.steps), Limits(max_states=300_000))
        except Exception as err:        # a limit: its words are part of the fingerprint
            captured.texts.append(str(err))
        out[f"native-liveness/{key}"] = captured.take()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("output", help="the JSON file of fingerprints to write")
    parser.add_argument("--quick", action="store_true", help="exports and generated sources only")
    args = parser.parse_args()
    out: dict[str, str] = {}
    sources(out)
    if not args.quick:
        core_outputs(out)
    with open(args.output, "w") as f:
        json.dump(out, f, indent=1, sort_keys=True)
    print(f"{len(out)} fingerprints in {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
