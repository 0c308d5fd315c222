"""The named co-simulation scenarios: terrains from the paper's field trials (§4) and its figures.

Each scenario fixes a terrain (seeded: ``--seed`` shifts the terrain's seed, so
boulders and roughness move while the kind of ground stays), whether the
sensors are noisy, and how long ``gaitnet regress`` runs it. Where the paper
gives a number (slopes, cross-slope, rut depths) it is used; where it does not
(rock sizes and counts, friction of snow), the choice is documented in
docs/cosim.md.
"""

from __future__ import annotations

from dataclasses import dataclass

from plant.terrain import Rock, Terrain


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


NOISY = SensorNoise()

SCENARIOS: dict[str, Scenario] = {s.name: s for s in (
    Scenario("flat", Terrain("flat"), "level ground", 3.0),
    Scenario("slope", Terrain("slope", slope_deg=20.0), "a plain 20° descent with the tether paid out", 3.0),
    # Figure 4: inner leg 0 skims 0.15 m above the ground and meets a 0.2 m rock in its path
    Scenario("leg-bump", Terrain("flat", rocks=(Rock(-0.6, 1.05, 0.2),)),
             "a raised leg hits a rock while the body advances (Figure 4)", 0.9),
    # Figure 6: the slope steepens under the robot; it pitches to follow and raises its body
    Scenario("pitch-raise", Terrain("pitch-raise", slope_deg=35.0, sections=((1.5, 0.0),), blend_m=0.6, length_m=20.0),
             "the slope steepens from 15° to 35° under the walking robot; it pitches and raises (Figure 6)", 3.0),
    # §4.1: 30–40° of slag with ±5° of cross-slope and boulders, on the tether
    Scenario("slag-heap", Terrain("slag-heap", slope_deg=30.0, sections=((8.0, 35.0), (16.0, 40.0), (24.0, 33.0)),
                                  blend_m=3.0, cross_wave=(5.0, 14.0), roughness_m=0.04,
                                  scatter=(40, 0.08, 0.2), length_m=40.0, seed=1),
             "30–40° of slag, ±5° cross-slope, boulders, tether paid out (§4.1)", 5.0, NOISY),
    # §4.2: a 30° sandy slope with 10–50 cm ruts that levels onto a bench and drops again
    Scenario("gravel-pit", Terrain("gravel-pit", slope_deg=30.0, sections=((2.0, 0.0), (5.0, 30.0)),
                                   blend_m=1.0, ruts=(0.25, 0.8, 2.3), friction=0.75, length_m=20.0, seed=2),
             "a rutted 30° slope onto a level bench and down again (§4.2)", 5.0, NOISY),
    # §4.3: hard-packed snow with loose rocks lying on it, cleared when bumped
    Scenario("snow-chute", Terrain("snow-chute", slope_deg=25.0, friction=0.55, scatter=(30, 0.1, 0.2),
                                   rocks=(Rock(0.6, 1.3, 0.18, loose=True), Rock(-1.0, 2.5, 0.18, loose=True)),
                                   loose_scatter=True, width_m=6.0, length_m=20.0, seed=3),
             "a 25° chute of hard snow with loose rocks on it (§4.3)", 5.0, NOISY),
)}
