name: two-stacks
description: Two stacks of two cartons 1 m apart; no removal in one can reach the other (locality tests).
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -0.85}}
workspace: {min: [-0.3, -1.2, -0.02], max: [0.9, 1.2, 1.5]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: a_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3, pose: {xyz: [0.6, -0.5, 0.15]}}
  - {name: a_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3, pose: {xyz: [0.6, -0.5, 0.45]}}
  - {name: b_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3, pose: {xyz: [0.6, 0.5, 0.15]}}
  - {name: b_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3, pose: {xyz: [0.6, 0.5, 0.45]}}
