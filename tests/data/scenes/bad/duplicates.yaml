robots:
  - name: thing
    urdf: ../box_robot.urdf
articulated:
  - name: d1
    urdf: ../../../../projects/models/furniture/bullet_door/door.urdf
objects:
  - name: thing
    box: [1, 1, 1]
  - name: d1
    sphere: 1
  - name: b1
    sphere: 1
    sphere: 2
locations:
  home: {}
  home: {xyz: [1, 0, 0]}
regions:
  r1: {min: [0, 0, 0], max: [1, 1, 1]}
  r1: {min: [0, 0, 0], max: [2, 2, 2]}
# expect: 8:11: duplicate name `thing` (first used at 2:11); robots, articulated
# expect: 10:11: duplicate name `d1` (first used at 5:11); robots, articulated objects
# expect: 14:5: duplicate key `sphere` (first at 13:5)
# expect: 17:3: duplicate location `home` (first at 16:3)
# expect: 20:3: duplicate region `r1` (first at 19:3)
