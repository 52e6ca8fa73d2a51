robots:
  - name: box
    urdf: ../box_robot.urdf
    mobile: true
    footprint_radius: -0.5
objects:
  - name: b1
    box: [0, 1, 1]
  - name: b2
    sphere: -1
  - name: b3
    cylinder: {radius: 0, length: 0.1}
  - name: b4
    cylinder: {radius: 0.1, length: -0.1}
  - name: b5
    mesh: {file: ../meshes/tetra.stl, scale: [1, 0, 1]}
# expect: 5:23: `footprint_radius` must be positive, got -0.5
# expect: 8:11: element 1 of `box` must be positive, got 0
# expect: 10:13: `sphere` must be positive, got -1
# expect: 12:24: `radius` must be positive, got 0
# expect: 14:37: `length` must be positive, got -0.1
# expect: 16:50: element 2 of `scale` must be positive, got 0
