"""verify.runtime.progress: the checker's one-line progress, on a terminal only and at most twice a second."""

from __future__ import annotations

from gaitnet.verify.runtime.progress import Progress


def test_a_disabled_display_writes_nothing(capsys):
    shown = Progress(False)
    shown.update(10, 2, force=True)
    shown.close()
    assert capsys.readouterr().err == ""


def test_updates_are_rate_limited_unless_forced(capsys):
    shown = Progress(True, every=3600.0)
    shown.last = 0.0
    shown.update(1_000, 3)               # the first update after start shows (last is long ago)
    shown.update(2_000, 4)               # within the hour: not shown
    shown.update(3_000, 5, force=True)
    shown.close()
    err = capsys.readouterr().err
    assert "1,000 states" in err and "2,000 states" not in err and "3,000 states" in err and "depth 5" in err
    assert err.count("\r") == 2 and err.endswith("\n")
