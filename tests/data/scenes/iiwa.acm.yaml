# hand-written for scene_file_test
robot: iiwa
pairs:
  - [iiwa_link_0, iiwa_link_1, adjacent]
  - [iiwa_link_2, iiwa_link_1, adjacent]  # reversed: stored with first < second
  - [world, iiwa_link_7]                  # no reason: user
