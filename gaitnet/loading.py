"""How every command finds its network: a FILE, or the built-in Dante II network."""

from __future__ import annotations

import argparse

from gaitnet.network import DEFAULT_VARIANT, VARIANTS, Network, NetworkError, dante2, load_network
from gaitnet.semantics.context import TICKS_PER_SECOND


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
    from gaitnet.plant import FAULT_KINDS
    from gaitnet.semantics.errors import SemanticsError
    if text.strip() == "all":
        return tuple(FAULT_KINDS)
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
        from gaitnet.semantics.errors import SemanticsError
        raise SemanticsError(f"{what} needs pybullet", entry=what,
                             fix="pip install pybullet (make test and make demo install it)")


TIMED_LATENCY = "1t:0.008333"   # the timed model's default: one tick to one 120 Hz sensing period
TIMED_JITTER = 0.1              # and motions within +-10 % of their nominal time


def add_timing_arguments(parser: argparse.ArgumentParser, latency_default: str, jitter_default: float,
                         shown: str | None = None) -> None:
    parser.add_argument("--latency", metavar="LO:HI", default=None,
                        help=("latency window of delayed links: seconds, or ticks with t (600 a second); "
                              f"one value for an exact latency (default {shown or latency_default}; "
                              "a file's timing: section gives its own)"))
    from gaitnet.arguments import JITTER
    parser.add_argument("--jitter", type=JITTER, default=None, metavar="F",
                        help=f"tolerance of plant motion times, a fraction (default {jitter_default:g})")
    parser.set_defaults(latency_default=latency_default, jitter_default=jitter_default)


def timing_fields(args: argparse.Namespace, latency_default: str | None = None,
                  jitter_default: float | None = None) -> dict:
    """CompileOptions fields from --latency and --jitter (with the command's defaults, or the ones
    given here: ``check --timed`` has its own)."""
    from gaitnet.semantics.timing import parse_window
    import math
    given = args.latency is not None
    text = args.latency if given else (latency_default if latency_default is not None else args.latency_default)
    if isinstance(text, float):
        text = repr(text)
    window = parse_window(text, "--latency")
    jitter = args.jitter if args.jitter is not None else \
        (jitter_default if jitter_default is not None else args.jitter_default)
    if not (isinstance(jitter, float) and math.isfinite(jitter) and 0 <= jitter < 1):
        from gaitnet.semantics.errors import SemanticsError
        raise SemanticsError(f"--jitter {jitter} is outside 0..1", entry="--jitter",
                             fix="give a fraction of the nominal time, e.g. 0.1 for +-10 %")
    lo, hi = window.ticks(TICKS_PER_SECOND)
    fields = {"latency": hi / TICKS_PER_SECOND if window.hi_ticks is not None else window.hi,
              "jitter": jitter, "latency_given": given}
    if not window.is_point:
        fields["latency_min"] = lo / TICKS_PER_SECOND if window.lo_ticks is not None else window.lo
    return fields
