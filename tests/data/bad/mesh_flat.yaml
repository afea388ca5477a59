format_version: 1
name: mesh-flat
types:
  thing: {mesh: flat.obj, mass: 1.0}
parts:
  - {id: t, type: thing, at: [0, 0, 0], entry: true}
