# A hallway 0.5 m wide built of 0.4 m blocks: an empty robot (0.3 m) fits, a
# robot carrying a block does not at any heading (0.4 m and the planner's
# clearances: 4 cm, and half a cell's diagonal for the grid). validate and
# run agree.
format_version: 1
name: narrow-hallway
blueprint:
  types:
    block: {box: [0.4, 0.4, 0.2], mass: 1.0}
  parts:
    - {id: h0, type: block, at: [0.5, 0, 0.1], access_from: [h1]}
    - {id: h1, type: block, at: [1.0, 0, 0.1], access_from: [h2]}
    - {id: h2, type: block, at: [1.5, 0, 0.1], access_from: [h3]}
    - {id: h3, type: block, at: [2.0, 0, 0.1], entry: true}
site: {min: [0, -0.25], max: [2.5, 0.25]}
depot: [3.5, 0]
walls:
  - {box: [2.6, 0.1, 0.6], at: [1.2, -0.3, 0.3]}
  - {box: [2.6, 0.1, 0.6], at: [1.2, 0.3, 0.3]}
  - {box: [0.1, 0.7, 0.6], at: [-0.15, 0, 0.3]}
