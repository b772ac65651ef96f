# 0: a bottle at the back; 1, 2, 3: a row of cans in front of it, 2 right in front.
name: supermarket-bottle-behind-cans
description: >
  A shelf board open to -x with a back panel; what falls off the board is lost. A bottle (r 4 cm,
  25 cm tall) stands behind a row of three cans (r 3.3 cm) 2.4 cm apart. A person takes the can
  right in front of the bottle first, or at least before the bottle: the bottle is too wide to
  come out between two cans. The cans to the sides can go at any time.
environment:
  - {name: board, box: {size: [0.5, 1.2, 0.04]}, pose: {xyz: [0.45, 0, 0.98]}}
  - {name: back_panel, box: {size: [0.04, 1.2, 0.8]}, pose: {xyz: [0.72, 0, 1.36]}}
workspace: {min: [-0.6, -0.6, 0.9], max: [0.75, 0.6, 1.76]}
access: {direction: [-1, 0, 0]}
gripper: {box: {size: [0.04, 0.16, 0.10]}, speed: 0.25}
objects:
  - {name: bottle, cylinder: {radius: 0.04, length: 0.25}, mass: 1.0, pose: {xyz: [0.55, 0.0, 1.125]}}
  - {name: left_can, cylinder: {radius: 0.033, length: 0.115}, mass: 0.35, pose: {xyz: [0.45, -0.09, 1.0575]}}
  - {name: middle_can, cylinder: {radius: 0.033, length: 0.115}, mass: 0.35, pose: {xyz: [0.45, 0.0, 1.0575]}}
  - {name: right_can, cylinder: {radius: 0.033, length: 0.115}, mass: 0.35, pose: {xyz: [0.45, 0.09, 1.0575]}}
planner: {cost: weighted_swept_volume, weights: [1, 1, 2, 1, 1, 1], threshold: 2.0}
drops: {floor: 0}  # what falls off the board lands on the shop floor
