# expect: format version 7 is not supported
gaitnet: 7
behaviors: []
links: []
