# OpenDoor: the hand's tool frame in the cupboard's frame (front towards +x).
# The hand points at the right door's handle (tool z along -x, fingers
# closing along y across the vertical handle), comes 8 cm closer, closes
# on the handle, then swings with it around the hinge at (0.151, 0.284) to
# 1.5 rad in 0.15 rad steps, and backs off 8 cm. Generated from
# handle(theta) = hinge + Rz(theta) * (0.041, -0.264, 0), yaw = theta.
- {xyz: [0.2720, 0.0200, 0], rpy: [0, -1.5708, 0.0000]}
- {xyz: [0.1920, 0.0200, 0], rpy: [0, -1.5708, 0.0000]}
- {xyz: [0.2310, 0.0291, 0], rpy: [0, -1.5708, 0.1500]}
- {xyz: [0.2682, 0.0439, 0], rpy: [0, -1.5708, 0.3000]}
- {xyz: [0.3027, 0.0641, 0], rpy: [0, -1.5708, 0.4500]}
- {xyz: [0.3339, 0.0893, 0], rpy: [0, -1.5708, 0.6000]}
- {xyz: [0.3610, 0.1188, 0], rpy: [0, -1.5708, 0.7500]}
- {xyz: [0.3833, 0.1520, 0], rpy: [0, -1.5708, 0.9000]}
- {xyz: [0.4004, 0.1882, 0], rpy: [0, -1.5708, 1.0500]}
- {xyz: [0.4119, 0.2266, 0], rpy: [0, -1.5708, 1.2000]}
- {xyz: [0.4176, 0.2662, 0], rpy: [0, -1.5708, 1.3500]}
- {xyz: [0.4172, 0.3062, 0], rpy: [0, -1.5708, 1.5000]}
- {xyz: [0.4229, 0.3860, 0], rpy: [0, -1.5708, 1.5000]}
