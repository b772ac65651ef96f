# 0: a cereal box standing at the back; 1: a cereal box tipped against it; 2, 3: cans beside
# them, one standing, one lying.
name: supermarket-tipped
description: >
  A shelf board open to -x with a back panel; what falls off the board is lost. A cereal box
  (7 x 19 x 28 cm) stands against the back panel; a second one has tipped 20° backwards and leans on it,
  resting on its rear bottom edge with its rear top edge against the standing box's front. Two cans,
  one standing, one lying, are to the sides. A person takes the leaning box first: taking the
  standing one lets it fall, and the way to the standing one's front is through it. The cans can
  go at any time.
environment:
  - {name: board, box: {size: [0.5, 1.2, 0.04]}, pose: {xyz: [0.45, 0, 0.98]}}
  - {name: back_panel, box: {size: [0.04, 1.2, 0.8]}, pose: {xyz: [0.72, 0, 1.36]}}
workspace: {min: [-0.6, -0.6, 0.9], max: [0.75, 0.6, 1.76]}
access: {direction: [-1, 0, 0]}
gripper: {box: {size: [0.04, 0.16, 0.10]}, speed: 0.25}
objects:
  - {name: standing, box: {size: [0.07, 0.19, 0.28]}, mass: 0.5, pose: {xyz: [0.6645, 0.0, 1.14]}}
  # Pitched 20° (top towards +x) about its rear bottom edge at x 0.5339 on the board (z 1.00):
  # centre = edge + R·(−0.035, 0, 0.14); its rear top edge meets the standing box's front
  # (x 0.6295) at z 1.263. Its centre of mass is 1.5 cm beyond the edge, towards the standing box,
  # which stands 1 mm from the back panel: regularised friction lets a pushed box creep.
  - {name: leaning, box: {size: [0.07, 0.19, 0.28]}, mass: 0.5, pose: {xyz: [0.5489, 0.0, 1.1435], rpy_deg: [0, 20, 0]}}
  - {name: can, cylinder: {radius: 0.033, length: 0.115}, mass: 0.35, pose: {xyz: [0.45, 0.25, 1.0575]}}
  # Tipped over too: its axis along the shelf, resting on the board at its radius.
  - {name: lying_can, cylinder: {radius: 0.033, length: 0.115}, mass: 0.35, pose: {xyz: [0.40, -0.25, 1.033], rpy_deg: [90, 0, 0]}}
planner: {cost: weighted_swept_volume, weights: [1, 1, 2, 1, 1, 1], threshold: 2.0}
drops: {floor: 0}  # what falls off the board lands on the shop floor
