# Two mistakes a user makes: a negative mass and a typo in a key (which also leaves `mass` missing).
name: bad
workspace: {min: [-1, -1, -0.1], max: [1, 1, 2]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: -1, pose: {xyz: [0, 0, 0.1]}}
  - {name: b, box: {size: [0.2, 0.2, 0.2]}, mas: 1, pose: {xyz: [0, 0, 0.1]}}
