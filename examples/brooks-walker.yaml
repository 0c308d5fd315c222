# Brooks' six-legged walker (Brooks 1989, "A Robot that Walks; Emergent Behaviors from a Carefully Evolved
# Network"), levels 0 to 3, as a gaitnet network. docs/brooks-walker.md says which parts are the paper's
# and which this file had to choose. Written by examples/make_brooks_walker.py (edit that, then run it).
#   gaitnet validate examples/brooks-walker.yaml     gaitnet check examples/brooks-walker.yaml --faults 1
gaitnet: 1
name: brooks-walker
description: 'Brooks'' six-legged walker (1989), levels 0 to 3: standup, simple walking with a tripod sequencer, force balancing
  and leg lifting; 45 behaviors. docs/brooks-walker.md says what is the paper''s and what the file chose.'
robot:
  frames:
    tripod_a: [0, 2, 4]
    tripod_b: [1, 3, 5]
plant:
  raise_speed: 0.1
  lower_speed: 0.1
  stroke: 0.06
  drive_speed: 0.05
  stroke_steps: 2
  faults: [slip, bump, crumble, tilt, pitch]
types:
- {name: hip_encoder, kind: sensor, per_leg: true, doc: fore-aft angle of one hip (the alpha joint)}
- {name: hip_servo, kind: actuator, per_leg: true, doc: fore-aft hip motor of one leg (alpha)}
- name: leg_down
  kind: behavior
  layer: standup
  per_leg: true
  role: stance-reflex
  doc: 'level 0: puts the leg down and keeps it down whenever it is not lifted (beta position)'
  accepts: [exhibit, inhibit]
  outputs:
  - name: pressing
    kinds: [inhibit]
    mode: level
    doc: the foot is still seeking the ground
  senses: [load_cell]
  commands: [leg_servo]
  machine:
    locations: [standing]
    outputs:
    - {signal: pressing, when: not loaded}
    actions:
    - {actuator: leg_servo, command: down, when: not loaded}
- name: alpha_pos
  kind: behavior
  layer: standup
  per_leg: true
  doc: 'level 0: holds the hip at its commanded angle (alpha position)'
  accepts: [exhibit, inhibit]
  senses: [hip_encoder]
  commands: [hip_servo]
  machine:
    locations: [holding]
    actions:
    - {actuator: hip_servo, command: hold}
- name: up_leg_trigger
  kind: behavior
  layer: walking
  per_leg: true
  role: step-reflex
  doc: 'level 1: lifts the leg off the ground when triggered, then has it swung forward'
  accepts: [exhibit, inhibit]
  outputs:
  - name: lifting
    kinds: [inhibit]
    mode: level
    doc: suppresses leg_down while the leg is up
  - name: freeing
    kinds: [inhibit]
    mode: level
    doc: asserted while lifting off a contact; pauses the body
  - name: advance
    kinds: [exhibit]
    mode: pulse
    doc: starts the swing forward
  senses: [load_cell]
  commands: [leg_servo]
  parameters:
  - {name: height, default: 0.03, unit: m, min: 0.005, max: 0.1, plant: lift_height, doc: how far the foot is lifted}
  machine:
    locations: [lifting, lifted]
    outputs:
    - {signal: lifting}
    - {signal: freeing, when: contact}
    actions:
    - {actuator: leg_servo, command: up, in: lifting, when: contact}
    transitions:
    - from: lifting
      to: lifted
      when: raised
      emit: [advance]
      label: leg up
    - {from: lifted, to: lifting, when: contact, label: touched again}
- name: alpha_advance
  kind: behavior
  layer: walking
  per_leg: true
  doc: 'level 1: swings a lifted leg forward (alpha advance)'
  accepts: [exhibit, inhibit]
  senses: [hip_encoder]
  commands: [hip_servo]
  machine:
    locations: [back, forward]
    actions:
    - {actuator: hip_servo, command: forward, in: back, when: raised}
    transitions:
    - {from: back, to: forward, when: raised, delay: 0.4, label: swung forward}
    - {from: forward, to: back, when: loaded, consume: true, label: planted}
