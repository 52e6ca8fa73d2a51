regions:
  r1: {min: [0, 3, 0], max: [1, 2, 1]}
# expect: 2:29: region `r1`: `min` must not exceed `max`, but y min 3 > max 2
