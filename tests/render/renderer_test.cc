// OSMesa, libpng and ffmpeg for real.
#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "render/frame_writer.h"
#include "models/load.h"

namespace cobuild::render {
namespace {

const std::string kData = COBUILD_TEST_DATA;

models::World Tower() {
  return models::LoadWorldText(R"(blueprint:
  types:
    block: {box: [0.4, 0.4, 0.2], mass: 1}
    peg: {cylinder: {radius: 0.1, length: 0.4}, mass: 0.2}
  parts:
    - {id: b0, type: block, at: [0, 0, 0.1]}
    - {id: b1, type: block, at: [0, 0, 0.3], needs: [b0]}
    - {id: b2, type: block, at: [0, 0, 0.5], needs: [b1]}
    - {id: p0, type: peg, at: [0.7, 0, 0.2]}
    - {id: p1, type: peg, at: [-0.7, 0, 0.2]}
site: {min: [-1, -1], max: [1, 1]}
depot: [2, 0]
walls:
  - {box: [2.2, 0.05, 0.4], at: [0, 1.1, 0.2]}
)",
                               "tower.yaml", kData);
}

FrameSettings Small(const models::World& world) {
  FrameSettings s;
  s.width = 320;
  s.height = 240;
  s.camera = DefaultCamera(world, 320.0 / 240.0);
  return s;
}

Snapshot TowerMidBuild() {
  Snapshot s;
  s.t = 12.5;
  s.placed_by = {0, 1, -1, 2, -1};
  s.robots = {{{0.6, -0.6}, false, 0, -1}, {{1.5, 0.5}, true, 0, 2}};
  return s;
}

// Compares with a golden PNG: mean and max per-channel difference. With
// COBUILD_UPDATE_GOLDENS=1 it rewrites the golden; on failure it writes the
// actual image next to the test's temporary files.
void ExpectMatchesGolden(const Image& actual, const std::string& name) {
  const std::string golden = kData + "/golden/" + name + ".png";
  std::string error;
  if (std::getenv("COBUILD_UPDATE_GOLDENS") != nullptr) {
    ASSERT_TRUE(WritePng(golden, actual, 9, &error)) << error;
  }
  Image expected;
  ASSERT_TRUE(ReadPng(golden, &expected, &error)) << error << " (COBUILD_UPDATE_GOLDENS=1 writes it)";
  ASSERT_EQ(expected.width, actual.width);
  ASSERT_EQ(expected.height, actual.height);
  double sum = 0.0;
  int worst = 0;
  for (std::size_t k = 0; k < actual.rgba.size(); ++k) {
    const int d = std::abs(int(actual.rgba[k]) - int(expected.rgba[k]));
    sum += d;
    worst = std::max(worst, d);
  }
  const double mean = sum / static_cast<double>(actual.rgba.size());
  if (mean > 1.0 || worst > 96) {
    const std::string out = testing::TempDir() + "/" + name + ".actual.png";
    WritePng(out, actual, 1, &error);
    ADD_FAILURE() << name << ": mean difference " << mean << ", max " << worst << "; actual image: " << out;
  }
}

int CountNear(const Image& image, const Eigen::Vector3f& rgb, int tolerance) {
  int n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.at(x, y);
      bool near = true;
      for (int c = 0; c < 3; ++c) near = near && std::abs(int(p[c]) - int(255 * rgb[c])) <= tolerance;
      n += near;
    }
  }
  return n;
}

TEST(Renderer, GoldenTowerMidBuild) {
  const models::World world = Tower();
  Renderer renderer(world, Small(world));
  ExpectMatchesGolden(renderer.Render(TowerMidBuild()), "tower_mid_build");
  EXPECT_LE(renderer.last_draw_calls(), 6);  // batched: one draw per shape and pass
}

