# Fetch a mug from a cupboard (the Drake manipulation station's cupboard,
# two hinged doors, shelves) and put it on a side table. A Franka Panda
# stands on the floor in front of the cupboard, which is turned to face it
# (yaw pi: the cupboard's front, its +x, points towards the robot). The mug
# stands on the middle shelf behind the right door (world y < 0).
robots:
  - name: panda
    urdf: ../models/franka_panda/panda.urdf
    base: {xyz: [0, 0, 0.35]}
    # The "ready" pose, fingers open (8 cm between them).
    initial: {panda_joint1: 0, panda_joint2: -0.785, panda_joint3: 0, panda_joint4: -2.356,
              panda_joint5: 0, panda_joint6: 1.571, panda_joint7: 0.785, panda_finger_joint1: 0.04}
    groups:
      arm: {joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4,
                     panda_joint5, panda_joint6, panda_joint7]}
    end_effectors:
      hand: {link: panda_hand, group: arm, tip: {xyz: [0, 0, 0.1034]}}
    allowed_collisions: panda.acm.yaml
articulated:
  # The cupboard's frame is its centre; it stands on the floor (bottom plate
  # at z = 0). Shelves: the middle compartment is z in [0.284, 0.531].
  - name: c1
    urdf: ../models/furniture/drake_cupboard/cupboard.urdf
    base: {xyz: [0.5922, -0.6098, 0.4075], rpy: [0, 0, 2.3416]}
    joints: {left_door_hinge: 0, right_door_hinge: 0}
objects:
  # The robot's pedestal, its top 1 cm below the base plate.
  - name: pedestal
    pose: {xyz: [0, 0, 0.17]}
    box: [0.25, 0.25, 0.34]
  # 2 mm above the middle shelf, in the right half.
  - name: mug
    movable: true
    pose: {xyz: [0.4569, -0.6714, 0.33635], rpy: [0, 0, -0.8000]}
    box: [0.05, 0.05, 0.1]
  # A side table to the robot's left, top at z = 0.3.
  - name: table
    pose: {xyz: [0.3, 0.55, 0.15]}
    box: [0.4, 0.4, 0.3]
