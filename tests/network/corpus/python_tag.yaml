# expect: a YAML tag asks to construct an object
behaviors:
  - !!python/object/apply:os.system ["echo pwned > /tmp/gaitnet-pwned"]
links: []