TEST(Renderer, GoldenTowerOrbitNoGhosts) {
  const models::World world = Tower();
  FrameSettings s = Small(world);
  s.ghosts = false;
  s.camera.orbit_deg_per_s = 6.0;
  Renderer renderer(world, s);
  Snapshot all = TowerMidBuild();
  all.placed_by = {0, 1, 2, 3, 4};
  ExpectMatchesGolden(renderer.Render(all), "tower_orbit_complete");
}

// The framebuffer object (the default target) and OSMesa's own buffer give
// the same frame, the right way up: both renderers live in one process and
// each frame makes its own context current.
TEST(Renderer, FramebufferObjectAndOsmesaBufferAgree) {
  const models::World world = Tower();
  FrameSettings settings = Small(world);
  Renderer fbo(world, settings);
  settings.target = RenderTarget::kOsmesaBuffer;
  Renderer osmesa(world, settings);
  const Image a = fbo.Render(TowerMidBuild());
  const Image b = osmesa.Render(TowerMidBuild());
  const Image c = fbo.Render(TowerMidBuild());
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  EXPECT_EQ(a.rgba, c.rgba);
  int differing = 0;
  for (std::size_t k = 0; k < a.rgba.size(); k += 4) {
    differing += !std::equal(a.rgba.begin() + k, a.rgba.begin() + k + 3, b.rgba.begin() + k);
  }
  // depth ties on the grid lines may fall either way; nothing else differs
  EXPECT_LT(differing, a.width * a.height / 500);
  // and it is a real frame: the top row is the sky's light grey, the bottom
  // row the darker floor (a frame upside down fails this)
  EXPECT_GT(a.at(a.width / 2, 0)[0], a.at(a.width / 2, a.height - 1)[0] + 10);
}

TEST(Renderer, FrameShowsWhatIsPlacedAndNothingElse) {
  const models::World world = Tower();
  FrameSettings s = Small(world);
  s.ghosts = false;
  s.overlay = false;
  Renderer renderer(world, s);
  Snapshot snap;
  snap.placed_by = {-1, -1, -1, 4, -1};  // only p0, placed by robot 4
  const Image with = renderer.Render(snap);
  snap.placed_by[3] = -1;
  const Image without = renderer.Render(snap);
  // where the two frames differ, the pixels are robot 4's purple (shaded):
  // red and blue above green
  int differ = 0, purple = 0;
  for (int y = 0; y < with.height; ++y) {
    for (int x = 0; x < with.width; ++x) {
      const std::uint8_t* a = with.at(x, y);
      const std::uint8_t* b = without.at(x, y);
      if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) < 30) continue;
      ++differ;
      purple += a[2] > a[1] + 20 && a[0] > a[1] + 10;
    }
  }
  EXPECT_GT(differ, 100);
  EXPECT_GT(purple, differ * 9 / 10);
  // not blank: many distinct shades
  std::set<int> shades;
  for (std::size_t k = 0; k < with.rgba.size(); k += 4) shades.insert(with.rgba[k] / 8);
  EXPECT_GT(shades.size(), 8u);
}

// A frame is an opaque picture, ghosts included (they blend their colour, not the
// frame's alpha), and its PNG is RGB; an image with transparency keeps its alpha.
TEST(Renderer, FramesAreOpaqueAndTheirPngIsRgb) {
  const models::World world = Tower();
  Renderer renderer(world, Small(world));
  const Image frame = renderer.Render(TowerMidBuild());  // b2 and p1 are ghosts
  int translucent = 0;
  for (std::size_t i = 3; i < frame.rgba.size(); i += 4) translucent += frame.rgba[i] != 255;
  EXPECT_EQ(translucent, 0);
  auto color_type = [](const std::string& path) {  // byte 25 of a PNG: IHDR's colour type
    std::FILE* f = std::fopen(path.c_str(), "rb");
    unsigned char header[26] = {0};
    const std::size_t n = f ? std::fread(header, 1, sizeof header, f) : 0;
    if (f) std::fclose(f);
    return n == sizeof header ? int(header[25]) : -1;
  };
  std::string error;
  const std::string opaque = testing::TempDir() + "/opaque.png", clear = testing::TempDir() + "/clear.png";
  ASSERT_TRUE(WritePng(opaque, frame, 1, &error)) << error;
  EXPECT_EQ(color_type(opaque), 2);  // RGB
  Image back;
  ASSERT_TRUE(ReadPng(opaque, &back, &error)) << error;
  EXPECT_EQ(back.rgba, frame.rgba);
  Image see_through = frame;
  see_through.rgba[3] = 7;
  ASSERT_TRUE(WritePng(clear, see_through, 1, &error)) << error;
  EXPECT_EQ(color_type(clear), 6);  // RGBA
  ASSERT_TRUE(ReadPng(clear, &back, &error)) << error;
  EXPECT_EQ(back.rgba, see_through.rgba);
}

