#include "cli/replay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <cstdlib>
#include <sstream>

#include "models/geometry.h"
#include "models/load.h"
#include "render/frame_writer.h"

namespace cobuild::cli {

Replay::Replay(const models::World& world, std::vector<engine::LogEvent> events) : world_(world) {
  std::stable_sort(events.begin(), events.end(), [](const auto& a, const auto& b) { return a.t < b.t; });
  auto track = [&](bool delivery, int index) -> Track& {
    for (auto& t : tracks_) {
      if (t.delivery == delivery && t.index == index) return t;
    }
    tracks_.push_back({delivery, index, {}, {}});
    return tracks_.back();
  };
  for (const auto& e : events) {
    end_ = std::max(end_, e.t);
    Track& t = track(e.delivery, e.robot);
    t.positions.push_back({e.t, e.position});
    if (e.kind == engine::LogKind::kLoad && e.part >= 0) t.loads.push_back({e.t, e.part});
    if (e.kind == engine::LogKind::kHandover) t.loads.push_back({e.t, -1});
    if (e.kind == engine::LogKind::kPlace && e.part >= 0) placements_.push_back({e.t, {e.part, t.index}});
  }
  std::sort(tracks_.begin(), tracks_.end(), [](const Track& a, const Track& b) {
    return a.delivery != b.delivery ? !a.delivery : a.index < b.index;
  });
}

render::Snapshot Replay::At(double t) const {
  render::Snapshot s;
  s.t = t;
  s.placed_by.assign(static_cast<std::size_t>(world_.blueprint->size()), -1);
  for (const auto& [when, what] : placements_) {
    if (when <= t) s.placed_by[what.first] = what.second;
  }
  for (const Track& track : tracks_) {
    if (track.positions.empty() || track.positions.front().first > t) continue;
    render::RobotPose pose;
    pose.delivery = track.delivery;
    pose.team_index = track.index;
    // the last logged position before t, moving on towards the next one
    auto next = std::upper_bound(track.positions.begin(), track.positions.end(), t,
                                 [](double x, const auto& p) { return x < p.first; });
    const auto& prev = *(next - 1);
    pose.position = prev.second;
    if (next != track.positions.end() && next->first > prev.first) {
      const double a = (t - prev.first) / (next->first - prev.first);
      pose.position = prev.second + a * (next->second - prev.second);
    }
    for (const auto& [when, part] : track.loads) {
      if (when <= t) pose.carrying = part;
    }
    s.robots.push_back(pose);
  }
  return s;
}

std::string Replay::LoggedWorld(const std::string& path) {
  std::istringstream in(models::ReadInputFile(path));
  std::string line;
  while (std::getline(in, line) && !line.empty() && line[0] == '#') {
    if (line.rfind("# world: ", 0) == 0) return line.substr(9);
  }
  return "";
}

std::vector<engine::LogEvent> Replay::ReadLog(const std::string& path, const models::World& world) {
  const std::string text = models::ReadInputFile(path);
  std::vector<engine::LogEvent> out;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line != "t,event,robot,part,x,y") throw models::InputError({path, number, 1}, "not a cobuild run log (header t,event,robot,part,x,y)");
      header = true;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    if (cells.size() == 5 && !line.empty() && line.back() == ',') cells.push_back("");
    if (cells.size() != 6) throw models::InputError({path, number, 1}, "expected 6 values");
    engine::LogEvent e;
    char* end = nullptr;
    e.t = std::strtod(cells[0].c_str(), &end);
    if (*end != '\0') throw models::InputError({path, number, 1}, "bad time '" + cells[0] + "'");
    const std::optional<engine::LogKind> kind = engine::ParseLogKind(cells[1]);
    if (!kind) throw models::InputError({path, number, 1}, "unknown event '" + cells[1] + "'");
    e.kind = *kind;
    // the robot: a (assembly) or d (delivery) and its index in the team
    const std::string& robot = cells[2];
    const bool team = !robot.empty() && (robot[0] == 'a' || robot[0] == 'd');
    const long index = robot.size() > 1 ? std::strtol(robot.c_str() + 1, &end, 10) : -1;
    if (!team || *end != '\0' || index < 0 || index > 32767) {
      throw models::InputError({path, number, 1}, "bad robot '" + robot + "' (a0, d1, ...)");
    }
    e.delivery = robot[0] == 'd';
    e.robot = static_cast<std::int16_t>(index);
    if (!cells[3].empty()) {
      const std::optional<models::PartIndex> part = world.blueprint->Find(cells[3]);
      if (!part) throw models::InputError({path, number, 1}, "part '" + cells[3] + "' is not in the world's blueprint");
      e.part = *part;
    }
    e.position = {std::strtod(cells[4].c_str(), nullptr), std::strtod(cells[5].c_str(), nullptr)};
    out.push_back(e);
  }
  if (!header) throw models::InputError({path, 0, 0}, "empty run log");
  return out;
}

