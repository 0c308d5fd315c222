"""Writes examples/brooks-walker.yaml: Brooks' six-legged walker, levels 0 to 3, as a gaitnet network.

    python examples/make_brooks_walker.py

The network is regular (seven behaviors per leg, three for the body), so it is written from this
description rather than by hand; docs/brooks-walker.md says what each part rests on.
"""

from pathlib import Path

import yaml
LEGS = range(6)
A, B = [0, 2, 4], [1, 3, 5]
types = [
 {"name": "hip_encoder", "kind": "sensor", "per_leg": True, "doc": "fore-aft angle of one hip (the alpha joint)"},
 {"name": "hip_servo", "kind": "actuator", "per_leg": True, "doc": "fore-aft hip motor of one leg (alpha)"},
 # level 0: standup
 {"name": "leg_down", "kind": "behavior", "layer": "standup", "per_leg": True, "role": "stance-reflex",
  "doc": "level 0: puts the leg down and keeps it down whenever it is not lifted (beta position)",
  "accepts": ["exhibit", "inhibit"],
  "outputs": [{"name": "pressing", "kinds": ["inhibit"], "mode": "level", "doc": "the foot is still seeking the ground"}],
  "senses": ["load_cell"], "commands": ["leg_servo"],
  "machine": {"locations": ["standing"], "outputs": [{"signal": "pressing", "when": "not loaded"}],
              "actions": [{"actuator": "leg_servo", "command": "down", "when": "not loaded"}]}},
 {"name": "alpha_pos", "kind": "behavior", "layer": "standup", "per_leg": True,
  "doc": "level 0: holds the hip at its commanded angle (alpha position)", "accepts": ["exhibit", "inhibit"],
  "senses": ["hip_encoder"], "commands": ["hip_servo"],
  "machine": {"locations": ["holding"], "actions": [{"actuator": "hip_servo", "command": "hold"}]}},
 # level 1: simple walking
 {"name": "up_leg_trigger", "kind": "behavior", "layer": "walking", "per_leg": True, "role": "step-reflex",
  "doc": "level 1: lifts the leg off the ground when triggered, then has it swung forward",
  "accepts": ["exhibit", "inhibit"],
  "outputs": [{"name": "lifting", "kinds": ["inhibit"], "mode": "level", "doc": "suppresses leg_down while the leg is up"},
              {"name": "freeing", "kinds": ["inhibit"], "mode": "level", "doc": "asserted while lifting off a contact; pauses the body"},
              {"name": "advance", "kinds": ["exhibit"], "mode": "pulse", "doc": "starts the swing forward"}],
  "senses": ["load_cell"], "commands": ["leg_servo"],
  "parameters": [{"name": "height", "default": 0.03, "unit": "m", "min": 0.005, "max": 0.1, "plant": "lift_height",
                  "doc": "how far the foot is lifted"}],
  "machine": {"locations": ["lifting", "lifted"],
              "outputs": [{"signal": "lifting"}, {"signal": "freeing", "when": "contact"}],
              "actions": [{"actuator": "leg_servo", "command": "up", "in": "lifting", "when": "contact"}],
              "transitions": [{"from": "lifting", "to": "lifted", "when": "raised", "emit": ["advance"], "label": "leg up"},
                              {"from": "lifted", "to": "lifting", "when": "contact", "label": "touched again"}]}},
 {"name": "alpha_advance", "kind": "behavior", "layer": "walking", "per_leg": True,
  "doc": "level 1: swings a lifted leg forward (alpha advance)", "accepts": ["exhibit", "inhibit"],
  "senses": ["hip_encoder"], "commands": ["hip_servo"],
  "machine": {"locations": ["back", "forward"],
              "actions": [{"actuator": "hip_servo", "command": "forward", "in": "back", "when": "raised"}],
              "transitions": [{"from": "back", "to": "forward", "when": "raised", "delay": 0.4, "label": "swung forward"},
                              {"from": "forward", "to": "back", "when": "loaded", "consume": True, "label": "planted"}]}},
 {"name": "walk", "kind": "behavior", "layer": "walking",
  "doc": "level 1: the tripod sequencer: triggers one tripod's up legs, has the body pushed, lets them down, then the other",
  "accepts": ["exhibit", "inhibit"],
  "outputs": [{"name": "step", "kinds": ["exhibit"], "mode": "pulse", "doc": "triggers the up_leg_trigger of one tripod"},
              {"name": "push", "kinds": ["exhibit"], "mode": "pulse", "doc": "starts the stance stroke"},
              {"name": "settle", "kinds": ["inhibit"], "mode": "pulse", "doc": "releases one tripod's up legs so they are put down"}],
  "senses": ["hip_encoder"],
  "machine": {"locations": [], "transitions": []}},
 {"name": "alpha_balance", "kind": "behavior", "layer": "walking", "role": "frame-drive",
  "doc": "level 1: moves the supporting hips back together, which drives the body over the planted tripod",
  "accepts": ["exhibit", "inhibit"],
  "outputs": [{"name": "done", "kinds": ["exhibit"], "mode": "pulse", "doc": "the stroke is complete"}],
  "senses": ["hip_encoder"], "commands": ["drive"],
  "machine": {"locations": ["ready", "pushing_tripod_a", "pushing_tripod_b"],
              "actions": [{"actuator": "drive", "command": "advance_tripod_a", "in": "pushing_tripod_a"},
                          {"actuator": "drive", "command": "advance_tripod_b", "in": "pushing_tripod_b"}],
              "transitions": [
                  {"from": "ready", "to": "pushing_tripod_a", "when": "all_raised(tripod_a)", "label": "push under tripod_a"},
                  {"from": "pushing_tripod_a", "to": "ready", "when": "stroke_done(tripod_a)", "emit": ["done"], "consume": True,
                   "label": "tripod_a stroke done"},
                  {"from": "ready", "to": "pushing_tripod_b", "when": "all_raised(tripod_b)", "label": "push under tripod_b"},
                  {"from": "pushing_tripod_b", "to": "ready", "when": "stroke_done(tripod_b)", "emit": ["done"], "consume": True,
                   "label": "tripod_b stroke done"}]}},
 # level 2: force balancing
 {"name": "beta_force", "kind": "behavior", "layer": "force_balancing", "per_leg": True,
  "doc": "level 2: watches the load on one supporting leg; an uneven load (the body rolled or pitched) asks for balance",
  "accepts": ["exhibit", "inhibit"],
  "outputs": [{"name": "uneven", "kinds": ["exhibit"], "mode": "level", "doc": "this leg's load says the body is off level"}],
  "senses": ["load_cell"],
  "machine": {"locations": ["watching"], "outputs": [{"signal": "uneven", "when": "loaded and (roll_error or pitch_error)"}]}},
 {"name": "beta_balance", "kind": "behavior", "layer": "force_balancing",
  "doc": "level 2: moves the supporting legs' beta joints so that the load is even again (roll and pitch compliance)",
  "accepts": ["exhibit", "inhibit"], "senses": [], "commands": ["leg_servo"],
  "machine": {"locations": ["balancing"],
              "actions": [{"actuator": "leg_servo", "command": "roll", "when": "roll_error"},
                          {"actuator": "leg_servo", "command": "pitch", "when": "pitch_error"}]}},
 # level 3: leg lifting
 {"name": "alpha_collide", "kind": "behavior", "layer": "leg_lifting", "per_leg": True,
  "doc": "level 3: notices a swinging leg striking an obstacle (lateral load on the leg)",
  "accepts": ["exhibit", "inhibit"],
  "outputs": [{"name": "collided", "kinds": ["exhibit"], "mode": "pulse", "doc": "the leg hit something while swinging"}],
  "senses": ["strain_gauge"],
  "machine": {"locations": ["watching", "struck"],
              "transitions": [{"from": "watching", "to": "struck", "when": "bumped", "emit": ["collided"], "label": "leg struck"},
                              {"from": "struck", "to": "watching", "when": "not bumped", "label": "clear again"}]}},
 {"name": "lift_higher", "kind": "behavior", "layer": "leg_lifting", "per_leg": True,
  "doc": "level 3: lifts a leg that struck an obstacle higher, pausing the body until it is clear",
  "accepts": ["exhibit", "inhibit"],
  "outputs": [{"name": "clearing", "kinds": ["inhibit"], "mode": "level", "doc": "the leg is being lifted over an obstacle"},
              {"name": "lifting", "kinds": ["inhibit"], "mode": "level", "doc": "suppresses leg_down until the leg is clear"}],
  "senses": ["strain_gauge"], "commands": ["leg_servo"],
  "machine": {"locations": ["lifting"],
              "outputs": [{"signal": "clearing", "when": "contact"}, {"signal": "lifting"}],
              "actions": [{"actuator": "leg_servo", "command": "up", "when": "contact"}],
              "transitions": [{"from": "lifting", "to": "lifting", "when": "not contact", "consume": True, "label": "clear"}]}},
]
walk = next(t for t in types if t["name"] == "walk")
locs, trs = [], []
for me, other in (("tripod_a", "tripod_b"), ("tripod_b", "tripod_a")):
    locs += [f"start_{me}", f"lifting_{me}", f"pushing_{me}", f"placing_{me}"]
    trs += [{"from": f"start_{me}", "to": f"lifting_{me}", "when": "all_loaded", "emit": [f"step@{me}"], "label": f"lift {me}"},
            {"from": f"lifting_{me}", "to": f"pushing_{me}", "when": f"all_raised({me})", "emit": ["push"], "label": f"{me} lifted"},
            {"from": f"pushing_{me}", "to": f"placing_{me}", "when": "engaged", "emit": [f"settle@{me}"], "consume": True,
             "label": f"{me} stroke over"},
            {"from": f"placing_{me}", "to": f"start_{other}", "when": "all_loaded", "label": f"{me} placed", "step": True}]
