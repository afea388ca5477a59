// Rendering (issue #8): a 1000-part structure at 1280x720. Medians of the
// render alone (into the framebuffer object, and into OSMesa's own buffer as
// the baseline, frames alternating in the same run), render + PNG (level 1)
// in series, and the frame-dump pipeline with encoding on its own thread
// against the serial one.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "render/frame_writer.h"
#include "render/renderer.h"
#include "worlds/generators/scenes.h"

namespace {
using namespace cobuild;
using Clock = std::chrono::steady_clock;
double Ms(Clock::time_point a) { return std::chrono::duration<double, std::milli>(Clock::now() - a).count(); }
double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 60;
  models::World world;
  world.blueprint = std::make_shared<models::Blueprint>(models::Blueprint::Build(worlds::StackGrid(10, 10, 10)));
  world.site = models::DefaultSite(*world.blueprint);
  world.depot = models::DefaultDepot(world.site);
  render::FrameSettings settings;
  settings.camera = render::DefaultCamera(world);
  render::Renderer renderer(world, settings);
  render::FrameSettings osmesa_settings = settings;
  osmesa_settings.target = render::RenderTarget::kOsmesaBuffer;
  render::Renderer osmesa_renderer(world, osmesa_settings);
  render::Snapshot snap;
  snap.placed_by.resize(static_cast<std::size_t>(world.blueprint->size()));
  for (std::size_t v = 0; v < snap.placed_by.size(); ++v) snap.placed_by[v] = v < 700 ? static_cast<int>(v % 5) : -1;
  for (int r = 0; r < 5; ++r) snap.robots.push_back({{-0.5 + 0.3 * r, -0.6}, r >= 3, r, r >= 3 ? 900 : -1});
  std::vector<double> render_ms, png_ms, osmesa_ms;
  long differing_pixels = 0;
  const std::string dir = (std::filesystem::temp_directory_path() / "cobuild_render_bench").string();
  std::filesystem::create_directories(dir);
  renderer.Render(snap);  // warm up
  osmesa_renderer.Render(snap);
  for (int k = 0; k < frames; ++k) {
    snap.t = k;
    auto t_osmesa = Clock::now();
    const render::Image baseline = osmesa_renderer.Render(snap);
    osmesa_ms.push_back(Ms(t_osmesa));
    auto t0 = Clock::now();
    render::Image image = renderer.Render(snap);
    render_ms.push_back(Ms(t0));
    if (k == 0) {  // the same frame from both targets, up to depth-precision ties
      for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
        differing_pixels += !std::equal(image.rgba.begin() + i, image.rgba.begin() + i + 3, baseline.rgba.begin() + i);
      }
    }
    auto t1 = Clock::now();
    std::string error;
    render::WritePng(dir + "/serial.png", image, 1, &error);
    png_ms.push_back(Ms(t1));
  }
  // the pipeline: render here, PNG on the writer's thread
  std::string error;
  auto writer = render::FrameWriter::Open(dir, "", settings.width, settings.height, 30.0, &error);
  auto p0 = Clock::now();
  for (int k = 0; k < frames; ++k) {
    snap.t = k;
    writer->Push(renderer.Render(snap));
  }
  writer->Finish(&error);
  const double pipeline_s = Ms(p0) / 1000.0;
  double serial_sum = 0;
  for (int k = 0; k < frames; ++k) serial_sum += render_ms[k] + png_ms[k];
  std::printf("%d parts at %dx%d, %d frames, %d draw calls per frame (%s)\n", world.blueprint->size(), settings.width,
              settings.height, frames, renderer.last_draw_calls(), renderer.Description().c_str());
  std::printf("pixels of the first frame that differ between the two targets: %ld of %d\n", differing_pixels,
              settings.width * settings.height);
  std::printf("| measure | median |\n| --- | ---: |\n");
  std::printf("| render into OSMesa's buffer (baseline) | %.1f ms |\n", Median(osmesa_ms));
  std::printf("| render into the framebuffer object | %.1f ms |\n| PNG (zlib level 1) | %.1f ms |\n| render + PNG, serial | %.1f ms |\n",
              Median(render_ms), Median(png_ms), Median(render_ms) + Median(png_ms));
  std::printf("| frame dump, serial | %.1f frames/s |\n| frame dump, encoding overlapped | %.1f frames/s |\n",
              frames / (serial_sum / 1000.0), frames / pipeline_s);
  std::filesystem::remove_all(dir);
  return 0;
}