- name: walk
  kind: behavior
  layer: walking
  doc: 'level 1: the tripod sequencer: triggers one tripod''s up legs, has the body pushed, lets them down, then the other'
  accepts: [exhibit, inhibit]
  outputs:
  - name: step
    kinds: [exhibit]
    mode: pulse
    doc: triggers the up_leg_trigger of one tripod
  - name: push
    kinds: [exhibit]
    mode: pulse
    doc: starts the stance stroke
  - name: settle
    kinds: [inhibit]
    mode: pulse
    doc: releases one tripod's up legs so they are put down
  senses: [hip_encoder]
  machine:
    locations: [start_tripod_a, lifting_tripod_a, pushing_tripod_a, placing_tripod_a, start_tripod_b, lifting_tripod_b, pushing_tripod_b,
      placing_tripod_b]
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
      label: tripod_a lifted
    - from: pushing_tripod_a
      to: placing_tripod_a
      when: engaged
      emit: [settle@tripod_a]
      consume: true
      label: tripod_a stroke over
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
      label: tripod_b lifted
    - from: pushing_tripod_b
      to: placing_tripod_b
      when: engaged
      emit: [settle@tripod_b]
      consume: true
      label: tripod_b stroke over
    - {from: placing_tripod_b, to: start_tripod_a, when: all_loaded, label: tripod_b placed, step: true}
- name: alpha_balance
  kind: behavior
  layer: walking
  role: frame-drive
  doc: 'level 1: moves the supporting hips back together, which drives the body over the planted tripod'
  accepts: [exhibit, inhibit]
  outputs:
  - name: done
    kinds: [exhibit]
    mode: pulse
    doc: the stroke is complete
  senses: [hip_encoder]
  commands: [drive]
  machine:
    locations: [ready, pushing_tripod_a, pushing_tripod_b]
    actions:
    - {actuator: drive, command: advance_tripod_a, in: pushing_tripod_a}
    - {actuator: drive, command: advance_tripod_b, in: pushing_tripod_b}
    transitions:
    - {from: ready, to: pushing_tripod_a, when: all_raised(tripod_a), label: push under tripod_a}
    - from: pushing_tripod_a
      to: ready
      when: stroke_done(tripod_a)
      emit: [done]
      consume: true
      label: tripod_a stroke done
    - {from: ready, to: pushing_tripod_b, when: all_raised(tripod_b), label: push under tripod_b}
    - from: pushing_tripod_b
      to: ready
      when: stroke_done(tripod_b)
      emit: [done]
      consume: true
      label: tripod_b stroke done
- name: beta_force
  kind: behavior
  layer: force_balancing
  per_leg: true
  doc: 'level 2: watches the load on one supporting leg; an uneven load (the body rolled or pitched) asks for balance'
  accepts: [exhibit, inhibit]
  outputs:
  - name: uneven
    kinds: [exhibit]
    mode: level
    doc: this leg's load says the body is off level
  senses: [load_cell]
  machine:
    locations: [watching]
    outputs:
    - {signal: uneven, when: loaded and (roll_error or pitch_error)}
- name: beta_balance
  kind: behavior
  layer: force_balancing
  doc: 'level 2: moves the supporting legs'' beta joints so that the load is even again (roll and pitch compliance)'
  accepts: [exhibit, inhibit]
  senses: []
  commands: [leg_servo]
  machine:
    locations: [balancing]
    actions:
    - {actuator: leg_servo, command: roll, when: roll_error}
    - {actuator: leg_servo, command: pitch, when: pitch_error}
- name: alpha_collide
  kind: behavior
  layer: leg_lifting
  per_leg: true
  doc: 'level 3: notices a swinging leg striking an obstacle (lateral load on the leg)'
  accepts: [exhibit, inhibit]
  outputs:
  - name: collided
    kinds: [exhibit]
    mode: pulse
    doc: the leg hit something while swinging
  senses: [strain_gauge]
  machine:
    locations: [watching, struck]
    transitions:
    - from: watching
      to: struck
      when: bumped
      emit: [collided]
      label: leg struck
    - {from: struck, to: watching, when: not bumped, label: clear again}
