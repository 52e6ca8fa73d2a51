objects:
  - name: b1
    pose: {quat: [0, 0, 0, 0]}
    box: [1, 1, 1]
  - name: b2
    pose: {rpy: [0, 0, 1], quat: [1, 0, 0, 0]}
    box: [1, 1, 1]
  - name: b3
    pose: {quat: [1, 0, 0]}
    box: [1, 1, 1]
# expect: 3:18: `quat` is the zero quaternion; it must have a non-zero length
# expect: 6:28: a pose has either `rpy` or `quat`, not both
# expect: 9:18: `quat` must be a list of 4 numbers, got a list of 3
