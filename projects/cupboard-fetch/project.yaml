# cupboard-fetch: open a cupboard door, take a mug off the shelf behind it
# and put it on a side table (a kitchen task after Lagriffoul et al. 2018).
# Opening the door is a playback skill: a recorded hand path relative to
# the cupboard, tracked with IK, with the door following the hand to its
# termination value (right_door_hinge = 1.5 rad).
domain: domain.pddl
problem: problem.pddl
scene: scene.yaml
robot: panda
planner:
  time_limit: 30
  seed: 1
  samples_per_action: 6
  max_replans: 5
  task_planner: gbfs
  motion_planner: rrtconnect
  motion_time_limit: 2
  resolution: 0.02
  # The domain has no obstruction predicate; the closed door is handled by
  # the task model (pick needs the cupboard open).
  failure_reasoning: false
objects:
  # Side grasps from the front (the tool's approach axis along the mug's +x,
  # into the cupboard; the hand's x axis up), the fingers closing along y;
  # 2 cm and 3 cm above the mug's centre. With the hand's x axis down the
  # Panda can only reach this pose with its wrist turned over (joint 5 near
  # its limit), and the motion plans in and out of the cupboard get slow.
  mug:
    grasps:
      - {xyz: [0, 0, 0.02], rpy: [0, -1.5708, 3.1416]}
      - {xyz: [0, 0, 0.03], rpy: [0, -1.5708, 3.1416]}
  # On the side table (its top 0.275 m above its centre), 2 mm above the
  # top, turned so that the hand keeps pointing away from the robot.
  table:
    placements:
      - {xyz: [0, -0.05, 0.327], rpy: [0, 0, 1.03]}
      - {xyz: [0.05, -0.1, 0.327], rpy: [0, 0, 0.9]}
      - {xyz: [-0.05, 0, 0.327], rpy: [0, 0, 1.2]}
skills:
  - name: OpenDoor
    action: open-door
    class: playback
    parameters: [?c]
    initiation:
      # Where the path starts: 8 cm in front of the right door's handle.
      end_effector:
        name: hand
        relative_to: ?c
        poses: [{xyz: [0.272, 0.02, 0], rpy: [0, -1.5708, 0]}]
      hand_empty: true
    termination:
      furniture: [{furniture: ?c, joint: right_door_hinge, value: 1.5}]
    path_file: paths/open_door.yaml
  - name: Pick
    action: pick
    class: motion
    parameters: [?i, ?p]
    initiation: {hand_empty: true}
    termination: {attach: ?i}
  - name: Place
    action: place
    class: motion
    parameters: [?i, ?s]
    initiation: {holding: ?i}
    termination: {detach: ?i, place_on: ?s}
