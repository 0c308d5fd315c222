"""Timing margins: how far a timing assumption may move before a property stops holding.

The timed model's windows are assumptions (docs/timed.md): links deliver within
[1 tick, one 120 Hz period], motions take their nominal time +-10 %. A margin is
the largest value of one parameter for which a property still holds, found by
checking the zone graph at chosen values:

* ``latency``: every delayed link's window is [lo, L] (lo the default's, L searched);
* ``jitter``: every motion's window is its nominal time +-J (J searched, in percent);
* ``link NAME``: one link's window is [lo, L], every other link keeps the default.

Why a search over single values is sound here. Each parameter only widens windows
as it grows (lo stays fixed, hi grows; a jittered window's bounds are rounded
outwards), so every timed run at a value is a run at every larger value. Every
property searched is universal over runs (an invariant, no-deadlock, a deadline
response, walk-liveness), so if it holds at L it holds at every L' <= L, and if it
fails at L it fails above: the values where it holds form an interval from the
bottom, and binary search finds its end. Two verdicts are not of this kind and are
not searched: a bound without a deadline (a number, not a verdict) and a vacuous
one (the situation can first arise at a larger value). ``timed-frame-safety`` is
searched with its frame bound fixed at the default timing's (as the default check
states it), otherwise its threshold would move with the parameter. A probe result
that contradicts the nesting (holds above a value where it failed) is reported as
such, with every value checked, instead of a number.

Evidence: the margin's check (exhaustive, "holds") and the check one step past it,
whose timed counterexample is a run of that model that ``gaitnet replay`` re-executes.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Callable, Sequence

from ...network import Network
from ...semantics.context import TICKS_PER_SECOND, CompileOptions
from ...semantics.system import TransitionSystem
from ..results import Limits, PropertyResult, Report
from ..properties.evidence import TIMED_FRAME_SAFETY



@dataclass(frozen=True)
class Parameter:
    """One timing parameter: its name, the values searched (whole numbers) and its unit."""

    name: str                 # latency, jitter or link:SOURCE.PORT->TARGET
    low: int
    high: int
    default: int
    unit: str                 # ticks or percent

    def text(self, value: int | None) -> str:
        if value is None:
            return "-"
        if self.unit == "percent":
            return f"{value} %"
        return f"{value * 1000 / TICKS_PER_SECOND:.4g} ms ({value}t)"


@dataclass
class Probe:
    """One check of the model at one value of a parameter."""

    value: int
    report: Report
    ts: TransitionSystem
    network: Network
    options: CompileOptions

    def verdict(self, name: str) -> str | None:
        found = next((r for r in self.report.properties if r.name == name), None)
        return None if found is None else found.verdict

    def result(self, name: str) -> PropertyResult | None:
        return next((r for r in self.report.properties if r.name == name), None)


@dataclass
class Margin:
    """A property's margin in one parameter: the largest value where it holds, with the evidence."""

    property: str
    parameter: Parameter
    holds_up_to: int | None = None          # largest value checked where it holds (None: holds nowhere)
    fails_from: int | None = None           # smallest value checked where it fails (None: holds at the top)
    note: str = ""
    monotone: bool = True
    checked: list[tuple[int, str]] = field(default_factory=list)   # (value, verdict) of every probe used
    proof: Probe | None = None              # the check at the margin
    counterexample: Probe | None = None     # the check one past it (its failing run)

    def as_dict(self) -> dict:
        p = self.parameter
        return {"property": self.property, "parameter": p.name, "unit": p.unit,
                "default": p.default, "holds_up_to": self.holds_up_to, "fails_from": self.fails_from,
                "holds_up_to_text": p.text(self.holds_up_to), "fails_from_text": p.text(self.fails_from),
                "searched_from": p.low, "searched_to": p.high, "monotone": self.monotone, "note": self.note,
                "checked": [[v, verdict] for v, verdict in self.checked]}


ModelCheck = Callable[[Network, CompileOptions, "Sequence[str] | None"], tuple[Report, TransitionSystem]]   # the timed check at given options


