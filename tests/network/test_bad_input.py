"""Every bad network file ends in exit 2 and one clear line, never a traceback.

The corpus in ``corpus/`` holds one file per mistake a user makes; its first
line says which words the message must contain. Binary and deeply nested
garbage are made here, and hypothesis throws arbitrary documents and bytes at
the loader.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st

from conftest import run_gaitnet
from gaitnet.network import NetworkError, loads

CORPUS = sorted((Path(__file__).parent / "corpus").glob("*.yaml"))


def expected(path: Path) -> str:
    first = path.read_text(encoding="utf-8").splitlines()[:1]
    return first[0].removeprefix("# expect: ") if first else "the file is empty"


@pytest.mark.parametrize("path", CORPUS, ids=lambda p: p.stem)
def test_corpus_file_is_refused_with_its_message(path):
    with pytest.raises(NetworkError) as caught:
        loads(path.read_bytes(), str(path))
    message = str(caught.value)
    assert expected(path) in message
    assert str(path) in message and "fix:" in message
    assert "\n" not in message


@pytest.mark.parametrize("path", CORPUS, ids=lambda p: p.stem)
def test_corpus_file_exits_2_on_the_command_line(path):
    result = run_gaitnet("validate", str(path))
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert expected(path) in result.stderr


def test_python_tag_constructs_nothing(tmp_path):
    marker = Path("/tmp/gaitnet-pwned")
    marker.unlink(missing_ok=True)
    with pytest.raises(NetworkError):
        loads((Path(__file__).parent / "corpus" / "python_tag.yaml").read_text())
    assert not marker.exists()


def test_binary_garbage(tmp_path):
    path = tmp_path / "garbage.yaml"
    path.write_bytes(bytes(range(256)) * 4)
    result = run_gaitnet("validate", str(path))
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert "UTF-8" in result.stderr or "binary" in result.stderr


def test_deeply_nested_garbage(tmp_path):
    path = tmp_path / "deep.yaml"
    path.write_text("behaviors: " + "[" * 5000 + "]" * 5000 + "\nlinks: []\n")
    result = run_gaitnet("validate", str(path))
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert "nest" in result.stderr


def test_missing_file_and_folder(tmp_path):
    for target, words in ((tmp_path / "nope.yaml", "no such file"), (tmp_path, "folder")):
        result = run_gaitnet("validate", str(target))
        assert result.returncode == 2 and words in result.stderr


def test_unknown_variant_and_variant_with_file(tmp_path):
    assert run_gaitnet("validate", "--variant", "wobbly").returncode == 2
    path = tmp_path / "n.yaml"
    path.write_text(run_gaitnet("export").stdout)
    result = run_gaitnet("validate", str(path), "--variant", "posture-at-rest")
    assert result.returncode == 2 and "--variant" in result.stderr


plain = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=True) | st.text(max_size=8),
    lambda children: st.lists(children, max_size=4)
    | st.dictionaries(st.sampled_from(["name", "type", "from", "to", "kind", "leg", "params",
                                        "behaviors", "links", "robot", "frames", "signal",
                                        "types", "outputs", "x"]), children, max_size=5),
    max_leaves=20,
)


@settings(max_examples=300)
@given(plain)
def test_arbitrary_documents_raise_only_network_errors(doc):
    import json
    try:
        text = json.dumps(doc)
    except ValueError:
        return
    try:
        loads(text)
    except NetworkError as err:
        assert str(err)


@settings(max_examples=300)
@given(st.binary(max_size=300))
def test_arbitrary_bytes_raise_only_network_errors(data):
    try:
        loads(data)
    except NetworkError as err:
        assert str(err)
