# A pergola in a corridor 1.8 m wide: two rows of seven posts 0.6 m apart,
# beams along each row from post to post, and cross beams 1.2 m long on
# the beams above the lane between the rows (above the robots: they pass
# under). The beams wall the corridor into a lane 0.8 m wide between the
# rows and two of 0.3 m beside them; a robot carrying a cross beam fits the
# lane only with the beam along it, and turns it only where there is room.
# A part is loaded, and taken, at a heading where it meets nothing, and no
# part goes down into a load a delivery robot carries.
format_version: 1
name: pergola
site: {min: [-0.3, -0.3], max: [3.9, 1.3]}
depot: [-2, 0.5]
robots: {assembly: 3, delivery: 3, radius: 0.12, reach: 0.8}
walls:
  - {box: [7.6, 0.1, 0.6], at: [1.3, -0.45, 0.3]}
  - {box: [7.6, 0.1, 0.6], at: [1.3, 1.45, 0.3]}
blueprint:
  types:
    post: {box: [0.2, 0.2, 0.5], mass: 1.0}
    beam: {box: [0.6, 0.2, 0.1], mass: 1.0}
    cbeam: {box: [0.2, 1.2, 0.1], mass: 1.0}
  parts:
    - {id: p0_0, type: post, at: [0, 0, 0.25]}
    - {id: p0_1, type: post, at: [0, 1, 0.25]}
    - {id: p1_0, type: post, at: [0.6, 0, 0.25]}
    - {id: p1_1, type: post, at: [0.6, 1, 0.25]}
    - {id: p2_0, type: post, at: [1.2, 0, 0.25]}
    - {id: p2_1, type: post, at: [1.2, 1, 0.25]}
    - {id: p3_0, type: post, at: [1.8, 0, 0.25]}
    - {id: p3_1, type: post, at: [1.8, 1, 0.25]}
    - {id: p4_0, type: post, at: [2.4, 0, 0.25]}
    - {id: p4_1, type: post, at: [2.4, 1, 0.25]}
    - {id: p5_0, type: post, at: [3, 0, 0.25]}
    - {id: p5_1, type: post, at: [3, 1, 0.25]}
    - {id: p6_0, type: post, at: [3.6, 0, 0.25]}
    - {id: p6_1, type: post, at: [3.6, 1, 0.25]}
    - {id: b0_0, type: beam, at: [0.3, 0, 0.55], needs: [p0_0, p1_0]}
    - {id: b0_1, type: beam, at: [0.3, 1, 0.55], needs: [p0_1, p1_1]}
    - {id: b1_0, type: beam, at: [0.9, 0, 0.55], needs: [p1_0, p2_0]}
    - {id: b1_1, type: beam, at: [0.9, 1, 0.55], needs: [p1_1, p2_1]}
    - {id: b2_0, type: beam, at: [1.5, 0, 0.55], needs: [p2_0, p3_0]}
    - {id: b2_1, type: beam, at: [1.5, 1, 0.55], needs: [p2_1, p3_1]}
    - {id: b3_0, type: beam, at: [2.1, 0, 0.55], needs: [p3_0, p4_0]}
    - {id: b3_1, type: beam, at: [2.1, 1, 0.55], needs: [p3_1, p4_1]}
    - {id: b4_0, type: beam, at: [2.7, 0, 0.55], needs: [p4_0, p5_0]}
    - {id: b4_1, type: beam, at: [2.7, 1, 0.55], needs: [p4_1, p5_1]}
    - {id: b5_0, type: beam, at: [3.3, 0, 0.55], needs: [p5_0, p6_0]}
    - {id: b5_1, type: beam, at: [3.3, 1, 0.55], needs: [p5_1, p6_1]}
    - {id: c1, type: cbeam, at: [0.6, 0.5, 0.65], needs: [b0_0, b1_0, b0_1, b1_1]}
    - {id: c2, type: cbeam, at: [1.2, 0.5, 0.65], needs: [b1_0, b2_0, b1_1, b2_1]}
    - {id: c3, type: cbeam, at: [1.8, 0.5, 0.65], needs: [b2_0, b3_0, b2_1, b3_1]}
    - {id: c4, type: cbeam, at: [2.4, 0.5, 0.65], needs: [b3_0, b4_0, b3_1, b4_1]}
    - {id: c5, type: cbeam, at: [3, 0.5, 0.65], needs: [b4_0, b5_0, b4_1, b5_1]}