walk["machine"] = {"locations": locs, "transitions": trs}
behaviors, sensors, actuators, links = [], [], [], []
per_leg_types = ["leg_down", "alpha_pos", "up_leg_trigger", "alpha_advance", "beta_force", "alpha_collide", "lift_higher"]
for t in per_leg_types:
    for l in LEGS:
        behaviors.append({"name": f"{t}[{l}]", "type": t, "leg": l})
for n in ("walk", "alpha_balance", "beta_balance"):
    behaviors.append({"name": n, "type": n})
for l in LEGS:
    sensors += [{"name": f"load[{l}]", "type": "load_cell", "leg": l}, {"name": f"strain[{l}]", "type": "strain_gauge", "leg": l},
                {"name": f"hip[{l}]", "type": "hip_encoder", "leg": l}]
    actuators += [{"name": f"lift[{l}]", "type": "leg_servo", "leg": l}, {"name": f"hip_motor[{l}]", "type": "hip_servo", "leg": l}]
actuators.append({"name": "body_drive", "type": "drive"})
def L(a, b, kind, signal=None):
    d = {"from": a, "to": b, "kind": kind}
    if signal: d["signal"] = signal
    links.append(d)
for l in LEGS:
    for t in ("leg_down", "alpha_pos", "beta_force", "alpha_collide"):
        L("operator", f"{t}[{l}]", "exhibit", "enable")
    L(f"up_leg_trigger[{l}]", f"leg_down[{l}]", "inhibit", "lifting")
    L(f"up_leg_trigger[{l}]", "alpha_balance", "inhibit", "freeing")
    L(f"leg_down[{l}]", "alpha_balance", "inhibit", "pressing")
    L("walk", f"up_leg_trigger[{l}]", "exhibit", "step")
    L("walk", f"up_leg_trigger[{l}]", "inhibit", "settle")
    L(f"up_leg_trigger[{l}]", f"alpha_advance[{l}]", "exhibit", "advance")
    L(f"beta_force[{l}]", "beta_balance", "exhibit", "uneven")
    L(f"alpha_collide[{l}]", f"lift_higher[{l}]", "exhibit", "collided")
    L(f"lift_higher[{l}]", "alpha_balance", "inhibit", "clearing")
    L(f"lift_higher[{l}]", f"leg_down[{l}]", "inhibit", "lifting")
    for s, b in ((f"load[{l}]", f"leg_down[{l}]"), (f"load[{l}]", f"up_leg_trigger[{l}]"), (f"hip[{l}]", f"alpha_pos[{l}]"),
                 (f"hip[{l}]", f"alpha_advance[{l}]"), (f"hip[{l}]", "walk"), (f"hip[{l}]", "alpha_balance"),
                 (f"load[{l}]", f"beta_force[{l}]"), (f"strain[{l}]", f"alpha_collide[{l}]"), (f"strain[{l}]", f"lift_higher[{l}]")):
        L(s, b, "senses")
    for b, a in ((f"leg_down[{l}]", f"lift[{l}]"), (f"up_leg_trigger[{l}]", f"lift[{l}]"), (f"lift_higher[{l}]", f"lift[{l}]"),
                 ("beta_balance", f"lift[{l}]"), (f"alpha_pos[{l}]", f"hip_motor[{l}]"), (f"alpha_advance[{l}]", f"hip_motor[{l}]")):
        L(b, a, "commands")
