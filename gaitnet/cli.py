"""The ``gaitnet`` command line: one subcommand per use, each with an example.

Every subcommand resolves its network the same way (FILE or the built-in Dante
II network), prints results on stdout (``--json`` for machines) and messages on
stderr, and exits 0 when all is well, 1 when a property fails and 2 on bad input.
Bad input never ends in a traceback: every ``NetworkError`` (and anything else a
user's input can cause) becomes one line naming the file, the entry and the fix.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Callable, Sequence

from gaitnet.network import NetworkError, printable
from gaitnet.verify.results import StopReason, reason_of
from gaitnet.verify.runtime.budget import INTERRUPTED, CtrlCMarks, Deadline, LimitReached, ctrl_c_pending
from gaitnet.verify.runtime.processes import kill_all

from gaitnet import __version__
from gaitnet.arguments import FAULT_BUDGET, OneLineParser
from gaitnet.terminal import guarded_output
from gaitnet.exitcodes import BAD_INPUT, CUT_SHORT, INTERNAL
from gaitnet.loading import add_network_arguments
from gaitnet.network_commands import run_export, run_render, run_validate
from gaitnet.check_command import add_check_arguments, run_check
from gaitnet.cosim_command import add_cosim_arguments, run_cosim
from gaitnet.margins_command import add_margins_arguments, run_margins_command
from gaitnet.fuzz_command import add_fuzz_arguments, run_fuzz
from gaitnet.regress_command import add_regress_arguments, run_regress
from gaitnet.sweep_command import add_sweep_arguments, run_sweep
from gaitnet.report import add_report_arguments, run_report
from gaitnet.simulate_commands import add_simulate_arguments, run_replay, run_simulate

DESCRIPTION = """\
gaitnet models behavior-based robot controllers (networks of processes wired by
exhibit and inhibit links) and checks that their wiring is safe. With no FILE,
every command uses the built-in Dante II gait controller (24 behaviors).

exit status: 0 valid / holds, 1 a property fails, 2 bad input or usage, 3 cut short (a limit,
Ctrl-C, memory), 4 internal error (a defect in gaitnet: please report it)
"""

EXAMPLES = {
    "validate": """\