int RenderReplay(const models::World& world, const Replay& replay, const render::FrameSettings& settings, double every,
                 const std::string& frames_dir, const std::string& movie, std::string* error) {
  auto writer = render::FrameWriter::Open(frames_dir, movie, settings.width, settings.height, 30.0, error);
  if (!writer) return -1;
  render::Renderer renderer(world, settings);
  const double end = replay.end_time() + 1.0;
  const int count = static_cast<int>(std::floor(end / every)) + 1;
  for (int k = 0; k < count; ++k) writer->Push(renderer.Render(replay.At(k * every)));
  if (!writer->Finish(error)) return -1;
  return writer->frames();
}

int WriteFailureMovies(const models::World& world, const std::vector<engine::UnstableCheck>& checks,
                       const std::string& dir, int max_clips, std::string* error) {
  std::error_code made;
  std::filesystem::create_directories(dir, made);
  if (made) {
    *error = dir + ": error: cannot make the folder: " + made.message();
    return -1;
  }
  render::FrameSettings settings;
  settings.width = 960;
  settings.height = 540;
  render::Renderer renderer(world, settings);
  const models::Blueprint& bp = *world.blueprint;
  const std::vector<Eigen::AlignedBox3d>& bounds = models::PartBounds(bp);
  const bool movie = render::FfmpegAvailable();
  int clips = 0;
  for (const engine::UnstableCheck& check : checks) {
    if (clips >= max_clips) break;
    const engine::CheckResult r = engine::RecordCheck(world, check);
    char name[32];
    std::snprintf(name, sizeof name, "%02d_", clips + 1);
    const std::string stem = dir + "/" + name + (check.part >= 0 ? bp.part(check.part).id : std::string("final"));
    auto writer = render::FrameWriter::Open(stem, movie ? stem + ".mp4" : "", settings.width, settings.height, 30.0, error);
    if (!writer) return -1;
    // the camera on the placed parts, from the default's side, far enough
    // back for their bounding sphere to fit the frame's height
    Eigen::AlignedBox3d seen;
    for (models::PartIndex u : check.placed) seen.extend(bounds[u]);
    if (check.part >= 0) seen.extend(bounds[check.part]);
    const double radius = std::max(0.25, 0.5 * seen.sizes().norm());
    const render::Camera side;
    const Eigen::Vector3d along = (side.eye - side.target).normalized();
    renderer.SetCamera({seen.center() + along * (1.3 * radius / std::sin(0.5 * side.fov_deg * std::numbers::pi / 180.0)), seen.center(),
                        side.fov_deg, 0.0});
    render::Snapshot snap;
    snap.placed_by.assign(bp.size(), -1);
    for (models::PartIndex u : check.placed) snap.placed_by[u] = 0;
    snap.highlight.assign(bp.size(), 0);
    for (const engine::PartMotion& m : r.moved) snap.highlight[m.part] = 1;
    if (check.part >= 0) {
      snap.placed_by[check.part] = 0;
      snap.highlight[check.part] = 2;
    }
    const std::string what = check.part >= 0 ? "   placed " + bp.part(check.part).id : std::string("   all placed");
    snap.caption = "t = 0.000 s" + what;
    for (int k = 0; k < 15; ++k) writer->Push(renderer.Render(snap));  // as it was
    for (const engine::CheckFrame& frame : r.frames) {
      snap.moved.clear();
      for (const auto& [v, pose] : frame.poses) snap.moved.push_back({v, pose.position, pose.rotation});
      char caption[32];
      std::snprintf(caption, sizeof caption, "t = %.3f s", frame.t_s);
      snap.caption = caption + what;
      writer->Push(renderer.Render(snap));
    }
    if (!writer->Finish(error)) return -1;
    ++clips;
  }
  return clips;
}

}  // namespace cobuild::cli
