#pragma once
// Driving on the floor (SPEC §7): a grid planner for ground robots and the
// physical check of its paths with convex sweeps in Bullet.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "models/world.h"

namespace cobuild::engine {

using models::PartIndex;

/// A path on the floor: waypoints (x, y) in m, and its length.
struct FloorPath {
  std::vector<Eigen::Vector2d> points;
  double length{0.0};
};

/// Settings of the floor planner.
struct PlannerSettings {
  double cell{0.05};          ///< m, grid resolution
  double robot_height{0.3};   ///< m, a robot's body; parts above body + load pass over it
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
  /// free), among `cells` when given, and with no wall between it and
  /// `from` when given (a robot at `from` steps there: never through a wall).
  std::optional<Eigen::Vector2d> NearestFree(const Eigen::Vector2d& p, double search,
                                             const std::vector<char>* cells = nullptr,
                                             const Eigen::Vector2d* from = nullptr) const;
  /// The footprint radius it keeps clear, m.
  double radius() const { return settings_.radius; }
  /// Whether a robot centred at p is clear of every obstacle (grid test).
  bool Free(const Eigen::Vector2d& p) const;

 private:
  void Rebuild();
  int Index(int x, int y) const { return y * nx_ + x; }
  Eigen::Vector2d Centre(int x, int y) const;
  /// Whether a robot at `spot` can place a part at `target`: within `reach`,
  /// and no wall between them (an arm does not reach across a wall).
  bool CanReach(const Eigen::Vector2d& spot, const Eigen::Vector2d& target, double reach) const;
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

class BulletScene;

/// The physical check of a path: sweeps of the robot's body (a vertical
/// cylinder of the robot radius) and its load (a box of `load_extents` on top)
/// along every segment, with zero allowed penetration, against the walls, the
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
                            const FloorPath& path, const Eigen::Vector3d& load_extents,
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
                          const Eigen::Vector3d& load_extents, double robot_height = 0.3,
                          Eigen::Vector3d* hit_point = nullptr);

}  // namespace cobuild::engine
