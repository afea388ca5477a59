# An enclosure turned 45 degrees with its door beside the depot, a tower and
# a posts-and-beam frame inside (a random layout of bench/random_worlds.py's
# kind). With 2 assembly and 1 delivery robot, seed 2, the beam's carrier
# stopped in the door with an assembly robot under the beam's end (loads pass
# over robots), and its planner, which keeps loads clear of robots, found the
# start not clear and turned the beam without testing the turn: 90 degrees
# through the door post's end. The engine refused that drive 588 times and
# the run stopped stuck (`Run.ABeamHeldOverARobotTurnsClearOfTheDoorPost`).
format_version: 1
name: beam_by_a_door
depot: [-2.810, 0.547]
robots: {assembly: 2, delivery: 1, radius: 0.12, reach: 0.80}
walls:
  - {box: [7.973, 0.100, 0.500], at: [2.8190, 1.6876, 0.250], rot: [0, 0, 45.00]}
  - {box: [7.973, 0.100, 0.500], at: [-1.6687, 6.1754, 0.250], rot: [0, 0, 45.00]}
  - {box: [0.100, 6.347, 0.500], at: [3.3941, 6.7505, 0.250], rot: [0, 0, 45.00]}
  - {box: [0.100, 2.773, 0.500], at: [-0.9803, -0.1511, 0.250], rot: [0, 0, 45.00]}
  - {box: [0.100, 2.773, 0.500], at: [-3.5074, 2.3761, 0.250], rot: [0, 0, 45.00]}
blueprint:
  types:
    block: {box: [0.2, 0.2, 0.1], mass: 1.0}
    post: {box: [0.15, 0.15, 0.6], mass: 1.0}
    beam: {box: [0.95, 0.15, 0.1], mass: 1.5}
    slab: {box: [0.7, 0.4, 0.08], mass: 1.0}
  parts:
    - {id: t0_0, type: block, at: [2.3857, 5.0251, 0.050], rot: [0, 0, 121.33]}
    - {id: t0_1, type: block, at: [2.3857, 5.0251, 0.150], rot: [0, 0, 121.33], needs: [t0_0]}
    - {id: t0_2, type: block, at: [2.3857, 5.0251, 0.250], rot: [0, 0, 121.33], needs: [t0_1]}
    - {id: f1_0, type: post, at: [-0.4367, 3.1962, 0.300], rot: [0, 0, 62.37]}
    - {id: f1_2, type: post, at: [-0.0656, 3.9049, 0.300], rot: [0, 0, 62.37]}
    - {id: f1_b, type: beam, at: [-0.2512, 3.5505, 0.650], rot: [0, 0, 62.37], needs: [f1_0, f1_2]}
