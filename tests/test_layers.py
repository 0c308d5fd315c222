"""The project's import structure, stated: layers point down, nothing imports in a circle.

The four layers are installed under the one name ``gaitnet`` (``gaitnet.network`` …
``gaitnet.verify``); the application modules (``gaitnet.cli`` and the commands) sit
on top. Inside verify, the sub-packages are layers of their own: what every engine
answers with and runs on at the bottom, the properties above, the engines above
those, the front door on top. Every import counts, the ones inside functions too:
a circle broken by a late import is still a circle.
"""

from __future__ import annotations

import ast
import tomllib
from pathlib import Path

from conftest import ROOT

FOLDERS = {"network": "gaitnet.network", "semantics": "gaitnet.semantics", "plant": "gaitnet.plant",
           "verify": "gaitnet.verify", "gaitnet": "gaitnet"}
ORDER = ["network", "semantics", "plant", "verify", "gaitnet"]
# inside verify: a sub-package may import only from its own rank and below
VERIFY_RANKS = {"results": 0, "runtime": 1, "properties": 2, "explicit": 3, "spin": 4, "timed": 4, "fuzz": 4,
                "cosim": 4, "front_door": 5}
VERIFY_TOP = {"__init__.py", "results.py", "front_door.py"}


def modules(root: Path) -> dict[str, Path]:
    """Every project module by its installed name."""
    found = {}
    for folder, package in FOLDERS.items():
        for path in sorted((root / folder).rglob("*.py")):
            parts = list(path.relative_to(root / folder).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts = parts[:-1]
            found[".".join([package, *parts])] = path
    return found


def imports(root: Path) -> dict[str, list[tuple[str, int]]]:
    """Each module's imports of project modules (the deepest module a name resolves to), with lines."""
    known = modules(root)
    graph: dict[str, list[tuple[str, int]]] = {}
    for name, path in known.items():
        tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        found = []
        for node in ast.walk(tree):
            targets: list[str] = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    up = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                    base = ".".join(up + ([node.module] if node.module else []))
                targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in known else base for a in node.names]
            for target in targets:
                while target and target not in known:
                    target = target.rpartition(".")[0]
                if target and target != name:
                    found.append((target, node.lineno))
        graph[name] = found
    return graph


def layer(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in ORDER[:4] else "gaitnet"


def verify_rank(module: str) -> int | None:
    parts = module.split(".")
    if parts[:2] != ["gaitnet", "verify"] or len(parts) < 3:
        return None
    return VERIFY_RANKS.get(parts[2], 5)


def upward_imports(root: Path) -> list[str]:
    found = []
    for module, targets in imports(root).items():
        for target, line in targets:
            if ORDER.index(layer(target)) > ORDER.index(layer(module)):
                found.append(f"{module}:{line} imports {target}")
            mine, theirs = verify_rank(module), verify_rank(target)
            if mine is not None and theirs is not None and theirs > mine:
                found.append(f"{module}:{line} imports {target} (a higher layer of verify)")
    return found


def circles(root: Path) -> list[list[str]]:
    """Strongly connected groups of more than one module (Tarjan), each sorted."""
    graph = {m: sorted({t for t, _ in ts}) for m, ts in imports(root).items()}
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    groups: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph.get(v, []):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = []
            while True:
                w = stack.pop()
                on.discard(w)
                group.append(w)
                if w == v:
                    break
            if len(group) > 1:
                groups.append(sorted(group))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return sorted(groups)


def test_imports_point_only_down():
    assert upward_imports(ROOT) == []


def test_no_module_imports_in_a_circle():
    assert circles(ROOT) == []


def test_the_layers_import_each_other_relatively():
    """Inside network/, semantics/, plant/ and verify/ every project import is relative: an absolute
    ``gaitnet....`` import names the top-level package, the application layer, and a reader of the
    folders (or a checker that goes by top-level names) would see the layer importing upwards."""
    found = []
    for folder in ORDER[:4]:
        for path in sorted((ROOT / folder).rglob("*.py")):
            for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
                names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                    [node.module] if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module else []
                found += [f"{path.relative_to(ROOT)}:{node.lineno} {n}" for n in names if n.split(".")[0] == "gaitnet"]
    assert found == []


def test_every_import_uses_the_installed_name():
    """No project module is imported by a bare layer name (``import network``): installed, it
    does not exist."""
    bare = []
    for folder in [*FOLDERS, "tests", "bench"]:
        for path in sorted((ROOT / folder).rglob("*.py")):
            for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
                names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                    [node.module] if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module else []
                bare += [f"{path.relative_to(ROOT)}:{node.lineno} {n}" for n in names
                         if n.split(".")[0] in ORDER[:4]]
    assert bare == []


def test_verify_has_only_its_front_door_and_results_at_the_top():
    top = sorted(p.name for p in (ROOT / "verify").iterdir() if p.suffix in (".py", ".c"))
    assert set(top) <= VERIFY_TOP, top
    for sub in sorted(p for p in (ROOT / "verify").iterdir() if p.is_dir() and p.name != "__pycache__"):
        if sub.name == "data":
            continue
        init = sub / "__init__.py"
        assert init.exists(), f"{sub} is not a package"
        tree = ast.parse(init.read_text(encoding="utf-8"))
        assert ast.get_docstring(tree), f"{init} has no docstring"
        assert any(isinstance(n, ast.Assign) and any(getattr(t, "id", "") == "__all__" for t in n.targets)
                   for n in tree.body), f"{init} has no __all__"
        assert sub.name in VERIFY_RANKS, f"{sub.name} has no rank in VERIFY_RANKS"


def test_every_package_folder_is_installed():
    """pyproject lists its packages by hand (the folders are mapped under gaitnet): none forgotten."""
    listed = set(tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    folders = {m for m, p in modules(ROOT).items() if p.name == "__init__.py"}
    assert listed == folders


def test_the_checks_see_an_upward_import_and_a_circle(tmp_path):
    for folder in FOLDERS:
        (tmp_path / folder).mkdir()
        (tmp_path / folder / "__init__.py").write_text("")
    (tmp_path / "network" / "bad.py").write_text("import gaitnet.verify\n")
    (tmp_path / "semantics" / "a.py").write_text("from . import b\n")
    (tmp_path / "semantics" / "b.py").write_text("def f():\n    from gaitnet.semantics import a\n")
    assert upward_imports(tmp_path) == ["gaitnet.network.bad:1 imports gaitnet.verify"]
    assert circles(tmp_path) == [["gaitnet.semantics.a", "gaitnet.semantics.b"]]


def test_the_architecture_page_names_every_module():
    """docs/architecture.md lists each module in its layer's section (a new module needs its line)."""
    import re
    page = (ROOT / "docs" / "architecture.md").read_text(encoding="utf-8")
    sections = {m.group(1): m.group(2) for m in re.finditer(r"^## (\w+)/\n(.*?)(?=^## |\Z)", page, re.M | re.S)}
    missing = []
    for folder in FOLDERS:
        text = sections.get(folder, "")
        for path in sorted((ROOT / folder).rglob("*")):
            if path.suffix not in (".py", ".c") or path.name == "__init__.py" or "__pycache__" in path.parts:
                continue
            rel = path.relative_to(ROOT / folder).as_posix()
            if f"`{rel}`" not in text:
                missing.append(f"{folder}/{rel}")
    assert missing == []
