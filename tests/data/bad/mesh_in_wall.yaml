format_version: 1
name: mesh-in-wall
blueprint:
  types:
    cube: {mesh: ../cube.obj, scale: 0.2, mass: 1.0}
  parts:
    - {id: a, type: cube, at: [0, 0, 0.1], entry: true}
walls:
  - {box: [0.1, 2.0, 0.6], at: [0.13, 0, 0.3]}
site: {min: [-1, -1], max: [1, 1]}
depot: [-2, 0]
