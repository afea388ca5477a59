// The referee's rules on hand-worked cases: order_gp, shut_in, unstable,
// and the sweep that refuses a drive.
#include "engine/referee.h"

#include <gtest/gtest.h>

#include "models/load.h"

namespace cobuild::engine {
namespace {

// a and b are entries, b needs a, and c is reached from where a or b goes:
// once both are placed before c, c has no access chain.
models::World Chain() {
  return models::LoadWorldText(R"(blueprint:
  types:
    t: {box: [0.2, 0.2, 0.2], mass: 1.0}
  parts:
    - {id: a, type: t, at: [0, 0, 0.1], entry: true}
    - {id: b, type: t, at: [1, 0, 0.1], needs: [a], entry: true}
    - {id: c, type: t, at: [2, 0, 0.1], access_from: [a, b]}
site: {min: [-1, -1], max: [3, 1]}
walls:
  - {box: [0.1, 2.0, 1.0], at: [0.5, 3.0, 0.5]}
)",
                               "chain.yaml", ".");
}

TEST(Referee, PlacingAChildBeforeItsParentBreaksOrderGp) {
  const models::World w = Chain();
  Referee referee(w, false);
  std::vector<char> placed(3, 0);
  referee.PartDown(1, placed, 2.5);  // b before a
  ASSERT_EQ(referee.violations().size(), 1u);
  EXPECT_EQ(referee.violations()[0].kind, "order_gp");
  EXPECT_EQ(referee.violations()[0].part, "b");
  EXPECT_EQ(referee.violations()[0].t, 2.5);
  EXPECT_NE(referee.violations()[0].detail.find("Gp parent a"), std::string::npos);
}

TEST(Referee, ShuttingAPartInIsNamed) {
  const models::World w = Chain();
  Referee referee(w, false);
  std::vector<char> placed(3, 0);
  referee.PartDown(0, placed, 1.0);  // a: c is still reached from where b goes
  EXPECT_TRUE(referee.violations().empty());
  placed[0] = 1;
  referee.PartDown(1, placed, 2.0);  // b: nowhere left to reach c from
  ASSERT_EQ(referee.violations().size(), 1u);
  EXPECT_EQ(referee.violations()[0].kind, "shut_in");
  EXPECT_EQ(referee.violations()[0].part, "b");
  EXPECT_NE(referee.violations()[0].detail.find("left c with no access chain"), std::string::npos);
}

TEST(Referee, AFloatingPartIsUnstable) {
  const models::World w = models::LoadWorldText(R"(blueprint:
  types: {t: {box: [0.2, 0.2, 0.2], mass: 1.0}}
  parts:
    - {id: high, type: t, at: [0, 0, 0.5]}
)",
                                                "float.yaml", ".");
  Referee referee(w, true);
  referee.PartDown(0, std::vector<char>(1, 0), 3.0);
  ASSERT_EQ(referee.violations().size(), 1u);
  EXPECT_EQ(referee.violations()[0].kind, "unstable");
  EXPECT_EQ(referee.violations()[0].part, "high");
}

TEST(Referee, ADriveThroughAWallOrARobotIsRefused) {
  const models::World w = Chain();
  Referee referee(w, true);
  const std::vector<char> none(3, 0);
  const controller::FloorPath through_wall{{{0, 2.0}, {1, 2.0}}, 1.0, {}};
  const auto hit = referee.CheckDrive(none, {}, through_wall, -1);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NE(hit->find("path_collision: segment 0 of 1"), std::string::npos) << *hit;
  const controller::FloorPath clear{{{0, -0.5}, {2, -0.5}}, 2.0, {}};
  EXPECT_FALSE(referee.CheckDrive(none, {}, clear, -1).has_value());
  // a robot at rest on the way
  const std::vector<Eigen::Vector2d> parked{{1.0, -0.5}};
  EXPECT_TRUE(referee.CheckDrive(none, parked, clear, -1).has_value());
  // a placed part on the way
  const controller::FloorPath over_b{{{0.5, 0}, {1.5, 0}}, 1.0, {}};
  std::vector<char> b_placed(3, 0);
  b_placed[1] = 1;
  EXPECT_TRUE(referee.CheckDrive(b_placed, {}, over_b, -1).has_value());
  EXPECT_TRUE(referee.violations().empty());  // a refused drive is a refusal, not a violation
}

}  // namespace
}  // namespace cobuild::engine
