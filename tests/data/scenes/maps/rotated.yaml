image: tiny.pgm
resolution: 0.05
origin: [1.0, 2.0, 0.5]
