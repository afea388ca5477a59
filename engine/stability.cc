#include "engine/stability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numeric>

#include "models/geometry.h"

namespace cobuild::engine {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

std::uint64_t Mix(std::uint64_t h, double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  h ^= bits;
  return h * 0x100000001b3ULL;
}

// Motion below this share of the rest thresholds is negligible.
constexpr double kNegligibleMotion = 0.05;

}  // namespace

StabilitySettings StabilitySettings::FromWorld(const models::PhysicsConfig& physics) {
  StabilitySettings s;
  s.settle = physics.settle;
  s.tol_position = physics.tol_position;
  s.tol_angle_deg = physics.tol_angle_deg;
  s.screen = physics.screen;
  s.scene.dt = physics.dt;
  s.local_scene = s.scene;
  s.local_scene.solver_iterations = 60;
  s.local_scene.substeps = 1;
  return s;
}

std::string CheckResult::Describe(const models::Blueprint& blueprint) const {
  std::string out;
  char buf[160];
  for (const PartMotion& m : moved) {
    std::snprintf(buf, sizeof buf, "%s%s moved %.3f m / %.1f deg at t = %.3f s", out.empty() ? "" : "; ",
                  blueprint.part(m.part).id.c_str(), m.moved_m, m.turned_deg, m.t_s);
    out += buf;
  }
  if (still_moving) out += std::string(out.empty() ? "" : "; ") + "motion had not died out";
  if (gave_way >= 0) {
    out += "; first to give way: " + blueprint.part(gave_way).id + " (it rested on ";
    if (gave_way_on.empty()) out += gave_way_rest.empty() ? "the ground" : gave_way_rest;
    for (std::size_t k = 0; k < gave_way_on.size(); ++k) out += (k ? ", " : "") + blueprint.part(gave_way_on[k]).id;
    out += ")";
  }
  if (screen == ScreenVerdict::kNoEquilibrium) out += "; statics finds no equilibrium: the whole structure was checked";
  for (const auto& [a, b] : broken_joints) {
    out += (out.empty() ? "" : "; ") + std::string("joint ") + blueprint.part(a).id + "-" + blueprint.part(b).id + " broke";
  }
  return out;
}

Structure::Structure(const models::World& world, StabilitySettings settings)
    : world_(&world), settings_(settings), pools_(std::make_unique<ScenePools>()) {
  const models::Blueprint& bp = *world.blueprint;
  const PartIndex n = bp.size();
  placed_.assign(n, false);
  touching_.assign(n, {});
  bearing_.assign(n, {});
  // the contact graph of the target poses: bounding boxes within contact_gap, by sort and sweep on x
  bounds_ = models::PartBounds(bp);
  const auto& bounds = bounds_;
  screen_ = std::make_unique<EquilibriumScreen>(
      bp, bounds_,
      EquilibriumScreen::Settings{settings_.contact_gap, settings_.scene.ground_friction, settings_.fasten_strength});
  std::vector<PartIndex> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](PartIndex a, PartIndex b) { return bounds[a].min().x() < bounds[b].min().x(); });
  const double gap = settings_.contact_gap;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto& a = bounds[order[i]];
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      const auto& b = bounds[order[j]];
      if (b.min().x() > a.max().x() + gap) break;
      if ((a.min().array() <= b.max().array() + gap).all() && (b.min().array() <= a.max().array() + gap).all()) {
        touching_[order[i]].push_back(order[j]);
        touching_[order[j]].push_back(order[i]);
        // a face contact: the boxes overlap over an area (in two axes), not
        // along an edge or at a corner only
        const Eigen::Array3d overlap = a.max().cwiseMin(b.max()).array() - a.min().cwiseMax(b.min()).array();
        if ((overlap > gap).count() >= 2) {
          bearing_[order[i]].push_back(order[j]);
          bearing_[order[j]].push_back(order[i]);
        }
      }
    }
  }
  for (auto& t : touching_) std::sort(t.begin(), t.end());
  for (auto& t : bearing_) std::sort(t.begin(), t.end());
  // canonical insertion order: by id
  std::vector<PartIndex> by_id(n);
  std::iota(by_id.begin(), by_id.end(), 0);
  std::sort(by_id.begin(), by_id.end(), [&](PartIndex a, PartIndex b) { return bp.part(a).id < bp.part(b).id; });
  id_rank_.assign(n, 0);
  for (PartIndex r = 0; r < n; ++r) id_rank_[by_id[r]] = r;
}

void Structure::Clear() {
  std::fill(placed_.begin(), placed_.end(), false);
  joints_.clear();
  screen_->Clear();
  screen_suspended_ = false;
}

