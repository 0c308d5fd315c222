"""Fuzzing campaigns: hypothesis throws schedules at the engine, monitors the properties after
every engine step, and shrinks a failure to the default run plus the fewest deviations.

The engine runs the same compiled transition system as the checker; a schedule
only decides what the engine leaves open (tie-breaks, fault times, reaction
delays). A failing run is saved as a trace (policy ``external``, with the picks
recorded) that ``gaitnet replay`` re-executes to the same violation.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Callable, Sequence

from hypothesis import HealthCheck, Phase, given, seed as hypothesis_seed, settings

from ...network import Network
from ...semantics.compile import CompileOptions, compile_network
from ...semantics.engine import Engine, RunEnd
from ...semantics.functions import guard_function
from ...semantics.plant_interface import PlantModel
from ...semantics.policy import External
from ...semantics.trace import Run, run_traced

from ..runtime.budget import ctrl_c_pending
from ..properties.property import Property, PropertyKind
from .strategies import Schedule, schedules

PROFILES = {"dev": {"batch": 200, "derandomize": False},
            "ci": {"batch": 1000, "derandomize": True},
            "nightly": {"batch": 2000, "derandomize": False}}


@dataclass
class Outcome:
    violated: str | None
    events: int
    time: int
    deviations: list[str]
    steps: int


class _Chooser:
    """Applies a schedule's picks at successive ties and writes each deviation in words."""

    def __init__(self, schedule: Schedule, ts, clock: Callable[[], int]) -> None:
        self.picks, self.ts, self.clock = schedule.picks, ts, clock
        self.tie = 0
        self.deviations: list[str] = []

    def __call__(self, names: Sequence[str]) -> int:
        k = self.tie
        self.tie += 1
        pick = self.picks[k] % len(names) if k < len(self.picks) else 0
        if pick:
            seconds = self.clock() / self.ts.ticks_per_second
            self.deviations.append(f"at {seconds:.3f} s, '{names[pick]}' fired before '{names[0]}' "
                                   f"(FIFO would fire '{names[0]}' first)")
        return pick


class FuzzTarget:
    """A network, its plant and the invariants to monitor, compiled once for many runs."""

    def __init__(self, network: Network, plant: PlantModel, options: CompileOptions,
                 properties: Sequence[Property], horizon: float) -> None:
        self.network, self.plant, self.options = network, plant, options
        self.ts = compile_network(network, plant, options)
        self.properties = [p for p in properties if p.expr is not None]
        self.deadlock = any(p.kind == PropertyKind.DEADLOCK for p in properties)
        self.monitors = [(p.name, guard_function(p.expr, p.name)) for p in self.properties]
        self.horizon = horizon
        self.until = round(horizon * self.ts.ticks_per_second)
        self.steps = list(self.ts.facts.steps)
        self.unmonitored: list[tuple[str, str]] = []
        self.vacuous: list[tuple[str, str]] = []
        self.specs: dict = {}

    @classmethod
    def for_names(cls, network: Network, plant: PlantModel, options: CompileOptions, names: Sequence[str],
                  horizon: float) -> "FuzzTarget":
        """A target monitoring the properties ``names`` (the library's and the file's; none named:
        the library's defaults and every property of the file), compiled once, by the one selection
        rule a check uses (``properties.selection``). What a run cannot show violated is kept apart
        with the reason (``unmonitored``), and so is what is vacuous on the network (``vacuous``):
        neither is ever reported as "no violation found"."""
        from ..properties.selection import Asked, select
        target = cls(network, plant, options, [], horizon)
        chosen = select(network, target.ts, Asked(names=tuple(names)))
        target.deadlock = any(p.kind == PropertyKind.DEADLOCK for p in chosen)
        target.unmonitored = [(p.name, _why_unmonitored(p)) for p in chosen
                              if p.expr is None and p.kind != PropertyKind.DEADLOCK]
        target.vacuous = [(p.name, p.constant_reason()) for p in chosen
                          if p.expr is not None and p.constant_reason()]
        target.properties = [p for p in chosen if p.expr is not None and not p.constant_reason()]
        target.monitors = [(p.name, guard_function(p.expr, p.name)) for p in target.properties]
        target.specs = {p.name: p.spec for p in chosen if p.spec is not None}
        return target

    @property
    def monitored(self) -> list[str]:
        return [p.name for p in self.properties] + (["no-deadlock"] if self.deadlock else [])

    def _violation(self, state) -> str | None:
        for name, holds in self.monitors:
            if not holds(state):
                return name
        return None

    def run(self, schedule: Schedule, visited: set | None = None) -> Outcome:
        found: list[str] = []
        engine_box: list[Engine] = []

        def monitor(event, state) -> bool:
            if visited is not None:
                visited.add(state)
            name = self._violation(state)
            if name is not None:
                found.append(name)
                return True
            return False

        chooser = _Chooser(schedule, self.ts, lambda: engine_box[0].now)
        extra = dict(schedule.delays)
        by_index = {self.ts.command_index[n]: t for n, t in extra.items() if n in self.ts.command_index}
        engine = Engine(self.ts, External(chooser), schedule.faults, monitor, self.steps,
                        (lambda ci: by_index.get(ci, 0)) if by_index else None)
        engine_box.append(engine)
        initial = self._violation(self.ts.initial)
        if visited is not None:
            visited.add(self.ts.initial)
        if initial is not None:
            return Outcome(initial, 0, 0, [], 0)
        result = engine.run(until=self.until)
        violated = found[0] if found else None
        if violated is None and self.deadlock and result.reason is RunEnd.QUIESCENT:
            violated = "no-deadlock"
        deviations = [f"{f.kind} on leg {f.leg} at {f.time:g} s" if f.leg is not None else f"{f.kind} at {f.time:g} s"
                      for f in result.faults_struck]
        deviations += [f"'{name}' took {ticks / self.ts.ticks_per_second * 1000:g} ms longer each time"
                       for name, ticks in schedule.delays]
        deviations += chooser.deviations
        return Outcome(violated, result.events, result.time, deviations, result.steps)

    def trace(self, schedule: Schedule, outcome: Outcome, tool_version: str) -> Run:
        """The failing run as a replayable trace that ends with the violating event."""
        chooser = _Chooser(schedule, self.ts, lambda: 0)
        return run_traced(self.network, self.plant, self.options, External(chooser), schedule.faults,
                          until=self.until, max_events=outcome.events, tool_version=tool_version,
                          system=self.ts, extra_delays=dict(schedule.delays),
                          claim=self._claim(outcome.violated))

    def _claim(self, name: str) -> dict:
        """A file's property carries its text, so that replay re-checks the property that was monitored."""
        from ..properties.evidence import Claim
        return Claim.of_counterexample(name, [], "fuzz", None, self.specs.get(name)).as_dict()


