# Part b (line 8) never closes its mapping: the error points at its brace.
format_version: 1
name: flow
types:
  block: {box: [0.2, 0.2, 0.2], mass: 1.0}
parts:
  - {id: a, type: block, at: [0, 0, 0.1], entry: true}
  - {id: b, type: block, at: [0.2, 0, 0.1], entry: true
  - {id: c, type: block, at: [0.4, 0, 0.1], entry: true}
  - {id: d, type: block, at: [0.6, 0, 0.1], entry: true}
