# Toor. The tile in the doorway closes room 2, so the
# reachability graph says: room 2 first, the doorway last.
format_version: 1
name: two-rooms
blueprint:
 "types:
    tile: {box: [0.3, 0.3, 0.05], mass: 0.5}
  parts:
    - {id: r1a, type: tile, at: [0.5, 0.0, 0.025], entry: true, access_from: [r1b]}
    - {id: r1b, type: tile, at: [1.2, 0.5, 0.025], entry: true, access_from: [r1a, door]}
    - {id: door, type: tile, at: [2.1, 0.6, 0.025], entry: true, access_from: [r1b, r2a, r2b]}
    - {id: r2a, type: tile, at: [3.0, 0.3, 0.025], access_from: [door, r2b]}
    - {id: r2b, type: tile, at: [3.6, -0.4, 0.025], access_from: [r2a, door]}
site: {min: [-0.2, -1.0], max: [4.3, 1.0]}
depot: [-1.5, 0.0]
walls:
  - {box: [4.6, 0.05, 0.5], at: [2.1, -1.05, 0.25]}
  - {box: [4.6, 0.05, 0.5], at: [2.1, 1.05, 0.25]}
  - {box: [0.05, 2.15, 0.5], at: [4.4, 0.0, 0.25]}
  - {box: [0.05, 1.2, 0.5], at: [2.1, -0.45, 0.25]}
robots: {assembly: 2, d needs: [b0], entry: tr2}
