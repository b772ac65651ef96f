# Paper Fig. 3b / Fig. 4b: goods that support each other.
# 0, 2: bottom cartons side by side; 1: a carton bridging both; 3: a carton on top of 1.
name: logistics-scene-2
description: >
  Four cartons in a shipping container open to -x that hold each other up: 0 and 2 stand side by
  side on the floor with a 2 cm gap, 1 lies across both of them, and 3 sits on 1. Taking 0 or 2
  tips 1 (and 3 with it) into the gap; pulling 1 out drags 3 along. A person takes 3 first, then
  1, then the bottom two.
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -1.15}}
  - {name: left_wall, plane: {normal: [0, 1, 0], offset: -0.7}}
  - {name: right_wall, plane: {normal: [0, -1, 0], offset: -0.7}}
workspace: {min: [-0.6, -0.7, -0.02], max: [1.2, 0.7, 2.0]}
access: {direction: [-1, 0, 0]}
gripper: {box: {size: [0.04, 0.16, 0.10]}, speed: 0.25}
objects:
  - {name: "0", box: {size: [0.40, 0.30, 0.30]}, mass: 4.0, pose: {xyz: [0.9, -0.16, 0.15]}}
  # 3 kg across the 2 cm gap between 0 and 2, half on each.
  - {name: "1", box: {size: [0.40, 0.40, 0.30]}, mass: 3.0, pose: {xyz: [0.9, 0.0, 0.45]}}
  - {name: "2", box: {size: [0.40, 0.30, 0.30]}, mass: 4.0, pose: {xyz: [0.9, 0.16, 0.15]}}
  # On top of 1, over the gap: it rides on 1, which rides on both 0 and 2.
  - {name: "3", box: {size: [0.30, 0.25, 0.20]}, mass: 1.5, pose: {xyz: [0.9, 0.0, 0.7]}}
planner: {cost: weighted_swept_volume, weights: [1, 1, 2, 1, 1, 1], threshold: 2.0}
