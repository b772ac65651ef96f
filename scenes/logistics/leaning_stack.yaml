# Harder than the paper's scenes: every removal order disturbs something (docs/benchmark.md#harder-scenes).
# Poses as settled by `sda scene settle` (MuJoCo); at rest in Simbody too.
name: "logistics-leaning-stack"
description: >
  A leaning stack in a container open to -x: a carton (front) stands upright, a taller one
  (middle) leans forward on it, and a taller one still (back) leans forward on the middle one.
  Each holds up the one behind it. A person reaches over and takes back first, then middle, then
  front; the robot's paddle reaches only front, and every order it has lets the others fall
  forward.
environment:
  - {name: "floor", plane: {normal: [0, 0, 1], offset: 0}, friction: 0.6}
  - {name: "back_wall", plane: {normal: [-1, 0, 0], offset: -1.2}, friction: 0.6}
  - {name: "left_wall", plane: {normal: [0, 1, 0], offset: -0.7}, friction: 0.6}
  - {name: "right_wall", plane: {normal: [0, -1, 0], offset: -0.7}, friction: 0.6}
workspace: {min: [-0.6, -0.7, -0.02], max: [1.25, 0.7, 2]}
access: {direction: [-1, 0, 0]}
gripper: {box: {size: [0.04, 0.16, 0.1]}, speed: 0.25, force_limit: 250}
objects:
  - {name: "front", box: {size: [0.25, 0.4, 0.45]}, mass: 4, friction: 0.6,
     pose: {xyz: [0.439993, 0, 0.224999], quat_wxyz: [1, -0.00000001, -0.000001571, -0.000001492]}}
  - {name: "middle", box: {size: [0.2, 0.4, 0.6]}, mass: 3, friction: 0.6,
     pose: {xyz: [0.741922, -0.000008, 0.313629], quat_wxyz: [0.974794226, -0.000000426, -0.223105844, -0.000001353]}}
  - {name: "back", box: {size: [0.2, 0.4, 0.75]}, mass: 3, friction: 0.6,
     pose: {xyz: [0.93635, -0.000001, 0.380225], quat_wxyz: [0.973389447, -0.000000057, -0.229157118, -0.000000862]}}
planner: {cost: weighted_swept_volume, weights: [1, 1, 2, 1, 1, 1], threshold: 2}