L("operator", "walk", "exhibit", "enable")
L("walk", "alpha_balance", "exhibit", "push")
L("alpha_balance", "walk", "exhibit", "done")
L("alpha_balance", "body_drive", "commands")
doc = {"gaitnet": 1, "name": "brooks-walker",
       "description": "Brooks' six-legged walker (1989), levels 0 to 3: standup, simple walking with a tripod sequencer, "
                      "force balancing and leg lifting; 45 behaviors. docs/brooks-walker.md says what is the paper's and what "
                      "the file chose.",
       "robot": {"frames": {"tripod_a": A, "tripod_b": B}},
       "plant": {"raise_speed": 0.1, "lower_speed": 0.1, "stroke": 0.06, "drive_speed": 0.05, "stroke_steps": 2,
                 "faults": ["slip", "bump", "crumble", "tilt", "pitch"]},
       "types": types, "behaviors": behaviors, "sensors": sensors, "actuators": actuators,
       "supervisors": [{"name": "operator", "type": "supervisor"}], "links": links,
       "properties": [
           {"name": "struck-leg-lifted", "doc": "a leg that strikes an obstacle while swinging is clear of it within 1 s",
            "response": {"when": "leg.bump[*] == 1", "then": "leg.bump[*] == 0", "within": "1s"}},
           {"name": "one-tripod-up", "doc": "the two tripods are never both off the ground",
            "never": "leg.h[0] > 0 and leg.h[1] > 0"}]}
HEADER = """\
# Brooks' six-legged walker (Brooks 1989, "A Robot that Walks; Emergent Behaviors from a Carefully Evolved
# Network"), levels 0 to 3, as a gaitnet network. docs/brooks-walker.md says which parts are the paper's
# and which this file had to choose. Written by examples/make_brooks_walker.py (edit that, then run it).
#   gaitnet validate examples/brooks-walker.yaml     gaitnet check examples/brooks-walker.yaml --faults 1
"""
if __name__ == "__main__":
    out = Path(__file__).with_name("brooks-walker.yaml")
    out.write_text(HEADER + yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, width=120))
    print(f"wrote {out}")
