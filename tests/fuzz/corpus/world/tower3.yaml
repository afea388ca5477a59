format_version: 1
name: tower-3
types:
  block:
    box: [0.2, 0.2, 0.1]
    mass: 1.0
    color: [0.8, 0.5, 0.2]
parts:
  - {id: b0, type: block, at: [0, 0, 0.05], entry: true}
  - {id: b1, type: block, at: [0, 0, 0.15], needs: [b0], entry: true}
  - {id: b2, type: block, at: [0, 0, 0.25], needs: [b1], entry: true}
