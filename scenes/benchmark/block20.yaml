name: block-20
description: >
  Benchmark scene: 20 cartons, 2 deep, 5 wide and 2 high, against a container's back wall. A person takes the front row (top first) before the back row.
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -0.85}}
  - {name: left_wall, plane: {normal: [0, 1, 0], offset: -0.8}}
  - {name: right_wall, plane: {normal: [0, -1, 0], offset: -0.8}}
workspace: {min: [-0.3, -0.8, -0.02], max: [0.9, 0.8, 1.5]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: back1_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.6100, 0.150]}}
  - {name: back1_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.6100, 0.450]}}
  - {name: back2_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.3050, 0.150]}}
  - {name: back2_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.3050, 0.450]}}
  - {name: back3_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.0000, 0.150]}}
  - {name: back3_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.0000, 0.450]}}
  - {name: back4_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.3050, 0.150]}}
  - {name: back4_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.3050, 0.450]}}
  - {name: back5_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.6100, 0.150]}}
  - {name: back5_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.6100, 0.450]}}
  - {name: front1_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, -0.6100, 0.150]}}
  - {name: front1_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, -0.6100, 0.450]}}
  - {name: front2_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, -0.3050, 0.150]}}
  - {name: front2_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, -0.3050, 0.450]}}
  - {name: front3_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 0.0000, 0.150]}}
  - {name: front3_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 0.0000, 0.450]}}
  - {name: front4_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 0.3050, 0.150]}}
  - {name: front4_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 0.3050, 0.450]}}
  - {name: front5_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 0.6100, 0.150]}}
  - {name: front5_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 0.6100, 0.450]}}
