# Tool poses of OpenDoor in the frame of the door (?d).
- {xyz: [0.1, 0.7, 1.0], rpy: [0, 0, 3.14159]}
- {xyz: [0.35, 0.6, 1.0], rpy: [0, 0, 2.6]}
- {xyz: [0.55, 0.35, 1.0], quat: [0.5, 0, 0, 0.8660254037844386]}
