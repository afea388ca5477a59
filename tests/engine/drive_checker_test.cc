// The drive checker: Bullet sweeps of a robot's body and load along a path.
#include "engine/drive_checker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "models/load.h"
#include "test_worlds.h"

namespace cobuild::engine {
namespace {

using testing_worlds::Room;

TEST(DriveChecker, PlannedPathsAreClear) {
  const models::World w = Room("  - {box: [0.1, 1.4, 1], at: [3, -0.3, 0.5]}\n");
  controller::FloorPlanner planner(w);
  const auto path = planner.Plan(w.depot, {5.5, 0}, w.robots.reach);
  ASSERT_TRUE(path.has_value());
  const std::vector<char> placed(w.blueprint->size(), 0);
  EXPECT_EQ(FirstCollidingSegment(w, placed, {}, *path, {0.2, 0.2, 0.2}), -1);
  // the straight line goes through the wall
  const FloorPath straight{{w.depot, {5.2, 0}}, 4.9, {}};
  EXPECT_EQ(FirstCollidingSegment(w, placed, {}, straight, {0.2, 0.2, 0.2}), 0);
}

TEST(PathSweep, ASweepThroughAPlacedPartIsCaught) {
  const models::World w = Room("", "    - {id: crate, type: crate, at: [3, 0, 0.2]}\n");
  std::vector<char> placed(w.blueprint->size(), 0);
  placed[1] = 1;
  const FloorPath straight{{{0.3, 0}, {5.0, 0}}, 4.7, {}};
  EXPECT_EQ(FirstCollidingSegment(w, placed, {}, straight, {0.2, 0.2, 0.2}), 0);
  // the same line is clear when the crate is not there
  placed[1] = 0;
  EXPECT_EQ(FirstCollidingSegment(w, placed, {}, straight, {0.2, 0.2, 0.2}), -1);
  // a parked robot in the way is hit too, on the second segment
  const FloorPath two{{{0.3, 0}, {1.0, 0}, {5.0, 0}}, 4.7, {}};
  const std::vector<Eigen::Vector2d> parked{{2.0, 0.1}};
  EXPECT_EQ(FirstCollidingSegment(w, placed, parked, two, {0.2, 0.2, 0.2}), 1);
  // a load that overhangs the robot hits a low overhead part the body alone passes under
  const models::World shelf = Room("  - {box: [0.5, 1.8, 0.05], at: [3, 0, 0.42]}\n");
  const std::vector<char> none(shelf.blueprint->size(), 0);
  EXPECT_EQ(FirstCollidingSegment(shelf, none, {}, straight, {0.01, 0.01, 0.0}), -1);
  EXPECT_EQ(FirstCollidingSegment(shelf, none, {}, straight, {0.2, 0.2, 0.2}), 0);
}

// A load standing still (a path of one pose twice, no turn) is tested where
// it stands: a 1 m part held lengthwise into a wall is caught, held across
// it is clear; turning from across to lengthwise hits the wall on the way.
TEST(PathSweep, ALoadStandingInAWallIsCaught) {
  const models::World w = Room("  - {box: [0.1, 1.4, 1], at: [3, -0.3, 0.5]}\n");
  const std::vector<char> placed(w.blueprint->size(), 0);
  const Eigen::Vector2d at(2.6, -0.3);
  const Eigen::Vector3d plank(1.0, 0.2, 0.05);
  EXPECT_EQ(FirstCollidingSegment(w, placed, {}, FloorPath{{at, at}, 0.0, {0.0, 0.0}}, plank), 0);
  EXPECT_EQ(FirstCollidingSegment(w, placed, {}, FloorPath{{at, at}, 0.0, {M_PI / 2, M_PI / 2}}, plank), -1);
  EXPECT_EQ(FirstCollidingSegment(w, placed, {}, FloorPath{{at, at}, 0.0, {M_PI / 2, 0.0}}, plank), 0);
}

// Whatever way the planner finds for a long load, the engine's exact sweep
// of the robot and its load along it meets nothing. A pillar stands in the
// room at a random place and angle, or pointing at the robot with its end
// just inside the circle the load's far corner sweeps as it turns (a
// corner between two of the headings the planner samples, where a sampled
// test misses it by millimetres). The robot starts where its load stands
// clear of the walls by the planner's own test, at a lattice heading or
// another; in every other trial a robot has come up beside it since, under
// its load (loads pass over robots: the planner keeps them apart, the
// engine's sweep does not ask). A guard, not a reproduction: the planner
// of 8759a9d, which tested a move only at its samples, passes it too
// (Run.ABeamHeldOverARobotTurnsClearOfTheDoorPost is the run it failed).
TEST(PathSweep, TheWaysThePlannerFindsForALongLoadAreClearOfWhatTheySweep) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector3d beam(0.95, 0.15, 0.1);
  const double corner = 0.5 * beam.head<2>().norm();
  int planned = 0, hit = 0;
  std::ostringstream hits;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector2d from(1.5 + 3.0 * unit(rng), -0.4 + 0.8 * unit(rng));
    const double heading = unit(rng) < 0.5 ? std::round(8.0 * unit(rng)) * M_PI / 8.0 : M_PI * unit(rng);
    const double angle = 2.0 * M_PI * unit(rng), length = 0.3 + 0.5 * unit(rng);
    const Eigen::Vector2d out(std::cos(angle), std::sin(angle));
    Eigen::Vector2d pillar;
    double turned;
    if (trial % 2 == 0) {
      pillar = from + (corner - 0.02 * unit(rng) + 0.5 * length) * out;  // its end face just inside the circle
      turned = angle * 180.0 / M_PI + 90.0;
    } else {
      pillar = from + (0.3 + 0.4 * unit(rng)) * out;
      turned = 180.0 * unit(rng);
    }
    std::ostringstream walls;
    walls << "  - {box: [0.1, " << length << ", 1], at: [" << pillar.x() << ", " << pillar.y() << ", 0.5], rot: [0, 0, "
          << turned << "]}\n";
    const models::World w = Room(walls.str());
    controller::FloorPlanner planner(w);
    if (!planner.FreeCarrying(from, heading, beam.head<2>())) continue;
    std::vector<Eigen::Vector2d> parked;
    if (trial % 4 < 2) {
      const Eigen::Vector2d side(-std::sin(heading), std::cos(heading));
      parked.push_back(from + (unit(rng) < 0.5 ? 0.32 : -0.32) * side + 0.2 * (unit(rng) - 0.5) * side.unitOrthogonal());
      planner.SetParked(parked);
      if (!planner.Free(from)) continue;
    }
    const Eigen::Vector2d target = unit(rng) < 0.5 ? Eigen::Vector2d(5.4, 0.0) : Eigen::Vector2d(0.6, 0.0);
    const auto path = planner.PlanCarrying(from, heading, beam.head<2>(), target, w.robots.reach);
    if (!path) continue;
    ++planned;
    const std::vector<char> placed(w.blueprint->size(), 0);
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    const int segment = FirstCollidingSegment(w, placed, parked, *path, beam, heading, 0.3, &at);
    if (segment >= 0) {
      ++hit;
      hits << "trial " << trial << ": segment " << segment << " of " << path->points.size() - 1 << " hits at "
           << at.transpose() << "\n";
    }
  }
  EXPECT_GT(planned, 100);
  EXPECT_EQ(hit, 0) << hits.str();
}

