# Harder than the paper's scenes: every removal order disturbs something (docs/benchmark.md#harder-scenes).
# Poses as settled by `sda scene settle` (MuJoCo); at rest in Simbody too.
name: "logistics-interlocked"
description: >
  Four cartons in a container open to -x, interlocked: two tall cartons (front, back) lean on each
  other like an A-frame, a flat carton (flat) lies before the front one's foot, and a carton
  (side) stands beside them. The back one cannot be reached past the front one. A person takes
  flat first, then front while holding back upright, then back and side. A robot's paddle cannot
  hold back: whichever tall carton goes first, the other falls, so every order disturbs something.
environment:
  - {name: "floor", plane: {normal: [0, 0, 1], offset: 0}, friction: 0.6}
  - {name: "back_wall", plane: {normal: [-1, 0, 0], offset: -1.2}, friction: 0.6}
  - {name: "left_wall", plane: {normal: [0, 1, 0], offset: -0.7}, friction: 0.6}
  - {name: "right_wall", plane: {normal: [0, -1, 0], offset: -0.7}, friction: 0.6}
workspace: {min: [-0.6, -0.7, -0.02], max: [1.25, 0.7, 2]}
access: {direction: [-1, 0, 0]}
gripper: {box: {size: [0.04, 0.16, 0.1]}, speed: 0.25, force_limit: 250}
objects:
  - {name: "front", box: {size: [0.15, 0.4, 0.6]}, mass: 3, friction: 0.6,
     pose: {xyz: [0.663798, 0, 0.307141], quat_wxyz: [0.983726637, 0.000000001, 0.179671658, -0.000000004]}}
  - {name: "back", box: {size: [0.15, 0.4, 0.6]}, mass: 3, friction: 0.6,
     pose: {xyz: [1.016205, 0, 0.307141], quat_wxyz: [0.983727936, 0, -0.179664544, 0.000000005]}}
  - {name: "flat", box: {size: [0.3, 0.35, 0.12]}, mass: 2, friction: 0.6,
     pose: {xyz: [0.32, 0, 0.059999], quat_wxyz: [1, 0, 0, 0]}}
  - {name: "side", box: {size: [0.4, 0.4, 0.4]}, mass: 6, friction: 0.6,
     pose: {xyz: [0.95, 0.45, 0.199999], quat_wxyz: [1, 0, 0, 0]}}
planner: {cost: weighted_swept_volume, weights: [1, 1, 2, 1, 1, 1], threshold: 2}
