# A scene with every kind of entry; scene_file_test checks what it loads to.
robots:
  - name: iiwa
    urdf: ../../../projects/models/kuka_iiwa7/iiwa7.urdf
    base: {xyz: [0.5, -0.25, 0.8], rpy: [0, 0, 1.5707963267948966]}
    initial: {iiwa_joint_2: 0.5, iiwa_joint_4: -1.2}
    groups:
      arm:
        joints: [iiwa_joint_1, iiwa_joint_2, iiwa_joint_3, iiwa_joint_4, iiwa_joint_5,
                 iiwa_joint_6, iiwa_joint_7]
      wrist: {joints: [iiwa_joint_7, iiwa_joint_6]}
    end_effectors:
      tool: {link: iiwa_link_ee, group: arm, tip: {xyz: [0, 0, 0.1]}}
    allowed_collisions: iiwa.acm.yaml
articulated:
  - name: d1
    urdf: ../../../projects/models/furniture/bullet_door/door.urdf
    base: {xyz: [2, 0, 0]}
    joints: {joint_baseLink_childA: 0.3}
objects:
  - name: table
    urdf: ../../../projects/models/furniture/bullet_table/table.urdf
    pose: {xyz: [1, 1, 0]}
  - name: b1
    pose: {xyz: [0.3, 0.4, 0.5], quat: [0, 0, 0, 2]}  # not unit: normalised (180 deg about z)
    movable: true
    box: [0.02, 1.0, 0.6]
  - name: jar
    movable: true
    mesh: {file: meshes/tetra.stl, scale: [2, 3, 4]}
  - name: peg
    cylinder: {radius: 0.03, length: 0.1}
  - name: ball
    sphere: 0.05
locations:
  home: {xyz: [0, 0, 0], rpy: [0, 0, 1.57]}
  door_front: {xyz: [2, -1, 0]}
regions:
  room_a: {min: [-3, -2, 0], max: [0, 2, 2]}
  shelf: {min: [1, 1, 0.5], max: [1.5, 1.2, 0.5]}
map: maps/tiny.yaml
