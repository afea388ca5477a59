format_version: 1
name: mesh-zero-volume
types:
  thing: {mesh: zero_volume.obj, mass: 1.0}
parts:
  - {id: t, type: thing, at: [0, 0, 0], entry: true}
