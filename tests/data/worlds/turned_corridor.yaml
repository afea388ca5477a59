# A corridor 1.3 m wide turned 25 degrees off the axes, closed at its far
# end, with two posts-and-beam frames across it and a slab between them and
# one before them, every part turned with the corridor. The walls' bounding
# boxes (6.4 by 3.0 m each) fill the corridor: the floor is their shadows,
# the strips they stand on. Unreachable at the first part, and every run
# stuck, when the floor planner took walls and parts for their bounding
# boxes (`Run.ACorridorTurnedOffTheAxesIsTheCorridorItIs`).
format_version: 1
name: turned_corridor
depot: [0.544, 0.254]
robots: {assembly: 1, delivery: 1, radius: 0.15, reach: 0.6}
walls:
  - {box: [7.0, 0.1, 0.6], at: [2.876, 2.114, 0.3], rot: [0, 0, 25.0]}
  - {box: [7.0, 0.1, 0.6], at: [3.468, 0.845, 0.3], rot: [0, 0, 25.0]}
  - {box: [0.1, 1.50, 0.6], at: [6.389, 2.979, 0.3], rot: [0, 0, 25.0]}
blueprint:
  types:
    post: {box: [0.15, 0.15, 0.6], mass: 1.0}
    beam: {box: [0.900, 0.15, 0.1], mass: 1.5}
    slab: {box: [0.8, 0.3, 0.08], mass: 1.0}
  parts:
    - {id: p0, type: post, at: [5.4923, 2.8921, 0.3], rot: [0, 0, 25.0]}
    - {id: p1, type: post, at: [5.7459, 2.3483, 0.3], rot: [0, 0, 25.0]}
    - {id: b0, type: beam, at: [5.6191, 2.6202, 0.65], rot: [0, 0, 115.0], needs: [p0, p1]}
    - {id: p2, type: post, at: [4.4048, 2.3850, 0.3], rot: [0, 0, 25.0]}
    - {id: p3, type: post, at: [4.6583, 1.8412, 0.3], rot: [0, 0, 25.0]}
    - {id: b1, type: beam, at: [4.5315, 2.1131, 0.65], rot: [0, 0, 115.0], needs: [p2, p3]}
    - {id: s0, type: slab, at: [5.0753, 2.3667, 0.04], rot: [0, 0, 25.0]}
    - {id: s1, type: slab, at: [3.8065, 1.7750, 0.04], rot: [0, 0, 25.0]}
