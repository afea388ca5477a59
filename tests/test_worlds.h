#pragma once
// Worlds that tests of several modules share.

#include <string>

#include "models/load.h"

namespace cobuild::testing_worlds {

// A 6 m x 2 m room: depot at the left, a part to place at the right.
inline models::World Room(const std::string& walls, const std::string& extra_parts = "") {
  return models::LoadWorldText(R"(blueprint:
  types:
    b: {box: [0.2, 0.2, 0.2], mass: 1.0}
    crate: {box: [0.4, 0.4, 0.4], mass: 5.0}
  parts:
    - {id: goal, type: b, at: [5.5, 0, 0.1]}
)" + extra_parts + R"(
site: {min: [0, -1], max: [6, 1]}
depot: [0.3, 0]
robots: {radius: 0.15, reach: 0.5}
walls:
  - {box: [6, 0.1, 1], at: [3, -1.05, 0.5]}
  - {box: [6, 0.1, 1], at: [3, 1.05, 0.5]}
  - {box: [0.1, 2.2, 1], at: [-0.05, 0, 0.5]}
  - {box: [0.1, 2.2, 1], at: [6.05, 0, 0.5]}
)" + walls,
                               "room.yaml", ".");
}

}  // namespace cobuild::testing_worlds
