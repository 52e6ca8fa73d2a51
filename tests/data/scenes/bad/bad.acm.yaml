robot: iiwa
pairs:
  - [iiwa_link_0, iiwa_link_99, adjacent]
  - [iiwa_link_1, iiwa_link_1, never]
  - [iiwa_link_1, iiwa_link_2, sometimes]
  - [iiwa_link_1]
  - [iiwa_link_3, iiwa_link_4, user]
colour: red
