# expect: has no parameter 'strok'
behaviors:
  - {name: go, type: move_frame, params: {strok: 0.5}}
links: []
