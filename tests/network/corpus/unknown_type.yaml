# expect: unknown behavior type 'contact_fot'
robot: {frames: {body: [0]}}
behaviors:
  - {name: stand, type: contact_fot, leg: 0}
links: []
