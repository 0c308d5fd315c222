"""The sensing map, the tip-over margin, the episode account and the tether, without pybullet:
each rule on the readings a run produces at the moments that matter."""

from __future__ import annotations

import math

from gaitnet.plant.sensing import SensingMap, SensingThresholds, stroke_position
from gaitnet.plant.tether import Tether, TetherParameters
from gaitnet.verify.cosim.truth import Episodes, tip_margin

T = SensingThresholds(contact_force=200.0, bump_force=4.4, lift=0.15, raised_clearance=0.05)


def test_a_foot_still_loaded_after_its_raise_starts_is_rising_not_slipped():
    """The old map dropped such a leg from the lifted set and then read it as a slipped supporting foot."""
    m = SensingMap([0], T)
    assert m.read(0, 1900.0, 30.0, 0.0).loaded                 # supporting
    m.commanded(0, up=True, down=False)
    assert m.read(0, 600.0, 40.0, 0.0).loaded                  # the compliant foot still carries load
    r = m.read(0, 80.0, 12.0, 0.01)                            # unloading, dragging sideways, 1 cm up
    assert (r.h, r.gap, r.bump) == (0, 0, 0) and r.contact     # the raise has not cleared: still in contact
    r = m.read(0, 0.0, 0.0, 0.03)
    assert (r.h, r.gap) == (0, 0), "a foot 3 cm up is not yet raised"
    r = m.read(0, 0.0, 0.0, 0.06)
    assert (r.h, r.gap, r.bump) == (1, 0, 0) and not r.contact   # clear: raised
    assert m.read(0, 0.0, 0.0, 0.3).h == 2                     # high above 1.5 lift heights
    assert m.recovering(0)


def test_lateral_contact_of_a_raised_foot_is_a_bump_at_once_and_a_vertical_touch_too():
    m = SensingMap([0], T)
    m.commanded(0, True, False)
    m.read(0, 0.0, 0.0, 0.10)
    r = m.read(0, 0.0, 6.0, 0.09)                              # presses sideways on a rock
    assert (r.h, r.bump) == (1, 1) and r.contact
    assert m.read(0, 0.0, 1.0, 0.12).bump == 1                 # off it, but its raise is not done yet
    m.raise_done(0)
    assert m.read(0, 0.0, 1.0, 0.12).bump == 0                 # the raise that answered it is done
    r = m.read(0, 80.0, 0.0, 0.10)                             # stands on something with 80 N
    assert r.bump == 1


def test_a_bump_lasts_until_its_raise_is_done_or_the_leg_is_commanded_down():
    """As the abstract plant's raise clears bump only when it completes: a map that cleared it when the
    pressure eased let the drive resume 40 ms after a bump with the foot still below the rock's top."""
    m = SensingMap([0], T)
    m.commanded(0, True, False)
    m.read(0, 0.0, 0.0, 0.10)
    assert m.read(0, 0.0, 6.0, 0.09).bump == 1
    for height in (0.10, 0.15, 0.20):                          # rising, no longer pressed
        assert m.read(0, 0.0, 0.0, height).bump == 1
    m.commanded(0, False, True)                                # lowered instead: the lower clears it
    assert m.read(0, 0.0, 0.0, 0.20).bump == 0


def test_a_recovering_leg_stays_recovering_until_commanded_down_and_loaded():
    m = SensingMap([0], T)
    m.commanded(0, True, False)
    m.read(0, 0.0, 0.0, 0.15)
    m.commanded(0, False, False)            # held up: still recovering
    assert m.read(0, 0.0, 0.0, 0.12).h == 1 and m.recovering(0)
    m.commanded(0, False, True)             # lowering
    assert m.read(0, 120.0, 10.0, 0.0).h == 1                  # landing: not yet loaded, a lowering foot's load
    assert m.read(0, 900.0, 10.0, 0.0).loaded and not m.recovering(0)
    r = m.read(0, 50.0, 0.0, 0.01)                             # now supporting: losing load is a slip
    assert (r.h, r.gap) == (0, 1)
    assert m.read(0, 0.0, 0.0, 0.5).gap == 2                   # fallen deeper than 1.5 lifts: crumble