void Structure::Add(PartIndex v) {
  if (placed_[v]) return;
  placed_[v] = true;
  const bool fasten = world_->blueprint->part(v).fasten;
  if (fasten) {
    for (PartIndex u : touching_[v]) {
      if (placed_[u]) joints_.push_back({v, u});
    }
  }
  std::vector<PartIndex> faces;  // the placed parts v is in face contact with
  for (PartIndex u : bearing_[v]) {
    if (placed_[u]) faces.push_back(u);
  }
  screen_->Add(v, faces, fasten);
}

CheckResult Structure::Place(PartIndex v) {
  Add(v);
  CheckResult r = CheckLocal(v);
  if (!settings_.screen) return r;
  if (screen_->Feasible()) {
    screen_suspended_ = false;
    r.screen = ScreenVerdict::kEquilibrium;
    return r;
  }
  if (!r.stable || screen_suspended_) {
    // the local check saw the collapse itself, or a full check has judged
    // this structure already
    screen_suspended_ = true;
    r.screen = ScreenVerdict::kSuspended;
    return r;
  }
  // the local check approves, but no contact forces balance the structure:
  // where it gives way may be far from v, so everything placed moves
  r = CheckAll();
  r.screen = ScreenVerdict::kNoEquilibrium;
  screen_suspended_ = true;
  return r;
}

CheckResult Structure::CheckLocal(PartIndex v) {
  // v and the placed parts within local_hops contact hops
  std::vector<PartIndex> dynamic{v};
  std::vector<int> depth(placed_.size(), -1);
  depth[v] = 0;
  for (std::size_t head = 0; head < dynamic.size(); ++head) {
    const PartIndex u = dynamic[head];
    if (depth[u] == settings_.local_hops) continue;
    for (PartIndex w : bearing_[u]) {
      if (placed_[w] && depth[w] < 0) {
        depth[w] = depth[u] + 1;
        dynamic.push_back(w);
      }
    }
  }
  return CheckParts(dynamic, false, false);
}

CheckResult Structure::CheckAll() {
  std::vector<PartIndex> all;
  for (PartIndex v = 0; v < static_cast<PartIndex>(placed_.size()); ++v) {
    if (placed_[v]) all.push_back(v);
  }
  // when statics finds contact forces that balance every block, a fall can
  // only be Bullet's motion growing: the check stops once the motion has
  // died out. Without that certificate it runs the whole settle time.
  const bool balanced = settings_.early_stop && settings_.screen && screen_->Feasible();
  return CheckParts(all, true, balanced);
}

CheckResult Structure::CheckParts(std::span<const PartIndex> dynamic_parts, bool full, bool balanced) {
  std::vector<std::size_t> broken;
  // (without the early stop every check runs the settle time: no quick verdict could stand)
  if (!full && settings_.early_stop && settings_.quick_iterations > 0 &&
      settings_.quick_iterations < settings_.local_scene.solver_iterations) {
    SceneSettings quick = settings_.local_scene;
    quick.solver_iterations = settings_.quick_iterations;
    CheckResult result = Simulate(dynamic_parts, full, balanced, quick, broken);
    // the quick verdict stands when nothing moved out of tolerance and the
    // motion died out before the settle time (not jitter that never settles)
    const bool died_out = result.simulated_s + 0.5 * quick.dt < settings_.settle;
    if (result.stable && died_out && broken.empty()) {
      ++quick_verdicts_;
      return result;
    }
    ++rechecked_;
    broken.clear();
  }
  CheckResult result = Simulate(dynamic_parts, full, balanced, full ? settings_.scene : settings_.local_scene, broken);
  Commit(broken, result);
  return result;
}

void Structure::Commit(const std::vector<std::size_t>& broken, CheckResult& result) {
  for (std::size_t k : broken) {
    Joint& j = joints_[k];
    j.broken = true;
    screen_->Unfasten(j.a, j.b);
    result.broken_joints.push_back({j.a, j.b});
  }
}

