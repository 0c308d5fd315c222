"""verify.properties.evidence: what a counterexample trace claims, written and read back field by field."""

from __future__ import annotations

import pytest

from gaitnet.semantics.errors import ReplayMismatch
from gaitnet.verify.properties.evidence import TIMED_FRAME_SAFETY, Claim
from gaitnet.verify.results import PropertyResult

CLAIMS = [Claim("frame-safety", "check"),
          Claim("not frame.moving", "check", invariant=True),
          Claim("walk-liveness", "check", loop_starts_after_step=12),
          Claim(TIMED_FRAME_SAFETY, "check --timed", frame_bound=5)]


@pytest.mark.parametrize("claim", CLAIMS, ids=lambda c: c.violates)
def test_a_claim_reads_back_as_it_was_written(claim):
    assert Claim.parse(claim.as_dict()) == claim


@pytest.mark.parametrize("edit, why", [
    ({"violates": "frame-safety", "found_by": "check", "note": "x"}, "fields gaitnet never writes"),
    ({"violates": "frame-safety", "found_by": "a friend"}, "not one of gaitnet's finders"),
    ({"violates": "frame-safety", "found_by": "check", "invariant": "other"}, "another under 'invariant'"),
    ({"violates": "no-such-property", "found_by": "check"}, "no property gaitnet knows"),
    ({"violates": TIMED_FRAME_SAFETY, "found_by": "check --timed"}, "without the frame bound"),
    ({"violates": "frame-safety", "found_by": "check", "frame_bound_ticks": 4}, "has none"),
    ({"violates": "walk-liveness", "found_by": "check", "loop_starts_after_step": "3"}, "whole step number"),
    ({"violates": "frame-safety", "found_by": "check", "invariant": "frame-safety"}, "as an invariant's text"),
])
def test_an_edited_claim_is_refused_with_what_was_edited(edit, why):
    with pytest.raises(ReplayMismatch, match=why):
        Claim.parse(edit)


def test_a_result_claims_what_its_checker_proved():
    """The timed checker's own frame-safety claims the report's frame bound; a user's invariant claims
    its text; a liveness counterexample carries where its cycle starts."""
    timed = PropertyResult(TIMED_FRAME_SAFETY, "", False)
    assert Claim.of_result(timed, 7, [], "check --timed") == Claim(TIMED_FRAME_SAFETY, "check --timed", frame_bound=7)
    mine = PropertyResult("not frame.moving", "", False)
    assert Claim.of_result(mine, None, ["not frame.moving"], "check").invariant is True
    lasso = PropertyResult("walk-liveness", "", False, loop_start=4)
    assert Claim.of_result(lasso, None, [], "check").loop_starts_after_step == 4
