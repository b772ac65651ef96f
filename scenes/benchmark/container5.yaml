name: container-5
description: >
  Benchmark scene: two stacks of two cartons against a container's back wall, and 1 can on the floor in front.
  A person takes the top cartons first and the cans before the cartons behind them.
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -0.85}}
  - {name: left_wall, plane: {normal: [0, 1, 0], offset: -0.6}}
  - {name: right_wall, plane: {normal: [0, -1, 0], offset: -0.6}}
workspace: {min: [-0.3, -0.6, -0.02], max: [0.9, 0.6, 1.5]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: left_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.6, -0.16, 0.15]}}
  - {name: left_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.6, -0.16, 0.45]}}
  - {name: right_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.6, 0.16, 0.15]}}
  - {name: right_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.6, 0.16, 0.45]}}
  - {name: can1, cylinder: {radius: 0.04, length: 0.12}, mass: 0.4, pose: {xyz: [0.3, -0.1, 0.06]}}