class MarginSearch:
    """Probes a parameter's values (each check once, memoized) and finds every property's margin."""

    def __init__(self, network: Network, options: CompileOptions, checker: ModelCheck) -> None:
        self.network, self.options, self.checker = network, options, checker
        self.probes: dict[tuple[str, int], Probe] = {}
        self.asked: list[str] | None = None     # the properties every later probe checks (None: all)

    def model_at(self, parameter: Parameter, value: int) -> tuple[Network, CompileOptions]:
        """The network and options of the model at ``value`` of ``parameter``."""
        lo_s = (self.options.latency_min if self.options.latency_min is not None else self.options.latency)
        if parameter.name == "latency":
            return self.network, replace(self.options, latency=value / TICKS_PER_SECOND, latency_min=lo_s, latency_given=True)
        if parameter.name == "jitter":
            return self.network, replace(self.options, jitter=value / 100)
        source, port, target = link_parts(parameter.name)
        timing = dict(self.network.timing)
        entries = [e for e in timing.get("links", []) if (e["from"], e["to"], e.get("signal")) != (source, target, port)]
        lo_ticks = round(lo_s * TICKS_PER_SECOND)
        entries.append({"from": source, "to": target, "signal": port, "latency": [f"{lo_ticks}t", f"{value}t"]})
        timing["links"] = entries
        from ...network.validate import validate
        net = validate(self.network.rebuilt(timing=timing))
        return net, self.options

    def probe(self, parameter: Parameter, value: int) -> Probe:
        # every parameter's default value is the one default model, checked once with every property
        key = ("default", 0) if value == parameter.default else (parameter.name, value)
        if key not in self.probes:
            network, options = self.model_at(parameter, value)
            report, ts = self.checker(network, options, self.asked)
            self.probes[key] = Probe(value, report, ts, network, options)
        return self.probes[key]

    def margins(self, parameter: Parameter, names: Sequence[str]) -> list[Margin]:
        """Every named property's margin in ``parameter`` (binary search per property, shared probes)."""
        at_default = self.probe(parameter, parameter.default)
        out = []
        for name in names:
            margin = Margin(name, parameter)
            verdict = at_default.verdict(name)
            margin.checked.append((parameter.default, str(verdict)))
            if verdict not in ("holds", "fails"):
                margin.note = f"{verdict} at the default timing: no margin is searched"
                out.append(margin)
                continue
            self._search(margin, parameter, verdict == "holds")
            out.append(margin)
        return out

    def _search(self, margin: Margin, parameter: Parameter, holds_at_default: bool) -> None:
        """Binary search between a value where the property holds and one where it fails."""
        d = parameter.default
        good, bad = (d, None) if holds_at_default else (None, d)
        end = parameter.high if holds_at_default else parameter.low
        if end != d:
            verdict = self._verdict(margin, parameter, end)
            if verdict == ("holds" if holds_at_default else "fails"):
                good, bad = (end, None) if holds_at_default else (None, end)
            elif verdict in ("holds", "fails"):
                good, bad = (d, end) if holds_at_default else (end, d)
            else:
                good, bad = self._below_the_cut(margin, parameter, holds_at_default, end, verdict)
        while not margin.note and good is not None and bad is not None and bad - good > 1:
            mid = (good + bad) // 2
            verdict = self._verdict(margin, parameter, mid)
            if verdict == "holds":
                good = mid
            elif verdict == "fails":
                bad = mid
            else:
                margin.note = f"{verdict} at {parameter.text(mid)}: the margin lies between the values around it"
        margin.holds_up_to, margin.fails_from = good, bad
        self._check_nesting(margin)
        if good is not None:
            margin.proof = self.probe(parameter, good)
        if bad is not None:
            margin.counterexample = self.probe(parameter, bad)

    def _below_the_cut(self, margin: Margin, parameter: Parameter, holds_at_default: bool, cut: int,
                       verdict: str) -> tuple[int | None, int | None]:
        """The check at the far end was cut short: search between the default and the cut for the
        last value with the default's verdict (and, if one turns up, a value with the other), so a
        margin cut at its top still says how far it is known to reach."""
        known, want = parameter.default, "holds" if holds_at_default else "fails"
        other = "fails" if holds_at_default else "holds"
        while abs(cut - known) > 1:
            mid = (known + cut) // 2
            seen = self._verdict(margin, parameter, mid)
            if seen == want:
                known = mid
            elif seen == other:
                return (known, mid) if holds_at_default else (mid, known)
            else:
                cut = mid
        margin.note = (f"{verdict} at {parameter.text(cut)}; the largest value decided below it is "
                       f"{parameter.text(known)}" if holds_at_default else
                       f"{verdict} at {parameter.text(cut)}; the smallest value decided above it is {parameter.text(known)}")
        return (known, None) if holds_at_default else (None, known)

    def _verdict(self, margin: Margin, parameter: Parameter, value: int) -> str:
        verdict = str(self.probe(parameter, value).verdict(margin.property))
        margin.checked.append((value, verdict))
        return verdict

    def _check_nesting(self, margin: Margin) -> None:
        """Every probe of this parameter agrees with one threshold, or the margin says it does not."""
        seen = sorted((margin.parameter.default if name == "default" else v, p.verdict(margin.property))
                      for (name, v), p in self.probes.items() if name in (margin.parameter.name, "default"))
        failed_below = None
        for value, verdict in seen:
            if verdict == "fails" and failed_below is None:
                failed_below = value
            if verdict == "holds" and failed_below is not None and value > failed_below:
                margin.monotone = False
                margin.note = (f"not monotone in the checks: fails at {margin.parameter.text(failed_below)} and holds "
                               f"at {margin.parameter.text(value)}; every value checked is listed")
                margin.checked = [(v, str(x)) for v, x in seen]
                return