class _Found(Exception):
    def __init__(self, schedule: Schedule, outcome: Outcome) -> None:
        super().__init__(outcome.violated)
        self.schedule, self.outcome = schedule, outcome


@dataclass
class CampaignReport:
    runs: int
    seconds: float
    violated: str | None = None
    schedule: Schedule | None = None
    outcome: Outcome | None = None
    visited: set = field(default_factory=set)
    interrupted: bool = False

    @property
    def rate(self) -> float:
        return self.runs / max(self.seconds, 1e-9)


def campaign(target: FuzzTarget, seconds: float | None = 60.0, examples: int | None = None, seed: int = 0,
             profile: str = "dev", max_faults: int = 2, kinds: tuple[str, ...] = ("slip", "bump", "crumble"),
             max_delayed: int = 2, progress: Callable[[CampaignReport], None] | None = None,
             include_urgent: bool = False) -> CampaignReport:
    """Run schedules until ``seconds`` or ``examples`` are spent or a property fails (then shrink)."""
    config = PROFILES[profile]
    strategy = schedules(target.network, target.ts, kinds, max_faults, target.horizon, max_delayed=max_delayed,
                         include_urgent=include_urgent)
    report = CampaignReport(0, 0.0)
    start = time.perf_counter()
    try:
        _search(target, strategy, config, report, start, seconds, examples, seed, progress)
    except KeyboardInterrupt:
        report.interrupted = True
    report.seconds = time.perf_counter() - start
    return report


def _stop_on_ctrl_c() -> None:
    if ctrl_c_pending():
        raise KeyboardInterrupt


class _TimeUp(KeyboardInterrupt):
    """Raised (synchronously) inside an example once the campaign's seconds are spent: hypothesis
    lets a KeyboardInterrupt through at once, without shrinking it as a failure."""


def _search(target: FuzzTarget, strategy, config: dict, report: CampaignReport, start: float,
            seconds: float | None, examples: int | None, seed: int,
            progress: Callable[[CampaignReport], None] | None) -> None:
    """Batches of hypothesis examples until the time or examples are spent or a property fails.

    Each example first checks Ctrl-C's mark (``verify.budget.ctrl_c_pending``): hypothesis
    installs a garbage-collector callback, and a KeyboardInterrupt raised inside it is printed
    and dropped, so the campaign would otherwise run to its end.
    """
    batch = 0
    while report.violated is None:
        _stop_on_ctrl_c()
        spent = time.perf_counter() - start
        if seconds is not None and spent >= seconds:
            break
        if examples is not None and report.runs >= examples:
            break
        size = config["batch"] if examples is None else min(config["batch"], examples - report.runs)

        @settings(max_examples=max(size, 1), deadline=None, database=None, derandomize=config["derandomize"],
                  suppress_health_check=list(HealthCheck), phases=(Phase.generate, Phase.shrink),
                  report_multiple_bugs=False)
        @given(strategy)
        def probe(schedule: Schedule) -> None:
            _stop_on_ctrl_c()
            if seconds is not None and time.perf_counter() - start >= seconds:
                raise _TimeUp          # --seconds bounds the campaign whatever --examples says
            report.runs += 1
            outcome = target.run(schedule, report.visited)
            if outcome.violated is not None:
                raise _Found(schedule, outcome)

        if not config["derandomize"]:
            probe = hypothesis_seed(seed * 100_003 + batch)(probe)
        try:
            probe()
        except _TimeUp:
            break
        except _Found as found:
            report.violated, report.schedule = found.outcome.violated, found.schedule
            report.outcome = target.run(found.schedule)   # the shrunk run, re-run for its report
        batch += 1
        report.seconds = time.perf_counter() - start
        if progress is not None:
            progress(report)
        if config["derandomize"]:
            break


def _why_unmonitored(prop: Property) -> str:
    """Why a run's states cannot show ``prop`` violated: a fuzzer sees finite runs, one state at a time."""
    if prop.kind == PropertyKind.LIVENESS:
        return "a liveness property needs the whole state graph: gaitnet check decides it"
    if prop.kind in (PropertyKind.LEADS_TO, PropertyKind.RESPONSE):
        return "a response is decided by gaitnet check (with its deadline, by check --timed)"
    if prop.kind == PropertyKind.BOUND:
        return "a bound is a sup over every timed run: gaitnet check --timed computes it"
    return f"a {prop.kind} property is decided by gaitnet check"
