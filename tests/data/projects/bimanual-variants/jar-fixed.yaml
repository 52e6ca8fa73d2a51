# Test variant: the jar is fixed to the table, so it cannot be grasped.
# bimanual-peanut-butter: the paper's bimanual experiment (§V). Expected
# plan: Grasp(j0), Open(j0), Grasp(k0), Scoop(k0, j0), Spread(k0, b0), with
# the hand each action uses as its first argument.
domain: ../../../../projects/bimanual-peanut-butter/domain.pddl
problem: ../../../../projects/bimanual-peanut-butter/problem.pddl
scene: scene-jar-fixed.yaml
robot: dual
planner:
  time_limit: 60
  seed: 1
  samples_per_action: 4
  max_replans: 5
  task_planner: gbfs
  motion_planner: rrtconnect
  motion_time_limit: 2
  resolution: 0.02
  # Nothing here can be in the way of anything else: the domain has no
  # obstruction predicate, so failure reasoning is off.
  failure_reasoning: false
objects:
  # Side grasps of the jar's upper half (palm on its surface, tool z
  # towards its axis), approaching from five headings.
  j0:
    grasps:
      - {xyz: [-0.0243, 0.0379, 0.04], rpy: [0, 1.5708, -1.00]}
      - {xyz: [-0.0395, 0.0216, 0.04], rpy: [0, 1.5708, -0.50]}
      - {xyz: [-0.0450, -0.0000, 0.04], rpy: [0, 1.5708, 0.00]}
      - {xyz: [-0.0395, -0.0216, 0.04], rpy: [0, 1.5708, 0.50]}
      - {xyz: [-0.0243, -0.0379, 0.04], rpy: [0, 1.5708, 1.00]}
  # The knife's handle from above (tool z down), 6 cm from its centre.
  k0:
    grasps:
      - {xyz: [-0.06, 0, 0.0125], rpy: [3.1416, 0, 0]}
      - {xyz: [-0.06, 0, 0.0125], rpy: [3.1416, 0, 3.1416]}
skills:
  - name: Grasp
    action: grasp
    class: motion
    parameters: [?h, ?i]
    initiation:
      end_effector: {name: ?h, relative_to: ?i, poses: [{xyz: [0, 0, 0]}]}
    termination:
      attach: ?i
    # The hand keeps what it holds up where it lifted it.
    tail: hold
  - name: Open
    action: open-jar
    class: playback
    parameters: [?h, ?j]
    initiation:
      end_effector: {name: ?h, relative_to: ?j, poses: [{xyz: [0, 0, 0.21], rpy: [3.1416, 0, 0]}]}
    path_file: ../../../../projects/bimanual-peanut-butter/paths/open_jar.yaml
    touches: [?j]
  - name: Scoop
    action: scoop
    class: playback
    parameters: [?h, ?k, ?j]
    initiation:
      end_effector: {name: ?h, relative_to: ?j, poses: [{xyz: [-0.0125, 0, 0.33], rpy: [0, 1.5708, 0]}]}
      holding: ?k
    path_file: ../../../../projects/bimanual-peanut-butter/paths/scoop.yaml
    touches: [?j]
  - name: Spread
    action: spread
    class: playback
    parameters: [?h, ?k, ?b]
    initiation:
      end_effector: {name: ?h, relative_to: ?b, poses: [{xyz: [-0.03, -0.06, 0.10], rpy: [3.1416, 0, 1.5708]}]}
      holding: ?k
    path_file: ../../../../projects/bimanual-peanut-butter/paths/spread.yaml
    touches: [?b]
