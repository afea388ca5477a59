# Two beams that each reach past the centre of the post they share: they
# fill the same 0.2 m of space above it.
format_version: 1
types:
  post: {box: [0.2, 0.2, 0.5], mass: 1}
  beam: {box: [1.2, 0.2, 0.1], mass: 1}
parts:
  - {id: p0, type: post, at: [0, 0, 0.25]}
  - {id: p1, type: post, at: [1, 0, 0.25]}
  - {id: p2, type: post, at: [2, 0, 0.25]}
  - {id: b0, type: beam, at: [0.5, 0, 0.55], needs: [p0, p1]}
  - {id: b1, type: beam, at: [1.5, 0, 0.55], needs: [p1, p2]}
