# panda-sussman: the Sussman anomaly (Lagriffoul et al. 2018, "Platform-
# independent benchmarks for task and motion planning", problem 1) on a
# Franka Panda. The difficulty is symbolic (the goals interact); geometry
# only has to supply grasps, free spots on the table and stacking poses.
domain: domain.pddl
problem: problem.pddl
scene: scene.yaml
robot: panda
obstruction_predicate: blocks
planner:
  time_limit: 30
  seed: 1
  samples_per_action: 8
  max_replans: 5
  task_planner: gbfs
  motion_planner: rrtconnect
  motion_time_limit: 2
  resolution: 0.02
  # The domain has no obstruction predicate: nothing is ever in the way.
  failure_reasoning: false
objects:
  # Top-down grasps: the tool 1 cm above the block's centre (finger tips
  # 2.6 cm above its bottom), fingers closing along the block's y or x.
  a: &block
    grasps:
      - {xyz: [0, 0, 0.01], rpy: [3.1416, 0, 0]}
      - {xyz: [0, 0, 0.01], rpy: [3.1416, 0, 1.5708]}
    # Another block on top, 2 mm above this one's top face. Relative to
    # this block's pose wherever it is at the time.
    placements:
      - {xyz: [0, 0, 0.052]}
  b: *block
  c: *block
  # Free spots on the table (its top is 2.5 cm above its centre). The
  # blocks' initial spots, (0.45, +-0.15), are not listed: the planner
  # does not check a placed block against other unattached objects.
  table:
    placements:
      - {xyz: [-0.05, 0, 0.052]}
      - {xyz: [0.1, 0.15, 0.052]}
      - {xyz: [0.1, -0.15, 0.052]}
      - {xyz: [0.1, 0, 0.052]}
skills:
  - name: Pick
    action: pick
    class: motion
    parameters: [?b, ?s]
    initiation: {hand_empty: true}
    termination: {attach: ?b}
  - name: Place
    action: place
    class: motion
    parameters: [?b, ?t]
    initiation: {holding: ?b}
    termination: {detach: ?b, place_on: ?t}
  - name: Stack
    action: stack
    class: motion
    parameters: [?b, ?c]
    initiation: {holding: ?b}
    termination: {detach: ?b, place_on: ?c}
