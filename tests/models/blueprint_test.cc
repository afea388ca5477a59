// The blueprint: its parts and the two graphs, Gp and Gr.
#include "models/blueprint.h"

#include <gtest/gtest.h>

#include "models/load.h"

namespace cobuild::models {
namespace {

Blueprint Load(const std::string& text) { return LoadBlueprintText(text, "bp.yaml", COBUILD_TEST_DATA); }

TEST(BlueprintLoad, AccessGraphAndEntries) {
  const Blueprint bp = Load(R"(types: {t: {box: [1, 1, 1], mass: 1}}
parts:
  - {id: a, type: t, at: [0, 0, 0.5], entry: true}
  - {id: b, type: t, at: [1, 0, 0.5], access_from: [a]}
  - {id: c, type: t, at: [2, 0, 0.5], access_from: [a, b]}
)");
  EXPECT_TRUE(bp.part(0).entry);
  EXPECT_FALSE(bp.part(1).entry);
  ASSERT_EQ(bp.AccessFrom(2).size(), 2u);
  ASSERT_EQ(bp.Accessors(0).size(), 2u);  // b and c are accessed from a's location
  EXPECT_EQ(bp.GrEdgeCount(), 3u);
  EXPECT_EQ(bp.candidate_bound(), 2);
}

}  // namespace
}  // namespace cobuild::models
