# Open: the free hand on the lid from above (tool z down), twisting it a
# quarter turn and lifting it off; in the jar's frame (lid at z 0.08).
- {xyz: [0, 0, 0.21], rpy: [3.1416, 0, 0]}
- {xyz: [0, 0, 0.11], rpy: [3.1416, 0, 0]}
- {xyz: [0, 0, 0.11], rpy: [3.1416, 0, 0.4]}
- {xyz: [0, 0, 0.11], rpy: [3.1416, 0, 0.8]}
- {xyz: [0, 0, 0.11], rpy: [3.1416, 0, 1.2]}
- {xyz: [0, 0, 0.21], rpy: [3.1416, 0, 1.2]}
