# cobuild run baseline: `cobuild run WORLD --baseline THIS_FILE` compares a run with it
kind: run
level: strict   # strict: also each robot's placement order and the final positions
world: "bridge"
assembly: 2
delivery: 1
seed: 1
controller: "paper"
ordering: "mass"
physics: true
complete: true
placed: 3
parts: 3
violations: []
order:
  a0: ["right", "plank"]
  a1: ["left"]
final_position_tolerance_m: 0.001000
final_positions:
  "left": [-0.449976, -0.000018, 0.150001]
  "plank": [0.000047, -0.000051, 0.325003]
  "right": [0.450025, -0.000013, 0.150001]
