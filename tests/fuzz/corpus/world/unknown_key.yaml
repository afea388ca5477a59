format_version: 1
types:
  block:
    box: [0.2, 0.2, 0.1]
    mass: 1.0
    colour: [1, 0, 0]
parts:
  - {id: a, type: block, at: [0, 0, 0.05]}
