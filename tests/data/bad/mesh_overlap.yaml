format_version: 1
name: mesh-overlap
types:
  cube: {mesh: ../cube.obj, scale: 0.2, mass: 1.0}
parts:
  - {id: a, type: cube, at: [0, 0, 0.1], entry: true}
  - {id: b, type: cube, at: [0.15, 0, 0.1], entry: true}
