# expect: a behavior cannot signal itself
behaviors:
  - {name: clr, type: clearance}
links:
  - {from: clr, to: clr, kind: inhibit}
