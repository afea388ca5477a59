# Two parts 20 km apart (inside the 10 km coordinate limit): the floor grid would need
# 1.6e11 cells; refused before anything is allocated.
format_version: 1
name: far
types:
  block: {box: [0.2, 0.2, 0.2], mass: 1.0}
parts:
  - {id: a, type: block, at: [-9999, -9999, 0.1], entry: true}
  - {id: b, type: block, at: [9999, 9999, 0.1], entry: true}
