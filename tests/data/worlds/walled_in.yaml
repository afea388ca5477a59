# A part enclosed by four walls with no door: validate says it is unreachable,
# and a run must stop with it unplaced, never drive through the walls.
format_version: 1
name: walled-in
blueprint:
  types:
    block: {box: [0.2, 0.2, 0.2], mass: 1.0}
  parts:
    - {id: free0, type: block, at: [0.5, 0.5, 0.1], entry: true}
    - {id: free1, type: block, at: [0.5, 1.5, 0.1], entry: true}
    - {id: boxed, type: block, at: [3.0, 1.0, 0.1], entry: true}
site: {min: [0, 0], max: [4, 2]}
depot: [-1.5, 1]
walls:
  - {box: [1.2, 0.1, 0.6], at: [3.0, 0.4, 0.3]}
  - {box: [1.2, 0.1, 0.6], at: [3.0, 1.6, 0.3]}
  - {box: [0.1, 1.3, 0.6], at: [2.4, 1.0, 0.3]}
  - {box: [0.1, 1.3, 0.6], at: [3.6, 1.0, 0.3]}
