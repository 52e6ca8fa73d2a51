robots:
  - name: iiwa
    urdf: ../../../../projects/models/kuka_iiwa7/iiwa7.urdf
    initial: {iiwa_joint_2: 2.5, iiwa_joint_9: 0, iiwa_joint_ee: 0, iiwa_joint_3: x}
    groups:
      arm: {joints: [iiwa_joint_1, iiwa_joint_8, iiwa_joint_1]}
      base: {base: true}
      both: {joints: [iiwa_joint_1], base: true}
      none: {}
      empty: {joints: []}
      notbase: {base: false}
    end_effectors:
      tool: {link: iiwa_link_9, group: arm}
      tool2: {link: iiwa_link_7, group: hand}
articulated:
  - name: d1
    urdf: ../../../../projects/models/furniture/bullet_door/door.urdf
    joints: {hinge: 0.1}
    groups: {}
# expect: 4:29: value 2.5 of joint `iiwa_joint_2` of robot `iiwa` is outside its
# expect: 4:34: robot `iiwa` has no joint variable `iiwa_joint_9`; its variables:
# expect: 4:51: joint `iiwa_joint_ee` of robot `iiwa` is fixed; it is not a variable
# expect: 4:83: `iiwa_joint_3` must be a number, got `x`
# expect: 6:36: robot `iiwa` has no joint variable `iiwa_joint_8`; its variables:
# expect: 6:50: joint `iiwa_joint_1` is twice in group `arm`
# expect: 7:14: group `base` is a base group, but robot `iiwa` is not mobile (add
# expect: 8:38: group `both` has either `joints` or `base: true`, not both
# expect: 9:7: group `none` needs `joints: [...]` or `base: true`
# expect: 10:23: group `empty` has no joints
# expect: 11:23: `base` of group `notbase` must be true when given
# expect: 13:20: robot `iiwa` has no link `iiwa_link_9`
# expect: 14:41: robot `iiwa` has no group `hand`
# expect: 19:5: unknown key `groups` in articulated object; allowed keys: name, urdf,
# expect: 18:14: articulated object `d1` has no joint variable `hinge`; its variables:
