# obstacle-first: a non-monotonic pick (after Lagriffoul et al. 2018). The
# first task plan, (pick target table), fails geometrically: every grasp of
# the target puts the hand where the obstacle stands. Failure reasoning
# re-runs the failed samples without the obstacle, they succeed, and the
# loop learns (blocks obstacle target); the replanned task plan moves the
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
  # Side grasps from the robot's side (the tool's approach axis along +x,
  # the hand's x axis down), 3 cm and 5 cm above the box's centre, the
  # fingers closing along y. No top-down grasp: the target must be taken
  # from the front, where the obstacle stands.
  target:
    grasps:
      - {xyz: [0, 0, 0.03], rpy: [0, 1.5708, 0]}
      - {xyz: [0, 0, 0.05], rpy: [0, 1.5708, 0]}
  obstacle:
    grasps:
      - {xyz: [0, 0, 0.03], rpy: [0, 1.5708, 0]}
      - {xyz: [0, 0, 0.05], rpy: [0, 1.5708, 0]}
  # Free spots on the table for a 0.2 m box standing 2 mm above its top
  # (the table's centre is at (0.5, 0, -0.03), its top 2.5 cm above that):
  # world (0.45, 0.3) and (0.45, -0.3), well clear of the target. The
  # obstacle's own spot is not listed: put back there it would block the
  # target again (the loop would then try the next placement).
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
