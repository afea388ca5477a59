#pragma once
// The paper's controller ("paper"): assembly robots that keep partitioning
// the blueprint by hull vertex swap (paper III) and place what they are
// handed in demanding-mass order (Algorithm 4, paper IV), delivery robots
// that fetch the highest-mass unclaimed part of a random assembly robot
// (Algorithm 3), and the floor rules that keep the team moving (step aside,
// make way, never shut anyone in). README "What robots perceive" lists what
// each robot knows and how.

#include <memory>

#include "controller/controller.h"

namespace cobuild::controller {

/// The paper's team for a world (its controller settings, robots and map).
std::unique_ptr<Controller> MakePaperTeam(const models::World& world);

}  // namespace cobuild::controller
