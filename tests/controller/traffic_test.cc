#include "controller/traffic.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cobuild::controller {
namespace {

// robots of radius 0.15 m at 0.5 m/s, turning at 90 degrees/s
const Timing kTiming{0.5, M_PI / 2.0};
constexpr double kRadius = 0.15;

Motion Straight(std::vector<Eigen::Vector2d> points, double start, double heading = 0.0,
                Eigen::Vector2d load = Eigen::Vector2d::Zero()) {
  Motion m;
  m.path.points = std::move(points);
  m.start = start;
  m.heading = heading;
  m.end = start + DriveDuration(m.path, heading, kTiming);
  m.load_extent = load;
  m.load = load.x() > 0.0 ? 0 : -1;
  return m;
}

Traveller Driving(const Motion& m) { return TravellerOf(m.path.points.front(), m.heading, m.load_extent, {&m, 1}, 0.0); }

Traveller Standing(const Eigen::Vector2d& at, double heading = 0.0, Eigen::Vector2d load = Eigen::Vector2d::Zero()) {
  return TravellerOf(at, heading, load, {}, 0.0);
}

// A leg of 2 m after a quarter turn in place: 1 s turning, 4 s driving.
TEST(Traffic, ALegTakesItsLengthAtTheSpeedAfterTheTurnInPlace) {
  Motion m;
  m.path.points = {{0, 0}, {2, 0}};
  m.path.headings = {M_PI / 2.0, M_PI / 2.0};
  m.heading = 0.0;
  m.start = 10.0;
  m.end = 10.0 + DriveDuration(m.path, m.heading, kTiming);
  EXPECT_DOUBLE_EQ(m.end, 15.0);
  const auto turning = Locate(m, 10.5, kTiming);
  ASSERT_TRUE(turning);
  EXPECT_EQ(turning->leg, 0u);
  EXPECT_NEAR(turning->heading, M_PI / 4.0, 1e-12);
  EXPECT_NEAR(turning->at.x(), 0.0, 1e-12);
  const auto driving = Locate(m, 13.0, kTiming);
  ASSERT_TRUE(driving);
  EXPECT_EQ(driving->leg, 1u);
  EXPECT_NEAR(driving->at.x(), 1.0, 1e-12);  // 2 s of 4 along the leg
  EXPECT_FALSE(Locate(m, 15.0, kTiming));
  // what is left: the whole path while it turns, from where it is once it drives
  EXPECT_EQ(RestOf(m, 10.5, kTiming)->points.size(), 2u);
  const auto rest = RestOf(m, 13.0, kTiming);
  ASSERT_TRUE(rest);
  EXPECT_NEAR(rest->points.front().x(), 1.0, 1e-12);
  EXPECT_NEAR(rest->points.back().x(), 2.0, 1e-12);
}

// Head on along the x axis from 4 m apart: the gap, 4 - t, is two radii
// (0.3 m) at t = 3.7 s, midway at x = 2.
TEST(Traffic, TwoRobotsDrivingHeadOnMeetWhenTheGapIsTwoRadii) {
  const Motion a = Straight({{0, 0}, {4, 0}}, 0.0), b = Straight({{4, 0}, {0, 0}}, 0.0);
  const auto met = FirstMeeting(Driving(a), Driving(b), 0.0, kRadius, kTiming);
  ASSERT_TRUE(met);
  EXPECT_FALSE(met->loads);
  EXPECT_NEAR(met->t, 3.7, 1e-5);
  EXPECT_NEAR(met->at.x(), 2.0, 1e-6);
  EXPECT_NEAR(met->at.y(), 0.0, 1e-9);
}

// b waits at (4, 0) to set off at t = 10: a drives into it, its front 0.3 m
// short of b's centre at x = 3.7, t = 7.4 s.
TEST(Traffic, ARobotDrivingToWhereAnotherWaitsToSetOffMeetsIt) {
  const Motion a = Straight({{0, 0}, {4, 0}}, 0.0), b = Straight({{4, 0}, {4, 2}}, 10.0);
  const auto met = FirstMeeting(Driving(a), Driving(b), 0.0, kRadius, kTiming);
  ASSERT_TRUE(met);
  EXPECT_NEAR(met->t, 7.4, 1e-5);
}

// Crossing ways at different times do not meet: a passes x = 2 at t = 4
// and stands at (4, 0), 2 m from b's way; b sets off at t = 10.
TEST(Traffic, WaysThatCrossAtDifferentTimesDoNotMeet) {
  const Motion a = Straight({{0, 0}, {4, 0}}, 0.0), b = Straight({{2, -2}, {2, 2}}, 10.0);
  EXPECT_FALSE(FirstMeeting(Driving(a), Driving(b), 0.0, kRadius, kTiming));
  // set off together, they meet: a is at x = 2 at t = 4, b at y = 0 at t = 4
  const Motion c = Straight({{2, -2}, {2, 2}}, 0.0);
  EXPECT_TRUE(FirstMeeting(Driving(a), Driving(c), 0.0, kRadius, kTiming));
}

// Loads ride above the bodies: a board 1.0 x 0.1 m held along x at the
// origin spans x in [-0.5, 0.5]; b drives down x = 0.8 holding the same
// board along x (x in [0.3, 1.3]), its body 0.8 m off: the boards touch when
// b is 0.1 m from the axis, at y = 2 - 0.5 t = 0.1, t = 3.8 s, and count as
// meeting from 5 mm before (t = 3.79 s), found by t = 3.80 s (tests a
// margin's closing apart). Held across (x in [0.75, 0.85]) it passes.
TEST(Traffic, HeldLoadsMeetWhereTheyOverlapAndPassWhereTheyDoNot) {
  const Eigen::Vector2d board(1.0, 0.1);
  const Traveller a = Standing({0, 0}, 0.0, board);
  const Motion along = Straight({{0.8, 2}, {0.8, -2}}, 0.0, 0.0, board);
  const auto met = FirstMeeting(a, Driving(along), 0.0, kRadius, kTiming);
  ASSERT_TRUE(met);
  EXPECT_TRUE(met->loads);
  EXPECT_GE(met->t, 3.79 - 1e-9);
  EXPECT_LE(met->t, 3.80 + 1e-9);
  const Motion across = Straight({{0.8, 2}, {0.8, -2}}, 0.0, M_PI / 2.0, board);
  EXPECT_FALSE(FirstMeeting(a, Driving(across), 0.0, kRadius, kTiming));
  // without a load of its own, a's body is passed under
  EXPECT_FALSE(FirstMeeting(Standing({0, 0}), Driving(along), 0.0, kRadius, kTiming));
}

// Two that overlap already only part (a load taken up beside another):
// no meeting; taking up a load that overlaps another's is one, at once.
TEST(Traffic, TwoThatOverlapAlreadyOnlyPart) {
  const Motion away = Straight({{0.2, 0}, {3, 0}}, 0.0);
  EXPECT_FALSE(FirstMeeting(Standing({0, 0}), Driving(away), 0.0, kRadius, kTiming));
  const Eigen::Vector2d board(1.0, 0.1);
  const Traveller holder = Standing({0, 0}, 0.0, board);
  const auto taken = TakingUpMeets(holder, Standing({0.5, 0.3}, M_PI / 2.0, board), 0.0, kRadius, kTiming);
  ASSERT_TRUE(taken);
  EXPECT_DOUBLE_EQ(taken->t, 0.0);
  EXPECT_FALSE(TakingUpMeets(holder, Standing({0.5, 0.7}, 0.0, board), 0.0, kRadius, kTiming));
}

}  // namespace
}  // namespace cobuild::controller
