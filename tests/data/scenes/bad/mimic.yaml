robots:
  - name: panda
    urdf: ../../../../projects/models/franka_panda/panda.urdf
    initial: {panda_finger_joint2: 0.01, panda_joint4: 0}
# expect: 4:15: joint `panda_finger_joint2` of robot `panda` is a mimic joint (it
