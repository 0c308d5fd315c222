"""Properties that mean what they say: the physical properties catch wiring mistakes the
controller-level ones restate, properties find behaviors by role, and a vacuous property is
never reported as holding."""

from __future__ import annotations

import json

import pytest

from conftest import run_gaitnet
from gaitnet.network import LinkKind, dante2, dumps, loads
from gaitnet.network.catalog import BUILTIN_TYPES
from gaitnet.network.document import _type_to_document
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics import library
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.verify.explicit.bfs import check_bfs
from gaitnet.verify.explicit.mutation import without_link
from gaitnet.verify.properties.library import LIBRARY, library_property
from gaitnet.verify.properties.invariants import invariant, names_for_invariants
from gaitnet.verify.explicit.symmetry import leg_symmetry


FOOT_TYPES = {"contact_foot": "stance_keeper", "free_foot": "step_keeper"}


def verdicts(network, names, faults=1):
    ts = compile_network(network, AbstractFramewalker(network), CompileOptions(faults=faults))
    props = [library_property(n, network, ts) for n in names]
    report = check_bfs(ts, props, symmetry=leg_symmetry(network, ts, props))
    assert report.complete or report.all_fail
    return {r.name: r for r in report.results}


def retyped(roles: bool, body_inhibits: bool = True):
    """Dante II with its foot behaviors of user-declared types whose machines are the built-in
    ones, optionally declaring their roles, optionally without any inhibit into the body motion."""
    network = dante2()
    doc = json.loads(dumps(network, "json"))
    types = []
    for builtin, name in FOOT_TYPES.items():
        declared = _type_to_document(BUILTIN_TYPES[builtin])
        declared["name"] = name
        declared["machine"] = getattr(library, builtin)(network)
        declared.pop("role", None)
        if roles:
            declared["role"] = BUILTIN_TYPES[builtin].role
        types.append(declared)
    doc["types"] = doc.get("types", []) + types
    for entry in doc["behaviors"]:
        entry["type"] = FOOT_TYPES.get(entry["type"], entry["type"])
    if not body_inhibits:
        doc["links"] = [l for l in doc["links"]
                        if not (l["kind"] == "inhibit" and l["to"] in ("move_frame", "turn_frame"))]
    return loads(json.dumps(doc))


def test_the_physical_frame_safety_holds_on_the_built_in_network_with_atomic_links():
    for faults in (0, 1, 2):
        results = verdicts(dante2("turning"), ["physical-frame-safety", "physical-leg-exclusion", "static-stability"],
                           faults)
        assert {n: r.verdict for n, r in results.items()} == {
            "physical-frame-safety": "holds", "physical-leg-exclusion": "holds", "static-stability": "holds"}
        assert all(r.antecedent_depth is not None for r in results.values())


def test_a_retyped_copy_without_body_inhibits_fails_physically_and_is_never_called_safe():
    """The audit's mutant: foot behaviors of the user's own types, identical machines, no role declared,
    every inhibit into move_frame and turn_frame removed. The controller-level frame-safety cannot
    find its behaviors and says so; the physical one sees the frame driven on unloaded legs once a
    fault can unload one (without faults the walk cycle alone keeps it safe, and it holds)."""
    mutant = retyped(roles=False, body_inhibits=False)
    assert verdicts(mutant, ["physical-frame-safety"], 0)["physical-frame-safety"].verdict == "holds"
    for faults in (1, 2):
        results = verdicts(mutant, ["physical-frame-safety", "frame-safety"], faults)
        assert results["physical-frame-safety"].verdict == "fails"
        assert results["frame-safety"].verdict == "vacuous" and "step-reflex" in results["frame-safety"].vacuous


def test_roles_bind_properties_to_a_networks_own_types():
    intact = verdicts(retyped(roles=True), ["physical-frame-safety", "frame-safety", "leg-exclusion"])
    assert {n: r.verdict for n, r in intact.items()} == {"physical-frame-safety": "holds", "frame-safety": "holds",
                                                           "leg-exclusion": "holds"}
    cut = verdicts(retyped(roles=True, body_inhibits=False), ["physical-frame-safety", "frame-safety"])
    assert cut["physical-frame-safety"].verdict == "fails" and cut["frame-safety"].verdict == "fails"