examples:
  gaitnet validate                       # the built-in Dante II network
  gaitnet validate examples/hexapod.yaml # a network file of your own
  gaitnet validate my.yaml --json        # machine-readable summary""",
    "render": """\
examples:
  gaitnet render -o dante2.svg                  # whole network, paper notation (default NAME.svg,
                                                # NAME made safe: letters, digits, . _ - only)
  gaitnet render --focus free_foot[0] -o ff.png # one behavior and its neighbours (Figure 3)
  gaitnet render --io -o full.svg               # with sensors and actuators
  gaitnet render my.yaml --format dot           # DOT text, no Graphviz needed
notation: an exhibit link ends in an open circle, an inhibit link in a filled circle.""",
    "export": """\
examples:
  gaitnet export --format yaml > dante2.yaml    # the built-in network as a file to edit
  gaitnet export my.yaml --format json -o my.json
  gaitnet export --format node-link             # networkx node-link data
  gaitnet export --format promela -o dante2.pml # the compiled model for SPIN:
      spin -a dante2.pml && cc -O2 -DNOREDUCE -o pan pan.c && ./pan -m1000000
  gaitnet export --format tchecker --links delayed -o dante2.tck   # the timed model for TChecker:
      tck-reach -a covreach -l bad_0 dante2.tck      # bad_K: property K of the list in the file fails
  gaitnet export --format uppaal --links delayed -o dante2.xml     # and for UPPAAL (dante2.xml.q: queries)""",
    "simulate": """\
examples:
  gaitnet simulate --seconds 600                      # ten minutes of walking, about 8 steps
  gaitnet simulate --fault slip@5:30 --plot slip.png  # a supporting foot slips mid-stroke
  gaitnet simulate --seed 7 --json                    # a shuffled interleaving, summary as JSON
  gaitnet simulate --links delayed --latency 0.05     # every signal takes 50 ms
fault kinds: slip, crumble, bump (KIND@LEG:SECONDS); tilt, pitch, sink (KIND:SECONDS).
the same arguments give the same trace, byte for byte; check it with gaitnet replay.""",
    "check": """\
examples:
  gaitnet check                                   # every property, atomic links, one fault
  gaitnet check --faults 2 --json                 # a bigger fault budget, verdicts as JSON
  gaitnet check broken.yaml --property frame-safety --counterexample cex.jsonl
  gaitnet check --invariant 'not (exhibits.move_frame and not loaded[5])'
  gaitnet check --promela model.pml               # the same model for SPIN
  gaitnet check --links delayed --property no-deadlock --search dfs --plot dl.png   # a deep bug, depth-first
  gaitnet check --faults 6 --property frame-safety   # 4.5 million states: the compiled core, seconds
  gaitnet check --faults 4 --backend spin --counterexample cex.jsonl   # SPIN decides; its trail replays
  gaitnet check --timed --links delayed --response 'leg.bump[*] == 1 --> leg.bump[*] == 0 within 0.5s'
  gaitnet check --never 'leg.h[0] > 0 and leg.h[4] > 0' --response 'leg.h[*] > 0 --> leg.h[*] == 0'
exit status: 0 every property holds, 1 one fails, 2 bad input, 3 not every verdict decided (a limit,
Ctrl-C, or a back end that does not decide a kind; no failure found).""",
    "margins": """\
examples:
  gaitnet margins --faults 0                      # every property's latency and jitter margin, fast
  gaitnet margins --faults 1 --traces out/        # at one fault; counterexamples past each margin replay
  gaitnet margins mine.yaml --property frame-safety --max-latency 40t --json
  gaitnet margins --faults 0 --per-link --diagram margins.svg   # each link alone, drawn by margin
exit status: 0 every margin was searched, 2 bad input, 3 a check was cut short (its margin is an interval).""",
    "fuzz": """\
examples:
  gaitnet fuzz --seconds 60                       # a one-minute campaign on Dante II
  gaitnet fuzz broken.yaml --property frame-safety --seconds 60 --save findings/
  gaitnet fuzz --profile ci --examples 2000 --json   # derandomized, reproducible
a failure is shrunk to the normal (FIFO, fault-free) run plus the fewest deviations, printed in
words and saved as a trace; gaitnet replay re-executes it to the same violation.
exit status: 0 none found, 1 a property fails, 2 bad input.""",
    "cosim": """\
examples:
  gaitnet cosim --scenario slag-heap --minutes 60 --json   # §4.1: 30–40°, ±5° cross-slope, boulders
  gaitnet cosim --scenario leg-bump --plot bump.png        # Figure 4: the bump reflex
  gaitnet cosim --scenario pitch-raise --plot fig6.png     # Figure 6: pitch, then raise, downhill
  gaitnet cosim --scenario gravel-pit --seed 3 --trace run.jsonl
  gaitnet cosim --scenario flat --rock=-0.3,1.75,0.9      # a 0.9 m stone in the inner front leg's path
  gaitnet cosim --scenario descent-40 --fault tether@20   # the tether cut: slide and tip monitored
the network decides, pybullet is the plant (docs/cosim.md); speed, steps, roll, pitch in named
bands, bump reactions and the tip margin are measured; the safety properties are monitored on the
controller's state and on the physics, and the physics' findings (a stuck leg or drive, the body
against rock, an unanswered bump, a slide) are listed with their times.
exit status: 0 walked without tipping, stall, violation or failing finding; 1 one of those;
2 bad input; 3 interrupted (Ctrl-C: the metrics, plot and trace cover the part that ran).""",
    "sweep": """\
examples:
  gaitnet sweep --scenario slag-heap --seeds 8 --minutes 5      # eight boulder fields, two at a time
  gaitnet sweep --scenario gravel-pit --scenario snow-chute --json
on a cluster, call gaitnet.verify.cosim.sweep.sweep(network, runs, executor=...) with a Dask or Ray executor
(docs/cosim.md). exit status: 0 every run walked, 1 some run tipped or violated, 2 bad input.""",
    "report": """\
examples:
  gaitnet report -o report          # the whole job on Dante II; open report/index.html
  gaitnet report my.yaml --quick    # a smaller run on your own network""",
    "regress": """\
examples:
  gaitnet regress                       # every scenario against its golden metrics
  gaitnet regress my.yaml --scenario flat
  gaitnet regress --update-golden       # after a deliberate change
  gaitnet regress my.yaml --scenario flat --goldens mine.json --update-golden --reason 'first run'
the scenarios (each runs in its own process; tolerances are in docs/cosim.md):
{scenarios}
exit status: 0 within tolerance, 1 a metric drifted, 2 bad input, 3 interrupted.""",
    "replay": """\
examples:
  gaitnet simulate -o run.jsonl && gaitnet replay run.jsonl
exit status: 0 every line re-executed identically, 1 a line differs, 2 not a readable trace.""",
}