CheckResult Structure::Simulate(std::span<const PartIndex> dynamic_parts, bool full, bool balanced,
                                const SceneSettings& solver, std::vector<std::size_t>& broken) const {
  const bool early_stop = settings_.early_stop && (!full || balanced);
  const models::Blueprint& bp = *world_->blueprint;
  CheckResult result;
  std::vector<char> role(placed_.size(), 0);  // 1 dynamic, 2 fixed
  for (PartIndex v : dynamic_parts) role[v] = 1;
  std::vector<PartIndex> members(dynamic_parts.begin(), dynamic_parts.end());
  auto hold = [&](PartIndex w) {
    if (placed_[w] && role[w] == 0) {
      role[w] = 2;
      members.push_back(w);
    }
  };
  // held fixed: the placed parts in face contact with the moving ones (an
  // edge or a corner carries next to nothing, and a part beside a moving one
  // at an edge or corner only would add contacts, not support), and those a
  // joint holds them to
  for (PartIndex v : dynamic_parts) {
    for (PartIndex w : bearing_[v]) hold(w);
  }
  for (const Joint& j : joints_) {
    if (j.broken) continue;
    if (role[j.a] == 1) hold(j.b);
    if (role[j.b] == 1) hold(j.a);
  }
  std::sort(members.begin(), members.end(), [&](PartIndex a, PartIndex b) { return id_rank_[a] < id_rank_[b]; });
  BulletScene scene(*world_, solver, pools_.get());
  std::vector<int> body(placed_.size(), -1);
  for (PartIndex v : members) {
    const models::Part& part = bp.part(v);
    body[v] = scene.AddPart(bp.type_of(v), part.type, {part.position, part.rotation}, role[v] == 1);
  }
  std::vector<std::size_t> joint_of_scene;
  for (std::size_t k = 0; k < joints_.size(); ++k) {
    const Joint& j = joints_[k];
    if (j.broken || body[j.a] < 0 || body[j.b] < 0 || (role[j.a] == 2 && role[j.b] == 2)) continue;
    scene.Fasten(body[j.a], body[j.b], settings_.fasten_strength);
    joint_of_scene.push_back(k);
  }
  result.dynamic_parts = static_cast<int>(dynamic_parts.size());
  result.fixed_parts = static_cast<int>(members.size() - dynamic_parts.size());

  const double tol_rad = settings_.tol_angle_deg / kRadToDeg;
  std::vector<PartMotion> worst(placed_.size());
  std::vector<bool> out_of_tolerance(placed_.size(), false);
  const int max_steps = static_cast<int>(std::ceil(settings_.settle / solver.dt - 1e-9));
  const int min_steps = static_cast<int>(std::ceil(settings_.min_settle / solver.dt - 1e-9));
  int dying_steps = 0;  // steps in a row at rest and slowing down
  // full checks of a balanced structure: windows of rest_steps steps at
  // rest in a row after min_steps, the current one's peak motion, and how
  // many windows in a row have peaked no higher than the one before
  int rest_run = 0, calmer_windows = 0;
  double window_peak = 0.0, last_window_peak = -1.0;  // -1: no window before
  bool quiet = false;
  bool failed = false;
  int moving = 0;  // steps in a row above the rest thresholds
  double last_motion = std::numeric_limits<double>::infinity();
  for (int step = 1; step <= max_steps; ++step) {
    scene.Step();
    double fastest = 0.0;
    for (PartIndex v : dynamic_parts) {
      const models::Part& part = bp.part(v);
      const Pose pose = scene.PoseOf(body[v]);
      const double moved = (pose.position - part.position).norm();
      const double turned = pose.rotation.angularDistance(part.rotation);
      PartMotion& w = worst[v];
      w.part = v;
      w.moved_m = std::max(w.moved_m, moved);
      w.turned_deg = std::max(w.turned_deg, turned * kRadToDeg);
      if (!out_of_tolerance[v] && (moved > settings_.tol_position || turned > tol_rad)) {
        out_of_tolerance[v] = true;
        w.t_s = scene.time();
        failed = true;
      }
      fastest = std::max({fastest, scene.LinearVelocity(body[v]).norm() / settings_.rest_linear,
                          scene.AngularVelocity(body[v]).norm() / settings_.rest_angular});
    }
    if (settings_.record_every > 0 && step % settings_.record_every == 0) {
      CheckFrame frame{scene.time(), {}};
      for (PartIndex v : dynamic_parts) frame.poses.emplace_back(v, scene.PoseOf(body[v]));
      result.frames.push_back(std::move(frame));
    }
    const bool rest = fastest <= 1.0;
    moving = rest ? 0 : moving + 1;
    // motion dies out: at rest and slowing down (or too slow to matter) for
    // rest_steps steps in a row. A part that starts to tip slowly is at rest
    // at first, but it speeds up.
    const bool dying = rest && (fastest <= last_motion || fastest <= kNegligibleMotion);
    last_motion = fastest;
    dying_steps = dying ? dying_steps + 1 : 0;
    // A large structure at rest jitters (the solver's noise: in a 100-block
    // cube every step is at rest, yet no six in a row slow down), so a full
    // check of a balanced structure also counts the motion as died out when
    // two windows of rest_steps steps at rest in a row each peak no higher
    // than the window before. A tip or a slide that starts slowly speeds up:
    // each window peaks higher than the last (after a jolt, the second).
    if (full && balanced && step > min_steps) {
      if (!rest) {
        rest_run = calmer_windows = 0;
        window_peak = 0.0;
        last_window_peak = -1.0;
      } else {
        window_peak = std::max(window_peak, fastest);
        if (++rest_run % settings_.rest_steps == 0) {
          calmer_windows = last_window_peak >= 0.0 && window_peak <= last_window_peak ? calmer_windows + 1 : 0;
          last_window_peak = window_peak;
          window_peak = 0.0;
          quiet = calmer_windows >= 2;
        }
      }
    }
    // stop early once motion has died out (never while a part is out of
    // tolerance: then the check runs on to name every part that falls)
    if (early_stop && !failed && step >= min_steps && (dying_steps >= settings_.rest_steps || quiet)) break;
  }
  result.simulated_s = scene.time();
  // still moving: above the rest thresholds for the last rest_steps steps
  // (one step over them, among steps under them, is jitter)
  result.still_moving = moving >= settings_.rest_steps;
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (PartIndex v : members) {
    if (role[v] != 1) continue;
    const Pose pose = scene.PoseOf(body[v]);
    if (full) result.final_positions.emplace_back(v, pose.position);
    for (int i = 0; i < 3; ++i) hash = Mix(hash, pose.position[i]);
    hash = Mix(Mix(Mix(Mix(hash, pose.rotation.w()), pose.rotation.x()), pose.rotation.y()), pose.rotation.z());
  }
  result.pose_hash = hash;
  for (std::size_t s = 0; s < joint_of_scene.size(); ++s) {
    if (!scene.JointIntact(static_cast<int>(s))) broken.push_back(joint_of_scene[s]);
  }
  for (PartIndex v = 0; v < static_cast<PartIndex>(placed_.size()); ++v) {
    if (out_of_tolerance[v]) result.moved.push_back(worst[v]);
  }
  // a full check of the whole structure: motion of a few tolerances that
  // died out, where statics finds equilibrium, is the solver creeping
  const auto placed_count = std::count(placed_.begin(), placed_.end(), true);
  const bool whole = full && static_cast<std::ptrdiff_t>(dynamic_parts.size()) == placed_count;
  if (whole && settings_.screen && !result.moved.empty() && !result.still_moving && broken.empty()) {
    const bool small = std::all_of(result.moved.begin(), result.moved.end(), [&](const PartMotion& m) {
      return m.moved_m <= settings_.drift_factor * settings_.tol_position &&
             m.turned_deg <= settings_.drift_factor * settings_.tol_angle_deg;
    });
    if (small && screen_->Feasible()) {
      result.drifted = std::move(result.moved);
      result.moved.clear();
    }
  }
  // the first support to give way: under the lowest part that moved
  for (const PartMotion& m : result.moved) {
    if (result.gave_way < 0 || bounds_[m.part].min().z() < bounds_[result.gave_way].min().z() - 1e-9) result.gave_way = m.part;
  }
  if (result.gave_way >= 0) {
    for (PartIndex u : bearing_[result.gave_way]) {
      if (placed_[u] && !out_of_tolerance[u] && bounds_[u].center().z() < bounds_[result.gave_way].center().z()) {
        result.gave_way_on.push_back(u);
      }
    }
    if (result.gave_way_on.empty()) result.gave_way_rest = WhatIsUnder(result.gave_way);
  }
  result.stable = result.moved.empty() && !result.still_moving;
  return result;
}

