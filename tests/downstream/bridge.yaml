# A plank across two posts. tests/downstream/check.sh removes the right post
# (a support the plank needs): the plank falls, and its stability test fails
# naming it.
format_version: 1
name: bridge
blueprint:
  types:
    post: {box: [0.1, 0.1, 0.3], mass: 1.0}
    plank: {box: [1.0, 0.2, 0.05], mass: 2.0}
  parts:
    - {id: left, type: post, at: [-0.45, 0, 0.15]}
    - {id: right, type: post, at: [0.45, 0, 0.15]}
    - {id: plank, type: plank, at: [0, 0, 0.325], needs: [left, right]}
site: {min: [-1.5, -1.5], max: [1.5, 1.5]}
depot: [0, -4]
robots: {assembly: 2, delivery: 1, radius: 0.15, reach: 0.6}
