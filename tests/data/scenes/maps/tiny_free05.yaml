image: tiny.pgm
resolution: 0.1
origin: [0, 0, 0]
free_thresh: 0.5
