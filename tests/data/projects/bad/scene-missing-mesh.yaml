# tests: the mini fixture's scene plus an object whose mesh file does not exist.
# project_test fixture: one mobile robot, a door, a table with an eraser.
robots:
  - name: spot
    urdf: ../mini/robot.urdf
    mobile: true
    footprint_radius: 0.4
    groups:
      arm: {joints: [shoulder]}
      base: {base: true}
    end_effectors:
      gripper: {link: hand, group: arm, tip: {xyz: [0.03, 0, 0]}}
articulated:
  - name: d1
    urdf: ../mini/door.urdf
    base: {xyz: [2, 0, 0]}
    joints: {hinge: 0}
objects:
  - name: f1
    pose: {xyz: [1, 1.5, 0.25]}
    box: [0.6, 0.6, 0.5]
  - name: e1
    movable: true
    pose: {xyz: [1, 1.5, 0.525]}
    box: [0.1, 0.05, 0.05]
  - name: vase
    pose: {xyz: [2.5, 2.5, 0]}
    mesh: {file: meshes/vase.stl}
locations:
  home: {xyz: [0, 0, 0]}
  table_front: {xyz: [0.4, 1.5, 0]}
regions:
  room_a: {min: [-1, -1, 0], max: [3, 3, 2]}
