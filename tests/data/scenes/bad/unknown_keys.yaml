robots:
  - name: iiwa
    urdf: ../../../../projects/models/kuka_iiwa7/iiwa7.urdf
    base: {xzy: [0, 0, 0]}
    initail: {}
    groups:
      arm: {joint: [iiwa_joint_1]}
    end_effectors:
      tool: {link: iiwa_link_ee, group: arm, offset: {}}
objects:
  - name: b1
    box: [1, 1, 1]
    colour: red
  - name: c1
    cylinder: {radius: 0.1, length: 0.2, height: 3}
  - name: m1
    mesh: {file: ../meshes/tetra.stl, scael: [1, 1, 1]}
regions:
  r1: {min: [0, 0, 0], max: [1, 1, 1], note: x}
robot: {}
# expect: 20:1: unknown key `robot` in scene file; allowed keys: robots, articulated,
# expect: 5:5: unknown key `initail` in robot; allowed keys: name, urdf, base,
# expect: 4:12: unknown key `xzy` in pose; allowed keys: xyz, rpy, quat
# expect: 7:13: unknown key `joint` in group; allowed keys: joints, base
# expect: 7:7: group `arm` needs `joints: [...]` or `base: true`
# expect: 9:46: unknown key `offset` in end effector; allowed keys: link, group, tip
# expect: 13:5: unknown key `colour` in object; allowed keys: name, pose, movable,
# expect: 15:42: unknown key `height` in cylinder; allowed keys: radius, length
# expect: 17:39: unknown key `scael` in mesh; allowed keys: file, scale
# expect: 19:40: unknown key `note` in region; allowed keys: min, max