- name: lift_higher
  kind: behavior
  layer: leg_lifting
  per_leg: true
  doc: 'level 3: lifts a leg that struck an obstacle higher, pausing the body until it is clear'
  accepts: [exhibit, inhibit]
  outputs:
  - name: clearing
    kinds: [inhibit]
    mode: level
    doc: the leg is being lifted over an obstacle
  - name: lifting
    kinds: [inhibit]
    mode: level
    doc: suppresses leg_down until the leg is clear
  senses: [strain_gauge]
  commands: [leg_servo]
  machine:
    locations: [lifting]
    outputs:
    - {signal: clearing, when: contact}
    - {signal: lifting}
    actions:
    - {actuator: leg_servo, command: up, when: contact}
    transitions:
    - {from: lifting, to: lifting, when: not contact, consume: true, label: clear}
behaviors:
- {name: 'leg_down[0]', type: leg_down, leg: 0}
- {name: 'leg_down[1]', type: leg_down, leg: 1}
- {name: 'leg_down[2]', type: leg_down, leg: 2}
- {name: 'leg_down[3]', type: leg_down, leg: 3}
- {name: 'leg_down[4]', type: leg_down, leg: 4}
- {name: 'leg_down[5]', type: leg_down, leg: 5}
- {name: 'alpha_pos[0]', type: alpha_pos, leg: 0}
- {name: 'alpha_pos[1]', type: alpha_pos, leg: 1}
- {name: 'alpha_pos[2]', type: alpha_pos, leg: 2}
- {name: 'alpha_pos[3]', type: alpha_pos, leg: 3}
- {name: 'alpha_pos[4]', type: alpha_pos, leg: 4}
- {name: 'alpha_pos[5]', type: alpha_pos, leg: 5}
- {name: 'up_leg_trigger[0]', type: up_leg_trigger, leg: 0}
- {name: 'up_leg_trigger[1]', type: up_leg_trigger, leg: 1}
- {name: 'up_leg_trigger[2]', type: up_leg_trigger, leg: 2}
- {name: 'up_leg_trigger[3]', type: up_leg_trigger, leg: 3}
- {name: 'up_leg_trigger[4]', type: up_leg_trigger, leg: 4}
- {name: 'up_leg_trigger[5]', type: up_leg_trigger, leg: 5}
- {name: 'alpha_advance[0]', type: alpha_advance, leg: 0}
- {name: 'alpha_advance[1]', type: alpha_advance, leg: 1}
- {name: 'alpha_advance[2]', type: alpha_advance, leg: 2}
- {name: 'alpha_advance[3]', type: alpha_advance, leg: 3}
- {name: 'alpha_advance[4]', type: alpha_advance, leg: 4}
- {name: 'alpha_advance[5]', type: alpha_advance, leg: 5}
- {name: 'beta_force[0]', type: beta_force, leg: 0}
- {name: 'beta_force[1]', type: beta_force, leg: 1}
- {name: 'beta_force[2]', type: beta_force, leg: 2}
- {name: 'beta_force[3]', type: beta_force, leg: 3}
- {name: 'beta_force[4]', type: beta_force, leg: 4}
- {name: 'beta_force[5]', type: beta_force, leg: 5}
- {name: 'alpha_collide[0]', type: alpha_collide, leg: 0}
- {name: 'alpha_collide[1]', type: alpha_collide, leg: 1}
- {name: 'alpha_collide[2]', type: alpha_collide, leg: 2}
- {name: 'alpha_collide[3]', type: alpha_collide, leg: 3}
- {name: 'alpha_collide[4]', type: alpha_collide, leg: 4}
- {name: 'alpha_collide[5]', type: alpha_collide, leg: 5}
- {name: 'lift_higher[0]', type: lift_higher, leg: 0}
- {name: 'lift_higher[1]', type: lift_higher, leg: 1}
- {name: 'lift_higher[2]', type: lift_higher, leg: 2}
- {name: 'lift_higher[3]', type: lift_higher, leg: 3}
- {name: 'lift_higher[4]', type: lift_higher, leg: 4}
- {name: 'lift_higher[5]', type: lift_higher, leg: 5}
- {name: walk, type: walk}
- {name: alpha_balance, type: alpha_balance}
- {name: beta_balance, type: beta_balance}
sensors:
- {name: 'load[0]', type: load_cell, leg: 0}
- {name: 'strain[0]', type: strain_gauge, leg: 0}
- {name: 'hip[0]', type: hip_encoder, leg: 0}
- {name: 'load[1]', type: load_cell, leg: 1}
- {name: 'strain[1]', type: strain_gauge, leg: 1}
- {name: 'hip[1]', type: hip_encoder, leg: 1}
- {name: 'load[2]', type: load_cell, leg: 2}
- {name: 'strain[2]', type: strain_gauge, leg: 2}
- {name: 'hip[2]', type: hip_encoder, leg: 2}
- {name: 'load[3]', type: load_cell, leg: 3}
- {name: 'strain[3]', type: strain_gauge, leg: 3}
- {name: 'hip[3]', type: hip_encoder, leg: 3}
- {name: 'load[4]', type: load_cell, leg: 4}
- {name: 'strain[4]', type: strain_gauge, leg: 4}
- {name: 'hip[4]', type: hip_encoder, leg: 4}
- {name: 'load[5]', type: load_cell, leg: 5}
- {name: 'strain[5]', type: strain_gauge, leg: 5}
- {name: 'hip[5]', type: hip_encoder, leg: 5}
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
- {name: body_drive, type: drive}
supervisors:
- {name: operator, type: supervisor}
links:
- {from: operator, to: 'leg_down[0]', kind: exhibit, signal: enable}
- {from: operator, to: 'alpha_pos[0]', kind: exhibit, signal: enable}
- {from: operator, to: 'beta_force[0]', kind: exhibit, signal: enable}
- {from: operator, to: 'alpha_collide[0]', kind: exhibit, signal: enable}
- {from: 'up_leg_trigger[0]', to: 'leg_down[0]', kind: inhibit, signal: lifting}
- {from: 'up_leg_trigger[0]', to: alpha_balance, kind: inhibit, signal: freeing}
- {from: 'leg_down[0]', to: alpha_balance, kind: inhibit, signal: pressing}
- {from: walk, to: 'up_leg_trigger[0]', kind: exhibit, signal: step}
- {from: walk, to: 'up_leg_trigger[0]', kind: inhibit, signal: settle}
- {from: 'up_leg_trigger[0]', to: 'alpha_advance[0]', kind: exhibit, signal: advance}
- {from: 'beta_force[0]', to: beta_balance, kind: exhibit, signal: uneven}
- {from: 'alpha_collide[0]', to: 'lift_higher[0]', kind: exhibit, signal: collided}
- {from: 'lift_higher[0]', to: alpha_balance, kind: inhibit, signal: clearing}
- {from: 'lift_higher[0]', to: 'leg_down[0]', kind: inhibit, signal: lifting}
- {from: 'load[0]', to: 'leg_down[0]', kind: senses}
- {from: 'load[0]', to: 'up_leg_trigger[0]', kind: senses}
- {from: 'hip[0]', to: 'alpha_pos[0]', kind: senses}
- {from: 'hip[0]', to: 'alpha_advance[0]', kind: senses}
- {from: 'hip[0]', to: walk, kind: senses}
- {from: 'hip[0]', to: alpha_balance, kind: senses}
- {from: 'load[0]', to: 'beta_force[0]', kind: senses}
- {from: 'strain[0]', to: 'alpha_collide[0]', kind: senses}
- {from: 'strain[0]', to: 'lift_higher[0]', kind: senses}
- {from: 'leg_down[0]', to: 'lift[0]', kind: commands}
- {from: 'up_leg_trigger[0]', to: 'lift[0]', kind: commands}
- {from: 'lift_higher[0]', to: 'lift[0]', kind: commands}
- {from: beta_balance, to: 'lift[0]', kind: commands}
- {from: 'alpha_pos[0]', to: 'hip_motor[0]', kind: commands}
- {from: 'alpha_advance[0]', to: 'hip_motor[0]', kind: commands}
- {from: operator, to: 'leg_down[1]', kind: exhibit, signal: enable}
- {from: operator, to: 'alpha_pos[1]', kind: exhibit, signal: enable}
- {from: operator, to: 'beta_force[1]', kind: exhibit, signal: enable}
- {from: operator, to: 'alpha_collide[1]', kind: exhibit, signal: enable}
- {from: 'up_leg_trigger[1]', to: 'leg_down[1]', kind: inhibit, signal: lifting}
- {from: 'up_leg_trigger[1]', to: alpha_balance, kind: inhibit, signal: freeing}
- {from: 'leg_down[1]', to: alpha_balance, kind: inhibit, signal: pressing}
- {from: walk, to: 'up_leg_trigger[1]', kind: exhibit, signal: step}
- {from: walk, to: 'up_leg_trigger[1]', kind: inhibit, signal: settle}
- {from: 'up_leg_trigger[1]', to: 'alpha_advance[1]', kind: exhibit, signal: advance}
- {from: 'beta_force[1]', to: beta_balance, kind: exhibit, signal: uneven}
- {from: 'alpha_collide[1]', to: 'lift_higher[1]', kind: exhibit, signal: collided}
- {from: 'lift_higher[1]', to: alpha_balance, kind: inhibit, signal: clearing}
- {from: 'lift_higher[1]', to: 'leg_down[1]', kind: inhibit, signal: lifting}
- {from: 'load[1]', to: 'leg_down[1]', kind: senses}
- {from: 'load[1]', to: 'up_leg_trigger[1]', kind: senses}
- {from: 'hip[1]', to: 'alpha_pos[1]', kind: senses}
- {from: 'hip[1]', to: 'alpha_advance[1]', kind: senses}
- {from: 'hip[1]', to: walk, kind: senses}
- {from: 'hip[1]', to: alpha_balance, kind: senses}
- {from: 'load[1]', to: 'beta_force[1]', kind: senses}
- {from: 'strain[1]', to: 'alpha_collide[1]', kind: senses}
- {from: 'strain[1]', to: 'lift_higher[1]', kind: senses}
- {from: 'leg_down[1]', to: 'lift[1]', kind: commands}
- {from: 'up_leg_trigger[1]', to: 'lift[1]', kind: commands}
- {from: 'lift_higher[1]', to: 'lift[1]', kind: commands}
- {from: beta_balance, to: 'lift[1]', kind: commands}
- {from: 'alpha_pos[1]', to: 'hip_motor[1]', kind: commands}
- {from: 'alpha_advance[1]', to: 'hip_motor[1]', kind: commands}
- {from: operator, to: 'leg_down[2]', kind: exhibit, signal: enable}
- {from: operator, to: 'alpha_pos[2]', kind: exhibit, signal: enable}
- {from: operator, to: 'beta_force[2]', kind: exhibit, signal: enable}
- {from: operator, to: 'alpha_collide[2]', kind: exhibit, signal: enable}
- {from: 'up_leg_trigger[2]', to: 'leg_down[2]', kind: inhibit, signal: lifting}
- {from: 'up_leg_trigger[2]', to: alpha_balance, kind: inhibit, signal: freeing}
- {from: 'leg_down[2]', to: alpha_balance, kind: inhibit, signal: pressing}
- {from: walk, to: 'up_leg_trigger[2]', kind: exhibit, signal: step}
- {from: walk, to: 'up_leg_trigger[2]', kind: inhibit, signal: settle}
- {from: 'up_leg_trigger[2]', to: 'alpha_advance[2]', kind: exhibit, signal: advance}
- {from: 'beta_force[2]', to: beta_balance, kind: exhibit, signal: uneven}
- {from: 'alpha_collide[2]', to: 'lift_higher[2]', kind: exhibit, signal: collided}
- {from: 'lift_higher[2]', to: alpha_balance, kind: inhibit, signal: clearing}
- {from: 'lift_higher[2]', to: 'leg_down[2]', kind: inhibit, signal: lifting}
- {from: 'load[2]', to: 'leg_down[2]', kind: senses}
- {from: 'load[2]', to: 'up_leg_trigger[2]', kind: senses}
- {from: 'hip[2]', to: 'alpha_pos[2]', kind: senses}
- {from: 'hip[2]', to: 'alpha_advance[2]', kind: senses}
- {from: 'hip[2]', to: walk, kind: senses}
- {from: 'hip[2]', to: alpha_balance, kind: senses}
- {from: 'load[2]', to: 'beta_force[2]', kind: senses}
- {from: 'strain[2]', to: 'alpha_collide[2]', kind: senses}
- {from: 'strain[2]', to: 'lift_higher[2]', kind: senses}
- {from: 'leg_down[2]', to: 'lift[2]', kind: commands}
- {from: 'up_leg_trigger[2]', to: 'lift[2]', kind: commands}
- {from: 'lift_higher[2]', to: 'lift[2]', kind: commands}
- {from: beta_balance, to: 'lift[2]', kind: commands}
- {from: 'alpha_pos[2]', to: 'hip_motor[2]', kind: commands}
- {from: 'alpha_advance[2]', to: 'hip_motor[2]', kind: commands}
- {from: operator, to: 'leg_down[3]', kind: exhibit, signal: enable}
- {from: operator, to: 'alpha_pos[3]', kind: exhibit, signal: enable}
- {from: operator, to: 'beta_force[3]', kind: exhibit, signal: enable}
- {from: operator, to: 'alpha_collide[3]', kind: exhibit, signal: enable}
- {from: 'up_leg_trigger[3]', to: 'leg_down[3]', kind: inhibit, signal: lifting}
- {from: 'up_leg_trigger[3]', to: alpha_balance, kind: inhibit, signal: freeing}
- {from: 'leg_down[3]', to: alpha_balance, kind: inhibit, signal: pressing}
- {from: walk, to: 'up_leg_trigger[3]', kind: exhibit, signal: step}
- {from: walk, to: 'up_leg_trigger[3]', kind: inhibit, signal: settle}
- {from: 'up_leg_trigger[3]', to: 'alpha_advance[3]', kind: exhibit, signal: advance}
- {from: 'beta_force[3]', to: beta_balance, kind: exhibit, signal: uneven}
- {from: 'alpha_collide[3]', to: 'lift_higher[3]', kind: exhibit, signal: collided}
- {from: 'lift_higher[3]', to: alpha_balance, kind: inhibit, signal: clearing}
- {from: 'lift_higher[3]', to: 'leg_down[3]', kind: inhibit, signal: lifting}
- {from: 'load[3]', to: 'leg_down[3]', kind: senses}
- {from: 'load[3]', to: 'up_leg_trigger[3]', kind: senses}
- {from: 'hip[3]', to: 'alpha_pos[3]', kind: senses}
- {from: 'hip[3]', to: 'alpha_advance[3]', kind: senses}
- {from: 'hip[3]', to: walk, kind: senses}
- {from: 'hip[3]', to: alpha_balance, kind: senses}
- {from: 'load[3]', to: 'beta_force[3]', kind: senses}
- {from: 'strain[3]', to: 'alpha_collide[3]', kind: senses}
- {from: 'strain[3]', to: 'lift_higher[3]', kind: senses}
- {from: 'leg_down[3]', to: 'lift[3]', kind: commands}
- {from: 'up_leg_trigger[3]', to: 'lift[3]', kind: commands}
- {from: 'lift_higher[3]', to: 'lift[3]', kind: commands}
- {from: beta_balance, to: 'lift[3]', kind: commands}
- {from: 'alpha_pos[3]', to: 'hip_motor[3]', kind: commands}
- {from: 'alpha_advance[3]', to: 'hip_motor[3]', kind: commands}
- {from: operator, to: 'leg_down[4]', kind: exhibit, signal: enable}
- {from: operator, to: 'alpha_pos[4]', kind: exhibit, signal: enable}
- {from: operator, to: 'beta_force[4]', kind: exhibit, signal: enable}
- {from: operator, to: 'alpha_collide[4]', kind: exhibit, signal: enable}
- {from: 'up_leg_trigger[4]', to: 'leg_down[4]', kind: inhibit, signal: lifting}
- {from: 'up_leg_trigger[4]', to: alpha_balance, kind: inhibit, signal: freeing}
- {from: 'leg_down[4]', to: alpha_balance, kind: inhibit, signal: pressing}
- {from: walk, to: 'up_leg_trigger[4]', kind: exhibit, signal: step}
- {from: walk, to: 'up_leg_trigger[4]', kind: inhibit, signal: settle}
- {from: 'up_leg_trigger[4]', to: 'alpha_advance[4]', kind: exhibit, signal: advance}
- {from: 'beta_force[4]', to: beta_balance, kind: exhibit, signal: uneven}
- {from: 'alpha_collide[4]', to: 'lift_higher[4]', kind: exhibit, signal: collided}
- {from: 'lift_higher[4]', to: alpha_balance, kind: inhibit, signal: clearing}
- {from: 'lift_higher[4]', to: 'leg_down[4]', kind: inhibit, signal: lifting}
- {from: 'load[4]', to: 'leg_down[4]', kind: senses}
- {from: 'load[4]', to: 'up_leg_trigger[4]', kind: senses}
- {from: 'hip[4]', to: 'alpha_pos[4]', kind: senses}
- {from: 'hip[4]', to: 'alpha_advance[4]', kind: senses}
- {from: 'hip[4]', to: walk, kind: senses}
- {from: 'hip[4]', to: alpha_balance, kind: senses}
- {from: 'load[4]', to: 'beta_force[4]', kind: senses}
- {from: 'strain[4]', to: 'alpha_collide[4]', kind: senses}
- {from: 'strain[4]', to: 'lift_higher[4]', kind: senses}
- {from: 'leg_down[4]', to: 'lift[4]', kind: commands}
- {from: 'up_leg_trigger[4]', to: 'lift[4]', kind: commands}
- {from: 'lift_higher[4]', to: 'lift[4]', kind: commands}
- {from: beta_balance, to: 'lift[4]', kind: commands}
- {from: 'alpha_pos[4]', to: 'hip_motor[4]', kind: commands}
- {from: 'alpha_advance[4]', to: 'hip_motor[4]', kind: commands}
- {from: operator, to: 'leg_down[5]', kind: exhibit, signal: enable}
- {from: operator, to: 'alpha_pos[5]', kind: exhibit, signal: enable}
- {from: operator, to: 'beta_force[5]', kind: exhibit, signal: enable}
- {from: operator, to: 'alpha_collide[5]', kind: exhibit, signal: enable}
- {from: 'up_leg_trigger[5]', to: 'leg_down[5]', kind: inhibit, signal: lifting}
- {from: 'up_leg_trigger[5]', to: alpha_balance, kind: inhibit, signal: freeing}
- {from: 'leg_down[5]', to: alpha_balance, kind: inhibit, signal: pressing}
- {from: walk, to: 'up_leg_trigger[5]', kind: exhibit, signal: step}
- {from: walk, to: 'up_leg_trigger[5]', kind: inhibit, signal: settle}
- {from: 'up_leg_trigger[5]', to: 'alpha_advance[5]', kind: exhibit, signal: advance}
- {from: 'beta_force[5]', to: beta_balance, kind: exhibit, signal: uneven}
- {from: 'alpha_collide[5]', to: 'lift_higher[5]', kind: exhibit, signal: collided}
- {from: 'lift_higher[5]', to: alpha_balance, kind: inhibit, signal: clearing}
- {from: 'lift_higher[5]', to: 'leg_down[5]', kind: inhibit, signal: lifting}
- {from: 'load[5]', to: 'leg_down[5]', kind: senses}
- {from: 'load[5]', to: 'up_leg_trigger[5]', kind: senses}
- {from: 'hip[5]', to: 'alpha_pos[5]', kind: senses}
- {from: 'hip[5]', to: 'alpha_advance[5]', kind: senses}
- {from: 'hip[5]', to: walk, kind: senses}
- {from: 'hip[5]', to: alpha_balance, kind: senses}
- {from: 'load[5]', to: 'beta_force[5]', kind: senses}
- {from: 'strain[5]', to: 'alpha_collide[5]', kind: senses}
- {from: 'strain[5]', to: 'lift_higher[5]', kind: senses}
- {from: 'leg_down[5]', to: 'lift[5]', kind: commands}
- {from: 'up_leg_trigger[5]', to: 'lift[5]', kind: commands}
- {from: 'lift_higher[5]', to: 'lift[5]', kind: commands}
- {from: beta_balance, to: 'lift[5]', kind: commands}
- {from: 'alpha_pos[5]', to: 'hip_motor[5]', kind: commands}
- {from: 'alpha_advance[5]', to: 'hip_motor[5]', kind: commands}
- {from: operator, to: walk, kind: exhibit, signal: enable}
- {from: walk, to: alpha_balance, kind: exhibit, signal: push}
- {from: alpha_balance, to: walk, kind: exhibit, signal: done}
- {from: alpha_balance, to: body_drive, kind: commands}
properties:
- name: struck-leg-lifted
  doc: a leg that strikes an obstacle while swinging is clear of it within 1 s
  response: {when: 'leg.bump[*] == 1', then: 'leg.bump[*] == 0', within: 1s}
- {name: one-tripod-up, doc: the two tripods are never both off the ground, never: 'leg.h[0] > 0 and leg.h[1] > 0'}
