# The cradle world with its mesh wound inward (tests/data/bad/inward_cradle.obj):
# repaired on loading, it simulates as the cradle does.
# A block in the notch of a concave mesh (tests/data/cradle.obj): simulated as
# HACD's convex pieces, the block rests on the notch's floor; as the mesh's
# convex hull, the block would be inside the hull and pushed out.
format_version: 1
name: inward-cradle
blueprint:
  types:
    cradle: {mesh: ../bad/inward_cradle.obj, mass: 2.0}
    block: {box: [0.08, 0.15, 0.08], mass: 0.5}
  parts:
    - {id: c, type: cradle, at: [0, 0, 0], entry: true}
    - {id: b, type: block, at: [0, 0, 0.14], needs: [c], entry: true}
site: {min: [-0.5, -0.5], max: [0.5, 0.5]}
depot: [-2.0, 0.0]
robots: {assembly: 1, delivery: 1}
