# obstacle-first: a non-monotonic pick (Lagriffoul et al. 2018). The first
# task plan, (pick target table), fails geometrically: every grasp of the
# target puts the hand where the obstacle stands. Failure reasoning re-runs
# the failed samples without the obstacle, they succeed, and the loop
# learns (blocks obstacle target); the replanned task plan moves the
# obstacle to a free spot on the table first.
domain: domain.pddl
problem: problem.pddl
scene: scene.yaml
robot: panda
obstruction_predicate: blocks
planner:
  time_limit: 30
  seed: 1
  samples_per_action: 4
  max_replans: 5
  task_planner: gbfs
  motion_planner: rrtconnect
  motion_time_limit: 2
  resolution: 0.02
  failure_reasoning: true
objects:
  # Side grasps from the robot's side (the tool's approach axis along +x),
  # 3 cm above the box's centre, the fingers closing along y.
  target:
    grasps:
      - {xyz: [0, 0, 0.03], rpy: [0, 1.5708, 0]}
      - {xyz: [0, 0, 0.05], rpy: [0, 1.5708, 0]}
  obstacle:
    grasps:
      - {xyz: [0, 0, 0.03], rpy: [0, 1.5708, 0]}
      - {xyz: [0, 0, 0.05], rpy: [0, 1.5708, 0]}
  # Free spots on the table for a 0.2 m box standing 2 mm above its top
  # (the table's top is 2.5 cm above its centre). The planner does not check
  # a placed object against other unattached objects, so the spots the two
  # boxes stand on at the start are not listed.
  table:
    placements:
      - {xyz: [-0.05, 0.3, 0.127]}
      - {xyz: [-0.05, -0.3, 0.127]}
skills:
  - name: Pick
    action: pick
    class: motion
    parameters: [?i, ?s]
    initiation: {hand_empty: true}
    termination: {attach: ?i}
    # Pick has no base or end-effector envelope to name the target of an
    # obstruction: say it is the object picked.
    obstruction_target: ?i
  - name: Place
    action: place
    class: motion
    parameters: [?i, ?s]
    initiation: {holding: ?i}
    termination: {detach: ?i, place_on: ?s}
