# A second robot, to show that the file format and the type system are not Dante-specific.
# Check it with:  gaitnet validate examples/hexapod.yaml   Draw it:  gaitnet render examples/hexapod.yaml -o hexapod.svg
gaitnet: 1
name: hexapod
description: 'A six-legged walker in the subsumption style (after Brooks'' 1989 network): alternating tripods, a
  stance reflex per leg, and a prowl layer that holds the walk until something moves in front of the robot. It declares
  its own behavior, sensor and actuator types.'
robot:
  frames:
    tripod_a: [0, 2, 4]
    tripod_b: [1, 3, 5]
# The plant's numbers (docs/file-format.md, "The plant"): the leg lift is up_leg's height parameter;
# the rest is stated here. The paper gives no speeds; these are a small walker's, chosen so that a
# lift takes 0.3 s and a stance stroke of 6 cm 1.2 s.
plant:
  raise_speed: 0.1
  lower_speed: 0.1
  stroke: 0.06
  drive_speed: 0.05
  stroke_steps: 2
  faults: [slip, bump, crumble]
types:
- {name: hip_encoder, kind: sensor, per_leg: true, doc: fore-aft angle of one hip}
- {name: ir_proximity, kind: sensor, doc: pyroelectric sensor that sees warm bodies ahead}
- {name: hip_servo, kind: actuator, per_leg: true, doc: fore-aft hip motor of one leg}
- name: leg_down
  kind: behavior
  layer: stand
  per_leg: true
  doc: keeps the leg down and loaded whenever it is not told to step
  accepts: [exhibit, inhibit]
  outputs:
  - name: pressing
    kinds: [inhibit]
    mode: level
    doc: the foot is still seeking the ground
  senses: [load_cell]
  commands: [leg_servo]
  parameters:
  - {name: force, default: 2.0, unit: N, min: 0.1, max: 50.0, doc: load that counts as standing}
  machine:
    locations: [standing]
    outputs:
    - {signal: pressing, when: not loaded}
    actions:
    - {actuator: leg_servo, command: down, when: not loaded}
- name: up_leg
  kind: behavior
  layer: step
  per_leg: true
  doc: lifts the leg off the ground for its swing
  accepts: [exhibit, inhibit]
  outputs:
  - name: lifting
    kinds: [inhibit]
    mode: level
  senses: [load_cell]
  commands: [leg_servo]
  parameters:
  - {name: height, default: 0.03, unit: m, min: 0.005, max: 0.1, plant: lift_height, doc: how far the foot is lifted}
  machine:
    locations: [lifting]
    outputs:
    - {signal: lifting}
    actions:
    - {actuator: leg_servo, command: up, when: contact}
- name: swing_leg
  kind: behavior
  layer: step
  per_leg: true
  doc: swings a raised leg forward
  accepts: [exhibit, inhibit]
  senses: [hip_encoder]
  commands: [hip_servo]
  parameters:
  - {name: angle, default: 20.0, unit: deg, min: 1.0, max: 40.0}
  machine:
    locations: [back, swung]
    actions:
    - {actuator: hip_servo, command: forward, in: back, when: raised}
    transitions:
    - {from: back, to: swung, when: raised, delay: 0.4, label: swung forward}
    - {from: swung, to: back, when: loaded, consume: true, label: planted}
- name: tripod_walk
  kind: behavior
  layer: walk
  doc: 'alternates the two tripods: one steps while the other pushes'
  accepts: [exhibit, inhibit]
  outputs:
  - name: step
    kinds: [exhibit]
    mode: pulse
    doc: starts the up_leg and swing_leg of one tripod
  - name: push
    kinds: [exhibit]
    mode: pulse
    doc: starts the stance stroke
  - name: settle
    kinds: [inhibit]
    mode: pulse
    doc: releases the up_leg of one tripod so its legs are put down
  senses: [hip_encoder]
  machine:
    locations: [start_tripod_a, lifting_tripod_a, pushing_tripod_a, placing_tripod_a, start_tripod_b, lifting_tripod_b,
      pushing_tripod_b, placing_tripod_b]
    transitions:
    - from: start_tripod_a
      to: lifting_tripod_a
      when: all_loaded
      emit: [step@tripod_a]
      label: lift tripod_a
    - from: lifting_tripod_a
      to: pushing_tripod_a
      when: all_raised(tripod_a)
      emit: [push]
      label: tripod_a raised
    - from: pushing_tripod_a
      to: placing_tripod_a
      when: engaged
      emit: [settle@tripod_a]
      consume: true
      label: tripod_a pushed
    - {from: placing_tripod_a, to: start_tripod_b, when: all_loaded, label: tripod_a placed, step: true}
    - from: start_tripod_b
      to: lifting_tripod_b
      when: all_loaded
      emit: [step@tripod_b]
      label: lift tripod_b
    - from: lifting_tripod_b
      to: pushing_tripod_b
      when: all_raised(tripod_b)
      emit: [push]
      label: tripod_b raised
    - from: pushing_tripod_b
      to: placing_tripod_b
      when: engaged
      emit: [settle@tripod_b]
      consume: true
      label: tripod_b pushed
    - {from: placing_tripod_b, to: start_tripod_a, when: all_loaded, label: tripod_b placed, step: true}
