# Paper Fig. 3c / Fig. 4c: a tall supermarket shelf with cans that roll away if dropped.
# 0: a cereal box; 1: a can in front of it; 2, 3: cans beside it, 3 close to the front edge.
name: supermarket-scene-3
description: >
  A supermarket shelf open to -x: a board at 1.0 m (front edge x 0.2) with a back panel and a
  board above; the floor below is outside the workspace, so anything that falls off is lost. A
  cereal box 0 stands at the back with a can 1 right in front of it; cans 2 and 3 stand to its
  sides, 3 near the front edge. A person takes can 1 first: the box can only be reached, and pulled
  out, through it. The side cans can be taken at any time.
environment:
  - {name: board, box: {size: [0.5, 1.2, 0.04]}, pose: {xyz: [0.45, 0, 0.98]}}
  - {name: back_panel, box: {size: [0.04, 1.2, 0.8]}, pose: {xyz: [0.72, 0, 1.36]}}
  - {name: upper_board, box: {size: [0.5, 1.2, 0.04]}, pose: {xyz: [0.45, 0, 1.78]}}
workspace: {min: [-0.6, -0.6, 0.9], max: [0.75, 0.6, 1.76]}
access: {direction: [-1, 0, 0]}
gripper: {box: {size: [0.04, 0.16, 0.10]}, speed: 0.25}
objects:
  - {name: "0", box: {size: [0.20, 0.25, 0.30]}, mass: 0.5, pose: {xyz: [0.55, 0.0, 1.15]}}
  - {name: "1", cylinder: {radius: 0.04, length: 0.12}, mass: 0.4, pose: {xyz: [0.36, 0.0, 1.06]}}
  - {name: "2", cylinder: {radius: 0.04, length: 0.12}, mass: 0.4, pose: {xyz: [0.5, -0.24, 1.06]}}
  - {name: "3", cylinder: {radius: 0.04, length: 0.12}, mass: 0.4, pose: {xyz: [0.28, 0.22, 1.06]}}
planner: {cost: weighted_swept_volume, weights: [1, 1, 2, 1, 1, 1], threshold: 2.0}
drops: {floor: 0}  # what falls off the board lands on the shop floor