// A robot whose load stands nearer a wall than the grid's clearance (a beam
// held lengthwise with its end 2 cm from the wall's face) cannot be vouched
// for by the grid at its own pose or any cell centre round it; it first
// backs off to a cell centre by an exact test of the wall's shape, and its
// way is clear by the engine's sweep from the first move on.
TEST(PathSweep, ALoadTooNearAWallForTheGridBacksOffByAnExactTest) {
  const models::World w = Room("  - {box: [0.1, 1.4, 1], at: [3, -0.3, 0.5]}\n");
  controller::FloorPlanner planner(w);
  const Eigen::Vector3d beam(0.95, 0.15, 0.1);
  const Eigen::Vector2d from(3.0 - 0.05 - 0.475 - 0.02, -0.3);
  ASSERT_FALSE(planner.FreeCarrying(from, 0.0, beam.head<2>()));  // the grid cannot tell
  const std::vector<char> placed(w.blueprint->size(), 0);
  ASSERT_EQ(FirstCollidingSegment(w, placed, {}, FloorPath{{from, from}, 0.0, {0.0, 0.0}}, beam), -1);  // it is clear
  const auto path = planner.PlanCarrying(from, 0.0, beam.head<2>(), {0.6, 0.0}, w.robots.reach);
  ASSERT_TRUE(path.has_value());
  ASSERT_GE(path->points.size(), 2u);
  EXPECT_LT(path->points[1].x(), from.x());  // away from the wall
  EXPECT_EQ(FirstCollidingSegment(w, placed, {}, *path, beam, 0.0), -1);
}

}  // namespace
}  // namespace cobuild::engine
