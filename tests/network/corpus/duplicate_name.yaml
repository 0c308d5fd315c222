# expect: the name 'go' is already used
behaviors:
  - {name: go, type: move_frame}
  - {name: go, type: turn_frame}
links: []
