# expect: missing field 'type'
behaviors:
  - {name: go}
links: []
