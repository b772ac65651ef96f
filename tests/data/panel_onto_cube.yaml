# Two piles that a removal joins (tests/apps/cli/plan_run_test.cc): a 0.5 m panel leaning at
# 15° on a box's top edge, and a 10 cm cube 14 cm beside the box on its far side from the panel,
# so that it is a pile of its own. Pulled out, the box leaves the panel to fall flat across its
# place, onto the cube: the piles were not independent after all, and `--piles` must plan the
# scene whole.
name: panel-onto-cube
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -1.0}}
workspace: {min: [-0.6, -0.8, -0.02], max: [1.05, 0.8, 1.5]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: box, box: {size: [0.4, 0.3, 0.3]}, mass: 4, pose: {xyz: [0.6, 0, 0.15]}}
  - {name: panel, box: {size: [0.3, 0.02, 0.5]}, mass: 1, pose: {xyz: [0.6, 0.1754, 0.2441], rpy_deg: [15, 0, 0]}}
  - {name: cube, box: {size: [0.1, 0.1, 0.1]}, mass: 0.5, pose: {xyz: [0.6, -0.34, 0.05]}}
