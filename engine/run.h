#pragma once
// The construction run (SPEC §6, §8 `run`): a controller's robots on the
// engine's world, in a deterministic discrete-event simulation. The engine
// (engine/simulation.cc) carries out what the robots ask when it is
// physically possible; the referee (engine/referee.h) checks every rule.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/report.h"
#include "models/world.h"

namespace cobuild::engine {

/// Overrides of the world's settings, and what to record.
struct RunOptions {
  std::optional<int> assembly;             ///< --assembly N
  std::optional<int> delivery;             ///< --delivery M
  std::optional<std::uint64_t> seed;       ///< --seed S
  std::optional<models::Ordering> ordering;  ///< --ordering mass|uniform
  std::optional<std::string> controller;   ///< --controller NAME
  bool physics{true};                      ///< false: --no-physics (no Bullet checks, straight drives)
  /// No part placed for this long (simulated s): the run stops, stuck. Default
  /// (StallLimit): ten delivery round trips to the far end of the site.
  std::optional<double> stall_limit_s;
  bool timeline{false};                    ///< record availability / throughput after each placement
  bool log{true};                          ///< record the run log (RunReport::log: replays, rendering)
  /// Faults (README "Faults"): robots lost besides the world's (--lose-robot),
  /// and the radio's loss and delay instead of the world's.
  std::vector<models::FaultsConfig::LostRobot> lose_robot;
  std::optional<double> message_loss, message_delay;
  /// With faults: the same run without them too, for what they cost (the
  /// report's faults.cost).
  bool fault_cost{true};
};

/// The default stall limit of a world: 10 x (a drive from the depot to the
/// site's farthest corner and back, a load and a placement), at least 600 s
/// (the longest pause between two placements in the world matrix's 525
/// complete runs was 148 s).
double StallLimit(const models::World& world);

/// The controller a run uses: --controller, else the world's controller.name.
std::string ControllerName(const models::World& world, const RunOptions& options);

/// How long after a robot is lost the others take it for lost: its heartbeat
/// comes once a second, and five missed ones (plus the radio's delay) say so.
constexpr double kLostAfterSilence = 5.0;

/// The world's faults with the options' on top. Throws models::InputError
/// for a lost robot the run does not have (at the file's line, when it came
/// from one).
models::FaultsConfig RunFaults(const models::World& world, const RunOptions& options);

/// Simulates a build. Deterministic: the same world, options and build give
/// the same report except wall times. Throws models::InputError when the
/// controller named is not registered.
RunReport RunConstruction(const models::World& world, const RunOptions& options);

}  // namespace cobuild::engine
