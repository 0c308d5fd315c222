"""The named co-simulation scenarios: terrains from the paper's field trials (§4) and its figures.

Each scenario fixes a terrain, whether the sensors are noisy (all are, by
default: the seed then always draws other noise) and how long ``gaitnet
regress`` runs it. ``--seed`` changes what ``Scenario.seeded`` names: the
terrain's seed (boulders, roughness and ruts move while the kind of ground
stays), the placement of the named rocks (``Scenario.terrain_for``) and the
sensor noise. Where the paper
gives a number (slopes, cross-slope, rut depths) it is used; where it does not
(rock sizes and counts, friction of snow), the choice is documented in
docs/cosim.md.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, replace

from ...network.numbers import read
from ...network.safe_text import printable
from ...plant.terrain import Rock, Terrain
from ...semantics.errors import SemanticsError


@dataclass(frozen=True)
class SensorNoise:
    load_n: float = 10.0            # σ of each load cell (N)
    lateral_n: float = 0.3          # σ of each strain-gauge pair (N); the bump threshold is 4.4 N
    inclinometer_deg: float = 0.05  # σ of each inclinometer axis


@dataclass(frozen=True)
class Scenario:
    name: str
    terrain: Terrain
    doc: str
    regress_minutes: float = 3.0
    noise: SensorNoise | None = None
    # behavior parameters this scenario sets, (behavior, parameter, value): how the operator directs
    # the robot on it (paper §3.1: the supervisor guides the robot by the behaviors' parameters)
    params: tuple[tuple[str, str, float], ...] = ()
    # how the robot is put down: "level" at the roll behavior's target (as if it had walked onto
    # this ground levelling), or "parallel" to the terrain beneath it
    start: str = "level"

    @property
    def seeded(self) -> tuple[str, ...]:
        """What ``--seed`` changes on this scenario: the terrain's seeded roughness, ruts and boulders,
        the placement of its named rocks, the sensor noise. Every scenario has at least one."""
        t = self.terrain
        out = []
        if t.roughness_m or t.scatter[0] or t.cross_wave[0]:
            out.append("terrain")
        if t.rocks:
            out.append("rocks")
        if self.noise is not None:
            out.append("noise")
        return tuple(out)

    def terrain_for(self, seed: int) -> Terrain:
        """The terrain a run with ``seed`` walks: the terrain's own seed shifted by it (another pit,
        another scatter of boulders), and each named rock moved by up to ``ROCK_JITTER_M`` across and
        twice that along the path (seed 0 leaves them where the scenario puts them)."""
        t = self.terrain
        rocks = t.rocks
        if seed and rocks:
            rng = random.Random(seed * 104729 + 3)
            rocks = tuple(replace(r, x=round(r.x + rng.uniform(-1, 1) * ROCK_JITTER_M, 3),
                                  y=round(r.y + rng.uniform(-2, 2) * ROCK_JITTER_M, 3)) for r in rocks)
        return replace(t, seed=t.seed + seed, rocks=rocks)


NOISY = SensorNoise()
ROCK_JITTER_M = 0.05    # a seed moves a named rock up to this across the path and twice it along


def _descent(slope: float) -> Scenario:
    return Scenario(f"descent-{slope:.0f}", Terrain(f"descent-{slope:.0f}", slope_deg=slope, length_m=20.0),
                    f"a plain {slope:.0f}° descent on the compliant tether: tension and foot shear grow with "
                    f"the slope (§4.1)", 3.0, NOISY)


def _cross(cross: float) -> Scenario:
    return Scenario(f"cross-{cross:.0f}", Terrain(f"cross-{cross:.0f}", slope_deg=15.0, cross_slope_deg=cross,
                                                  length_m=20.0),
                    f"a 15° descent across {cross:.0f}° of cross-slope, levelled by the roll behavior (§4.3: "
                    f"cross-slopes up to 30°)", 4.0, NOISY)


SCENARIOS: dict[str, Scenario] = {s.name: s for s in (
    Scenario("flat", Terrain("flat"), "level ground", 3.0, NOISY),
    Scenario("slope", Terrain("slope", slope_deg=20.0), "a plain 20° descent with the tether paid out", 3.0, NOISY),
    # Figure 4: inner leg 0 skims 0.15 m above the ground and meets a 0.2 m rock in its path
    Scenario("leg-bump", Terrain("flat", rocks=(Rock(-0.6, 1.05, 0.2),)),
             "a raised leg hits a rock while the body advances (Figure 4)", 0.9, NOISY),
    # Figure 6: the slope changes under the robot; it pitches to follow and raises its body
    Scenario("pitch-raise", Terrain("pitch-raise", slope_deg=35.0, sections=((1.5, 0.0),), blend_m=0.6, length_m=20.0),
             "a 35° descent that levels out 1.5 m ahead, under the walking robot: it pitches to follow "
             "and raises its body (Figure 6)", 3.0, NOISY, start="parallel"),
    # §4.1: 30–40° of slag with ±5° of cross-slope and boulders, on the tether; the sections are
    # spaced so a ten-minute run (5 m) crosses 30°, 35° and 40°
    Scenario("slag-heap", Terrain("slag-heap", slope_deg=30.0, sections=((1.8, 35.0), (3.4, 40.0), (5.5, 33.0)),
                                  blend_m=1.0, cross_wave=(5.0, 6.0), roughness_m=0.04,
                                  scatter=(40, 0.08, 0.2), length_m=40.0, seed=1),
             "30° steepening to 35° and 40° within 5 m, ±5° cross-slope, boulders, tether paid out (§4.1)",
             10.0, NOISY),
    # §4.2: a 30° sandy slope with 10–50 cm ruts that levels onto a bench and drops again; seeded
    # stones, so another seed is another pit
    Scenario("gravel-pit", Terrain("gravel-pit", slope_deg=30.0, sections=((2.0, 0.0), (5.0, 30.0)),
                                   blend_m=1.0, ruts=(0.25, 0.8, 2.3), roughness_m=0.02, scatter=(25, 0.06, 0.15),
                                   friction=0.75, length_m=20.0, seed=2),
             "a rutted 30° slope onto a level bench and down again (§4.2)", 5.0, NOISY),
    # §4.2: the same pit climbed, as in Figure 7: 30° up onto the bench and up 30° again; the tether's
    # anchor is at the top, ahead of the robot
    Scenario("gravel-pit-ascent", Terrain("gravel-pit-ascent", slope_deg=-30.0, sections=((1.5, 0.0), (3.5, -30.0)),
                                          blend_m=1.0, ruts=(0.25, 0.8, 2.3), roughness_m=0.02,
                                          scatter=(25, 0.06, 0.15), friction=0.75, length_m=20.0, seed=2),
             "the gravel pit climbed: 30° up onto the level bench and up 30° again, the tether anchored "
             "above (§4.2, Figure 7)", 9.0, NOISY),
    # §4.3: hard-packed snow with loose rocks lying on it, cleared when bumped
    Scenario("snow-chute", Terrain("snow-chute", slope_deg=25.0, friction=0.55, scatter=(30, 0.1, 0.2),
                                   rocks=(Rock(0.6, 1.3, 0.18, loose=True), Rock(-1.0, 2.5, 0.18, loose=True)),
                                   loose_scatter=True, width_m=6.0, length_m=20.0, seed=3),
             "a 25° chute of hard snow with loose rocks on it (§4.3)", 5.0, NOISY),
    _descent(30.0), _descent(35.0), _descent(40.0),
    _cross(10.0), _cross(20.0), _cross(30.0),
    # §4.3: the teleoperated ascent out of the crater "tipped on a 30° cross-slope"; here the
    # operator keeps the body parallel to the ground (the roll behavior holds a 22° lean and lets
    # 15° pass): on eight feet it stands, and the first time the narrow inner frame carries it
    # alone it goes over (with this model's assumed geometry that happens from 20° on)
    Scenario("spurr-tipover", Terrain("spurr-tipover", slope_deg=-15.0, cross_slope_deg=24.0, length_m=20.0,
                                      seed=4),
             "a teleoperated-style ascent across a 24° cross-slope, the body held parallel to the ground: "
             "the robot tips when the inner frame alone supports it, and the margin monitor warns first "
             "(§4.3)", 1.5, NOISY,
             params=(("roll", "target", 22.0), ("roll", "tolerance", 15.0)), start="parallel"),
    # obstacles the paper's robot meets and this model must judge, not walk through: a stone
    # taller than a lift that the inner front leg climbs over by repeated bumps; a pillar between
    # the feet taller than the body's clearance; a wall higher than any leg can lift
    Scenario("stone-step", Terrain("flat", rocks=(Rock(-0.3, 1.75, 0.9),)),
             "a 0.9 m stone in the inner front leg's path: the leg climbs it bump by bump, steps onto or "
             "past it and is lowered again", 3.0, NOISY),
    Scenario("pillar", Terrain("flat", rocks=(Rock(0.0, 1.9, 0.6, height=1.8),)),
             "a 1.8 m pillar between the feet, taller than the body's clearance: the frame meets it "
             "(a body-collision finding, exit 1)", 2.0, NOISY),
    Scenario("wall", Terrain("flat", rocks=(Rock(0.0, 2.3, 1.5, height=1.3),)),
             "a 1.3 m wall across the inner legs' path, higher than they can lift: the robot stalls with "
             "an unanswered bump (exit 1)", 3.0, NOISY),
)}


def with_rocks(scenario: Scenario, rocks: tuple[Rock, ...]) -> Scenario:
    """The scenario with more fixed rocks on its terrain (``--rock``): the same name, another ground."""
    if not rocks:
        return scenario
    return replace(scenario, terrain=replace(scenario.terrain, rocks=scenario.terrain.rocks + rocks))


def parse_rock(text: str) -> Rock:
    """``X,Y,SIZE[,HEIGHT]`` in metres: a rock's centre across and along the path, its edge, its height."""
    fix = "write X,Y,SIZE or X,Y,SIZE,HEIGHT in metres, e.g. --rock=-0.3,1.75,0.9"
    parts = text.split(",")
    if len(parts) not in (3, 4):
        raise SemanticsError(f"the rock {printable(text)[:60]!r} needs three or four finite numbers", entry="--rock",
                             fix=fix)
    try:
        numbers = [float(read(p, -10**4, 10**4, what="a finite length in metres", entry="--rock", fix=fix,
                              error=SemanticsError)) for p in parts]
    except SemanticsError as err:
        if "cannot read" in str(err):
            raise SemanticsError(f"the rock {printable(text)[:60]!r} is not numbers", entry="--rock", fix=fix) \
                from None
        raise SemanticsError(f"the rock {printable(text)[:60]!r} needs three or four finite numbers",
                             entry="--rock", fix=fix) from None
    x, y, size, *height = numbers
    if not 0.01 <= size <= 20 or (height and not 0.01 <= height[0] <= 20):
        raise SemanticsError(f"the rock {text!r}: its edge and height must be between 0.01 and 20 m",
                             entry="--rock", fix=fix)
    return Rock(x, y, size, height=height[0] if height else None)
