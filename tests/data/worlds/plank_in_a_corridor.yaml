# A plank (0.9 x 0.3 m) across two blocks 0.8 m apart and a block on it,
# two more blocks beside them, in a corridor 1.8 m wide closed at its far
# end. The disc that holds the plank at any heading is 1.03 m wide: once
# the blocks at x = 0.4 stand, it passes neither beside nor between them,
# so judged by that disc, the block under the plank's near end could never
# go down after the other one. A robot carrying the plank lengthwise fits
# through the 0.45 m beside the blocks, and the floor rules ask that robot.
format_version: 1
name: plank-in-a-corridor
site: {min: [0, 0], max: [2, 1.2]}
depot: [-2, 0.6]
robots: {assembly: 3, delivery: 3, radius: 0.12, reach: 0.8}
walls:
  - {box: [5, 0.1, 0.6], at: [0.5, -0.35, 0.3]}
  - {box: [5, 0.1, 0.6], at: [0.5, 1.55, 0.3]}
  - {box: [0.1, 1.9, 0.6], at: [3.05, 0.6, 0.3]}
blueprint:
  types:
    block: {box: [0.3, 0.3, 0.2], mass: 1.0}
    plank: {box: [0.9, 0.3, 0.05], mass: 1.0}
  parts:
    - {id: near, type: block, at: [0.4, 0.3, 0.1]}
    - {id: far, type: block, at: [1.2, 0.3, 0.1]}
    - {id: plank, type: plank, at: [0.8, 0.3, 0.225], needs: [near, far]}
    - {id: top, type: block, at: [0.8, 0.3, 0.35], needs: [plank]}
    - {id: beside, type: block, at: [0.4, 0.9, 0.1]}
    - {id: corner, type: block, at: [1.6, 0.9, 0.1]}
