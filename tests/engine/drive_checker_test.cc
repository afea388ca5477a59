// The drive checker: Bullet sweeps of a robot's body and load along a path.
#include "engine/drive_checker.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace cobuild::engine
