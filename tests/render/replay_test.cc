// A frame of a real run mid-build shows the run's state at that time.
#include "cli/replay.h"

#include <gtest/gtest.h>

#include "models/load.h"

namespace cobuild::cli {
namespace {

TEST(Replay, FrameMidBuildMatchesTheRun) {
  const models::World world = models::LoadWorldFile(std::string(COBUILD_SOURCE_DIR) + "/worlds/solid_box.yaml");
  engine::RunOptions options;
  options.assembly = 3;
  options.delivery = 2;
  const engine::RunReport report = engine::RunConstruction(world, options);
  ASSERT_TRUE(report.ok()) << engine::RunSummary(report);
  const Replay replay(world, report.log);
  // just before the 40th placement: 39 parts placed, the 40th not drawn yet
  const engine::Placement& fortieth = report.placements[39];
  const double t = fortieth.t - 1e-3;
  const render::Snapshot before = replay.At(t);
  int placed = 0;
  for (int by : before.placed_by) placed += by >= 0;
  EXPECT_EQ(placed, 39);
  const models::PartIndex part = *world.blueprint->Find(fortieth.part);
  EXPECT_EQ(before.placed_by[part], -1);
  const render::Snapshot after = replay.At(fortieth.t + 1e-3);
  EXPECT_EQ(after.placed_by[part], fortieth.robot);
  EXPECT_EQ(before.robots.size(), 5u);  // 3 assembly + 2 delivery robots on the floor

  render::FrameSettings settings;
  settings.width = 320;
  settings.height = 240;
  settings.camera = render::DefaultCamera(world, 320.0 / 240.0);
  settings.ghosts = false;
  render::Renderer renderer(world, settings);
  const render::Image a = renderer.Render(before);
  const render::Image b = renderer.Render(after);
  // not blank, and the new part changes the picture in the robot's colour
  const Eigen::Vector3f color = render::RobotColor(fortieth.robot);
  int differ = 0, colored = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t* p = a.at(x, y);
      const std::uint8_t* q = b.at(x, y);
      if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) < 30) continue;
      ++differ;
      // shaded, so compare the dominant channel with the robot colour's
      int top = 0;
      for (int c = 1; c < 3; ++c) top = q[c] > q[top] ? c : top;
      int want = 0;
      for (int c = 1; c < 3; ++c) want = color[c] > color[want] ? c : want;
      colored += top == want;
    }
  }
  EXPECT_GT(differ, 20);
  EXPECT_GT(colored, differ / 2);
}

}  // namespace
}  // namespace cobuild::cli
