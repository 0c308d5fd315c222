# expect: missing the 'links:' list
behaviors:
  - {name: go, type: move_frame}
