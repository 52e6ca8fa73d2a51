robots:
  - name: ghost
    urdf: no_such_robot.urdf
  - name: broken
    urdf: broken.urdf
# expect: no_such_robot.urdf: cannot open URDF file
# expect: 3:11: robot `ghost`: the URDF `/
# expect: 3:11: bad/no_such_robot.urdf` could not be loaded (1 error)
# expect: broken.urdf:3:1: malformed XML
# expect: 5:11: robot `broken`: the URDF `/
# expect: 5:11: bad/broken.urdf` could not be loaded (1 error)
