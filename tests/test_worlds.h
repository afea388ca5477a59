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

// A plank (1.0 x 0.4 m) to be built in a room that only a corridor of
// `width` metres leads into, from a depot on the other side. The robots
// (radius 0.1 m) fit the corridor empty when it is wider than about 0.3 m;
// carrying the plank, only lengthwise, when it is wider than its 0.4 m
// width and the planner's clearance.
inline models::World Corridor(double width) {
  const std::string h = std::to_string(0.5 * width + 0.05);  // wall centres
  const std::string side = std::to_string(0.5 * (1.5 - 0.5 * width));  // room wall pieces beside the opening
  const std::string side_at = std::to_string(0.5 * width + 0.5 * (1.5 - 0.5 * width));
  return models::LoadWorldText(R"(name: corridor
blueprint:
  types:
    plank: {box: [1.0, 0.4, 0.05], mass: 2.0}
  parts:
    - {id: plank, type: plank, at: [2.5, 0, 0.025], rot: [0, 0, 90]}
site: {min: [1.3, -1.3], max: [3.7, 1.3]}
depot: [-3, 0]
robots: {assembly: 1, delivery: 1, radius: 0.1, reach: 0.6}
walls:
  - {box: [2.0, 0.1, 0.6], at: [0, )" + h + R"(, 0.3]}
  - {box: [2.0, 0.1, 0.6], at: [0, -)" + h + R"(, 0.3]}
  - {box: [0.1, )" + std::to_string(2 * std::stod(side)) + R"(, 0.6], at: [1.05, )" + side_at + R"(, 0.3]}
  - {box: [0.1, )" + std::to_string(2 * std::stod(side)) + R"(, 0.6], at: [1.05, -)" + side_at + R"(, 0.3]}
  - {box: [3.0, 0.1, 0.6], at: [2.5, 1.55, 0.3]}
  - {box: [3.0, 0.1, 0.6], at: [2.5, -1.55, 0.3]}
  - {box: [0.1, 3.2, 0.6], at: [4.05, 0, 0.3]}
)",
                               "corridor.yaml", ".");
}

}  // namespace cobuild::testing_worlds
