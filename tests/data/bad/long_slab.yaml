# A slab 999 m long (inside the 1000 m shape limit): robots carry parts of at most 10 m.
format_version: 1
name: wide
types:
  slab: {box: [999, 0.1, 0.1], mass: 1.0}
parts:
  - {id: a, type: slab, at: [0, 0, 0.05], entry: true}
  - {id: b, type: slab, at: [0, 3, 0.05], entry: true}
