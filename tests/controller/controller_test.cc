// The controller registry and robot names.
#include "controller/controller.h"

#include <gtest/gtest.h>

#include "models/load.h"

namespace cobuild::controller {
namespace {

TEST(Registry, TheLibrarysControllersAreThereByName) {
  const std::vector<std::string> names = ControllerNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "paper"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "centralized"), names.end());
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  const models::World world = models::LoadWorldOrBlueprintFile(std::string(COBUILD_SOURCE_DIR) + "/worlds/examples/tower3.yaml");
  EXPECT_NE(MakeController("paper", world), nullptr);
  EXPECT_NE(MakeController("centralized", world), nullptr);
  EXPECT_EQ(MakeController("no-such-controller", world), nullptr);
}

TEST(Registry, ANameIsTakenOnce) {
  auto factory = [](const models::World& w) { return MakeController("paper", w); };
  EXPECT_TRUE(RegisterController("test-once", factory));
  EXPECT_FALSE(RegisterController("test-once", factory));
  EXPECT_FALSE(RegisterController("paper", factory));
}

TEST(RobotNames, TeamLetterAndIndex) {
  EXPECT_EQ(RobotName(Assembler(0)), "a0");
  EXPECT_EQ(RobotName(Deliverer(12)), "d12");
}

}  // namespace
}  // namespace cobuild::controller
