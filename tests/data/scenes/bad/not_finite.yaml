objects:
  - name: b1
    pose: {xyz: [.nan, 0, 0]}
    box: [1, .inf, 1]
  - name: b2
    pose: {rpy: [0, -.inf, 0]}
    sphere: .NaN
locations:
  l1: {xyz: [0, 0, 0], quat: [1, 0, .nan, 0]}
regions:
  r1: {min: [-.inf, 0, 0], max: [1, 1, 1]}
# expect: 3:18: element 1 of `xyz` is not a finite number: `.nan`
# expect: 4:14: element 2 of `box` is not a finite number: `.inf`
# expect: 6:21: element 2 of `rpy` is not a finite number: `-.inf`
# expect: 7:13: `sphere` is not a finite number: `.NaN`
# expect: 9:37: element 3 of `quat` is not a finite number: `.nan`
# expect: 11:14: element 1 of `min` is not a finite number: `-.inf`
