// cobuild validate: the structural checks, then Gp checked physically with
// Bullet (missing and superfluous dependencies, unstable build orders) and
// Gr with the run's model of a robot.
#include "engine/validation.h"

#include <gtest/gtest.h>

#include "models/load.h"

namespace cobuild::engine {
namespace {

ValidationReport Validate(const std::string& blueprint) {
  std::string nested = "  ";  // the blueprint, nested under `blueprint:`
  for (char ch : blueprint) {
    nested += ch;
    if (ch == '\n') nested += "  ";
  }
  return ValidateWorld(models::LoadWorldText("blueprint:\n" + nested, "w.yaml", "."), {});
}

const char* kBlock = "types:\n  b: {box: [0.2, 0.2, 0.1], mass: 1.0}\n";

const char* kLintel = "types:\n"
                      "  post: {box: [0.1, 0.1, 0.4], mass: 2.0}\n"
                      "  lintel: {box: [0.6, 0.1, 0.1], mass: 1.0}\n"
                      "parts:\n"
                      "  - {id: left, type: post, at: [0, 0, 0.2]}\n"
                      "  - {id: right, type: post, at: [0.5, 0, 0.2]}\n";

TEST(PhysicalValidation, TowerOfThree) {
  const std::string good = std::string(kBlock) + "parts:\n  - {id: b0, type: b, at: [0, 0, 0.05]}\n"
                           "  - {id: b1, type: b, at: [0, 0, 0.15], needs: [b0]}\n"
                           "  - {id: b2, type: b, at: [0, 0, 0.25], needs: [b1]}\n";
  const ValidationReport ok = Validate(good);
  EXPECT_TRUE(ok.ok);
  EXPECT_TRUE(ok.missing.empty());
  EXPECT_TRUE(ok.superfluous.empty());
  std::string bad = good;
  bad.replace(bad.find(", needs: [b1]"), 13, "");
  const ValidationReport r = Validate(bad);
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.missing.size(), 1u);
  EXPECT_EQ(r.missing[0].part, "b2");
  EXPECT_NE(r.missing[0].detail.find("stable once any of these is placed too: b1"), std::string::npos)
      << r.missing[0].detail;
}

TEST(PhysicalValidation, LintelNeedsBothPosts) {
  const ValidationReport one = Validate(std::string(kLintel) + "  - {id: top, type: lintel, at: [0.25, 0, 0.45], needs: [left]}\n");
  ASSERT_EQ(one.missing.size(), 1u);
  EXPECT_EQ(one.missing[0].part, "top");
  EXPECT_NE(one.missing[0].detail.find("right"), std::string::npos);
  const ValidationReport both = Validate(std::string(kLintel) + "  - {id: top, type: lintel, at: [0.25, 0, 0.45], needs: [left, right]}\n");
  EXPECT_TRUE(both.ok);
  EXPECT_TRUE(both.missing.empty());
  EXPECT_TRUE(both.superfluous.empty());
}

TEST(PhysicalValidation, UnrelatedNeedIsSuperfluous) {
  const ValidationReport r = Validate(std::string(kBlock) + "parts:\n  - {id: a, type: b, at: [0, 0, 0.05]}\n"
                                      "  - {id: far, type: b, at: [2, 0, 0.05], needs: [a]}\n");
  EXPECT_TRUE(r.ok);  // a warning, not a failure
  ASSERT_EQ(r.superfluous.size(), 1u);
  EXPECT_EQ(r.superfluous[0].from, "a");
  EXPECT_EQ(r.superfluous[0].to, "far");
}

// Cylinder columns: a beam whose ends rest on two column tops, declared to
// need only one of them, is named, with the other column as the fix.
TEST(PhysicalValidation, ABeamOnOneColumnNamesTheOther) {
  const char* columns = "types:\n"
                        "  column: {cylinder: {radius: 0.08, length: 0.8}, mass: 6.0}\n"
                        "  beam: {box: [1.0, 0.16, 0.12], mass: 4.0}\n"
                        "parts:\n"
                        "  - {id: c0, type: column, at: [0, 0, 0.4]}\n"
                        "  - {id: c1, type: column, at: [1, 0, 0.4]}\n";
  const ValidationReport both = Validate(std::string(columns) + "  - {id: b, type: beam, at: [0.5, 0, 0.86], needs: [c0, c1]}\n");
  EXPECT_TRUE(both.ok);
  EXPECT_TRUE(both.missing.empty());
  const ValidationReport one = Validate(std::string(columns) + "  - {id: b, type: beam, at: [0.5, 0, 0.86], needs: [c0]}\n");
  EXPECT_FALSE(one.ok);
  ASSERT_EQ(one.missing.size(), 1u);
  EXPECT_EQ(one.missing[0].part, "b");
  EXPECT_NE(one.missing[0].detail.find("stable once any of these is placed too: c1"), std::string::npos)
      << one.missing[0].detail;
}

TEST(PhysicalValidation, SeesawTipsInSomeOrders) {
  // a plank balanced on a pivot, a weight for each end: whichever weight comes first tips it
  const ValidationReport r = Validate("types:\n"
                                      "  pivot: {box: [0.1, 0.1, 0.2], mass: 5.0}\n"
                                      "  plank: {box: [1.0, 0.1, 0.04], mass: 0.5}\n"
                                      "  weight: {box: [0.1, 0.1, 0.1], mass: 2.0}\n"
                                      "parts:\n"
                                      "  - {id: pivot, type: pivot, at: [0, 0, 0.1]}\n"
                                      "  - {id: plank, type: plank, at: [0, 0, 0.22], needs: [pivot]}\n"
                                      "  - {id: wl, type: weight, at: [-0.45, 0, 0.29], needs: [plank]}\n"
                                      "  - {id: wr, type: weight, at: [0.45, 0, 0.29], needs: [plank]}\n");
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.unstable_orders.empty());
  for (const auto& o : r.unstable_orders) {
    EXPECT_EQ(o.prefix.size(), 3u);  // pivot, plank, the first weight
    EXPECT_TRUE(o.part == "wl" || o.part == "wr");
  }
  ASSERT_EQ(r.missing.size(), 2u);  // each weight alone tips it; the other would balance it
  EXPECT_NE(r.missing[0].detail.find("stable once any of these is placed too: wr"), std::string::npos)
      << r.missing[0].detail;
}

}  // namespace
}  // namespace cobuild::engine
