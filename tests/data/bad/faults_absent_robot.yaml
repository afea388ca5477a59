# a fault for a robot the world does not have
blueprint: ../../../worlds/examples/hallway.yaml
robots: {assembly: 2, delivery: 2}
faults:
  lose_robot: [{robot: d2, t: 10}]
