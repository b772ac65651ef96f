# Paper Fig. 3d / Fig. 4d: products tipped over by customers, partly on top of each other.
# 0: a cereal box lying flat; 1: a smaller box lying partly on it; 2: a can lying on its side
# beside 0; 3: a can standing at the back.
name: supermarket-scene-4
description: >
  A supermarket shelf open to -x after customers: a cereal box 0 lies flat on the board, a smaller
  box 1 lies across its edge, partly on top of it, and a can 2 has tipped over and lies on its side
  next to 0, free to roll; can 3 still stands at the back. A person picks up 1 first: it rests on
  0, and taking 0 from under it drops it onto the board. The cans can go at any time, gently.
environment:
  - {name: board, box: {size: [0.5, 1.2, 0.04]}, pose: {xyz: [0.45, 0, 0.98]}}
  - {name: back_panel, box: {size: [0.04, 1.2, 0.8]}, pose: {xyz: [0.72, 0, 1.36]}}
  - {name: upper_board, box: {size: [0.5, 1.2, 0.04]}, pose: {xyz: [0.45, 0, 1.78]}}
workspace: {min: [-0.6, -0.6, 0.9], max: [0.75, 0.6, 1.76]}
access: {direction: [-1, 0, 0]}
gripper: {box: {size: [0.04, 0.16, 0.10]}, speed: 0.25}
objects:
  - {name: "0", box: {size: [0.30, 0.20, 0.08]}, mass: 0.5, pose: {xyz: [0.5, -0.05, 1.04]}}
  # Its centre of mass (x 0.46, y -0.01) lies over 0 (x 0.35–0.65, y up to 0.05): it rests on 0,
  # overhanging its front by 1 cm and its side by 3 cm.
  - {name: "1", box: {size: [0.24, 0.18, 0.07]}, mass: 0.3, pose: {xyz: [0.46, -0.01, 1.115]}}
  # Axis along y (rolled 90°), resting on the board: centre at its radius above it.
  # A can lying on its side, its axis along x (pitched 90°), beside 0: centre at its radius above
  # the board, so that the paddle reaching for its end face just clears the board.
  - {name: "2", cylinder: {radius: 0.05, length: 0.12}, mass: 0.4, pose: {xyz: [0.45, 0.13, 1.05], rpy_deg: [0, 90, 0]}}
  - {name: "3", cylinder: {radius: 0.04, length: 0.12}, mass: 0.4, pose: {xyz: [0.6, 0.3, 1.06]}}
planner: {cost: weighted_swept_volume, weights: [1, 1, 2, 1, 1, 1], threshold: 2.0}
drops: {floor: 0}  # what falls off the board lands on the shop floor
