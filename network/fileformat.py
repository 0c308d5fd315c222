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
import stat
from pathlib import Path
from typing import Any

import networkx as nx
import yaml

from .atomic import write_atomic
from .document import network_from_document, network_to_document
from .errors import FileFormatError, NetworkError
from .graph import Network

MAX_BYTES = 8 * 1024 * 1024
MAX_DEPTH = 64
MAX_NODES = 200_000        # YAML nodes after aliases are expanded (a billion-laughs file has 10^9)
MAX_DIGITS = 18            # digits of an integer literal
MAX_MAGNITUDE = 1e12       # every number in a network file is at most this large


def _check_values(value: Any, limit: int, source: str) -> None:
    """Depth and numbers of a parsed document, iteratively so garbage cannot blow the stack."""
    stack = [(value, 1)]
    while stack:
        item, depth = stack.pop()
        if depth > limit:
            raise FileFormatError(f"the file nests deeper than {limit} levels", source=source,
                                  fix="a network file nests only a few levels")
        if isinstance(item, dict):
            stack.extend((v, depth + 1) for v in item.values())
        elif isinstance(item, list):
            stack.extend((v, depth + 1) for v in item)
        elif isinstance(item, (int, float)) and not isinstance(item, bool):
            if isinstance(item, float) and item != item:
                continue     # NaN: the field's own check names it
            if abs(item) > MAX_MAGNITUDE and item not in (float("inf"), float("-inf")):
                raise FileFormatError(f"the number {item:g} is larger than a network file allows "
                                      f"({MAX_MAGNITUDE:g})", source=source,
                                      fix="give a value in the field's range (docs/file-format.md, Bounds)")


class _BoundedLoader(yaml.SafeLoader):
    """``yaml.SafeLoader`` that refuses duplicate keys, over-long integers and alias bombs."""

    def construct_mapping(self, node, deep=False):
        if isinstance(node, yaml.MappingNode):
            seen: dict = {}
            for key_node, _ in node.value:
                if isinstance(key_node, yaml.ScalarNode):
                    key = key_node.value
                    if key in seen:
                        raise _Refused(f"duplicate key '{key}' at line {key_node.start_mark.line + 1} "
                                       f"(first at line {seen[key]})",
                                       "keep one of them: YAML would silently use the last")
                    seen[key] = key_node.start_mark.line + 1
        return super().construct_mapping(node, deep)

    def construct_yaml_int(self, node):
        digits = sum(ch.isdigit() for ch in str(node.value))
        if digits > MAX_DIGITS:
            raise _Refused(f"an integer of {digits} digits at line {node.start_mark.line + 1}",
                           f"numbers in a network file have at most {MAX_DIGITS} digits")
        return super().construct_yaml_int(node)


_BoundedLoader.add_constructor("tag:yaml.org,2002:int", _BoundedLoader.construct_yaml_int)
_BoundedLoader.add_constructor("tag:yaml.org,2002:map", _BoundedLoader.construct_yaml_map)


class _Refused(Exception):
    def __init__(self, message: str, fix: str) -> None:
        super().__init__(message)
        self.message, self.fix = message, fix


def _token_depth(text: str, source: str) -> None:
    """Refuse deep nesting from the token stream (the scanner is iterative; the composer
    that comes after it is not)."""
    depth = 0
    opening = (yaml.BlockMappingStartToken, yaml.BlockSequenceStartToken,
               yaml.FlowMappingStartToken, yaml.FlowSequenceStartToken)
    closing = (yaml.BlockEndToken, yaml.FlowMappingEndToken, yaml.FlowSequenceEndToken)
    for token in yaml.scan(text, Loader=yaml.SafeLoader):
        if isinstance(token, opening):
            depth += 1
            if depth > MAX_DEPTH:
                line = token.start_mark.line + 1
                raise FileFormatError(f"the file nests deeper than {MAX_DEPTH} levels (line {line})",
                                      source=source, fix="a network file nests only a few levels")
        elif isinstance(token, closing):
            depth -= 1


def _expanded_size(root) -> int:
    """How many nodes the document has once every alias is expanded, without expanding it."""
    size: dict[int, int] = {}
    stack = [(root, False)]
    while stack:
        node, done = stack.pop()
        if id(node) in size:
            continue
        children = []
        if isinstance(node, yaml.SequenceNode):
            children = node.value
        elif isinstance(node, yaml.MappingNode):
            children = [part for pair in node.value for part in pair]
        if done:
            size[id(node)] = min(1 + sum(size[id(c)] for c in children), 10 * MAX_NODES)
            continue
        stack.append((node, True))
        stack.extend((c, False) for c in children if id(c) not in size)
    return size[id(root)]


