image: maxval15.pgm
resolution: 1
origin: [0, 0, 0]