// What part v stands on when no placed part holds it up: the ground (its
// bottom within 5 mm of the floor), a wall (a wall's top within 5 mm of its
// bottom, under its footprint), or nothing.
std::string Structure::WhatIsUnder(PartIndex v) const {
  constexpr double kTouch = 0.005;  // m
  const Eigen::AlignedBox3d& box = bounds_[v];
  if (box.min().z() <= kTouch) return "the ground";
  for (const models::Wall& wall : world_->walls) {
    const Eigen::AlignedBox3d wb = models::WallBounds(wall);
    const Eigen::AlignedBox2d shared = models::Footprint(wb).intersection(models::Footprint(box));
    if (!shared.isEmpty() && (shared.sizes().array() > 0.0).all() && std::abs(wb.max().z() - box.min().z()) <= kTouch) {
      return "a wall";
    }
  }
  return "nothing: no part or wall is under it";
}

CheckResult RecordCheck(const models::World& world, const UnstableCheck& check) {
  StabilitySettings settings = StabilitySettings::FromWorld(world.physics);
  settings.record_every = 1;
  Structure s(world, settings);
  for (PartIndex u : check.placed) s.Add(u);
  return check.part >= 0 ? s.Place(check.part) : s.CheckAll();
}

}  // namespace cobuild::engine
