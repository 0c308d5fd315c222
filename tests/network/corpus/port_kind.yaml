# expect: gives no exhibit signal
robot: {frames: {body: [0]}}
behaviors:
  - {name: stand, type: contact_foot, leg: 0}
  - {name: go, type: move_frame}
links:
  - {from: stand, to: go, kind: exhibit}
