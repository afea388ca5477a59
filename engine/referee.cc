#include "engine/referee.h"

#include <chrono>
#include <cstdio>

namespace cobuild::engine {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

Referee::Referee(const models::World& world, bool physics)
    : bp_(*world.blueprint),
      physics_(physics),
      access_(bp_, {models::Ordering::kUniform, 0}) {
  if (!physics) return;
  structure_ = std::make_unique<Structure>(world, StabilitySettings::FromWorld(world.physics));
  drive_checker_ = std::make_unique<DriveChecker>(world);
}

std::optional<std::string> Referee::CheckDrive(std::span<const char> placed, std::span<const Eigen::Vector2d> parked,
                                               const controller::FloorPath& path, models::PartIndex load,
                                               double heading) {
  if (!physics_ || path.points.size() < 2) return std::nullopt;
  const auto start = Clock::now();
  Eigen::Vector3d load_extents = Eigen::Vector3d::Zero();
  if (load >= 0) load_extents = models::ShapeBounds(bp_.type_of(load).shape).sizes();
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
  const int hit = drive_checker_->FirstCollidingSegment(placed, parked, path, load_extents, heading, &at);
  paths_s_ += Since(start);
  if (hit < 0) return std::nullopt;
  char where[160];
  std::snprintf(where, sizeof where, "path_collision: segment %d of %zu hits something at (%.3f, %.3f, %.3f)", hit,
                path.points.size() - 1, at.x(), at.y(), at.z());
  return std::string(where);
}

std::optional<std::string> Referee::CheckHold(std::span<const char> placed, const Eigen::Vector2d& at,
                                              models::PartIndex load, double heading) {
  if (!physics_) return std::nullopt;
  const auto start = Clock::now();
  const Eigen::Vector3d load_extents = models::ShapeBounds(bp_.type_of(load).shape).sizes();
  const controller::FloorPath still{{at, at}, 0.0, {heading, heading}};  // a load standing still is tested where it is
  Eigen::Vector3d hit = Eigen::Vector3d::Zero();
  const bool meets = drive_checker_->FirstCollidingSegment(placed, {}, still, load_extents, heading, &hit) >= 0;
  paths_s_ += Since(start);
  if (!meets) return std::nullopt;
  char where[160];
  std::snprintf(where, sizeof where, "held at its heading, %s would meet something at (%.3f, %.3f, %.3f)",
                bp_.part(load).id.c_str(), hit.x(), hit.y(), hit.z());
  return std::string(where);
}

void Referee::PartDown(models::PartIndex v, std::span<const char> placed, double t) {
  for (models::PartIndex u : bp_.GpParents(v)) {
    if (!placed[u]) Violate("order_gp", v, t, "placed before its Gp parent " + bp_.part(u).id);
  }
  auto start = Clock::now();
  access_.Place(v);
  for (models::PartIndex u : bp_.Accessors(v)) {
    if (access_.status(u) != controller::PartStatus::kPlaced && access_.dist(u) == controller::kUnreachable) {
      Violate("shut_in", v, t, "placing it left " + bp_.part(u).id + " with no access chain to an entry");
    }
  }
  ordering_s_ += Since(start);
  if (!physics_) return;
  start = Clock::now();
  const CheckResult r = structure_->Place(v);
  physics_s_ += Since(start);
  ++(r.screen == ScreenVerdict::kNoEquilibrium ? checks_.whole
     : r.screen == ScreenVerdict::kSuspended  ? checks_.suspended
                                              : checks_.local);
  if (!r.stable) {
    Violate("unstable", v, t, r.Describe(bp_));
    KeepUnstableCheck(v);
  }
}

void Referee::Finish(double t) {
  if (!physics_) return;
  const auto start = Clock::now();
  const CheckResult r = structure_->CheckAll();  // one full dynamic check of the whole structure
  const double took = Since(start);
  final_check_s_ += took;
  physics_s_ += took;
  for (const auto& [v, at] : r.final_positions) final_positions_.emplace_back(bp_.part(v).id, at);
  if (!r.stable) {
    Violate("final_unstable", -1, t, r.Describe(bp_));
    KeepUnstableCheck(-1);
  }
  if (r.stable && !r.drifted.empty()) {
    CheckResult crept;
    crept.moved = r.drifted;
    checks_.drift = crept.Describe(bp_) + " (came to rest; statics finds equilibrium)";
  }
}

// The check of `part` (-1: the final check), to be seen again: the parts
// placed before it.
void Referee::KeepUnstableCheck(models::PartIndex part) {
  UnstableCheck& again = checks_unstable_.emplace_back();
  again.part = part;
  for (models::PartIndex u = 0; u < bp_.size(); ++u) {
    if (structure_->placed(u) && u != part) again.placed.push_back(u);
  }
}

void Referee::Violate(const std::string& kind, models::PartIndex part, double t, const std::string& detail) {
  violations_.push_back({kind, part >= 0 ? bp_.part(part).id : "", t, detail});
}

}  // namespace cobuild::engine
