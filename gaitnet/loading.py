"""How every command finds its network: a FILE, or the built-in Dante II network."""

from __future__ import annotations

import argparse

from network import DEFAULT_VARIANT, VARIANTS, Network, NetworkError, dante2, load_network


def add_network_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("file", nargs="?", metavar="FILE",
                        help="a network file (YAML or JSON); default: the built-in Dante II network")
    parser.add_argument("--variant", metavar="NAME", choices=list(VARIANTS),
                        help=("variant of the built-in Dante II network: "
                              + "; ".join(f"{k}: {v[0]}" for k, v in VARIANTS.items())
                              + f" (default {DEFAULT_VARIANT})"))


def network_from_arguments(args: argparse.Namespace) -> Network:
    if args.file is not None:
        if args.variant is not None:
            raise NetworkError("--variant chooses a variant of the built-in network only",
                               entry="--variant", fix="drop --variant, or drop FILE")
        return load_network(args.file)
    return dante2(args.variant or DEFAULT_VARIANT)


def fault_kinds_from(text: str) -> tuple[str, ...]:
    """``--fault-kinds slip,bump``: known kinds only, in the order given."""
    from plant import FAULT_KINDS
    from semantics.errors import SemanticsError
    kinds = tuple(k.strip() for k in text.split(",") if k.strip())
    for kind in kinds:
        if kind not in FAULT_KINDS:
            raise SemanticsError(f"unknown fault kind '{kind}'", entry="--fault-kinds",
                                 fix=f"use some of: {', '.join(FAULT_KINDS)}")
    return kinds


def has_pybullet() -> bool:
    import importlib.util
    return importlib.util.find_spec("pybullet") is not None


def require_pybullet(what: str) -> None:
    """Co-simulation needs pybullet; without it, say how to get it (exit 2, no traceback)."""
    if not has_pybullet():
        from semantics.errors import SemanticsError
        raise SemanticsError(f"{what} needs pybullet", entry=what,
                             fix="pip install pybullet (make test and make demo install it)")
