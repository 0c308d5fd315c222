"""pan's report, read by the one reader both SPIN paths use (verify/spin/pan_output.py)."""

from __future__ import annotations

import shutil


from gaitnet.network import load_network
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.verify.spin.pan_output import read_pan
from gaitnet.verify.spin.promela import to_promela
from gaitnet.verify.spin.runner import run_spin

from conftest import ROOT, need_binary


def test_a_real_report_is_read_whole():
    if shutil.which("spin") is None:
        need_binary("spin", "spin")
    net = load_network(ROOT / "examples" / "guide" / "shuffler.yaml")
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=1))
    result = run_spin(to_promela(ts))
    pan = read_pan(result.output)
    assert pan.stored == result.stored > 0
    assert pan.errors == 0 and pan.transitions > 0 and pan.depth > 0 and pan.elapsed is not None
    assert not (pan.not_completed or pan.out_of_memory or pan.assertion_violated)
    assert "invalid end states\t+" in result.output and not pan.invalid_end_state   # the summary, not an error


def test_what_pan_did_not_print_is_none_never_zero():
    pan = read_pan("pan: out of memory\n")
    assert pan.stored is None and pan.errors is None and pan.out_of_memory
    cut = read_pan("Warning: Search not completed\n  12 states, stored\nerrors: 0\nmax search depth too small\n")
    assert (cut.stored, cut.errors, cut.not_completed, cut.depth_too_small) == (12, 0, True, True)


def test_a_deadlock_is_pan_s_error_line_not_its_summary():
    summary = "Full statespace search for:\n\tinvalid end states\t+\n\nState-vector 20 byte\nerrors: 0\n"
    assert not read_pan(summary).invalid_end_state
    assert read_pan("pan:1: invalid end state (at depth 4)\n" + summary.replace("errors: 0", "errors: 1")).invalid_end_state
