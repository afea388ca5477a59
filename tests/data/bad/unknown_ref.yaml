format_version: 1
types:
  block: {box: [0.2, 0.2, 0.1], mass: 1}
parts:
  - {id: b0, type: block, at: [0, 0, 0.05], entry: true, access_from: [b9]}
