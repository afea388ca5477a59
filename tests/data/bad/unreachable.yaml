# 'island' is accessed only from 'far', and 'far' only from 'island': no chain
# of access reaches an entry part, so no robot can ever get there.
format_version: 1
types:
  block: {box: [0.2, 0.2, 0.1], mass: 1}
parts:
  - {id: door, type: block, at: [0, 0, 0.05], entry: true, access_from: []}
  - {id: island, type: block, at: [1, 0, 0.05], access_from: [far]}
  - {id: far, type: block, at: [2, 0, 0.05], access_from: [island]}
