# The hallway world with faults (README "Faults"): an assembly robot stops
# for good at 5 s, a delivery robot at 20 s, and the radio loses one message
# in five and delivers the rest 0.3 s late. The other two robots build what
# the lost ones leave room for: with seed 1, d1 stops where h0 goes, and the
# run ends stuck at 4 of 5 parts, saying so.
format_version: 1
name: faulty-hallway
blueprint: ../../../worlds/examples/hallway.yaml
seed: 1
site: {min: [-0.3, -0.8], max: [1.5, 0.8]}
depot: [-2.0, 0.0]
walls:
  - {box: [2.3, 0.05, 0.5], at: [0.85, -0.85, 0.25]}
  - {box: [2.3, 0.05, 0.5], at: [0.85, 0.85, 0.25]}
  - {box: [0.05, 1.75, 0.5], at: [2.0, 0, 0.25]}
robots: {assembly: 2, delivery: 2, radius: 0.12, reach: 0.6, comm_radius: 3.0}
faults:
  lose_robot:
    - {robot: a0, t: 5}
    - {robot: d1, t: 20}
  message_loss: 0.2
  message_delay: 0.3
