"""verify.properties.episode: when an episode a bound measures began, read off a run's states."""

from __future__ import annotations

from gaitnet.semantics.expr import Var, eq
from gaitnet.verify.properties.episode import WHOLE_ROBOT, Episode

HOT = eq(Var(0, "hot"), 1)
COOL = eq(Var(1, "cool"), 1)


def test_a_predicate_episode_begins_at_the_first_rise_of_its_last_stretch():
    episode = Episode("heat", "", {WHOLE_ROBOT: HOT})
    states = [(0, 0), (1, 0), (0, 0), (1, 0), (1, 0), (1, 0)]
    assert episode.began(states) == (3, WHOLE_ROBOT)
    assert episode.began(states[:3]) is None                  # over in the last state: nothing running


def test_an_after_episode_begins_at_the_last_listed_command_fired_with_the_predicate_true():
    episode = Episode("slip", "", {WHOLE_ROBOT: HOT}, after=(7,))
    states = [(1, 0), (1, 0), (1, 0), (1, 0)]
    assert episode.began(states, commands=[7, 3, 7]) == (3, WHOLE_ROBOT)
    assert episode.began(states, commands=[7, 3, 2]) == (1, WHOLE_ROBOT)
    assert episode.began(states, commands=[2, 3, 4]) is None     # no listed command: never began


def test_a_response_waits_from_the_first_trigger_until_its_answer():
    """A trigger that rises again while the answer is awaited does not restart the clock."""
    episode = Episode("answer", "", {1: HOT, 2: HOT}, until={1: COOL, 2: COOL})
    states = [(0, 0), (1, 0), (0, 0), (1, 0), (1, 1)]
    assert episode.began(states[:4]) == (1, 1)                 # the lowest tag on a tie
    assert episode.began(states[:4], tag=2) == (1, 2)
    assert episode.began(states) is None                       # answered in the last state
