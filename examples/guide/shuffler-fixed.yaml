# The worked example of docs/guide.md, fixed: the pacer waits for the settled leg to land.
# gaitnet check examples/guide/shuffler-fixed.yaml --property static-stability --faults 0
name: shuffler-fixed
robot:
  frames: {left: [0], right: [1]}
types:
  - name: stance
    layer: stand
    per_leg: true
    outputs: [{name: pressing, kinds: [inhibit], mode: level}]
    commands: [leg_servo]
    machine:
      locations: [standing]
      outputs: [{signal: pressing, when: "not loaded"}]
      actions: [{actuator: leg_servo, command: down, when: "not loaded"}]
  - name: lift
    layer: step
    per_leg: true
    outputs: [{name: lifting, kinds: [inhibit], mode: level}]
    commands: [leg_servo]
    machine:
      locations: [up]
      outputs: [{signal: lifting}]
      actions: [{actuator: leg_servo, command: up, when: contact}]
  - name: pacer
    layer: walk
    outputs:
      - {name: go, kinds: [exhibit], mode: pulse}
      - {name: settle, kinds: [inhibit], mode: pulse}
    machine:
      locations: [start, lifting_left, placing_left, lifting_right, placing_right]
      transitions:
        - {from: start, to: lifting_left, when: all_loaded, emit: [go@left]}
        - {from: lifting_left, to: placing_left, when: all_raised(left), emit: [settle@left]}
        - {from: placing_left, to: lifting_right, when: all_loaded, emit: [go@right]}
        - {from: lifting_right, to: placing_right, when: all_raised(right), emit: [settle@right]}
        - {from: placing_right, to: lifting_left, when: all_loaded, emit: [go@left]}
behaviors:
  - {name: "stance[0]", type: stance, leg: 0}
  - {name: "stance[1]", type: stance, leg: 1}
  - {name: "lift[0]", type: lift, leg: 0}
  - {name: "lift[1]", type: lift, leg: 1}
  - {name: pacer, type: pacer}
supervisors: [{name: operator}]
actuators:
  - {name: "leg[0]", type: leg_servo, leg: 0}
  - {name: "leg[1]", type: leg_servo, leg: 1}
links:
  - {from: operator, to: "stance[0]", kind: exhibit}
  - {from: operator, to: "stance[1]", kind: exhibit}
  - {from: operator, to: pacer, kind: exhibit}
  - {from: "lift[0]", to: "stance[0]", kind: inhibit}
  - {from: "lift[1]", to: "stance[1]", kind: inhibit}
  - {from: pacer, to: "lift[0]", kind: exhibit, signal: go}
  - {from: pacer, to: "lift[1]", kind: exhibit, signal: go}
  - {from: pacer, to: "lift[0]", kind: inhibit, signal: settle}
  - {from: pacer, to: "lift[1]", kind: inhibit, signal: settle}
  - {from: "stance[0]", to: "leg[0]", kind: commands}
  - {from: "stance[1]", to: "leg[1]", kind: commands}
  - {from: "lift[0]", to: "leg[0]", kind: commands}
  - {from: "lift[1]", to: "leg[1]", kind: commands}
