# OpenDrawer: the gripper's tool frame in the chest's frame (front towards
# +x), pointing down (pitch 90 deg): above the top drawer's handle bar, down
# onto it, pull the drawer 0.25 m out, let go upwards.
- {xyz: [0.2575, 0, 0.62], rpy: [0, 1.5708, 3.1416]}
- {xyz: [0.2575, 0, 0.515], rpy: [0, 1.5708, 3.1416]}
- {xyz: [0.34, 0, 0.515], rpy: [0, 1.5708, 3.1416]}
- {xyz: [0.425, 0, 0.515], rpy: [0, 1.5708, 3.1416]}
- {xyz: [0.5075, 0, 0.515], rpy: [0, 1.5708, 3.1416]}
- {xyz: [0.5075, 0, 0.65], rpy: [0, 1.5708, 3.1416]}
