# expect: YAML syntax error at line 5
behaviors:
  - name: a
    type: [contact_foot
links: []
