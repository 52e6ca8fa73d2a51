image: tiny.pgm
resolution: -0.05
origin: [0, 0]
negate: 2
mode: scale
occupied_thresh: 1.5
colour: red
