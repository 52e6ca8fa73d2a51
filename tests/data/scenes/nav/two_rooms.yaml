# Two rooms (x < 0 and x > 0) joined by a doorway at x = 0, y in [-0.5, 0.5],
# which holds the bullet door d1 (open: swung into the west room). The
# door's frame is 1 m wide (0.8 m between its posts, 0.8 m between its
# bars); it is sunk 6 cm so its bottom bar is below the 5 cm navigation
# ignores. Spot crouches (0.67 m tall) with its arm stowed to fit under the
# top bar. navigation_test loads this file.
robots:
  - name: spot
    urdf: ../../../../projects/models/spot_arm/spot_arm.urdf
    base: {xyz: [-2, 0, 0.45]}
    mobile: true
    # Half Spot's width plus a margin: a circle around all of Spot (0.6 m)
    # cannot pass the 0.8 m opening; full collision checks verify paths.
    footprint_radius: 0.3
    initial: {fl_hy: 1.1, fl_kn: -2.2, fr_hy: 1.1, fr_kn: -2.2,
              hl_hy: 1.1, hl_kn: -2.2, hr_hy: 1.1, hr_kn: -2.2,
              arm_sh1: -3.1, arm_el0: 3.1}
    groups:
      base: {base: true}
articulated:
  - name: d1
    urdf: ../../../../projects/models/furniture/bullet_door/door.urdf
    base: {xyz: [0, -0.5, -0.06], rpy: [0, 0, 1.5707963267948966]}
    joints: {joint_baseLink_childA: 1.57}
objects:
  - {name: wall_s, pose: {xyz: [0, -1.75, 0.5]}, box: [0.1, 2.5, 1.0]}
  - {name: wall_n, pose: {xyz: [0, 1.75, 0.5]}, box: [0.1, 2.5, 1.0]}
  - {name: wall_west, pose: {xyz: [-3.05, 0, 0.5]}, box: [0.1, 6.2, 1.0]}
  - {name: wall_east, pose: {xyz: [3.05, 0, 0.5]}, box: [0.1, 6.2, 1.0]}
  - {name: wall_south, pose: {xyz: [0, -3.05, 0.5]}, box: [6.0, 0.1, 1.0]}
  - {name: wall_north, pose: {xyz: [0, 3.05, 0.5]}, box: [6.0, 0.1, 1.0]}
locations:
  west: {xyz: [-2, 0, 0]}
  east: {xyz: [2, 0, 0]}
  cabinet: {xyz: [2, 2, 0]}
map: two_rooms_map.yaml
