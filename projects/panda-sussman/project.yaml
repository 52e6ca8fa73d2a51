# panda-sussman: the Sussman anomaly, one of the problems of Lagriffoul et
# al. 2018 ("Platform-independent benchmarks for task and motion
# planning"), on a Franka Panda. The difficulty is symbolic (the goals
# interact); geometry only has to supply grasps, free spots on the table and
# stacking poses.
domain: domain.pddl
problem: problem.pddl
scene: scene.yaml
robot: panda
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
  # 2.6 cm above its bottom), the fingers closing along the block's y or x.
  # Placements: another block on top, 2 mm above this one's top face,
  # relative to this block's pose wherever it is at the time.
  a:
    grasps:
      - {xyz: [0, 0, 0.01], rpy: [3.1416, 0, 0]}
      - {xyz: [0, 0, 0.01], rpy: [3.1416, 0, 1.5708]}
    placements:
      - {xyz: [0, 0, 0.052]}
  b:
    grasps:
      - {xyz: [0, 0, 0.01], rpy: [3.1416, 0, 0]}
      - {xyz: [0, 0, 0.01], rpy: [3.1416, 0, 1.5708]}
    placements:
      - {xyz: [0, 0, 0.052]}
  c:
    grasps:
      - {xyz: [0, 0, 0.01], rpy: [3.1416, 0, 0]}
      - {xyz: [0, 0, 0.01], rpy: [3.1416, 0, 1.5708]}
    placements:
      - {xyz: [0, 0, 0.052]}
  # Spots on the table, in its frame (its centre is at (0.5, 0, -0.03), its
  # top 2.5 cm above that): world (0.45, 0), (0.6, 0.15), (0.6, -0.15),
  # (0.6, 0). The i-th sample of Place uses the spot i mod 4. A spot taken
  # by another block is refused (the placed block is checked against
  # everything once the hand lets go) and the next sample is tried.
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
