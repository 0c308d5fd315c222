# expect: parameter stroke=61 is outside its range
behaviors:
  - {name: go, type: move_frame, params: {stroke: 61}}
links: []
