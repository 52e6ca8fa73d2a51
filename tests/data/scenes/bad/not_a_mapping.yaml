- robots
# expect: 1:1: the scene must be a mapping, got a list of 1
