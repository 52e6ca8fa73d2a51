image: two_rooms_map.pgm
resolution: 0.1
origin: [-4.0, -4.0, 0.0]
occupied_thresh: 0.65
free_thresh: 0.196
negate: 0
mode: trinary
