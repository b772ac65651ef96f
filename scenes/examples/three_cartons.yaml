name: three-cartons
description: >
  Three cartons stacked in a container corner, open to -x. A person takes the top one first:
  pulling a lower carton drops everything above it.
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -0.9}}
workspace: {min: [-0.5, -0.8, -0.02], max: [0.95, 0.8, 1.5]}
access: {direction: [-1, 0, 0]}
gripper: {box: {size: [0.04, 0.16, 0.10]}, speed: 0.25}
objects:
  - {name: bottom, box: {size: [0.40, 0.30, 0.30]}, mass: 4.0, pose: {xyz: [0.6, 0, 0.15]}}
  - {name: middle, box: {size: [0.40, 0.30, 0.30]}, mass: 3.0, pose: {xyz: [0.6, 0, 0.45]}}
  - {name: top,    box: {size: [0.40, 0.30, 0.30]}, mass: 2.0, pose: {xyz: [0.6, 0, 0.75]}}
planner: {cost: weighted_swept_volume, weights: [1, 1, 2, 1, 1, 1], threshold: 2.0}
