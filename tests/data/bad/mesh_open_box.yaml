format_version: 1
name: mesh-open-box
types:
  thing: {mesh: open_box.obj, mass: 1.0}
parts:
  - {id: t, type: thing, at: [0, 0, 0], entry: true}
