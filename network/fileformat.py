"""Reading and writing network files: YAML (the format people write), JSON and
networkx node-link data (exports for other tools).

Files are untrusted data. YAML is read with ``yaml.safe_load`` only, so a tag
that would construct a Python object is refused; the file size and nesting
depth are bounded; every failure becomes a ``NetworkError`` naming the file,
and for syntax errors the line and column. Writes are atomic (a temporary file
in the same folder, then a rename) so an interrupted save never leaves half a
file behind.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any

import networkx as nx
import yaml

from .document import network_from_document, network_to_document
from .errors import FileFormatError, NetworkError
from .graph import Network

MAX_BYTES = 8 * 1024 * 1024
MAX_DEPTH = 64


def _depth(value: Any, limit: int) -> int:
    """Nesting depth of a parsed document, iteratively so garbage cannot blow the stack."""
    deepest, stack = 0, [(value, 1)]
    while stack:
        item, depth = stack.pop()
        deepest = max(deepest, depth)
        if deepest > limit:
            return deepest
        if isinstance(item, dict):
            stack.extend((v, depth + 1) for v in item.values())
        elif isinstance(item, list):
            stack.extend((v, depth + 1) for v in item)
    return deepest


def parse_text(text: str | bytes, source: str = "<text>") -> Any:
    """Parse YAML or JSON text (JSON is YAML) into a plain document, safely."""
    if isinstance(text, bytes):
        if len(text) > MAX_BYTES:
            raise FileFormatError(f"the file is larger than {MAX_BYTES // 1024 // 1024} MiB",
                                  source=source, fix="a network file is a few hundred lines")
        try:
            text = text.decode("utf-8")
        except UnicodeDecodeError as err:
            raise FileFormatError(f"not UTF-8 text (byte {err.start} is not valid)", source=source,
                                  fix="save the file as UTF-8 text; is it the right file?") from None
    if len(text) > MAX_BYTES:
        raise FileFormatError("the file is too large", source=source, fix="split or shorten it")
    if "\x00" in text:
        raise FileFormatError("the file holds binary data (a NUL byte)", source=source,
                              fix="give a YAML network file; is it the right file?")
    if not text.strip():
        raise FileFormatError("the file is empty", source=source,
                              fix="start from the example in docs/file-format.md")
    doc = _json_document(text)
    if doc is not None:
        return doc
    try:
        doc = yaml.safe_load(text)
    except yaml.constructor.ConstructorError as err:
        where = _mark(err)
        raise FileFormatError(f"a YAML tag asks to construct an object{where}", source=source,
                              fix="network files hold plain data; remove tags such as !!python/...") from None
    except yaml.YAMLError as err:
        problem = getattr(err, "problem", None) or str(err).splitlines()[0]
        raise FileFormatError(f"YAML syntax error{_mark(err)}: {problem}", source=source,
                              fix="correct the YAML at that line (indentation, a missing ':' or quote)") from None
    except RecursionError:
        raise FileFormatError("the file nests too deeply to be a network", source=source,
                              fix="a network file nests only a few levels") from None
    if _depth(doc, MAX_DEPTH) > MAX_DEPTH:
        raise FileFormatError(f"the file nests deeper than {MAX_DEPTH} levels", source=source,
                              fix="a network file nests only a few levels")
    return doc


def _json_document(text: str) -> Any:
    """JSON text parsed as JSON: YAML 1.1 would read exponents such as 1e-05 as text."""
    if not text.lstrip().startswith(("{", "[")):
        return None
    try:
        doc = json.loads(text)
    except (ValueError, RecursionError):
        return None  # not JSON after all: YAML parses it and reports its errors with a line
    if _depth(doc, MAX_DEPTH) > MAX_DEPTH:
        raise FileFormatError(f"the file nests deeper than {MAX_DEPTH} levels",
                              fix="a network file nests only a few levels")
    return doc


def _mark(err: Exception) -> str:
    mark = getattr(err, "problem_mark", None) or getattr(err, "context_mark", None)
    return f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""


def loads(text: str | bytes, source: str = "<text>") -> Network:
    """A validated network from YAML or JSON text."""
    try:
        return network_from_document(parse_text(text, source))
    except NetworkError as err:
        raise err.with_source(source)
    except RecursionError:
        raise FileFormatError("the file nests too deeply", source=source, fix="simplify it") from None


def load_network(path: str | os.PathLike) -> Network:
    """A validated network from a file; every problem is a ``NetworkError`` naming the file."""
    path = Path(path)
    try:
        size = path.stat().st_size
        if size > MAX_BYTES:
            raise FileFormatError("the file is too large to be a network", source=str(path),
                                  fix="a network file is a few hundred lines")
        data = path.read_bytes()
    except FileNotFoundError:
        raise FileFormatError("no such file", source=str(path), fix="check the path") from None
    except IsADirectoryError:
        raise FileFormatError("this is a folder, not a file", source=str(path),
                              fix="give the path of a .yaml network file") from None
    except PermissionError:
        raise FileFormatError("the file cannot be read (permission denied)", source=str(path),
                              fix="check its permissions") from None
    return loads(data, str(path))


def dumps(network: Network, format: str = "yaml") -> str:
    """The network as text: ``yaml`` (round-trips through ``loads``), ``json`` or ``node-link``."""
    if format == "yaml":
        return yaml.safe_dump(network_to_document(network), sort_keys=False, allow_unicode=True,
                              default_flow_style=None, width=100)
    if format == "json":
        return json.dumps(network_to_document(network), indent=2) + "\n"
    if format == "node-link":
        return json.dumps(node_link(network), indent=2) + "\n"
    raise ValueError(f"unknown format {format!r}; use yaml, json or node-link")


def node_link(network: Network) -> dict:
    """networkx node-link data, with plain attributes so any JSON reader can use it."""
    plain = nx.MultiDiGraph(name=network.name)
    for node in network.nodes():
        plain.add_node(node.name, kind=node.kind.value, type=node.type,
                       **({"leg": node.leg} if node.leg is not None else {}),
                       **({"frame": network.robot.frame_of(node.leg)} if node.leg is not None else {}),
                       params=dict(node.params))
    for link in network.links():
        plain.add_edge(link.source, link.target, key="/".join(link.key[2:]).rstrip("/"),
                       kind=link.kind.value, **({"signal": link.port} if link.port else {}))
    return nx.node_link_data(plain, edges="links")


def write_atomic(path: str | os.PathLike, data: str | bytes) -> None:
    """Write a file so that readers see the old content or the new, never a part."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; give the file the usual mode
        with os.fdopen(fd, "wb") as handle:
            handle.write(data.encode("utf-8") if isinstance(data, str) else data)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _umask() -> int:
    current = os.umask(0)
    os.umask(current)
    return current


def save_network(network: Network, path: str | os.PathLike, format: str | None = None) -> None:
    """Save in the format the suffix names (.yaml/.yml, .json), atomically."""
    path = Path(path)
    if format is None:
        format = "json" if path.suffix == ".json" else "yaml"
    write_atomic(path, dumps(network, format))
