# expect: 'to' names 'move_fram', which is not a node
robot: {frames: {body: [0]}}
behaviors:
  - {name: stand, type: contact_foot, leg: 0}
  - {name: move_frame, type: move_frame}
links:
  - {from: stand, to: move_fram, kind: inhibit}