def _epilog(name: str) -> str | None:
    """A command's examples; regress lists every scenario from the scenarios themselves."""
    text = EXAMPLES.get(name)
    if name != "regress" or text is None:
        return text
    import textwrap
    from gaitnet.verify.cosim.scenarios import SCENARIOS
    lines = []
    for scenario in SCENARIOS.values():
        head = f"  {scenario.name:<18} {scenario.regress_minutes:g} min: "
        words = f"{scenario.doc} [the seed changes: {', '.join(scenario.seeded)}]"
        lines += textwrap.wrap(words, 100, initial_indent=head, subsequent_indent=" " * len(head))
    return text.replace("{scenarios}", "\n".join(lines))


def _network_commands(command: Callable[..., argparse.ArgumentParser]) -> None:
    """validate, render and export: the commands that read a network and need no search."""
    p = command("validate", "check a network file against its types and print a summary", run_validate)
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--strict", action="store_true",
                   help="treat warnings (unreachable machine locations, overlapping transitions) as errors: exit 2")

    p = command("render", "draw the wiring diagram (SVG, PNG or DOT)", run_render)
    p.add_argument("-o", "--output", metavar="OUT", help="file to write (default NAME.svg)")
    p.add_argument("--format", choices=["svg", "png", "dot"],
                   help="diagram format (default: from OUT's suffix, else svg)")
    p.add_argument("--focus", metavar="NODE", help="draw only NODE and its neighbours, links labelled")
    p.add_argument("--io", action="store_true", help="also draw sensors and actuators")
    p.set_defaults(output_files=("output",))

    p = command("export", "write the network as YAML, JSON, networkx node-link data, Promela, or a timed "
                "model for TChecker or UPPAAL", run_export)
    p.add_argument("--format", choices=["yaml", "json", "node-link", "promela", "tchecker", "uppaal"],
                   default="yaml", help="output format (default yaml); promela: the compiled model for SPIN; "
                   "tchecker, uppaal: the timed model (labels bad_K per property, dead for deadlock)")
    from gaitnet.loading import TIMED_JITTER, TIMED_LATENCY, add_timing_arguments
    add_timing_arguments(p, TIMED_LATENCY, TIMED_JITTER)
    p.add_argument("--links", choices=["atomic", "delayed"], default="atomic", help="promela: link mode")
    p.add_argument("--faults", type=FAULT_BUDGET, default=1, help="promela: fault budget (default 1)")
    p.add_argument("--fault-kinds", default="slip,bump,crumble", help="promela: fault kinds")
    p.add_argument("--property", action="append", default=[], metavar="NAME",
                   help="promela: properties to assert (default: the safety properties)")
    p.add_argument("-o", "--output", metavar="OUT", help="file to write (default stdout)")
    p.set_defaults(output_files=("output",))


