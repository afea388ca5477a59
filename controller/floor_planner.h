#pragma once
// Driving on the floor (SPEC §7): a ground robot's map of the floor (walls,
// placed parts, other robots) and its grid planner. Robots plan with it; the
// engine checks every path it is asked to drive with its own sweeps
// (engine/drive_checker.h) and validate uses it for physical reachability.

#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "models/world.h"

namespace cobuild::controller {

using models::PartIndex;

/// A path on the floor: waypoints (x, y) in m, and its length.
struct FloorPath {
  std::vector<Eigen::Vector2d> points;
  double length{0.0};
};

/// Parts whose bottom is below this height stand in the way of a robot
/// carrying a part (its body, 0.3 m, and a load of up to 0.3 m); higher ones
/// pass over it.
constexpr double kLowPartHeight = 0.6;  // m
/// Whether a part with this bounding box stands in the robots' way on the floor.
inline bool InTheWayOfRobots(const Eigen::AlignedBox3d& part) { return part.min().z() < kLowPartHeight; }

/// Settings of the floor planner.
struct PlannerSettings {
  double cell{0.05};          ///< m, grid resolution
  double clearance{0.04};     ///< m kept between a robot and an obstacle (> half a cell diagonal)
  double radius{0.0};         ///< m, the footprint to keep clear; 0: the world's robot radius
};

/// The radius of the floor footprint of a robot carrying the largest part
/// type of the blueprint (at least the robot's own radius).
double LoadedRadius(const models::World& world);

/// An occupancy grid of the floor for robots of the world's radius: walls,
/// the footprints of placed parts (low enough to be in the way), and parked
/// robots are obstacles, grown by the robot radius.
class FloorPlanner {
 public:
  FloorPlanner(const models::World& world, PlannerSettings settings = {});

  /// Which parts stand on the floor now (one flag per part).
  void SetPlaced(std::span<const char> placed);
  /// Robots standing still, as circles of the robot radius.
  void SetParked(std::vector<Eigen::Vector2d> robots);

  /// A shortest path (8-connected grid, then shortcut) from `from` to a free
  /// point within `reach` of `target`, which also keeps the footprint clear of
  /// `keep_clear` when given (the part about to be placed there); none when
  /// there is no such path.
  std::optional<FloorPath> Plan(const Eigen::Vector2d& from, const Eigen::Vector2d& target, double reach,
                                const Eigen::AlignedBox2d* keep_clear = nullptr,
                                const std::vector<char>* goal_cells = nullptr) const;
  /// The cells a robot at `from` can drive to when `extra` (a part about to
  /// be placed) is an obstacle too; for Plan's `goal_cells`, so that a robot
  /// never places a part from where the part then shuts it in.
  std::vector<char> ConnectedCells(const Eigen::Vector2d& from, const Eigen::AlignedBox2d& extra) const;
  /// Whether some free grid point among `cells` (from ConnectedCells) is
  /// within `reach` of `target` and keeps the footprint clear of `keep_clear`
  /// when given: whether a robot that can get to `cells` can place a part at
  /// `target` (Plan's goal test, without the path).
  bool AnyStandingSpot(const std::vector<char>& cells, const Eigen::Vector2d& target, double reach,
                       const Eigen::AlignedBox2d* keep_clear) const;
  /// Whether p lies in one of `cells` (from ConnectedCells).
  bool InCells(const std::vector<char>& cells, const Eigen::Vector2d& p) const;
  /// Whether any robot at `from` can drive to within `reach` of `target`.
  bool Reachable(const Eigen::Vector2d& from, const Eigen::Vector2d& target, double reach) const {
    return Plan(from, target, reach).has_value();
  }
  /// The free grid point nearest p within `search` metres (p itself when
  /// free), among `cells` when given, with no wall between it and `from`
  /// when given (a robot at `from` steps there: never through a wall), and
  /// that `accept` accepts when given.
  std::optional<Eigen::Vector2d> NearestFree(const Eigen::Vector2d& p, double search,
                                             const std::vector<char>* cells = nullptr,
                                             const Eigen::Vector2d* from = nullptr,
                                             const std::function<bool(const Eigen::Vector2d&)>& accept = {}) const;
  /// The footprint radius it keeps clear, m.
  double radius() const { return settings_.radius; }
  /// Whether a robot centred at p is clear of every obstacle (grid test).
  bool Free(const Eigen::Vector2d& p) const;
  /// Whether a robot at `spot` can place a part at `target`: within `reach`,
  /// and no wall between them (an arm does not reach across a wall).
  bool CanReach(const Eigen::Vector2d& spot, const Eigen::Vector2d& target, double reach) const;

 private:
  void Rebuild();
  int Index(int x, int y) const { return y * nx_ + x; }
  Eigen::Vector2d Centre(int x, int y) const;
  /// Whether no wall stands between a and b.
  bool InSight(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  const models::World* world_;
  PlannerSettings settings_;
  Eigen::Vector2d origin_;
  int nx_{0}, ny_{0};
  std::vector<Eigen::AlignedBox3d> bounds_;  // of every part at its target pose
  std::vector<Eigen::AlignedBox2d> walls_;   // the walls' footprints
  std::vector<char> placed_;
  std::vector<Eigen::Vector2d> parked_;
  std::vector<char> blocked_;
};

}  // namespace cobuild::controller
