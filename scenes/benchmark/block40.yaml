name: block-40
description: >
  Benchmark scene: 40 cartons, 2 deep, 10 wide and 2 high, across a 3.2 m wide container's back wall. A person takes the front row (top first) before the back row.
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -0.85}}
  - {name: left_wall, plane: {normal: [0, 1, 0], offset: -1.6}}
  - {name: right_wall, plane: {normal: [0, -1, 0], offset: -1.6}}
workspace: {min: [-0.3, -1.6, -0.02], max: [0.9, 1.6, 1.5]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: back1_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -1.3725, 0.150]}}
  - {name: back1_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -1.3725, 0.450]}}
  - {name: back2_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -1.0675, 0.150]}}
  - {name: back2_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -1.0675, 0.450]}}
  - {name: back3_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.7625, 0.150]}}
  - {name: back3_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.7625, 0.450]}}
  - {name: back4_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.4575, 0.150]}}
  - {name: back4_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.4575, 0.450]}}
  - {name: back5_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.1525, 0.150]}}
  - {name: back5_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, -0.1525, 0.450]}}
  - {name: back6_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.1525, 0.150]}}
  - {name: back6_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.1525, 0.450]}}
  - {name: back7_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.4575, 0.150]}}
  - {name: back7_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.4575, 0.450]}}
  - {name: back8_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.7625, 0.150]}}
  - {name: back8_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 0.7625, 0.450]}}
  - {name: back9_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 1.0675, 0.150]}}
  - {name: back9_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 1.0675, 0.450]}}
  - {name: back10_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 1.3725, 0.150]}}
  - {name: back10_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.645, 1.3725, 0.450]}}
  - {name: front1_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, -1.3725, 0.150]}}
  - {name: front1_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, -1.3725, 0.450]}}
  - {name: front2_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, -1.0675, 0.150]}}
  - {name: front2_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, -1.0675, 0.450]}}
  - {name: front3_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, -0.7625, 0.150]}}
  - {name: front3_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, -0.7625, 0.450]}}
  - {name: front4_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, -0.4575, 0.150]}}
  - {name: front4_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, -0.4575, 0.450]}}
  - {name: front5_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, -0.1525, 0.150]}}
  - {name: front5_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, -0.1525, 0.450]}}
  - {name: front6_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 0.1525, 0.150]}}
  - {name: front6_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 0.1525, 0.450]}}
  - {name: front7_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 0.4575, 0.150]}}
  - {name: front7_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 0.4575, 0.450]}}
  - {name: front8_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 0.7625, 0.150]}}
  - {name: front8_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 0.7625, 0.450]}}
  - {name: front9_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 1.0675, 0.150]}}
  - {name: front9_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 1.0675, 0.450]}}
  - {name: front10_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 1.3725, 0.150]}}
  - {name: front10_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3.0, pose: {xyz: [0.240, 1.3725, 0.450]}}
