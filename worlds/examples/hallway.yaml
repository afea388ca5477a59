# A hallway of five floor tiles h0..h4; robots come in at h0 only. A robot
# standing on a tile reaches its neighbours, so a tile placed too early shuts
# the ones behind it in: the build must go from the far end h4 outward.
format_version: 1
name: hallway-5
types:
  tile:
    box: [0.3, 0.3, 0.05]
    mass: 0.5
parts:
  - {id: h0, type: tile, at: [0.0, 0, 0.025], entry: true, access_from: [h1]}
  - {id: h1, type: tile, at: [0.3, 0, 0.025], access_from: [h0, h2]}
  - {id: h2, type: tile, at: [0.6, 0, 0.025], access_from: [h1, h3]}
  - {id: h3, type: tile, at: [0.9, 0, 0.025], access_from: [h2, h4]}
  - {id: h4, type: tile, at: [1.2, 0, 0.025], access_from: [h3]}
