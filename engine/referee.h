#pragma once
// The referee: every rule of the run, checked by the engine whatever the
// controller (SPEC §6-7). Drives are swept before they are carried out
// (path_collision: a refused drive); each part that goes down is checked
// against Gp (order_gp), Gr (shut_in) and the Bullet world (unstable); the
// finished structure gets one full dynamic check (final_unstable).

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "controller/demanding_mass.h"
#include "controller/floor_planner.h"
#include "engine/drive_checker.h"
#include "engine/report.h"
#include "engine/stability.h"
#include "models/world.h"

namespace cobuild::engine {

class Referee {
 public:
  /// `world` must outlive the referee. Without physics only the graph rules
  /// (order_gp, shut_in) are checked.
  Referee(const models::World& world, bool physics);

  /// Why a drive along `path` cannot be carried out (it hits a wall, a placed
  /// part or a robot at rest: path_collision), or nothing when it is clear.
  /// `load` is the part carried, or -1; `heading` the robot's where the path
  /// starts (its load turns with it).
  std::optional<std::string> CheckDrive(std::span<const char> placed, std::span<const Eigen::Vector2d> parked,
                                        const controller::FloorPath& path, models::PartIndex load, double heading = 0.0);
  /// Why a robot at `at` with this heading cannot hold part `load` (the part
  /// would meet a wall or a placed part there), or nothing when it can.
  std::optional<std::string> CheckHold(std::span<const char> placed, const Eigen::Vector2d& at,
                                       models::PartIndex load, double heading);
  /// Part v goes down at t (`placed` without v): order_gp, shut_in, unstable.
  void PartDown(models::PartIndex v, std::span<const char> placed, double t);
  /// The end of a run that placed something: final_unstable.
  void Finish(double t);

  const std::vector<Violation>& violations() const { return violations_; }
  double physics_s() const { return physics_s_; }
  /// of physics_s, the final check's
  double final_check_s() const { return final_check_s_; }
  double paths_s() const { return paths_s_; }
  double ordering_s() const { return ordering_s_; }
  const RunReport::Checks& checks() const { return checks_; }
  /// the unstable placements and final check, to be seen again
  const std::vector<UnstableCheck>& unstable_checks() const { return checks_unstable_; }
  /// where each part ended up in the final check, by id
  const std::vector<std::pair<std::string, Eigen::Vector3d>>& final_positions() const { return final_positions_; }

 private:
  void Violate(const std::string& kind, models::PartIndex part, double t, const std::string& detail);
  void KeepUnstableCheck(models::PartIndex part);

  const models::Blueprint& bp_;
  bool physics_;
  std::unique_ptr<Structure> structure_;         // physics on only
  std::unique_ptr<DriveChecker> drive_checker_;  // physics on only
  controller::DemandingMass access_;  // the referee's own Gr state: dist through the parts not placed
  std::vector<Violation> violations_;
  double physics_s_{0.0}, final_check_s_{0.0}, paths_s_{0.0}, ordering_s_{0.0};
  RunReport::Checks checks_;
  std::vector<UnstableCheck> checks_unstable_;
  std::vector<std::pair<std::string, Eigen::Vector3d>> final_positions_;
};

}  // namespace cobuild::engine
