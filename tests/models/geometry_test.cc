// Floor shadows: what a part or a wall at its pose covers of the floor.
#include "models/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace cobuild::models {
namespace {

Eigen::Quaterniond Yaw(double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
}

const Eigen::AlignedBox3d kUnitCube(Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5));

// A box turned by a quarter turn about z is its bounding box: the same
// arithmetic as before shadows, so axis-aligned worlds get the same answers.
TEST(FloorShadow, AQuarterTurnIsItsBoundingBox) {
  const Eigen::AlignedBox3d board(Eigen::Vector3d(-1.0, -0.25, -0.05), Eigen::Vector3d(1.0, 0.25, 0.05));
  const FloorShadow s(board, Eigen::Vector3d(3.0, 1.0, 0.05), Yaw(90));
  EXPECT_TRUE(s.aligned());
  EXPECT_NEAR(s.bounds().min().x(), 2.75, 1e-12);
  EXPECT_NEAR(s.bounds().max().y(), 2.0, 1e-12);
  EXPECT_EQ(s.vertices().size(), 4u);
  EXPECT_NEAR(s.Distance({3.0, 2.5}), 0.5, 1e-12);  // beyond the end
  EXPECT_NEAR(s.Distance({3.25, 1.0}), 0.0, 1e-12);  // on the side
  // rolled a quarter turn about x: the shadow is its 0.5 x 0.1 cross-section's length by height
  const FloorShadow rolled(board, Eigen::Vector3d::Zero(),
                           Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX())));
  EXPECT_TRUE(rolled.aligned());
  EXPECT_NEAR(rolled.bounds().sizes().y(), 0.1, 1e-12);
}

// The unit cube turned 45 degrees about z: a diamond with its corners at
// (±√2/2, 0) and (0, ±√2/2). Worked by hand: the point (0.5, 0.5) is
// (1 - √2/2)/√2 = √2/2 - 1/2 from the edge x + y = √2/2 (inside its
// bounding box, so a box test says 0); (1, 0) is 1 - √2/2 from the corner.
TEST(FloorShadow, AnEighthTurnIsADiamond) {
  const FloorShadow s(kUnitCube, Eigen::Vector3d::Zero(), Yaw(45));
  const double h = std::sqrt(0.5);
  EXPECT_FALSE(s.aligned());
  ASSERT_EQ(s.vertices().size(), 4u);  // the top and bottom corners fall on each other
  EXPECT_NEAR(s.bounds().max().x(), h, 1e-12);
  EXPECT_NEAR(s.Distance({0.5, 0.5}), h - 0.5, 1e-12);
  EXPECT_NEAR(s.Distance({1.0, 0.0}), 1.0 - h, 1e-12);
  EXPECT_EQ(s.Distance({0.3, 0.0}), 0.0);
  EXPECT_EQ(s.Distance({0.0, 0.0}), 0.0);
  // a segment through the inside crosses it; one above the top corner, one
  // that only touches the top corner and one that stops short do not
  EXPECT_TRUE(s.SegmentCrosses({-1.0, 0.6}, {1.0, 0.6}));
  EXPECT_TRUE(s.SegmentCrosses({0.0, 0.0}, {2.0, 2.0}));  // from inside out
  EXPECT_FALSE(s.SegmentCrosses({-1.0, 0.75}, {1.0, 0.75}));
  EXPECT_FALSE(s.SegmentCrosses({-1.0, h}, {1.0, h}));
  EXPECT_FALSE(s.SegmentCrosses({1.0, 0.0}, {2.0, 0.0}));
  EXPECT_FALSE(s.SegmentCrosses({0.5, 0.5}, {0.9, 0.1}));  // beside the edge x + y = √2/2
}

// At any pose: the shadow is convex and counter-clockwise, every corner of
// the box falls on or in it, every vertex is a corner's shadow, and a point
// pushed out of a vertex along the outward bisector is outside it.
TEST(FloorShadow, HoldsEveryCornerAtAnyPose) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    const Eigen::AlignedBox3d box(Eigen::Vector3d(-0.3, -0.1, -0.6), Eigen::Vector3d(0.5, 0.2, 0.4));
    const Eigen::Quaterniond q = Eigen::Quaterniond(unit(random), unit(random), unit(random), unit(random)).normalized();
    const Eigen::Vector3d at(unit(random), unit(random), 1.0);
    const FloorShadow s(box, at, q);
    const auto v = s.vertices();
    ASSERT_GE(v.size(), 4u);
    ASSERT_LE(v.size(), 6u);  // a box's shadow has at most six sides
    std::vector<Eigen::Vector2d> corners;
    for (int c = 0; c < 8; ++c) {
      corners.push_back((at + q * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c))).head<2>());
      EXPECT_LT(s.Distance(corners.back()), 1e-9);
    }
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Eigen::Vector2d e0 = v[i] - v[(i + v.size() - 1) % v.size()], e1 = v[(i + 1) % v.size()] - v[i];
      EXPECT_GT(e0.x() * e1.y() - e0.y() * e1.x(), 0.0);  // a left turn at every vertex
      EXPECT_TRUE(std::any_of(corners.begin(), corners.end(), [&](const Eigen::Vector2d& c) { return (c - v[i]).norm() < 1e-12; }));
      const Eigen::Vector2d out = (Eigen::Vector2d(e0.y(), -e0.x()).normalized() + Eigen::Vector2d(e1.y(), -e1.x()).normalized()).normalized();
      EXPECT_GT(s.Distance(v[i] + 0.01 * out), 0.005);
    }
  }
}

TEST(FloorShadow, AWallTurnedOffTheAxesCoversItsOwnStripOnly) {
  Wall wall;
  wall.extents = {4.0, 0.1, 1.0};
  wall.position = {0.0, 0.0, 0.5};
  wall.rotation = Yaw(30);
  const FloorShadow s = WallShadow(wall);
  // the wall's axis runs along (cos 30°, sin 30°); a point 1 m off it, across, is 0.95 m from its face
  const Eigen::Vector2d across(-0.5, std::sqrt(0.75));
  EXPECT_NEAR(s.Distance(across), 0.95, 1e-12);
  EXPECT_TRUE(s.bounds().contains(across));  // its bounding box says the point is in the wall
  EXPECT_FALSE(s.SegmentCrosses(across, 2.0 * across));
  EXPECT_TRUE(s.SegmentCrosses(across, -across));
}

}  // namespace
}  // namespace cobuild::models
