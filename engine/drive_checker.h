#pragma once
// The physical check of a drive: convex sweeps in Bullet of a robot's body
// and load along a path (SPEC §7). The engine's referee runs it on every
// drive it is asked to carry out, whatever planned the path.

#include <Eigen/Core>
#include <memory>
#include <span>
#include <vector>

#include "controller/floor_planner.h"
#include "models/world.h"

namespace cobuild::engine {

using controller::FloorPath;

class BulletScene;

/// The physical check of a path: sweeps of the robot's body (a vertical
/// cylinder of the robot radius) and its load (a box of `load_extents` on top,
/// turned with the robot: the path's headings, from `heading`) along every
/// segment, turns in place included, with zero allowed penetration, against the walls, the
/// placed parts and the parked robots. Keeps its Bullet scene between drives:
/// parts join it as they are placed (and leave it if unplaced), parked robots
/// are moved to where they are, so a drive costs its sweeps, not a new world.
class DriveChecker {
 public:
  /// `world` must outlive the checker.
  DriveChecker(const models::World& world, double robot_height = 0.3);
  ~DriveChecker();
  DriveChecker(const DriveChecker&) = delete;
  DriveChecker& operator=(const DriveChecker&) = delete;

  /// The first segment of `path` that hits something with these parts placed
  /// and robots parked, or -1 when the path is clear; `hit_point` receives where.
  int FirstCollidingSegment(std::span<const char> placed, std::span<const Eigen::Vector2d> parked,
                            const FloorPath& path, const Eigen::Vector3d& load_extents, double heading = 0.0,
                            Eigen::Vector3d* hit_point = nullptr);

 private:
  const models::World* world_;
  double robot_height_;
  std::unique_ptr<BulletScene> scene_;
  std::vector<int> part_body_;   // per part: its body in the scene, or -1
  std::vector<int> robot_body_;  // bodies for parked robots, reused
};

/// DriveChecker::FirstCollidingSegment in a checker of its own (one drive).
int FirstCollidingSegment(const models::World& world, std::span<const char> placed,
                          std::span<const Eigen::Vector2d> parked, const FloorPath& path,
                          const Eigen::Vector3d& load_extents, double heading = 0.0, double robot_height = 0.3,
                          Eigen::Vector3d* hit_point = nullptr);

}  // namespace cobuild::engine
