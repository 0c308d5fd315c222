"""Pictures of a run: leg extensions over time with behavior activity below.

The upper panel has the form of the paper's Figures 4 and 6: one line per leg,
inner-frame legs dotted and outer-frame legs solid. The abstract framewalker
knows feet only by level (down, clear, high, or below the terrain after a slip),
so heights are those levels times the lift height. The lower panel has one lane
per behavior group, filled while it exhibits (for the reflexes: while they
assert their pausing signal).
"""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

from gaitnet.network import Network, printable, write_atomic
from gaitnet.semantics.system import TransitionSystem


def save_figure(fig, out: str | Path) -> Path:
    """Write a matplotlib figure atomically and close it.

    The image is drawn in memory and written through ``write_atomic`` (a temporary file
    created with a unique name and O_EXCL in the target folder, then renamed), so a file or
    symbolic link planted under a predictable name is never written through, and two
    commands writing into one folder cannot collide."""
    import io
    import matplotlib.pyplot as plt
    fig.tight_layout()
    out = Path(out)
    image = io.BytesIO()
    fig.savefig(image, dpi=110, format=(out.suffix[1:].lower() or "png"))
    plt.close(fig)
    write_atomic(out, image.getvalue())
    return out


def lanes_for(network: Network, system: TransitionSystem) -> list[tuple[str, list[str]]]:
    """(label, observables any of which fills the lane), in the walk cycle's order."""
    names = set(system.observables)
    lanes: list[tuple[str, list[str]]] = []
    for b in network.behaviors():
        if b.type in ("contact_foot", "free_foot", "roll", "pitch", "clearance"):
            continue
        lanes.append((b.name, [f"exhibits.{b.name}"]))
    reflex = [("contact_foot lowering", "lowering"), ("free_foot freeing", "freeing")]
    for label, port in reflex:
        obs = sorted(n for n in names if n.startswith("asserts.") and n.endswith(f".{port}"))
        if obs:
            lanes.append((label, obs))
    for posture in ("roll", "pitch", "clearance"):
        obs = [f"commands.leg[{leg}].{posture}" for leg in network.robot.legs]
        obs = [o for o in obs if o in names]
        if obs:
            lanes.append((f"{posture} correcting", obs))
    return lanes


def plot_run(network: Network, system: TransitionSystem, samples: Sequence[tuple[int, tuple[int, ...]]],
             end_tick: int, out: str | Path, lift_height: float, title: str) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tps = system.ticks_per_second
    times = [t / tps for t, _ in samples] + [end_tick / tps]
    lanes = lanes_for(network, system)
    fig, (ax, lanes_ax) = plt.subplots(2, 1, figsize=(11, 6.5), sharex=True,
                                       gridspec_kw={"height_ratios": [3, 2]})
    frames = list(network.robot.frames.items())
    colours = plt.get_cmap("tab10")
    for fi, (frame, legs) in enumerate(frames):
        for li, leg in enumerate(legs):
            name = f"foot_level[{leg}]"
            if name not in system.observables:
                continue
            values = [system.observe(name, s) * lift_height for _, s in samples]
            values.append(values[-1])
            ax.step(times, values, where="post", linestyle=":" if fi == 0 else "-",
                    color=colours(leg % 10), linewidth=1.4, label=f"leg {leg} ({frame})")
    ax.set_ylabel("foot height above terrain (m)")
    ax.set_title(_plain(title))
    ax.legend(ncol=4, fontsize=8, loc="upper right")
    ax.grid(alpha=0.3)
    for row, (label, obs) in enumerate(lanes):
        active = [any(system.observe(o, s) for o in obs) for _, s in samples]
        start = None
        for i, on in enumerate(active + [False]):
            t = times[i] if i < len(times) else times[-1]
            if on and start is None:
                start = t
            elif not on and start is not None:
                lanes_ax.broken_barh([(start, max(t - start, 1e-3))], (row - 0.4, 0.8), color=colours(row % 10))
                start = None
    lanes_ax.set_yticks(range(len(lanes)), [label for label, _ in lanes], fontsize=8)
    lanes_ax.set_ylim(-0.6, len(lanes) - 0.4)
    lanes_ax.invert_yaxis()
    lanes_ax.set_xlabel("time (s)")
    lanes_ax.grid(axis="x", alpha=0.3)
    return save_figure(fig, out)


LONG_PATH = 150      # steps beyond which a counterexample is drawn compressed


def _runs(indices: list[int]) -> list[tuple[int, int]]:
    """Consecutive indices merged into (first, last) runs, so a long timeline stays a few bars."""
    runs: list[tuple[int, int]] = []
    for k in indices:
        if runs and runs[-1][1] == k - 1:
            runs[-1] = (runs[-1][0], k)
        else:
            runs.append((k, k))
    return runs


