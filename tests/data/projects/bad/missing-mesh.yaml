# tasp project check: a project whose scene names a mesh file that does not exist.
domain: ../mini/domain.pddl
problem: ../mini/problem.pddl
scene: scene-missing-mesh.yaml
robot: spot
obstruction_predicate: blocks
planner:
  {time_limit: 30, seed: 7, samples_per_action: 10, max_replans: 5, task_planner: astar,
   motion_planner: prm, motion_time_limit: 1.5, resolution: 0.01, failure_reasoning: true}
objects:
  e1: {grasps: [{xyz: [0, 0, 0.05], rpy: [0, 1.5708, 0]}, {xyz: [0, 0, 0.05], rpy: [0, 1.5708, 3.14159]}]}
  f1: {placements: [{xyz: [0, 0, 0.275]}]}
skills:
  - name: GoTo
    action: goto
    class: navigation
    parameters: [?r, ?from, ?to, ?room]
    termination:
      base: {relative_to: ?to, x: [-0.1, 0.1], y: [-0.05, 0.05], facing: false, yaw: 0.5,
             yaw_tolerance: 0.3, within: ?room}
    execution: {builtin: true, noise: 0.01, failure_rate: 0.1}
  - name: OpenDoor
    action: open-door
    class: playback
    parameters: [?r, ?d]
    initiation:
      base: {relative_to: ?d, x: [0.6, 0.9], y: [0.2, 0.5], facing: true, yaw: 0,
             yaw_tolerance: 0.25}
      end_effector:
        name: gripper
        relative_to: ?d
        poses: [{xyz: [0.1, 0.7, 1.0], rpy: [0, 0, 3.14159]}]
        position_tolerance: 0.02
        orientation_tolerance: 0.1
      hand_empty: true
      gripper_opening: 0.05
    termination:
      furniture: [{furniture: ?d, joint: hinge, value: 1.5}]
    path_file: ../mini/paths/open.yaml
    obstruction_target: ?d
  - name: Pick
    action: pick
    class: motion
    parameters:
      - ?r
      - ?i
      - ?s
    initiation: {hand_empty: true}
    termination: {attach: ?i}
  - name: Place
    action: place
    class: motion
    parameters: [?r, ?i, ?s]
    initiation: {holding: ?i}
    termination: {detach: ?i, place_on: ?s}
  - name: Wipe
    action: wipe
    class: black_box
    parameters: [?r, ?s]
    initiation:
      end_effector:
        name: gripper
        relative_to: ?s
        poses: [{xyz: [0, 0, 0.3], quat: [0, 1, 0, 0]}]
    termination:
      end_effector:
        name: gripper
        relative_to: ?s
        poses: [{xyz: [0.2, 0, 0.3], quat: [0, 1, 0, 0]}]
        position_tolerance: 0.05
    execution: {program: ../mini/skills/wipe, args: [--fast, "two words"], timeout: 5}
