format_version: 1
name: below-ground
types:
  cube: {mesh: ../cube.obj, scale: 0.2, mass: 1.0}
parts:
  - {id: a, type: cube, at: [0, 0, 0.1], entry: true}
  - {id: sunk, type: cube, at: [0.5, 0, 0.05], rot: [0, 0, 30], entry: true}