def link_name(source: str, port: str | None, target: str) -> str:
    return f"link:{source}.{port or ''}->{target}"


def link_parts(name: str) -> tuple[str, str | None, str]:
    body = name[len("link:"):]
    head, target = body.split("->")
    source, _, port = head.rpartition(".")
    return source, port or None, target


# --- the whole job: every property's margin in latency and jitter (and each link's, if asked) --------
@dataclass
class MarginsResult:
    network: Network
    options: CompileOptions
    margins: list[Margin]
    links: list[Margin]                     # per link: the first property to break (see ``link_margins``)
    frame_bound: int
    probes: int
    seconds: float

    def as_dict(self) -> dict:
        return {"margins": [m.as_dict() for m in self.margins], "links": [m.as_dict() for m in self.links],
                "frame_bound_ticks": self.frame_bound, "checks": self.probes, "seconds": round(self.seconds, 2),
                "options": self.options.as_dict()}


def compiled_checker(plant_factory, property_names: Sequence[str], frame_bound: int, limits: Limits,
                     progress=None) -> ModelCheck:
    """A checker of the timed model of a network at given options: the library's properties named
    and the file's own, timed-frame-safety against ``frame_bound`` ticks (fixed: see the module)."""
    from ...semantics.compile import compile_network
    from ..explicit.symmetry import leg_symmetry
    from ..properties.language import from_spec
    from ..properties.library import library_property
    from .checker import check_timed

    def check_at(network: Network, options: CompileOptions, asked: Sequence[str] | None) -> tuple[Report, TransitionSystem]:
        ts = compile_network(network, plant_factory(network), options)
        keep = set(asked) if asked is not None else None
        if keep is not None and TIMED_FRAME_SAFETY in keep:
            keep.add("frame-safety")        # timed-frame-safety is decided with frame-safety
        properties = [library_property(n, network, ts) for n in property_names if keep is None or n in keep]
        properties += [from_spec(spec, network, ts) for spec in network.properties if keep is None or spec.name in keep]
        symmetry = leg_symmetry(network, ts, properties)
        report = check_timed(network, ts, properties, limits, symmetry, ts.facts.steps, progress,
                             bounds=["unsafe-motion"], frame_bound=frame_bound, verdicts_only=True)
        return report, ts
    return check_at


