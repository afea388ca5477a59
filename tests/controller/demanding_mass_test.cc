#include <gtest/gtest.h>

#include "controller/demanding_mass.h"
#include "models/load.h"

namespace cobuild::controller {
namespace {

TEST(DemandingMass, TowerHandWorked) {
  const models::Blueprint bp = models::LoadBlueprintText(R"(types: {b: {box: [1, 1, 1], mass: 1}}
parts:
  - {id: b0, type: b, at: [0, 0, 0.5]}
  - {id: b1, type: b, at: [0, 0, 1.5], needs: [b0]}
  - {id: b2, type: b, at: [0, 0, 2.5], needs: [b1]}
)", "t.yaml", ".");
  DemandingMass state(bp, {});
  // c = 1; ε = 2^(-1·(max(2·1, 0+1)+1)-2) = 2^-5
  EXPECT_EQ(state.c(), 1);
  EXPECT_DOUBLE_EQ(state.log2_epsilon(), -5.0);
  // φ(b0) = φp + ε = 2^(-1·deg⁻(b1)) + 2^-5 = 0.5 + 0.03125
  EXPECT_DOUBLE_EQ(state.Mass(0).ToDouble(), 0.53125);
  EXPECT_TRUE(state.Mass(1).is_zero());
}

}  // namespace
}  // namespace cobuild::controller