def test_a_foot_whose_frame_is_being_raised_sheds_load_without_slipping():
    """Measured on the gravel-pit ascent: as three legs of the inner frame rise, the fourth, still
    down and not yet commanded up, drops from 500 N to 10–190 N. Read as a slip, the free foot never
    raised it and the frame dragged it for 2.3 s; it is a leg down waiting for its own raise."""
    m = SensingMap([0, 1, 2, 3], T, [[0, 1], [2, 3]])
    m.commanded(1, up=True, down=False)
    r = m.read(0, 10.0, 0.0, 0.0)
    assert r.loaded and not m.recovering(0)
    assert m.read(0, 0.0, 0.0, 0.1).gap == 1, "off the ground it is no longer waiting: the ground went"
    assert m.read(2, 10.0, 0.0, 0.0).gap == 1, "a leg of the other frame losing its load slipped"
    m.commanded(0, up=True, down=False)
    assert m.read(0, 5.0, 0.0, 0.01).contact and m.recovering(0)


def test_up_and_down_at_once_move_nothing_and_change_no_phase():
    m = SensingMap([0], T)
    m.commanded(0, True, True)
    assert not m.recovering(0)


def test_the_stroke_reads_its_ends_only_when_reached():
    assert stroke_position(0.61, 0.61, 4) == 4 and stroke_position(-0.61, 0.61, 4) == 0
    assert stroke_position(0.55, 0.61, 4) == 3 and stroke_position(-0.55, 0.61, 4) == 1


def test_tip_margin_of_a_square_under_a_centred_mass_and_a_leaning_one():
    square = [(-1.0, -1.0, 0.0), (1.0, -1.0, 0.0), (1.0, 1.0, 0.0), (-1.0, 1.0, 0.0)]
    down = (0.0, 0.0, -1.0)
    m, deg = tip_margin((0.0, 0.0, 1.0), square, down)
    assert math.isclose(m, 1.0) and math.isclose(deg, 45.0)
    m, deg = tip_margin((0.8, 0.0, 1.0), square, down)
    assert math.isclose(m, 0.2) and math.isclose(deg, math.degrees(math.atan(0.2)))
    m, deg = tip_margin((1.3, 0.0, 1.0), square, down)
    assert m < 0 and deg < 0                                       # outside: over
    # the same mass seen along a force leaning 45° towards +x sits over the edge
    m, _ = tip_margin((0.0, 0.0, 1.0), square, (1.0, 0.0, -1.0))
    assert abs(m) < 1e-9
    m, deg = tip_margin((0.0, 0.0, 1.0), square[:2], down)        # two feet: no polygon
    assert m < 0


def test_episodes_count_durations_and_violations_past_the_grace():
    e = Episodes("x", grace_s=0.1)
    dt = 1 / 120
    for k in range(240):
        now = k * dt
        e.update(now, 10 <= k < 15 or 100 <= k < 160, dt, 0.001)
    assert e.count == 2 and e.violations == 1
    assert math.isclose(e.longest_s, 60 * dt) and math.isclose(e.total_s, 65 * dt)
    assert math.isclose(e.first_violation, 100 * dt)


def test_the_tether_holds_its_set_point_and_lags_a_robot_walking_away():
    anchor = (0.0, -25.0, 15.0)
    attach = (0.0, 0.0, 1.0)
    weight = 770 * 9.81
    line = Tether(anchor, attach, weight, ahead=False, parameters=TetherParameters())
    line.set_inclination(-30.0)                    # nose down: a descent, anchor behind
    line.pretension(attach)
    pull = line.force(attach, 1 / 120)
    assert math.isclose(line.tension, 0.9 * weight * 0.5, rel_tol=1e-6)
    assert pull[1] < 0 and pull[2] > 0             # up the slope, towards the anchor
    at = attach
    for k in range(600):                           # walking away at the drive's 0.019 m/s
        at = (0.0, at[1] + 0.019 / 120, at[2] - 0.011 / 120)
        line.force(at, 1 / 120)
    assert line.tension > line.setpoint            # the winch pays out behind the robot, so the line is taut
    line.set_inclination(10.0)                     # nose up with the anchor behind: nothing to hold
    assert line.setpoint == 0.0
