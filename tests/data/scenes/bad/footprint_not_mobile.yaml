robots:
  - name: box
    urdf: ../box_robot.urdf
    footprint_radius: 0.5
objects:
  - name: b1
    bx: [1, 1, 1]
# expect: 7:5: unknown key `bx` in object; allowed keys: name, pose, movable, box,
# expect: 6:5: object `b1` has no geometry; give one of box, cylinder, sphere, mesh,
