"""gaitnet/check_ending.py: the untimed and the timed check end the same way (--strict, an unwritable
counterexample, the exit status), because both end through it."""

from __future__ import annotations

import argparse
import json

import pytest

from conftest import run_gaitnet
from gaitnet.check_ending import end_check
from gaitnet.exitcodes import BAD_INPUT, CUT_SHORT, FAILS, HOLDS
from gaitnet.verify.results import PropertyResult, Report


def _report(*results: PropertyResult, complete: bool = True) -> Report:
    return Report(list(results), 10, 20, 0.1, 3, complete, "exhausted")


def _args(counterexample=None, json_out=True, strict=False):
    return argparse.Namespace(counterexample=counterexample, json=json_out, strict=strict)


@pytest.mark.parametrize("strict", [False, True])
def test_the_status_is_the_report_s_outcome(tmp_path, capsys, strict):
    cases = [(_report(PropertyResult("a", "", True)), HOLDS),
             (_report(PropertyResult("a", "", None)), CUT_SHORT),
             (_report(PropertyResult("a", "", True), complete=False), CUT_SHORT),
             (_report(PropertyResult("a", "", False, path=[(None, (0,))])), FAILS),
             (_report(PropertyResult("a", "", None, vacuous="never reached")), FAILS if strict else HOLDS)]
    for report, status in cases:
        assert end_check(_args(strict=strict), report, None, lambda w: {}, lambda w: None) == status
    capsys.readouterr()


def test_an_unwritable_counterexample_is_reported_after_the_verdicts_with_exit_2(tmp_path, capsys):
    (tmp_path / "plain").write_text("")
    target = tmp_path / "plain" / "cex.jsonl"          # its "folder" is a file when the trace is written
    report = _report(PropertyResult("a", "", False, path=[(None, (0,))]))
    status = end_check(_args(str(target)), report, lambda: "trace\n",
                       lambda written: {"verdicts": ["a fails"], "counterexample_trace": written}, lambda w: None)
    out, err = capsys.readouterr()
    document = json.loads(out)
    assert status == BAD_INPUT and document["verdicts"] == ["a fails"] and document["counterexample_trace"] is None
    assert "cannot write the counterexample" in document["errors"][0] and str(target) in err and "fix:" in err
    written = tmp_path / "cex.jsonl"
    assert end_check(_args(str(written)), report, lambda: "trace\n", lambda w: {"at": w},
                     lambda w: None) == FAILS
    assert written.read_text() == "trace\n" and json.loads(capsys.readouterr().out)["at"] == str(written)


@pytest.mark.parametrize("timed", [(), ("--timed",)])
def test_strict_makes_a_vacuous_property_fail_in_both_paths(timed):
    asked = ("check", *timed, "--faults", "0", "--property", "bump-response", "--json")
    plain, strict = run_gaitnet(*asked), run_gaitnet(*asked, "--strict")
    assert plain.returncode == 0, plain.stderr
    assert strict.returncode == 1, strict.stderr
    assert [p["verdict"] for p in json.loads(strict.stdout)["properties"]] == ["vacuous"]
