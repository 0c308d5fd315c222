# expect: the same link is listed twice
robot: {frames: {body: [0]}}
behaviors:
  - {name: stand, type: contact_foot, leg: 0}
  - {name: go, type: move_frame}
links:
  - {from: stand, to: go, kind: inhibit}
  - {from: stand, to: go, kind: inhibit, signal: lowering}