// A PNG cut short, or with its header's bytes spoiled, is an error named
// by the reader (libpng's longjmp back to it), not a crash.
TEST(PngWriter, ABrokenPngIsAnErrorNotACrash) {
  Image frame;
  frame.width = 16;
  frame.height = 8;
  frame.rgba.assign(16 * 8 * 4, 200);
  const std::string whole = testing::TempDir() + "/whole.png";
  std::string error;
  ASSERT_TRUE(WritePng(whole, frame, 1, &error)) << error;
  std::ifstream in(whole, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 40u);
  std::string spoiled = bytes;
  spoiled[20] = static_cast<char>(0xff);  // the width's high byte: far too wide, and the header's CRC fails
  for (const std::string& broken : {bytes.substr(0, bytes.size() / 2), spoiled}) {
    const std::string path = testing::TempDir() + "/broken.png";
    std::ofstream(path, std::ios::binary) << broken;
    Image back;
    error.clear();
    EXPECT_FALSE(ReadPng(path, &back, &error));
    EXPECT_EQ(error, "cannot decode PNG '" + path + "'");
  }
}

TEST(Renderer, OverlayWritesText) {
  Image image{64, 16, std::vector<std::uint8_t>(64 * 16 * 4, 255)};
  DrawText(image, 1, 1, "t = 1.5", 1, {0, 0, 0});
  EXPECT_GT(CountNear(image, {0, 0, 0}, 1), 20);
}

TEST(FrameWriter, PngFramesAndAMovieThatFfprobeReads) {
  ASSERT_TRUE(FfmpegAvailable()) << "ffmpeg is part of the setup (scripts/setup.sh)";
  const models::World world = Tower();
  Renderer renderer(world, Small(world));
  const std::string dir = testing::TempDir() + "/frames_test";
  const std::string movie = testing::TempDir() + "/movie_test.mp4";
  std::filesystem::remove_all(dir);
  std::string error;
  auto writer = FrameWriter::Open(dir, movie, 320, 240, 30.0, &error);
  ASSERT_NE(writer, nullptr) << error;
  Snapshot snap = TowerMidBuild();
  for (int k = 0; k < 12; ++k) {
    snap.t = k;
    writer->Push(renderer.Render(snap));
  }
  ASSERT_TRUE(writer->Finish(&error)) << error;
  EXPECT_EQ(writer->frames(), 12);
  EXPECT_TRUE(std::filesystem::exists(dir + "/frame_000011.png"));
  Image back;
  ASSERT_TRUE(ReadPng(dir + "/frame_000000.png", &back, &error)) << error;
  EXPECT_EQ(back.width, 320);
  const std::string probe = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                            "stream=width,height,nb_read_frames -of csv=p=0 '" + movie + "'";
  std::FILE* pipe = popen(probe.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char line[128] = {0};
  ASSERT_NE(std::fgets(line, sizeof line, pipe), nullptr);
  pclose(pipe);
  EXPECT_EQ(std::string(line), "320,240,12\n");
  // odd sizes are refused for movies, with a clear message
  EXPECT_EQ(FrameWriter::Open("", movie, 321, 240, 30.0, &error), nullptr);
  EXPECT_NE(error.find("even width and height"), std::string::npos);
}

}  // namespace
}  // namespace cobuild::render
