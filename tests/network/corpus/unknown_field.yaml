# expect: unknown field 'behaviours'
behaviours: []
behaviors: []
links: []
