"""The import layers point only down: network < semantics < plant < verify < gaitnet."""

from __future__ import annotations

import ast
from pathlib import Path

from conftest import ROOT

ORDER = ["network", "semantics", "plant", "verify", "gaitnet"]


def upward_imports(root: Path) -> list[str]:
    found = []
    for rank, package in enumerate(ORDER):
        for path in sorted((root / package).rglob("*.py")):
            tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
            for node in ast.walk(tree):
                names = []
                if isinstance(node, ast.Import):
                    names = [a.name.split(".")[0] for a in node.names]
                elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                    names = [node.module.split(".")[0]]
                for top in names:
                    if top in ORDER and ORDER.index(top) > rank:
                        found.append(f"{path.relative_to(root)}:{node.lineno} imports {top}")
    return found


def test_imports_point_only_down():
    assert upward_imports(ROOT) == []


def test_the_check_sees_an_upward_import(tmp_path):
    for package in ORDER:
        (tmp_path / package).mkdir()
    (tmp_path / "network" / "bad.py").write_text("import verify\n")
    assert upward_imports(tmp_path) == ["network/bad.py:1 imports verify"]
