# expect: does not read inclinometer sensors
behaviors:
  - {name: go, type: move_frame}
sensors:
  - {name: tilt, type: inclinometer}
links:
  - {from: tilt, to: go, kind: senses}
