#pragma once

#include <cstdint>

#include "models/blueprint.h"

namespace cobuild::worlds {

/// A floor of nx x ny stacks of `layers` blocks (0.1 m cubes). Each block
/// needs the one under it; Gr links floor neighbours of the same layer
/// symmetrically (4-neighbourhood) and the x = 0 column is the entry.
/// nx * ny * layers parts; used by tests and benchmarks.
models::BlueprintSpec StackGrid(int nx, int ny, int layers);

/// A hallway of n floor tiles: tile 0 is the entry, tile i is accessed from
/// tiles i-1 and i+1. Built right, it goes from the far end outward.
models::BlueprintSpec Hallway(int n);

/// A hallway of `hall` tiles (tile 0 the entry) that opens into a dead-end
/// room of w x h tiles with 4-neighbour access inside.
models::BlueprintSpec DeadEndRoom(int hall, int w, int h);

/// A corridor of n tiles curling inward in a square spiral: the entry is the
/// outer end; each tile is accessed from its two neighbours along the spiral.
models::BlueprintSpec Spiral(int n);

/// A random layered blueprint on a width x depth grid with `layers` layers:
/// each part above the ground needs 1-3 random parts of the layer below
/// within one cell (a DAG by construction); Gr is the symmetric 4-neighbour
/// grid inside each layer, plus each part accessed from the one below it;
/// the parts of column x = 0 are entries. Always buildable.
models::BlueprintSpec RandomLayered(std::uint64_t seed, int width, int depth, int layers);

}  // namespace cobuild::worlds
