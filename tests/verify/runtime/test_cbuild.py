"""Compiled binaries are trusted by content, not by name; temporary files by O_EXCL, not by luck."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

from conftest import ROOT, run_gaitnet
from gaitnet.network import load_network
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.verify.runtime import cbuild
from gaitnet.verify.explicit import native
from gaitnet.verify.runtime.cbuild import ToolchainError, cache_root, trusted

needs_cc = pytest.mark.skipif(not cbuild.available(), reason="no C compiler for the compiled cores")
GUIDE = ROOT / "examples" / "guide" / "shuffler.yaml"
FIXED = ROOT / "examples" / "guide" / "shuffler-fixed.yaml"


@pytest.fixture
def cache(tmp_path, monkeypatch) -> Path:
    root = tmp_path / "cache"
    monkeypatch.setenv("GAITNET_CACHE", str(root))
    monkeypatch.setattr(cbuild, "OPTIMIZE", "-O0")
    return root


def _ts():
    network = load_network(GUIDE)
    return compile_network(network, AbstractFramewalker(network), CompileOptions(faults=0))


@needs_cc
def test_the_cache_is_private_and_a_planted_core_is_rebuilt_not_run(cache):
    ts = _ts()
    honest = native.search(ts, [], [], True)
    binary = native.build(ts, [], [])
    assert stat.S_IMODE(os.stat(cache).st_mode) == 0o700 and trusted(binary)
    # another hand replaces the core with one that forges "no deadlock, state space exhausted"
    binary.write_text("#!/bin/sh\necho 'stats 1 0 0.0 0 1 exhausted 0 0'\n")
    binary.chmod(0o700)
    assert not trusted(binary)
    again = native.search(ts, [], [], True)
    assert (again.states, again.deadlock is None) == (honest.states, honest.deadlock is None)
    assert trusted(binary) and binary.read_bytes()[:4] == b"\x7fELF"      # built again, then run


@needs_cc
def test_a_core_writable_by_others_or_without_its_record_is_rebuilt(cache):
    ts = _ts()
    binary = native.build(ts, [], [])
    binary.chmod(0o777)
    assert not trusted(binary)
    native.build(ts, [], [])
    assert trusted(binary)
    binary.with_name(binary.name + ".sha256").unlink()
    assert not trusted(binary)
    native.build(ts, [], [])
    assert trusted(binary)


@needs_cc
def test_a_cache_folder_of_another_user_is_refused(cache):
    if os.getuid() != 0:
        pytest.skip("needs root to give a folder to another user")
    cache.mkdir(mode=0o700)
    os.chown(cache, 65534, 65534)
    with pytest.raises(ToolchainError, match="belongs to another user"):
        native.build(_ts(), [], [])


def test_an_empty_cache_variable_means_the_default(monkeypatch):
    monkeypatch.setenv("GAITNET_CACHE", "")
    assert cache_root() == Path.home() / ".cache" / "gaitnet"
    monkeypatch.setenv("GAITNET_CACHE", "  ")
    assert cache_root() == Path.home() / ".cache" / "gaitnet"


def test_a_compiler_that_fails_is_bad_input_with_its_message(tmp_path):
    env = dict(os.environ, CC="/bin/false", GAITNET_CACHE=str(tmp_path / "cache"))
    result = run_gaitnet("check", str(GUIDE), "--core", "compiled", "--faults", "0", env=env)
    assert result.returncode == 2, result.stdout + result.stderr
    assert "did not compile with /bin/false" in result.stderr and "internal error" not in result.stderr


def test_a_plot_never_writes_through_a_planted_link(tmp_path):
    victim = tmp_path / "victim.txt"
    victim.write_text("precious")
    for planted in (".slip.png.tmp.png", "slip.png"):        # the old temporary name, and the output itself
        link = tmp_path / planted
        if link.is_symlink() or link.exists():
            link.unlink()
        link.symlink_to(victim)
    result = run_gaitnet("simulate", str(FIXED), "--seconds", "30", "--plot", "slip.png", "-o", "run.jsonl",
                         cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert victim.read_text() == "precious"
    assert not (tmp_path / "slip.png").is_symlink() and (tmp_path / "slip.png").read_bytes()[:4] == b"\x89PNG"


def test_a_shared_folder_as_cache_is_refused_and_left_as_it_was(tmp_path, monkeypatch):
    shared = tmp_path / "shared"
    shared.mkdir()
    shared.chmod(0o1777)                                  # like /tmp
    monkeypatch.setenv("GAITNET_CACHE", str(shared))
    with pytest.raises(ToolchainError, match="writable by others"):
        cbuild.private_dir(cache_root())
    assert stat.S_IMODE(os.stat(shared).st_mode) == 0o1777
    link = tmp_path / "link"
    link.symlink_to(tmp_path / "elsewhere", target_is_directory=True)
    (tmp_path / "elsewhere").mkdir(mode=0o700)
    with pytest.raises(ToolchainError, match="not a plain folder"):
        cbuild.private_dir(link)
