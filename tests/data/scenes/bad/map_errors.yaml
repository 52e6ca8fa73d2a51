map: ../maps/rotated.yaml
# expect: ../maps/rotated.yaml:3:20: rotated maps are not supported: the origin yaw must be 0, got 0.5
# expect: 1:6: could not be loaded: 
# expect: 1:6: rotated.yaml:3:20: rotated maps are not supported