def plot_path(network: Network, system: TransitionSystem, path: Sequence[tuple[int | None, tuple[int, ...]]],
              out: str | Path, title: str, loop_start: int | None = None) -> Path:
    """A counterexample as a timeline: one lane per behavior (filled while it exhibits), the
    plant below (each foot's level), one column per step of the untimed run."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    behaviors = [b.name for b in network.behaviors()]
    legs = [leg for legs in network.robot.frames.values() for leg in legs]
    steps = len(path)
    long = steps > LONG_PATH      # a deep (depth-first) counterexample: runs merged, numbered ticks
    height = 0.22 * (len(behaviors) + len(legs)) + 2.2
    width = min(24, 0.08 * steps + 6) if long else max(8, 0.32 * steps + 4)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(width, height), sharex=True,
                                      gridspec_kw={"height_ratios": [len(behaviors), max(len(legs), 1) + 1]})
    for row, name in enumerate(behaviors):
        on = [k for k, (_, state) in enumerate(path) if system.observe(f"exhibits.{name}", state)]
        top.broken_barh([(a - 0.5, b - a + 1.0) for a, b in _runs(on)], (row - 0.4, 0.8), color="#2e7d32")
    top.set_yticks(range(len(behaviors)), behaviors, fontsize=7)
    top.set_ylim(len(behaviors) - 0.4, -0.6)
    top.set_title(_plain(title), fontsize=10)
    top.grid(axis="x", alpha=0.25)
    cmap = plt.get_cmap("RdYlBu")
    for row, leg in enumerate(legs):
        name = f"foot_level[{leg}]"
        if name not in system.observables:
            continue
        levels = [system.observe(name, state) for _, state in path]
        for level in sorted(set(levels)):
            at = [k for k, v in enumerate(levels) if v == level]
            bottom.broken_barh([(a - 0.5, b - a + 1.0) for a, b in _runs(at)], (row - 0.4, 0.8),
                               color=cmap(0.5 + 0.22 * level))
        if not long:
            for k, level in enumerate(levels):
                if level:
                    bottom.text(k, row, str(level), ha="center", va="center", fontsize=6)
    bottom.set_yticks(range(len(legs)), [f"leg {l} level" for l in legs], fontsize=7)
    bottom.set_ylim(len(legs) - 0.4, -0.6)
    if long:
        bottom.set_xlim(-0.5, steps - 0.5)
        bottom.set_xlabel(f"step of the counterexample, {steps - 1} in all (level: colour from 0 down to 2 high; "
                          "the steps are named in --json and the trace)", fontsize=8)
    else:
        labels = ["start"] + [system.commands[c].name for c, _ in path[1:]]
        bottom.set_xticks(range(steps), labels, rotation=75, ha="right", fontsize=6)
        bottom.set_xlabel("step of the counterexample (level: 0 down, 1 clear, 2 high, negative: ground fell away)",
                          fontsize=8)
    if loop_start is not None:
        for ax in (top, bottom):
            ax.axvspan(loop_start + 0.5, steps - 0.5, color="#fff3e0", zorder=0)
        top.text(loop_start + 0.6, -0.5, "repeats forever", fontsize=7, color="#e65100", va="bottom")
    return save_figure(fig, out)


EVENT_COLOURS = {"bump": "#b71c1c", "pitch": "#1565c0", "roll": "#6a1b9a", "clearance": "#2e7d32",
                 "tip-over": "#000000", "violation": "#e65100", "pitch-capped": "#1565c0"}


def plot_cosim(network: Network, result, title: str):
    """A co-simulation in the form of Figures 4 and 6: leg extensions, inner frame dotted, events marked.

    The upper panel is each leg's extension (what the paper plots); the lower one
    the body's roll and its pitch relative to the terrain, with the ±2° band the
    paper reports holding. Steps are ticks on the time axis; bumps, posture
    corrections and violations are labelled vertical lines.
    """
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, low) = plt.subplots(2, 1, figsize=(11, 5.5), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
    times = [s["t"] / 60 for s in result.samples]
    first = list(network.robot.frames.values())[0]
    for i, leg in enumerate(network.robot.legs):
        ax.plot(times, [-s["extension"][i] for s in result.samples], linestyle=":" if leg in first else "-",
                linewidth=1.2, label=f"leg {leg}")
    top = max((-min(s["extension"]) for s in result.samples), default=0.0)
    marked = [e for e in result.events if e[1] != "step"]
    words_fit = len(marked) <= 12      # a long run gets coloured lines and a key instead of labels
    kinds_seen: list[str] = []
    for t, kind, words in result.events:
        if kind == "step":
            ax.axvline(t / 60, color="#bbbbbb", linewidth=0.6, zorder=0)
            continue
        colour = EVENT_COLOURS.get(kind, "#555555")
        first = kind not in kinds_seen
        kinds_seen.append(kind)
        ax.axvline(t / 60, color=colour, linewidth=0.9, label=kind if (first and not words_fit) else None)
        if words_fit:
            ax.annotate(words, (t / 60, top), fontsize=7, color=colour, rotation=90, va="top", ha="right")
    ax.set_ylabel("foot below frame (m; up = raised)")
    ax.set_title(_plain(title))
    ax.legend(ncol=8, fontsize=7, loc="lower left")
    # the drive's stroke on its own scale: where it is flat, the body has paused
    stroke = ax.twinx()
    stroke.plot(times, [s["stroke"] for s in result.samples], color="#000000", linewidth=0.7, linestyle="--",
                alpha=0.6)
    stroke.set_ylabel("stroke (m, dashed)", fontsize=8)
    stroke.tick_params(labelsize=7)
    low.plot(times, [s["roll"] for s in result.samples], label="roll (inclinometer)", color="#6a1b9a")
    low.plot(times, [s["pitch"] for s in result.samples], label="pitch relative to terrain", color="#1565c0")
    low.axhspan(-2, 2, color="#e8f5e9", zorder=0)
    low.set_ylabel("degrees")
    low.set_xlabel("time (min); grey lines: steps complete")
    low.legend(fontsize=7, loc="lower left", ncol=2)
    return fig


def _plain(title: str) -> str:
    """A title as literal text: control characters escaped, and ``$`` not read as mathtext
    (a network named ``$\\frac{`` would otherwise stop matplotlib)."""
    return printable(title).replace("$", r"\$")