def build_parser(words: Sequence[str] = ()) -> argparse.ArgumentParser:
    """The parser; with ``words`` asking for a command's ``--help`` and naming a network file, that
    command's help ends with the file's own properties, which ``--property`` accepts like the library's."""
    parser = OneLineParser(prog="gaitnet", description=DESCRIPTION,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"gaitnet {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    def command(name: str, help: str, run: Callable[[argparse.Namespace], int]) -> argparse.ArgumentParser:
        p = sub.add_parser(name, help=help, description=help, epilog=_epilog(name) + _file_properties(name, words),
                           formatter_class=argparse.RawDescriptionHelpFormatter)
        add_network_arguments(p)
        p.set_defaults(run=run)
        return p

    _network_commands(command)

    # the commands whose options live beside their implementation: (name, help, run, add options)
    for name, help, run, add_arguments in (
        ("simulate", "run the network against the abstract framewalker and record a trace", run_simulate,
         add_simulate_arguments),
        ("check", "model-check safety properties over every reachable state", run_check, add_check_arguments),
        ("margins", "find how much link latency and motion jitter each property survives (timed model)",
         run_margins_command, add_margins_arguments),
        ("fuzz", "throw hypothesis-chosen schedules (tie-breaks, faults, delays) at the engine", run_fuzz,
         add_fuzz_arguments),
        ("cosim", "co-simulate the network driving the pybullet framewalker", run_cosim, add_cosim_arguments),
        ("sweep", "co-simulate many seeds and scenarios in parallel processes", run_sweep, add_sweep_arguments),
        ("report", "render, check, simulate, fuzz and co-simulate, written as one HTML report", run_report,
         add_report_arguments),
        ("regress", "compare co-simulation scenarios with their golden metrics", run_regress, add_regress_arguments),
    ):
        add_arguments(command(name, help, run))

    p = sub.add_parser("replay", help="re-execute a trace and check that every line matches",
                       description="re-execute a trace and check that every line matches",
                       epilog=EXAMPLES["replay"], formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("trace", metavar="TRACE", help="a .jsonl trace written by gaitnet simulate")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.set_defaults(run=run_replay)
    return parser


def _file_properties(name: str, words: Sequence[str]) -> str:
    """The properties of the network file ``words`` name, for ``gaitnet CMD FILE --help`` (nothing if
    help was not asked for, no file is named, or the file does not load: the command says why then)."""
    if name not in ("check", "fuzz", "margins", "report", "export") or not words or words[0] != name or \
            not ({"-h", "--help"} & set(words)):
        return ""
    files = [w for w in words[1:] if not w.startswith("-") and w.endswith((".yaml", ".yml", ".json"))]
    if not files:
        return ""
    try:
        from gaitnet.network.fileformat import load_network
        network = load_network(files[0])
    except Exception:               # the help is still printed; running the command reports the file
        return ""
    if not network.properties:
        return f"\n\n{printable(files[0])} declares no properties of its own."
    lines = [f"  {printable(spec.name):<24} {printable(spec.doc or spec.kind)}" for spec in network.properties]
    return f"\n\nproperties of {printable(files[0])} (--property NAME accepts these too):\n" + "\n".join(lines)


def main(argv: Sequence[str] | None = None, early_mark: list[bool] | None = None) -> int:
    """Parse, run, and answer on every exit: one line on stderr (one JSON document on stdout with
    ``--json``) and a documented status. Every child process is gone when this returns."""
    with CtrlCMarks(pressed_already=bool(early_mark and early_mark[0])), guarded_output():
        words = list(sys.argv[1:] if argv is None else argv)
        try:
            parser = build_parser(words)
            args = parser.parse_args(words)
        except KeyboardInterrupt:
            _say("gaitnet: interrupted")
            _usage_json(words, CUT_SHORT, "interrupted")
            return CUT_SHORT
        except SystemExit as done:      # --help, --version, or a usage error already said in one line
            if done.code not in (0, None):
                _usage_json(words, BAD_INPUT, "bad usage (see the message on stderr)")
            raise
        try:
            if not getattr(args, "run", None):
                parser.print_help(sys.stderr)
                return BAD_INPUT
            if ctrl_c_pending():
                raise LimitReached(INTERRUPTED)
            _check_destinations(args)
            with _command_limits(args):
                return args.run(args)
        except BaseException as err:        # every way out is one line and a documented status
            return _failure(args, err)
        finally:
            kill_all()


def _check_destinations(args: argparse.Namespace) -> None:
    """Every file and folder the command will write, checked before its work: an unwritable one
    ends the command now with the path as given, not after a campaign or a search."""
    from gaitnet.network.atomic import check_writable
    for name in getattr(args, "output_files", ()):
        if getattr(args, name, None):
            check_writable(getattr(args, name))
    for name in getattr(args, "output_folders", ()):
        if getattr(args, name, None):
            check_writable(getattr(args, name), folder=True)


def _command_limits(args: argparse.Namespace) -> Deadline:
    """The command's own --timeout and --max-memory, open around all of its work: every phase polls
    them, and the time counts from the moment the process started running gaitnet."""
    started = sys.modules.get("gaitnet.entry")
    if not getattr(args, "limits_bound_the_command", False):
        return Deadline()
    timeout = getattr(args, "timeout", None)
    memory = getattr(args, "max_memory", None)
    return Deadline(timeout if isinstance(timeout, (int, float)) else None,
                    memory if isinstance(memory, (int, float)) else None,
                    getattr(started, "STARTED", None))


def _failure(args: argparse.Namespace, err: BaseException) -> int:
    """One line on stderr (and with ``--json`` one JSON document on stdout) and the exit status
    for an exception that ended a command.

    Bad input (a ``NetworkError``) is 2, a limit, Ctrl-C or running out of memory 3 (the
    work was cut short), and anything else is a defect of gaitnet's own: 4, never 1, which
    would read as "a property fails".
    """
    if isinstance(err, SystemExit):
        raise err
    status, message, stopped = _classify(args, err)
    _say(message)
    if getattr(args, "json", False) and not isinstance(err, BrokenPipeError):
        document = {"command": args.command, "complete": False, "exit": status, "error": printable(message),
                    "stopped": stopped}
        names = planned_properties(args)
        if names:
            document["properties"] = [{"name": n, "verdict": "undecided", "holds": None} for n in names]
            document["states"] = 0
        try:
            print(json.dumps(document, indent=2))
        except OSError:
            pass
    return status


def _classify(args: argparse.Namespace, err: BaseException) -> tuple[int, str, str | None]:
    """(exit status, the one line, the phase or limit that stopped the work) for ``err``."""
    command = f"gaitnet {args.command}"
    if isinstance(err, BrokenPipeError):
        _silence_stdout()            # the reader (head, less) has gone: nothing more to say to it
        return CUT_SHORT, f"{command}: the output was closed", "output closed"
    if isinstance(err, LimitReached):
        fix = "" if reason_of(err.reason) is StopReason.INTERRUPTED else " (fix: raise the limit)"
        return CUT_SHORT, f"{command}: {err.reason} before any verdict could be reported{fix}", err.reason
    if isinstance(err, KeyboardInterrupt):
        return CUT_SHORT, f"{command}: interrupted", INTERRUPTED
    if isinstance(err, NetworkError):
        if getattr(args, "file", None):
            err.with_source(args.file)
        return BAD_INPUT, f"{command}: {err}", None
    if isinstance(err, OSError):
        target = getattr(err, "filename", None) or ""
        return BAD_INPUT, (f"{command}: cannot write or read {target}: {err.strerror or err} "
                           "(fix: check the path and its permissions)"), None
    if isinstance(err, MemoryError):
        return CUT_SHORT, (f"{command}: ran out of memory before the work was done (fix: a smaller fault budget "
                           "or horizon, or --max-memory MB to stop in time with a partial result)"), "memory"
    if isinstance(err, RecursionError):
        return BAD_INPUT, f"{command}: the input nests too deeply to process (fix: simplify the file or expression)", \
            None
    return INTERNAL, (f"{command}: internal error: {type(err).__name__}: {err} (fix: this is a defect in gaitnet "
                      f"{__version__}; please report it with the command line and the input file)"), None


def _usage_json(words: list[str], status: int, error: str) -> None:
    """With --json on the command line, a usage error still answers with one JSON document."""
    if "--json" in words:
        command = next((w for w in words if not w.startswith("-")), None)
        print(json.dumps({"command": command, "complete": False, "exit": status, "error": error,
                          "stopped": None}, indent=2))


def planned_properties(args: argparse.Namespace) -> list[str]:
    """The properties a ``check`` was asked for, as names (for the JSON of a check stopped early)."""
    if args.command != "check" or getattr(args, "list_names", False):
        return []
    from gaitnet.check_command import asked
    from gaitnet.verify.properties.selection import planned_names
    try:
        return planned_names(asked(args))
    except NetworkError:        # an option that does not parse has its own message; list none
        return []


def _say(line: str) -> None:
    try:
        print(printable(line), file=sys.stderr)
    except OSError:
        pass


def _silence_stdout() -> None:
    import os
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


if __name__ == "__main__":      # python -m gaitnet.cli, like python -m gaitnet
    sys.exit(main())
