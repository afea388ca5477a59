# A corridor 1.0 m wide with a post in its middle and a slab 0.5 m wide
# behind it. A robot carrying the slab lengthwise passes the empty corridor
# (the disc round the widest load passes nowhere in it); beside the post the
# gaps (0.425 m) let a robot's body by, not the slab. So the post waits for
# the slab. Stuck with the post down when the floor rules asked only about
# parts within reach of the floor a placement cuts off, while `validate`
# found the order (`Run.APostThatNarrowsAWideLoadsWayWaitsForIt`).
format_version: 1
name: post_and_wide_slab
depot: [0.6, 0.0]
robots: {assembly: 1, delivery: 1, radius: 0.15, reach: 0.8}
walls:
  - {box: [7.0, 0.1, 0.6], at: [3.5, 0.55, 0.3]}
  - {box: [7.0, 0.1, 0.6], at: [3.5, -0.55, 0.3]}
  - {box: [0.1, 1.2, 0.6], at: [7.05, 0.0, 0.3]}
blueprint:
  types:
    post: {box: [0.15, 0.15, 0.6], mass: 1.0}
    slab: {box: [0.8, 0.5, 0.08], mass: 1.0}
  parts:
    - {id: p, type: post, at: [4.2, 0.0, 0.3]}
    - {id: w, type: slab, at: [5.6, 0.0, 0.04]}