- name: push_back
  kind: behavior
  layer: walk
  doc: moves every supporting hip backward, propelling the body
  accepts: [exhibit, inhibit]
  outputs:
  - name: done
    kinds: [exhibit]
    mode: pulse
  senses: [hip_encoder]
  commands: [hip_servo]
  machine:
    locations: [pushing]
    actions:
    - {actuator: hip_servo, command: back}
    transitions:
    - from: pushing
      to: pushing
      delay: 1.0
      emit: [done]
      consume: true
      label: stroke done
- name: prowl
  kind: behavior
  layer: explore
  doc: holds the walk until a warm body appears ahead
  accepts: [exhibit, inhibit]
  outputs:
  - name: quiet
    kinds: [inhibit]
    mode: level
  senses: [ir_proximity]
  machine:
    locations: [waiting, hunting]
    outputs:
    - {signal: quiet, in: waiting}
    transitions:
    - {from: waiting, to: hunting, delay: 2.0, label: something warm ahead}
behaviors:
- {name: 'leg_down[0]', type: leg_down, leg: 0}
- {name: 'leg_down[1]', type: leg_down, leg: 1}
- {name: 'leg_down[2]', type: leg_down, leg: 2}
- {name: 'leg_down[3]', type: leg_down, leg: 3}
- {name: 'leg_down[4]', type: leg_down, leg: 4}
- {name: 'leg_down[5]', type: leg_down, leg: 5}
- {name: 'up_leg[0]', type: up_leg, leg: 0}
- {name: 'up_leg[1]', type: up_leg, leg: 1}
- {name: 'up_leg[2]', type: up_leg, leg: 2}
- {name: 'up_leg[3]', type: up_leg, leg: 3}
- {name: 'up_leg[4]', type: up_leg, leg: 4}
- {name: 'up_leg[5]', type: up_leg, leg: 5}
- {name: 'swing_leg[0]', type: swing_leg, leg: 0}
- {name: 'swing_leg[1]', type: swing_leg, leg: 1}
- {name: 'swing_leg[2]', type: swing_leg, leg: 2}
- {name: 'swing_leg[3]', type: swing_leg, leg: 3}
- {name: 'swing_leg[4]', type: swing_leg, leg: 4}
- {name: 'swing_leg[5]', type: swing_leg, leg: 5}
- {name: tripod_walk, type: tripod_walk}
- {name: push_back, type: push_back}
- {name: prowl, type: prowl}
sensors:
- {name: 'load[0]', type: load_cell, leg: 0}
- {name: 'hip[0]', type: hip_encoder, leg: 0}
- {name: 'load[1]', type: load_cell, leg: 1}
- {name: 'hip[1]', type: hip_encoder, leg: 1}
- {name: 'load[2]', type: load_cell, leg: 2}
- {name: 'hip[2]', type: hip_encoder, leg: 2}
- {name: 'load[3]', type: load_cell, leg: 3}
- {name: 'hip[3]', type: hip_encoder, leg: 3}
- {name: 'load[4]', type: load_cell, leg: 4}
- {name: 'hip[4]', type: hip_encoder, leg: 4}
- {name: 'load[5]', type: load_cell, leg: 5}
- {name: 'hip[5]', type: hip_encoder, leg: 5}
- {name: ir, type: ir_proximity}
actuators:
- {name: 'lift[0]', type: leg_servo, leg: 0}
- {name: 'hip_motor[0]', type: hip_servo, leg: 0}
- {name: 'lift[1]', type: leg_servo, leg: 1}
- {name: 'hip_motor[1]', type: hip_servo, leg: 1}
- {name: 'lift[2]', type: leg_servo, leg: 2}
- {name: 'hip_motor[2]', type: hip_servo, leg: 2}
- {name: 'lift[3]', type: leg_servo, leg: 3}
- {name: 'hip_motor[3]', type: hip_servo, leg: 3}
- {name: 'lift[4]', type: leg_servo, leg: 4}
- {name: 'hip_motor[4]', type: hip_servo, leg: 4}
- {name: 'lift[5]', type: leg_servo, leg: 5}
- {name: 'hip_motor[5]', type: hip_servo, leg: 5}
supervisors:
- {name: operator, type: supervisor}
links:
- {from: operator, to: 'leg_down[0]', kind: exhibit, signal: enable}
- {from: 'up_leg[0]', to: 'leg_down[0]', kind: inhibit, signal: lifting}
- {from: 'leg_down[0]', to: push_back, kind: inhibit, signal: pressing}
- {from: tripod_walk, to: 'up_leg[0]', kind: exhibit, signal: step}
- {from: tripod_walk, to: 'swing_leg[0]', kind: exhibit, signal: step}
- {from: 'load[0]', to: 'leg_down[0]', kind: senses}
- {from: 'load[0]', to: 'up_leg[0]', kind: senses}
- {from: 'hip[0]', to: 'swing_leg[0]', kind: senses}
- {from: 'hip[0]', to: push_back, kind: senses}
- {from: 'hip[0]', to: tripod_walk, kind: senses}
- {from: 'leg_down[0]', to: 'lift[0]', kind: commands}
- {from: 'up_leg[0]', to: 'lift[0]', kind: commands}
- {from: 'swing_leg[0]', to: 'hip_motor[0]', kind: commands}
- {from: push_back, to: 'hip_motor[0]', kind: commands}
- {from: operator, to: 'leg_down[1]', kind: exhibit, signal: enable}
- {from: 'up_leg[1]', to: 'leg_down[1]', kind: inhibit, signal: lifting}
- {from: 'leg_down[1]', to: push_back, kind: inhibit, signal: pressing}
- {from: tripod_walk, to: 'up_leg[1]', kind: exhibit, signal: step}
- {from: tripod_walk, to: 'swing_leg[1]', kind: exhibit, signal: step}
- {from: 'load[1]', to: 'leg_down[1]', kind: senses}
- {from: 'load[1]', to: 'up_leg[1]', kind: senses}
- {from: 'hip[1]', to: 'swing_leg[1]', kind: senses}
- {from: 'hip[1]', to: push_back, kind: senses}
- {from: 'hip[1]', to: tripod_walk, kind: senses}
- {from: 'leg_down[1]', to: 'lift[1]', kind: commands}
- {from: 'up_leg[1]', to: 'lift[1]', kind: commands}
- {from: 'swing_leg[1]', to: 'hip_motor[1]', kind: commands}
- {from: push_back, to: 'hip_motor[1]', kind: commands}
- {from: operator, to: 'leg_down[2]', kind: exhibit, signal: enable}
- {from: 'up_leg[2]', to: 'leg_down[2]', kind: inhibit, signal: lifting}
- {from: 'leg_down[2]', to: push_back, kind: inhibit, signal: pressing}
- {from: tripod_walk, to: 'up_leg[2]', kind: exhibit, signal: step}
- {from: tripod_walk, to: 'swing_leg[2]', kind: exhibit, signal: step}
- {from: 'load[2]', to: 'leg_down[2]', kind: senses}
- {from: 'load[2]', to: 'up_leg[2]', kind: senses}
- {from: 'hip[2]', to: 'swing_leg[2]', kind: senses}
- {from: 'hip[2]', to: push_back, kind: senses}
- {from: 'hip[2]', to: tripod_walk, kind: senses}
- {from: 'leg_down[2]', to: 'lift[2]', kind: commands}
- {from: 'up_leg[2]', to: 'lift[2]', kind: commands}
- {from: 'swing_leg[2]', to: 'hip_motor[2]', kind: commands}
- {from: push_back, to: 'hip_motor[2]', kind: commands}
- {from: operator, to: 'leg_down[3]', kind: exhibit, signal: enable}
- {from: 'up_leg[3]', to: 'leg_down[3]', kind: inhibit, signal: lifting}
- {from: 'leg_down[3]', to: push_back, kind: inhibit, signal: pressing}
- {from: tripod_walk, to: 'up_leg[3]', kind: exhibit, signal: step}
- {from: tripod_walk, to: 'swing_leg[3]', kind: exhibit, signal: step}
- {from: 'load[3]', to: 'leg_down[3]', kind: senses}
- {from: 'load[3]', to: 'up_leg[3]', kind: senses}
- {from: 'hip[3]', to: 'swing_leg[3]', kind: senses}
- {from: 'hip[3]', to: push_back, kind: senses}
- {from: 'hip[3]', to: tripod_walk, kind: senses}
- {from: 'leg_down[3]', to: 'lift[3]', kind: commands}
- {from: 'up_leg[3]', to: 'lift[3]', kind: commands}
- {from: 'swing_leg[3]', to: 'hip_motor[3]', kind: commands}
- {from: push_back, to: 'hip_motor[3]', kind: commands}
- {from: operator, to: 'leg_down[4]', kind: exhibit, signal: enable}
- {from: 'up_leg[4]', to: 'leg_down[4]', kind: inhibit, signal: lifting}
- {from: 'leg_down[4]', to: push_back, kind: inhibit, signal: pressing}
- {from: tripod_walk, to: 'up_leg[4]', kind: exhibit, signal: step}
- {from: tripod_walk, to: 'swing_leg[4]', kind: exhibit, signal: step}
- {from: 'load[4]', to: 'leg_down[4]', kind: senses}
- {from: 'load[4]', to: 'up_leg[4]', kind: senses}
- {from: 'hip[4]', to: 'swing_leg[4]', kind: senses}
- {from: 'hip[4]', to: push_back, kind: senses}
- {from: 'hip[4]', to: tripod_walk, kind: senses}
- {from: 'leg_down[4]', to: 'lift[4]', kind: commands}
- {from: 'up_leg[4]', to: 'lift[4]', kind: commands}
- {from: 'swing_leg[4]', to: 'hip_motor[4]', kind: commands}
- {from: push_back, to: 'hip_motor[4]', kind: commands}
- {from: operator, to: 'leg_down[5]', kind: exhibit, signal: enable}
- {from: 'up_leg[5]', to: 'leg_down[5]', kind: inhibit, signal: lifting}
- {from: 'leg_down[5]', to: push_back, kind: inhibit, signal: pressing}
- {from: tripod_walk, to: 'up_leg[5]', kind: exhibit, signal: step}
- {from: tripod_walk, to: 'swing_leg[5]', kind: exhibit, signal: step}
- {from: 'load[5]', to: 'leg_down[5]', kind: senses}
- {from: 'load[5]', to: 'up_leg[5]', kind: senses}
- {from: 'hip[5]', to: 'swing_leg[5]', kind: senses}
- {from: 'hip[5]', to: push_back, kind: senses}
- {from: 'hip[5]', to: tripod_walk, kind: senses}
- {from: 'leg_down[5]', to: 'lift[5]', kind: commands}
- {from: 'up_leg[5]', to: 'lift[5]', kind: commands}
- {from: 'swing_leg[5]', to: 'hip_motor[5]', kind: commands}
- {from: push_back, to: 'hip_motor[5]', kind: commands}
- {from: operator, to: tripod_walk, kind: exhibit, signal: enable}
- {from: operator, to: prowl, kind: exhibit, signal: enable}
- {from: prowl, to: tripod_walk, kind: inhibit, signal: quiet}
- {from: push_back, to: tripod_walk, kind: exhibit, signal: done}
- {from: ir, to: prowl, kind: senses}
- {from: tripod_walk, to: 'up_leg[0]', kind: inhibit, signal: settle}
- {from: tripod_walk, to: 'up_leg[1]', kind: inhibit, signal: settle}
- {from: tripod_walk, to: 'up_leg[2]', kind: inhibit, signal: settle}
- {from: tripod_walk, to: 'up_leg[3]', kind: inhibit, signal: settle}
- {from: tripod_walk, to: 'up_leg[4]', kind: inhibit, signal: settle}
- {from: tripod_walk, to: 'up_leg[5]', kind: inhibit, signal: settle}
- {from: tripod_walk, to: push_back, kind: exhibit, signal: push}
