# Products tipped over on a shelf (docs/benchmark.md#harder-scenes). Poses as settled by
# `sda scene settle` (MuJoCo); plan it with --engine mujoco: Simbody finds no order here.
name: "supermarket-tipped-products"
description: >
  A supermarket shelf open to -x after customers: a cereal box (tipped) has fallen over and lies
  as a ramp from the board onto two cans side by side behind it (can_left, can_right), and a third
  can (front_can) stands before the ramp's foot. The floor is below the workspace: what falls off
  the board is lost. A person takes front_can first, then the tipped box, then the cans. Taking a
  can first drops the ramp; reaching for the cans over it knocks front_can off.
environment:
  - {name: "board", box: {size: [0.5, 1.2, 0.04]}, pose: {xyz: [0.45, 0, 0.98], quat_wxyz: [1, 0, 0, 0]}, friction: 0.6}
  - {name: "back_panel", box: {size: [0.04, 1.2, 0.8]}, pose: {xyz: [0.72, 0, 1.36], quat_wxyz: [1, 0, 0, 0]}, friction: 0.6}
  - {name: "upper_board", box: {size: [0.5, 1.2, 0.04]}, pose: {xyz: [0.45, 0, 1.78], quat_wxyz: [1, 0, 0, 0]}, friction: 0.6}
workspace: {min: [-0.6, -0.6, 0.9], max: [0.75, 0.6, 1.76]}
access: {direction: [-1, 0, 0]}
gripper: {box: {size: [0.04, 0.16, 0.1]}, speed: 0.25, force_limit: 250}
objects:
  - {name: "tipped", box: {size: [0.28, 0.19, 0.07]}, mass: 0.5, friction: 0.5,
     pose: {xyz: [0.467801, -0.000004, 1.094138], quat_wxyz: [0.973012787, -0.000008048, -0.230751197, -0.000022604]}}
  - {name: "can_left", cylinder: {radius: 0.033, length: 0.115}, mass: 0.35, friction: 0.4,
     pose: {xyz: [0.620234, -0.054994, 1.057493], quat_wxyz: [0.999999512, 0.000003652, 0.000004081, 0.000987957]}}
  - {name: "can_right", cylinder: {radius: 0.033, length: 0.115}, mass: 0.35, friction: 0.4,
     pose: {xyz: [0.620242, 0.054988, 1.057494], quat_wxyz: [0.999999612, 0.000010277, 0.00000867, -0.000880418]}}
  - {name: "front_can", cylinder: {radius: 0.033, length: 0.115}, mass: 0.35, friction: 0.4,
     pose: {xyz: [0.259999, 0.000001, 1.057493], quat_wxyz: [0.999999989, 0.000001116, -0.000008686, -0.000147364]}}
planner: {cost: weighted_swept_volume, weights: [1, 1, 2, 1, 1, 1], threshold: 2}
drops: {floor: 0}  # what falls off the board lands on the shop floor
