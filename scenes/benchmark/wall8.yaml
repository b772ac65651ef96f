name: wall-8
description: >
  Benchmark scene: a wall of 8 cartons, 4 wide and 2 high, against a container's back wall. A person takes the top row first, then the bottom row.
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -0.85}}
  - {name: left_wall, plane: {normal: [0, 1, 0], offset: -0.7}}
  - {name: right_wall, plane: {normal: [0, -1, 0], offset: -0.7}}
workspace: {min: [-0.3, -0.7, -0.02], max: [0.9, 0.7, 1.5]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: c1_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.4575, 0.150]}}
  - {name: c1_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.4575, 0.450]}}
  - {name: c2_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.1525, 0.150]}}
  - {name: c2_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.1525, 0.450]}}
  - {name: c3_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.1525, 0.150]}}
  - {name: c3_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.1525, 0.450]}}
  - {name: c4_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.4575, 0.150]}}
  - {name: c4_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.4575, 0.450]}}
