#pragma once
// Robots in transit, against each other (SPEC §7): where a robot is at each
// moment of its drives, by the engine's timing, and the first moment two
// robots' bodies or carried loads would meet. The engine's drive checker
// sweeps a drive against walls, parts and robots where they stand; this is
// the rest of "nobody passes through a robot": two robots on their ways at
// the same time. The engine refuses a drive that meets another robot so;
// the robots ask it of the ways others announce before they set off.

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <vector>

#include <span>

#include "controller/floor_planner.h"

namespace cobuild::controller {

/// A drive, step or placement's drive of one robot.
struct Motion {
  FloorPath path;
  double start{0.0}, end{0.0};  ///< s
  double heading{0.0};          ///< rad, where it sets off
  models::PartIndex load{-1};   ///< the part it carries on the way, -1 for none
  /// The load's floor extent (x along the heading; LoadExtent), zero for none.
  Eigen::Vector2d load_extent{Eigen::Vector2d::Zero()};
};

/// How robots move: each leg of a path takes its length at `speed` plus its
/// load's turn at `turn_rate`, after a turn in place to the first heading.
struct Timing {
  double speed{0.5};      ///< m/s
  double turn_rate{0.0};  ///< rad/s
};
/// The robots' timing (their turn rate is in degrees/s).
inline Timing TimingOf(const models::RobotsConfig& robots) {
  return {robots.speed, robots.turn_rate * M_PI / 180.0};
}

/// How long a robot takes to drive `path` from `heading` (the legs and
/// turns of Timing; the engine's measure, whatever a controller expects).
double DriveDuration(const FloorPath& path, double heading, const Timing& timing);

/// Where a motion is at time t (start <= t < end): the leg it is on (its end
/// waypoint's index, 0 while it turns in place before setting off), how far
/// along that leg (0..1), and the position and heading there.
struct Along {
  std::size_t leg{0};
  double fraction{0.0};
  Eigen::Vector2d at{Eigen::Vector2d::Zero()};
  double heading{0.0};
};
std::optional<Along> Locate(const Motion& m, double t, const Timing& timing);

/// What is left at `now` of a motion: all of it when it has not set off
/// (a step queued after a drive) or is still turning in place before it
/// does, else the rest of its path from where the robot is, at the heading
/// it has turned to there; nothing when it has arrived.
std::optional<FloorPath> RestOf(const Motion& m, double now, const Timing& timing);

/// A robot's way from now on, as it announces it (RobotWorld::MotionsAhead):
/// the rest of each of its motions, one after the other, with the heading
/// at each waypoint. Empty when it is not on its way.
FloorPath WayAhead(std::span<const Motion> ahead, double now, const Timing& timing);

/// One robot from now on: where it stands and what it holds when none of
/// its motions moves it, and its motions in the order it drives them (none
/// over yet).
struct Traveller {
  Eigen::Vector2d at{Eigen::Vector2d::Zero()};
  double heading{0.0};
  Eigen::Vector2d load_extent{Eigen::Vector2d::Zero()};
  std::vector<const Motion*> motions;
};

/// A robot as the traffic check sees it: where it stands (or where its
/// drive ends) at `heading`, the extent of what it carries or is placing
/// (zero for nothing), and its motions not over at `now`.
Traveller TravellerOf(const Eigen::Vector2d& at, double heading, const Eigen::Vector2d& load_extent,
                      std::span<const Motion> ahead, double now);

/// Where two robots first meet.
struct Meeting {
  double t{0.0};
  Eigen::Vector2d at{Eigen::Vector2d::Zero()};  ///< midway between the two
  bool loads{false};                            ///< their loads meet (else their bodies)
};

/// The first moment in [from, the end of the later robot's last motion]
/// when robots a and b meet: their bodies (discs of `radius`) closer than
/// 2 radius, or their loads (rectangles of their extents, turned with the
/// robots; both ride at the same height on top of the bodies, above the
/// other's body) closer than 5 mm. Exact for the bodies (each moves
/// linearly between waypoints); the loads are tested as often as their gap
/// could close by the margin (their corners' speeds between waypoints), so
/// an overlap is never missed. Two that overlap (or are nearer than the
/// margin) at `from` meet only once they have been apart (or when they
/// truly overlap). Both standing the whole time: nothing (the drive checker
/// has them).
std::optional<Meeting> FirstMeeting(const Traveller& a, const Traveller& b, double from, double radius,
                                    const Timing& timing);

/// FirstMeeting for robot a taking up a load where it stands (a.load_extent):
/// a load that overlaps b's at `from` meets it then.
std::optional<Meeting> TakingUpMeets(const Traveller& a, const Traveller& b, double from, double radius,
                                     const Timing& timing);

}  // namespace cobuild::controller
