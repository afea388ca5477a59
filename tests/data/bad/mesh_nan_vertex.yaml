format_version: 1
name: mesh-nan-vertex
types:
  thing: {mesh: nan_vertex.obj, mass: 1.0}
parts:
  - {id: t, type: thing, at: [0, 0, 0], entry: true}
