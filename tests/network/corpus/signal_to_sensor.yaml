# expect: exhibit links end at a behavior, not a sensor
robot: {frames: {body: [0]}}
behaviors:
  - {name: plan, type: raise_legs}
sensors:
  - {name: load, type: load_cell, leg: 0}
links:
  - {from: plan, to: load, kind: exhibit, signal: go}