def run_margins(network: Network, options: CompileOptions, plant_factory, property_names: Sequence[str],
                max_latency: int, max_jitter: int, per_link: bool = False, limits: Limits | None = None,
                progress=None) -> MarginsResult:
    """Every property's latency and jitter margin (and, with ``per_link``, each link's latency margin)."""
    import time
    from ...semantics.compile import compile_network
    from .checker import latency_bound
    start = time.perf_counter()
    limits = limits or Limits()
    ts = compile_network(network, plant_factory(network), options)
    links = [c for c in ts.commands if c.klass == "link"]
    if not links:
        from ...semantics.errors import SemanticsError
        raise SemanticsError("margins need delayed links (atomic links have no latency)", entry="--links",
                             fix="leave --links at delayed")
    frame = latency_bound(ts)
    lo = min(c.window[0] for c in links)
    d_latency = max(c.window[1] for c in links)
    search = MarginSearch(network, options, compiled_checker(plant_factory, property_names, frame, limits, progress))
    latency = Parameter("latency", max(lo, 1), max(max_latency, d_latency), d_latency, "ticks")
    jitter = Parameter("jitter", 0, max(max_jitter, round(options.jitter * 100)), round(options.jitter * 100),
                       "percent")
    default = search.probe(latency, latency.default)
    names = [r.name for r in default.report.properties]
    # a property undecided or vacuous at the default is not searched: later probes leave it out, so a
    # search that needs the whole graph (a liveness refinement cut at its limit) is not rerun at each value
    search.asked = [n for n in names if default.verdict(n) in ("holds", "fails")]
    margins = search.margins(latency, names) + search.margins(jitter, names)
    per = link_margins(search, network, names, latency) if per_link else []
    return MarginsResult(network, options, margins, per, frame, len(search.probes), time.perf_counter() - start)


def link_margins(search: MarginSearch, network: Network, names: Sequence[str],
                 latency: Parameter) -> list[Margin]:
    """For each signal link alone: the largest latency at which every property that holds at the default
    still holds, and which property breaks first past it (binary search on "all of them hold")."""
    at_default = search.probe(latency, latency.default)
    at_top = search.probe(latency, latency.high)
    holding = [n for n in names if at_default.verdict(n) == "holds"]
    # one link's window at L lies inside every link's at L: a property that holds with every link at the top
    # holds with any one of them there, so only those that fail at the top are searched link by link
    searched = [n for n in holding if at_top.verdict(n) != "holds"]
    search.asked = list(searched)           # each link's probes check only what they search
    out = []
    for link in network.links():
        if not link.kind.is_signal:
            continue
        parameter = Parameter(link_name(link.source, link.port, link.target), latency.low, latency.high,
                              latency.default, "ticks")
        if not searched:
            implied = Margin(holding[0] if holding else "-", parameter, latency.high, None,
                             checked=[(latency.high, "holds")])
            implied.proof = at_top
            out.append(implied)
            continue
        worst: Margin | None = None
        for margin in search.margins(parameter, searched):
            if worst is None or (margin.fails_from is not None and
                                 (worst.fails_from is None or margin.fails_from < worst.fails_from)):
                worst = margin
        if worst is not None:
            out.append(worst)
    return out


def counterexample_run(margin: Margin, plant_factory, version: str):
    """The failing run one step past the margin, as a trace ``gaitnet replay`` re-executes (or None)."""
    from ...semantics.trace import timed_trace
    from ..properties.evidence import Claim
    probe = margin.counterexample
    result = probe.result(margin.property) if probe is not None else None
    if result is None or result.run is None:
        return None
    spec = next((s for s in probe.network.properties if s.name == margin.property), None)
    claim = Claim.of_result(result, probe.report.bound_ticks, [], "check --timed", spec)
    firings = list(zip(result.run.commands, result.run.times))
    return timed_trace(probe.network, plant_factory(probe.network), probe.ts, probe.options, firings,
                       result.run.end, version, claim=claim.as_dict())
