# A shelf as a new user would build it (issue: grasping like a robot). 0: a cereal box against the
# back panel; 1: a can lying on its side in front of it; 2: a juice carton; 3: a can standing in
# front of the juice.
name: supermarket-lying-can
description: >
  A shelf board open to -x with a back panel; the floor below is outside the workspace, so
  anything that falls off the board is lost. A can (r 3.3 cm) lies on its side, its axis along
  the shelf, in front of a cereal box (7 x 19 x 28 cm); a can stands in front of a juice carton.
  A person takes the lying can before the cereal box and the standing can before the juice:
  the cereal box comes out over the lying can and the juice through the standing can. The paddle
  (10 cm tall) cannot reach the lying can's centre without going into the board, so it grasps
  it higher up.
environment:
  - {name: board, box: {size: [0.5, 1.2, 0.04]}, pose: {xyz: [0.45, 0, 0.98]}}
  - {name: back_panel, box: {size: [0.04, 1.2, 0.8]}, pose: {xyz: [0.72, 0, 1.36]}}
workspace: {min: [-0.6, -0.6, 0.9], max: [0.75, 0.6, 1.76]}
access: {direction: [-1, 0, 0]}
gripper: {box: {size: [0.04, 0.16, 0.10]}, speed: 0.25}
objects:
  - {name: cereal, box: {size: [0.07, 0.19, 0.28]}, mass: 0.5, pose: {xyz: [0.50, 0.0, 1.14]}}
  # Rolled 90° about x: its axis along y, resting on the board at its radius.
  - {name: lying_can, cylinder: {radius: 0.033, length: 0.115}, mass: 0.35, pose: {xyz: [0.425, 0.0, 1.033], rpy_deg: [90, 0, 0]}}
  - {name: juice, box: {size: [0.07, 0.07, 0.20]}, mass: 1.0, pose: {xyz: [0.50, 0.325, 1.10]}}
  - {name: standing_can, cylinder: {radius: 0.033, length: 0.115}, mass: 0.35, pose: {xyz: [0.43, 0.325, 1.0575]}}
planner: {cost: weighted_swept_volume, weights: [1, 1, 2, 1, 1, 1], threshold: 2.0}
drops: {floor: 0}  # what falls off the board lands on the shop floor
