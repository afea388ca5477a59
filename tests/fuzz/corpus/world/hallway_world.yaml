# The five-tile hallway of hallway.yaml as a world, walled
# on three sides, with the depot at its mouth.
format_version: 1
name: hallway-world
blueprint: hallway.yaml
seed: 1
site: {min: [-0.3, -0.8], max: [1.5, 0.8]}
depot: [-2.0, 0.0]
walls:
  - {box: [2.3, 0.05, 0.5], at: [0.85, -0.85, 0.25]}
  - {box: [2.3, 0.05, 0.5], at: [0.85, 0.85, 0.25]}
  - {box: [0.05, 1.75, 0.5], at: [2.0, 0, 0.25]}
robots: {assembly: 2, delivery: 2, radius: 0.12, speed: 0.5, place_time: 4.0, load_time: 1.0, reach: 0.6, comm_radius: 3.0}
controller: {ordering: mass, gamma: 0, partition_space: floor}
physics: {dt: 0.004166667, settle: 0.5, tol_position: 0.002, tol_angle_deg: 1.0}
