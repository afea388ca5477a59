#pragma once
// The centralized baseline ("centralized"): one omniscient scheduler that
// sees the whole team, assigns each free delivery robot the placeable part
// of highest demanding mass and the free assembly robot nearest to it, and
// plans every drive on the same floor, on the same engine and referee as
// the paper's decentralized team. It is what researchers compare the
// decentralized controller against (makespan, availability, messages).

#include <memory>

#include "controller/controller.h"

namespace cobuild::controller {

/// The centralized scheduler for a world.
std::unique_ptr<Controller> MakeScheduler(const models::World& world);

}  // namespace cobuild::controller
