# Paper Fig. 3b / Fig. 4b: goods that support each other.
# 0, 2: bottom cartons side by side; 1: a carton bridging both; 3: a flat carton leaning on 2.
name: logistics-scene-2
description: >
  Four cartons in a shipping container open to -x that hold each other up: 0 and 2 stand side by
  side on the floor, 1 lies across both of them, and 3, a flat carton, leans at 10° against
  2's outer top edge. Taking 0 or 2 drops 1 (and taking 2 drops 3). A person takes the leaning 3
  and the bridging 1 first, which rest on the others and carry nothing, then the bottom two.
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
  # Leaning on 2's top outer edge (y 0.31, z 0.3) at 10°, its inner bottom edge on the floor:
  # centre z = (t/2) sin 10° + (h/2) cos 10°, inner face through the edge (t 0.08, h 0.45).
  # It reaches 5 cm further forward than 2, so that its own front face can be reached.
  - {name: "3", box: {size: [0.30, 0.08, 0.45]}, mass: 1.0, pose: {xyz: [0.8, 0.3632, 0.2285], rpy_deg: [10, 0, 0]}}
planner: {cost: weighted_swept_volume, weights: [1, 1, 2, 1, 1, 1], threshold: 2.0}
