"""The properties: section and the command line's property forms: shapes, one-line errors, round trip."""

from __future__ import annotations

import pytest

from gaitnet.network import dante2, dumps, loads
from gaitnet.network.errors import SchemaError
from gaitnet.network.property_specs import parse_deadline, parse_option, parse_properties

SECTION = [
    {"name": "no-double-raise", "never": "leg.h[0] > 0 and leg.h[4] > 0"},
    {"always": "leg.h[*] <= 2"},
    {"name": "bump-cleared", "response": {"when": "leg.bump[*] == 1", "then": "leg.bump[*] == 0", "within": "0.5s"}},
    {"name": "drive-on-slip", "bound": {"while": "frame.stroke > 0", "after": ["slip", "crumble"]}},
]


def test_every_kind_parses_and_round_trips_through_a_network_file():
    specs = parse_properties(SECTION)
    assert [s.kind for s in specs] == ["never", "always", "response", "bound"]
    assert specs[1].name == "property-1" and specs[1].each_leg
    assert specs[2].within.in_ticks(600) == 300
    assert specs[3].after == ("slip", "crumble")
    text = dumps(dante2()).rstrip("\n") + "\nproperties:\n" + "".join(
        f"- {line}\n" for line in ('{name: a, never: "leg.h[0] > 0"}',
                                   '{name: b, response: {when: "leg.bump[*] == 1", then: "leg.bump[*] == 0", within: 300t}}'))
    net = loads(text)
    assert [p.name for p in net.properties] == ["a", "b"]
    again = loads(dumps(net))
    assert again.properties == net.properties and again == net


@pytest.mark.parametrize("raw, words", [
    ([{"always": "x", "never": "y"}], "exactly one of"),
    ([{"sometimes": "x"}], "unknown field"),
    ([{"response": {"when": "x"}}], "needs 'then'"),
    ([{"response": {"when": "x", "then": "y", "within": "soon"}}], "cannot read the deadline"),
    ([{"response": {"when": "x", "then": "y", "within": "-1s"}}], "cannot read the deadline"),
    ([{"response": {"when": "x", "then": "y", "within": "2h"}}], "cannot read the deadline"),
    ([{"response": {"when": "x", "then": "y", "within": 7200}}], "outside"),
    ([{"name": "Bad Name!", "always": "x"}], "not allowed"),
    ([{"name": "a", "always": "x"}, {"name": "a", "never": "y"}], "is used by"),
    ([{"always": ""}], "expected an expression"),
    ([{"bound": {"while": "x", "after": ["slip; rm -rf"]}}], "not a fault kind"),
    ("always: x", "expected a list"),
])
def test_a_malformed_entry_is_one_line_naming_the_entry_and_the_fix(raw, words):
    with pytest.raises(SchemaError) as err:
        parse_properties(raw, source="robot.yaml")
    text = str(err.value)
    assert words in text and "robot.yaml" in text and "fix:" in text and "\n" not in text


def test_the_command_line_forms():
    r = parse_option("response", "leg.bump[*] == 1 --> leg.bump[*] == 0 within 500ms", 1)
    assert (r.when, r.then, r.within.in_ticks(600)) == ("leg.bump[*] == 1", "leg.bump[*] == 0", 300)
    assert parse_option("response", "a --> b", 2).within is None
    b = parse_option("bound", "frame.stroke > 0 after slip,crumble", 1)
    assert (b.expr, b.after) == ("frame.stroke > 0", ("slip", "crumble"))
    for bad in ("a b", "a --> b --> c"):
        with pytest.raises(SchemaError, match="-->"):
            parse_option("response", bad, 1)
    assert parse_deadline("300t", "e").in_ticks(600) == 300
    assert parse_deadline(0.0084, "e").in_ticks(600) == 5        # a deadline between ticks rounds down
