#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "models/blueprint.h"
#include "models/error.h"

namespace cobuild::models {

/// The construction region Q: a floor rectangle.
struct SiteRect {
  Eigen::Vector2d min{0.0, 0.0};  ///< m
  Eigen::Vector2d max{2.0, 2.0};  ///< m
};

/// Static world geometry: a box.
struct Wall {
  Eigen::Vector3d extents{1.0, 0.1, 1.0};  ///< full extents, m
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};  ///< centre, m
  Eigen::Quaterniond rotation{Eigen::Quaterniond::Identity()};
};

/// The robot teams and their timing (SPEC §3).
struct RobotsConfig {
  int assembly{3};          ///< number of assembly robots, >= 1
  int delivery{2};          ///< number of delivery robots, >= 1
  double radius{0.15};      ///< footprint radius, m
  double speed{0.5};        ///< driving speed, m/s
  double place_time{4.0};   ///< s an assembly robot needs to attach one part
  double load_time{1.0};    ///< s a delivery robot needs to pick one part up
  double reach{0.6};        ///< horizontal reach from a robot's centre, m
  double comm_radius{3.0};  ///< messages reach robots this close, m
  double sense_radius{0.0}; ///< robots see parts and robots this close, m; 0: comm_radius
  double turn_rate{90.0};   ///< how fast a robot turns in place, degrees/s
  /// How far a robot perceives (sense_radius, or comm_radius when not given).
  double sensing() const { return sense_radius > 0.0 ? sense_radius : comm_radius; }
};

/// Which mass function orders the placements.
enum class Ordering { kMass, kUniform };
/// Where hull vertex swap partitions: the floor (x, y) or 3-D tangent cones.
enum class PartitionSpace { kFloor, kCones3d };

/// Controller settings (SPEC §3-5).
struct ControllerConfig {
  std::string name{"paper"};           ///< the registered controller (controller/controller.h)
  SourceLocation name_at;              ///< where the file names it, for errors
  Ordering ordering{Ordering::kMass};  ///< mass (eq. 23) or uniform (eq. 10)
  int gamma{0};                        ///< γ of eq. 21, in {-1, 0, 1}
  PartitionSpace partition_space{PartitionSpace::kFloor};
};

/// Physics settings (SPEC §7).
struct PhysicsConfig {
  double dt{1.0 / 240.0};        ///< fixed step, s
  double settle{0.5};            ///< s simulated after each placement
  double tol_position{0.002};    ///< m a placed part may move
  double tol_angle_deg{1.0};     ///< degrees a placed part may turn
  /// the static screen (rigid-block equilibrium) decides when a placement
  /// needs the full check; false: local checks only (for comparison)
  bool screen{true};
};

/// Faults injected into a run (SPEC §10 `faults`): robots that stop for good
/// and an unreliable radio. None by default.
struct FaultsConfig {
  /// A robot that stops for good at time t, with whatever it carries.
  struct LostRobot {
    bool delivery{false};  ///< "d<index>", else "a<index>"
    int index{0};
    double t{0.0};         ///< simulated s, >= 0
    SourceLocation at;     ///< where the file names it (no file: the command line)
  };
  std::vector<LostRobot> lose_robot;
  double message_loss{0.0};   ///< each radio message is lost with this probability, in [0, 1)
  double message_delay{0.0};  ///< s each radio message takes to arrive
  bool any() const { return !lose_robot.empty() || message_loss > 0.0 || message_delay > 0.0; }
  /// Limits: a delay of at most an hour.
  static constexpr double kMaxDelay = 3600.0;
};

/// "a1" or "d0" → the robot, or nothing when `name` is not such a name.
std::optional<FaultsConfig::LostRobot> ParseRobotName(std::string_view name);

/// A blueprint plus its environment (SPEC §3). Every field has a default;
/// the site and depot defaults are derived from the blueprint when absent.
struct World {
  std::string name;
  std::string source;  ///< the file this world came from
  std::shared_ptr<const Blueprint> blueprint;
  std::uint64_t seed{1};
  SiteRect site;               ///< default: the parts' floor bounds + 0.5 m
  Eigen::Vector2d depot{0, 0}; ///< default: 2 m past the site's max x, centred in y
  std::vector<Wall> walls;
  RobotsConfig robots;
  ControllerConfig controller;
  PhysicsConfig physics;
  FaultsConfig faults;
};

/// A delivery robot's round trip to the site's farthest corner, s: the drive
/// from the depot there and back, a load and a placement (what the run's
/// stall limit and the controllers' claim timeout are measured in).
double DeliveryRoundTrip(const World& world);

/// The site a world gets when its file does not give one: the floor bounds of
/// the parts, grown by 0.5 m on each side.
SiteRect DefaultSite(const Blueprint& blueprint);
/// The depot a world gets when its file does not give one.
Eigen::Vector2d DefaultDepot(const SiteRect& site);

/// The floor robots drive on is a grid of 5 cm cells over the site, the walls,
/// the depot and the parts' footprints; its size is bounded so that a world
/// runs in bounded memory (a few hundred bytes a cell over the planners).
struct FloorLimits {
  static constexpr double kMaxArea = 1.0e4;  ///< m² of that bounding rectangle (100 m x 100 m)
};
/// The floor's bounding rectangle: site, walls, depot and parts' footprints.
Eigen::AlignedBox2d FloorExtent(const World& world);
/// Throws InputError at `where` when FloorExtent exceeds FloorLimits::kMaxArea,
/// naming its size and the limit (before anything the size of the floor is
/// allocated).
void CheckFloorLimits(const World& world, const SourceLocation& where);

}  // namespace cobuild::models
