name: block-12
description: >
  Benchmark scene: 12 cartons, 2 deep, 3 wide and 2 high, against a container's back wall. A person takes the front row (top first) before the back row, since the gripper reaches the back cartons only through the front ones.
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -0.85}}
  - {name: left_wall, plane: {normal: [0, 1, 0], offset: -0.6}}
  - {name: right_wall, plane: {normal: [0, -1, 0], offset: -0.6}}
workspace: {min: [-0.3, -0.6, -0.02], max: [0.9, 0.6, 1.5]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: back1_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.3050, 0.150]}}
  - {name: back1_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.3050, 0.450]}}
  - {name: back2_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.0000, 0.150]}}
  - {name: back2_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.0000, 0.450]}}
  - {name: back3_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.3050, 0.150]}}
  - {name: back3_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.3050, 0.450]}}
  - {name: front1_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, -0.3050, 0.150]}}
  - {name: front1_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, -0.3050, 0.450]}}
  - {name: front2_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 0.0000, 0.150]}}
  - {name: front2_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 0.0000, 0.450]}}
  - {name: front3_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 0.3050, 0.150]}}
  - {name: front3_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 0.3050, 0.450]}}
