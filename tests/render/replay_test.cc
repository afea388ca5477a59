// A frame of a real run mid-build shows the run's state at that time.
#include "cli/replay.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "models/load.h"
#include "render/frame_writer.h"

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


// The leaning tower's 7th block tips it: run again with its motion recorded,
// the check shows the blocks above the first leaving their places, and the
// clip written from it has the collapse in red in its last frames, none in
// its first (the structure as it was), 15 + one a simulated step of frames.
TEST(FailureMovies, TheLeaningTowersClipShowsTheUpperBlocksMoving) {
  const models::World world = models::LoadWorldFile(std::string(COBUILD_TEST_DATA) + "/worlds/leaning_tower.yaml");
  const engine::UnstableCheck seventh{6, {0, 1, 2, 3, 4, 5}};
  const engine::CheckResult r = engine::RecordCheck(world, seventh);
  ASSERT_FALSE(r.stable);
  ASSERT_FALSE(r.frames.empty());
  const engine::CheckFrame& last = r.frames.back();
  for (const auto& [v, pose] : last.poses) {
    const double moved = (pose.position - world.blueprint->part(v).position).norm();
    if (v >= 1) {
      EXPECT_GT(moved, 0.005) << world.blueprint->part(v).id;
    }
  }
  const std::string dir = ::testing::TempDir() + "/failure_movies";
  std::filesystem::remove_all(dir);
  std::string error;
  ASSERT_EQ(WriteFailureMovies(world, {seventh}, dir, 5, &error), 1) << error;
  const std::string frames = dir + "/01_b06";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(frames)) count += entry.path().extension() == ".png";
  EXPECT_EQ(count, 15 + static_cast<int>(r.frames.size()));
  if (render::FfmpegAvailable()) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/01_b06.mp4"));
  }
  // the frames themselves: red where the moving blocks are, at the end only
  render::FrameSettings settings;
  settings.width = 320;
  settings.height = 180;
  settings.camera.target = {0.1, 0, 0.35};
  settings.camera.eye = {-1.2, -1.6, 1.2};
  render::Renderer renderer(world, settings);
  render::Snapshot snap;
  snap.placed_by.assign(world.blueprint->size(), -1);
  snap.highlight.assign(world.blueprint->size(), 0);
  for (models::PartIndex v = 0; v <= 6; ++v) snap.placed_by[v] = 0;
  for (const engine::PartMotion& m : r.moved) snap.highlight[m.part] = 1;
  auto red = [](const render::Image& image) {
    int n = 0;
    for (std::size_t p = 0; p + 3 < image.rgba.size(); p += 4) {
      n += image.rgba[p] > 150 && image.rgba[p + 1] < 80 && image.rgba[p + 2] < 80;
    }
    return n;
  };
  const render::Image as_placed = renderer.Render(snap);
  EXPECT_GT(red(as_placed), 100);  // the moving parts are marked
  for (const auto& [v, pose] : last.poses) snap.moved.push_back({v, pose.position, pose.rotation});
  const render::Image fallen = renderer.Render(snap);
  std::size_t differ = 0;
  for (std::size_t p = 0; p < fallen.rgba.size(); ++p) differ += fallen.rgba[p] != as_placed.rgba[p];
  EXPECT_GT(differ, 1000u);  // drawn where the check left them
}

}  // namespace
}  // namespace cobuild::cli
