name: piles-11
description: >
  Benchmark scene: three separate piles across a 3.2 m container, 11 objects. Left, four cartons
  two wide and two high; middle, two stacked cartons with two cans standing in front of them;
  right, two stacked cartons with a can standing on top. No removal in one pile can reach
  another, so `sda plan --piles` plans each on its own.
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -0.85}}
  - {name: left_wall, plane: {normal: [0, 1, 0], offset: -1.6}}
  - {name: right_wall, plane: {normal: [0, -1, 0], offset: -1.6}}
workspace: {min: [-0.3, -1.6, -0.02], max: [0.9, 1.6, 1.5]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: left1_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -1.200, 0.150]}}
  - {name: left1_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -1.200, 0.450]}}
  - {name: left2_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.895, 0.150]}}
  - {name: left2_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.895, 0.450]}}
  - {name: middle_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.000, 0.150]}}
  - {name: middle_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.000, 0.450]}}
  - {name: can_left, cylinder: {radius: 0.033, length: 0.12}, mass: 0.4, pose: {xyz: [0.402, -0.060, 0.060]}}
  - {name: can_right, cylinder: {radius: 0.033, length: 0.12}, mass: 0.4, pose: {xyz: [0.402, 0.060, 0.060]}}
  - {name: right_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 1.000, 0.150]}}
  - {name: right_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 1.000, 0.450]}}
  - {name: can_on_top, cylinder: {radius: 0.033, length: 0.12}, mass: 0.4, pose: {xyz: [0.645, 1.000, 0.660]}}
