# A tower of 20 blocks (0.2 x 0.2 x 0.1 m), each 3 cm further along x than
# the one below. By statics it falls when its 7th block goes on: the six
# blocks above the first then have their centre of mass 10.5 cm from the
# first's centre, beyond its 10 cm half-width. `cobuild run` flags the 7th
# placement `unstable`; `cobuild validate` names b06 as a missing dependency.
format_version: 1
name: leaning-tower
blueprint:
  types:
    block: {box: [0.2, 0.2, 0.1], mass: 1.0}
  parts:
    - {id: b00, type: block, at: [0.00, 0, 0.05]}
    - {id: b01, type: block, at: [0.03, 0, 0.15], needs: [b00]}
    - {id: b02, type: block, at: [0.06, 0, 0.25], needs: [b01]}
    - {id: b03, type: block, at: [0.09, 0, 0.35], needs: [b02]}
    - {id: b04, type: block, at: [0.12, 0, 0.45], needs: [b03]}
    - {id: b05, type: block, at: [0.15, 0, 0.55], needs: [b04]}
    - {id: b06, type: block, at: [0.18, 0, 0.65], needs: [b05]}
    - {id: b07, type: block, at: [0.21, 0, 0.75], needs: [b06]}
    - {id: b08, type: block, at: [0.24, 0, 0.85], needs: [b07]}
    - {id: b09, type: block, at: [0.27, 0, 0.95], needs: [b08]}
    - {id: b10, type: block, at: [0.30, 0, 1.05], needs: [b09]}
    - {id: b11, type: block, at: [0.33, 0, 1.15], needs: [b10]}
    - {id: b12, type: block, at: [0.36, 0, 1.25], needs: [b11]}
    - {id: b13, type: block, at: [0.39, 0, 1.35], needs: [b12]}
    - {id: b14, type: block, at: [0.42, 0, 1.45], needs: [b13]}
    - {id: b15, type: block, at: [0.45, 0, 1.55], needs: [b14]}
    - {id: b16, type: block, at: [0.48, 0, 1.65], needs: [b15]}
    - {id: b17, type: block, at: [0.51, 0, 1.75], needs: [b16]}
    - {id: b18, type: block, at: [0.54, 0, 1.85], needs: [b17]}
    - {id: b19, type: block, at: [0.57, 0, 1.95], needs: [b18]}
site: {min: [-1.5, -1.5], max: [2.0, 1.5]}
depot: [0, -4]
robots: {assembly: 1, delivery: 1, radius: 0.15, reach: 0.6}
