# Paper Fig. 3a / Fig. 4a: the RobLog container, four cartons in two rows.
# 0, 1: large cartons against the back wall; 3, 2: smaller cartons in front of 0 and 1.
name: logistics-scene-1
description: >
  Four cartons in a shipping container open to -x: two large ones (0 left, 1 right) against the
  back wall, a smaller one in front of each (3 before 0, 2 before 1). A person takes the front
  cartons 2 and 3 first: the gripper can only reach a back carton's face, and pull it out, through
  the carton standing in front of it.
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -1.2}}
  - {name: left_wall, plane: {normal: [0, 1, 0], offset: -0.7}}
  - {name: right_wall, plane: {normal: [0, -1, 0], offset: -0.7}}
workspace: {min: [-0.6, -0.7, -0.02], max: [1.25, 0.7, 2.0]}
access: {direction: [-1, 0, 0]}
gripper: {box: {size: [0.04, 0.16, 0.10]}, speed: 0.25}
objects:
  - {name: "0", box: {size: [0.40, 0.40, 0.45]}, mass: 6.0, pose: {xyz: [0.95, -0.22, 0.225]}}
  - {name: "1", box: {size: [0.40, 0.40, 0.45]}, mass: 6.0, pose: {xyz: [0.95, 0.22, 0.225]}}
  - {name: "2", box: {size: [0.30, 0.30, 0.25]}, mass: 2.5, pose: {xyz: [0.55, 0.22, 0.125]}}
  - {name: "3", box: {size: [0.30, 0.30, 0.25]}, mass: 2.5, pose: {xyz: [0.55, -0.22, 0.125]}}
planner: {cost: weighted_swept_volume, weights: [1, 1, 2, 1, 1, 1], threshold: 2.0}