def _yaml_document(text: str, source: str) -> Any:
    _token_depth(text, source)
    loader = _BoundedLoader(text)
    try:
        root = loader.get_single_node()
        if root is None:
            return None
        if _expanded_size(root) > MAX_NODES:
            raise FileFormatError(f"the file's aliases expand to more than {MAX_NODES:,} entries",
                                  source=source, fix="a network file needs no aliases (&name, *name); "
                                                     "write the entries out")
        return loader.construct_document(root)
    except _Refused as err:
        raise FileFormatError(err.message, source=source, fix=err.fix) from None
    finally:
        loader.dispose()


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
    doc = _json_document(text, source)
    if doc is not None:
        return doc
    try:
        doc = _yaml_document(text, source)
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
    _check_values(doc, MAX_DEPTH, source)
    return doc


def _json_document(text: str, source: str = "<text>") -> Any:
    """JSON text parsed as JSON: YAML 1.1 would read exponents such as 1e-05 as text."""
    if not text.lstrip().startswith(("{", "[")):
        return None

    def pairs(items: list) -> dict:
        seen: dict = {}
        for key, value in items:
            if key in seen:
                raise _Refused(f"duplicate key '{key}'", "keep one of them: JSON readers would silently "
                                                         "use the last")
            seen[key] = value
        return seen

    def integer(digits: str) -> int:
        if len(digits.lstrip("-")) > MAX_DIGITS:
            raise _Refused(f"an integer of {len(digits)} digits",
                           f"numbers in a network file have at most {MAX_DIGITS} digits")
        return int(digits)

    try:
        doc = json.loads(text, object_pairs_hook=pairs, parse_int=integer)
    except _Refused as err:
        raise FileFormatError(err.message, source=source, fix=err.fix) from None
    except (ValueError, RecursionError):
        return None  # not JSON after all: YAML parses it and reports its errors with a line
    _check_values(doc, MAX_DEPTH, source)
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


def read_user_file(path: str | os.PathLike, what: str = "network file", max_bytes: int = MAX_BYTES) -> bytes:
    """The bytes of a file a user named, refusing what is not a regular file of a sane size.

    A FIFO would block the reader and ``/dev/zero`` never ends, so the type is checked on the
    opened descriptor (no race with a rename) before a bounded read.
    """
    path = Path(path)
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except FileNotFoundError:
        raise FileFormatError("no such file", source=str(path), fix="check the path") from None
    except IsADirectoryError:
        raise FileFormatError("this is a folder, not a file", source=str(path),
                              fix=f"give the path of a {what}") from None
    except PermissionError:
        raise FileFormatError("the file cannot be read (permission denied)", source=str(path),
                              fix="check its permissions") from None
    try:
        info = os.fstat(fd)
        if stat.S_ISDIR(info.st_mode):
            raise FileFormatError("this is a folder, not a file", source=str(path),
                                  fix=f"give the path of a {what}")
        if not stat.S_ISREG(info.st_mode):
            raise FileFormatError("this is not a regular file (a device, pipe or socket)", source=str(path),
                                  fix=f"give the path of a {what} saved on disk")
        if info.st_size > max_bytes:
            raise FileFormatError(f"the file is larger than {max_bytes // 1024 // 1024} MiB", source=str(path),
                                  fix=f"is it the right file? a {what} is far smaller")
        chunks, total = [], 0
        while True:
            chunk = os.read(fd, 1 << 20)
            if not chunk:
                break
            total += len(chunk)
            if total > max_bytes:
                raise FileFormatError(f"the file is larger than {max_bytes // 1024 // 1024} MiB",
                                      source=str(path), fix=f"is it the right file? a {what} is far smaller")
            chunks.append(chunk)
        return b"".join(chunks)
    finally:
        os.close(fd)


def load_network(path: str | os.PathLike) -> Network:
    """A validated network from a file; every problem is a ``NetworkError`` naming the file."""
    return loads(read_user_file(path), str(path))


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


def save_network(network: Network, path: str | os.PathLike, format: str | None = None) -> None:
    """Save in the format the suffix names (.yaml/.yml, .json), atomically."""
    path = Path(path)
    if format is None:
        format = "json" if path.suffix == ".json" else "yaml"
    write_atomic(path, dumps(network, format))