def test_an_added_exhibit_that_raises_a_supporting_leg_fails_the_physical_property():
    """sit_still -exhibit(done)-> free_foot[4]: the inner frame is driven with outer leg 4 raised. The
    controller-level frame-safety holds (the controller believes leg 4 free); the physical one fails."""
    network = dante2()
    doc = json.loads(dumps(network, "json"))
    doc["links"].append({"from": "sit_still", "to": "free_foot[4]", "kind": "exhibit", "signal": "done"})
    mutant = loads(json.dumps(doc))
    for faults in (0, 1, 2):
        results = verdicts(mutant, ["physical-frame-safety", "frame-safety"], faults)
        assert results["physical-frame-safety"].verdict == "fails"
        assert results["frame-safety"].verdict == "holds"


@pytest.mark.slow
def test_every_removed_inhibit_into_the_body_motion_fails_the_physical_property_when_turning():
    base = dante2("turning")
    links = [l for l in base.links(LinkKind.INHIBIT) if l.target in ("move_frame", "turn_frame")]
    assert len(links) == 32
    for link in links:
        results = verdicts(without_link(base, link), ["physical-frame-safety"])
        assert results["physical-frame-safety"].verdict == "fails", link.describe()


def test_the_example_hexapod_gets_no_holds_for_a_constant(tmp_path):
    result = run_gaitnet("check", "examples/hexapod.yaml", "--json")
    info = json.loads(result.stdout)
    by_name = {p["name"]: p for p in info["properties"]}
    for name in ("physical-frame-safety", "frame-safety", "leg-exclusion", "gait-order", "bump-response"):
        assert by_name[name]["verdict"] == "vacuous" and by_name[name]["holds"] is None, name
    assert len(info["warnings"]) == 5
    text = run_gaitnet("check", "examples/hexapod.yaml")
    for name in ("physical-frame-safety", "frame-safety", "leg-exclusion", "gait-order", "bump-response"):
        line = next(l for l in text.stdout.splitlines() if l.strip().startswith(name + " "))
        assert "VACUOUS" in line and "holds" not in line
    assert "warning:" in text.stdout and text.returncode == 0
    assert run_gaitnet("check", "examples/hexapod.yaml", "--strict").returncode == 1


def test_an_antecedent_never_reached_is_vacuous_not_holds():
    """Without faults no leg is ever bumped, so bump-response says nothing."""
    results = verdicts(dante2(), ["bump-response", "physical-frame-safety"], faults=0)
    assert results["bump-response"].verdict == "vacuous" and "antecedent" in results["bump-response"].vacuous
    assert results["physical-frame-safety"].verdict == "holds"


def test_every_listed_name_is_accepted_by_invariant():
    for network in (dante2(), loads(open("examples/hexapod.yaml").read())):
        ts = compile_network(network, AbstractFramewalker(network), CompileOptions(faults=0))
        names = names_for_invariants(ts)
        assert any("].freeing" in n for n in names) or network.name == "hexapod"
        for name in names:
            invariant(f"{name} == {name}", network, ts)


def test_every_library_property_says_what_level_it_is():
    assert {n for n, e in LIBRARY.items() if e.level == "physical"} == {
        "physical-frame-safety", "physical-leg-exclusion", "static-stability"}
    assert all(e.level in ("physical", "controller", "structural") for e in LIBRARY.values())


@pytest.mark.parametrize("role, fix", [("step_reflex", "did you mean 'step-reflex'"), ("step-reflex", "freeing")])
def test_a_bad_role_is_bad_input(tmp_path, role, fix):
    doc = json.loads(dumps(dante2(), "json"))
    doc["types"] = [{"name": "odd", "kind": "behavior", "per_leg": True, "role": role,
                     "outputs": [{"name": "free", "kinds": ["inhibit"]}]}]
    path = tmp_path / "odd.json"
    path.write_text(json.dumps(doc))
    result = run_gaitnet("validate", str(path))
    assert result.returncode == 2 and fix in (result.stdout + result.stderr)


def test_the_timed_check_calls_an_unreachable_antecedent_vacuous():
    result = run_gaitnet("check", "--timed", "--faults", "0", "--property", "bump-response",
                         "--property", "static-stability", "--json")
    info = json.loads(result.stdout)
    by_name = {p["name"]: p for p in info["properties"]}
    assert by_name["bump-response"]["verdict"] == "vacuous" and by_name["bump-response"]["holds"] is None
    assert by_name["static-stability"]["verdict"] == "holds"
