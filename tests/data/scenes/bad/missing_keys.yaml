robots:
  - urdf: ../box_robot.urdf
  - name: nourdf
    mobile: true
  - name: box
    urdf: ../box_robot.urdf
    end_effectors:
      tool: {group: arm}
objects:
  - name: nogeometry
    pose: {xyz: [0, 0, 0]}
  - box: [1, 1, 1]
  - name: c1
    cylinder: {radius: 0.1}
  - name: m1
    mesh: {scale: [1, 1, 1]}
regions:
  r1: {min: [0, 0, 0]}
# expect: 2:5: robot has no `name`
# expect: 3:5: robot `nourdf` has no `urdf`
# expect: 8:7: end effector `tool` has no `link`
# expect: 8:21: robot `box` has no group `arm`
# expect: 10:5: object `nogeometry` has no geometry; give one of box, cylinder,
# expect: 12:5: object has no `name`
# expect: 14:15: `cylinder` has no `length`
# expect: 16:11: `mesh` has no `file`
# expect: 18:3: region `r1` has no `max`
