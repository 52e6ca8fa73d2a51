# Spread: the knife flat on the bread (blade along +y of the bread), drawn
# across it and back, then lifted; tool poses in the bread's frame.
- {xyz: [-0.03, -0.06, 0.10], rpy: [3.1416, 0, 1.5708]}
- {xyz: [-0.03, -0.06, 0.04], rpy: [3.1416, 0, 1.5708]}
- {xyz: [0.0, -0.06, 0.04], rpy: [3.1416, 0, 1.5708]}
- {xyz: [0.03, -0.06, 0.04], rpy: [3.1416, 0, 1.5708]}
- {xyz: [0.03, -0.06, 0.10], rpy: [3.1416, 0, 1.5708]}
