# Scoop: the hand holding the knife (grasped from above: the blade runs
# along the tool's x axis, its tip 0.17 m out) turns the tool horizontal so
# the blade points down, dips the tip 1.5 cm into the open jar (top at
# z 0.08), stirs and pulls out; tool poses in the jar's frame.
- {xyz: [-0.0125, 0, 0.33], rpy: [0, 1.5708, 0]}
- {xyz: [-0.0125, 0, 0.235], rpy: [0, 1.5708, 0]}
- {xyz: [0.0025, 0, 0.235], rpy: [0, 1.5708, 0]}
- {xyz: [-0.0275, 0, 0.235], rpy: [0, 1.5708, 0]}
- {xyz: [-0.0125, 0, 0.33], rpy: [0, 1.5708, 0]}
