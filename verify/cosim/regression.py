"""Co-simulation regression: every scenario against stored golden metrics, with tolerances.

A golden is the metrics of one scenario run for a fixed time on the built-in
network. ``compare`` lists every metric that drifted beyond its tolerance; a
changed behavior parameter that changes how the robot walks shows up here.

A golden records a result, not a verdict on it: a golden that stores a defect
as the expected run (a stall the master caused, a rock passing through the
body) makes the regression defend the defect. So each golden keeps a
``record``: every time it was re-made, why (the fix that changed it) and the
metrics that moved, and ``remade`` refuses to change a golden without a
reason.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from ...network.safe_text import printable

GOLDEN_PATH = Path(__file__).with_name("data") / "cosim-goldens.json"
VOLATILE = ("real_time_factor", "wall_seconds", "controller_share", "monitor_share", "trace_sha256", "events",
            "interrupted")


def runs() -> dict[str, float]:
    """Simulated minutes per scenario, from the scenarios themselves."""
    from .scenarios import SCENARIOS
    return {name: s.regress_minutes for name, s in SCENARIOS.items()}


@dataclass(frozen=True)
class Tolerance:
    metric: str
    relative: float = 0.0   # allowed |got - golden| / |golden|
    absolute: float = 0.0   # allowed |got - golden|


TOLERANCES = (
    Tolerance("speed_m_per_min", relative=0.05),
    Tolerance("distance_m", relative=0.05),
    Tolerance("steps", absolute=0),
    Tolerance("step_period_s", relative=0.05),
    Tolerance("step_length_m", relative=0.05),
    Tolerance("max_abs_roll_deg", absolute=1.0),
    Tolerance("max_abs_pitch_deg", absolute=1.0),
    Tolerance("bump_reaction_s_max", absolute=0.05),
    Tolerance("slide_m", absolute=0.05),
    Tolerance("truth.frame_safety.total_s", absolute=0.5),
    Tolerance("truth.static_stability.total_s", absolute=0.5),
    Tolerance("truth.max_abs_roll_deg", absolute=1.0),
    Tolerance("truth.max_abs_pitch_deg", absolute=1.0),
    Tolerance("truth.max_abs_support_pitch_deg", absolute=1.0),
    Tolerance("truth.tip_margin_min_deg", absolute=2.0),
    Tolerance("truth.tip_warning_s", absolute=5.0),
)


def _metric(info: dict, path: str):
    """A metric by its dotted path (``truth.frame_safety.total_s``)."""
    for key in path.split("."):
        if not isinstance(info, dict):
            return None
        info = info.get(key)
    return info


def load_goldens(path: Path = GOLDEN_PATH) -> dict:
    return json.loads(path.read_text()) if path.exists() else {}


def compare(scenario: str, got: dict, golden: dict) -> list[str]:
    """Every drift beyond tolerance, in words (empty when the run matches its golden)."""
    drifts = []
    for key in ("tipped", "stalled"):
        if bool(got.get(key)) != bool(golden.get(key)):
            drifts.append(f"{scenario}: {key} is {got.get(key)!r}, golden {golden.get(key)!r}")
    for key in ("violations", "truth_violations", "disagreements", "findings"):
        a, b = got.get(key, []), golden.get(key, [])
        if len(a) != len(b):
            def said(items):
                return "; ".join(x["kind"] if isinstance(x, dict) else str(x) for x in items) or "none"
            drifts.append(f"{scenario}: {len(a)} {key} ({said(a)}), golden {len(b)} ({said(b)})")
    for tol in TOLERANCES:
        a, b = _metric(got, tol.metric), _metric(golden, tol.metric)
        if a is None and b is None:
            continue
        if a is None or b is None:
            drifts.append(f"{scenario}: {tol.metric} is {a}, golden {b}")
            continue
        allowed = max(tol.absolute, tol.relative * abs(b))
        if abs(a - b) > allowed + 1e-12:
            drifts.append(f"{scenario}: {tol.metric} {a} differs from golden {b} by more than {allowed:g}")
    return drifts


MAX_REASON = 500          # characters of a golden's reason that are kept


def remade(goldens: dict, results: dict, reason: str | None) -> list[str]:
    """Store ``results`` as the goldens, in place: a new or changed golden (any stored metric differs)
    gets an entry in its ``record`` (the reason and what moved: the drifts beyond tolerance, or the
    metrics that changed within it); an unchanged one keeps its record. Returns the scenarios
    whose goldens changed. Raises ``SemanticsError`` if one changes and no reason is given."""
    from ...semantics.errors import SemanticsError
    changed = {}
    for name, info in results.items():
        old = goldens.get(name)
        if old is None:
            changed[name] = ["new golden"]
            continue
        old = {k: v for k, v in old.items() if k != "record"}
        if info != old:
            # beyond tolerance in words; within it, which metrics moved at all
            changed[name] = compare(name, info, old) or [
                f"{name}: within tolerance, changed: " + ", ".join(sorted(k for k in set(info) | set(old)
                                                                          if info.get(k) != old.get(k)))]
    if changed and not (reason and reason.strip()):
        raise SemanticsError(f"the goldens of {', '.join(changed)} would change and no reason was given",
                             entry="--update-golden", fix='add --reason "the fix that changed them"')
    for name, info in results.items():
        record = list((goldens.get(name) or {}).get("record", []))
        if name in changed:
            record.append({"reason": printable(reason.strip())[:MAX_REASON], "moved": changed[name]})
        goldens[name] = {**info, "record": record}
    return list(changed)
