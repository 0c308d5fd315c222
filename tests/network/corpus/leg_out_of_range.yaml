# expect: leg 9 is not a leg of the robot
robot: {frames: {body: [0, 1]}}
behaviors:
  - {name: stand, type: contact_foot, leg: 9}
links: []
