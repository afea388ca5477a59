// Per-placement check cost while building a 10 x 10 x 10 block cube one part
// at a time (issue #5, #18): the placement check (the static screen over the
// whole structure, then the new part and 2 contact hops dynamic, their
// neighbours fixed, early stop) against the same local check without the
// screen, placement by placement in the same run, and against the naive way
// (every placed part dynamic for the whole settle time); and a convex sweep
// in a world of 10^4 placed parts. Prints medians and a hash of the verdicts
// next to the times.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "engine/bullet_scene.h"
#include "engine/stability.h"
#include "models/load.h"
#include "worlds/generators/scenes.h"

namespace {

using namespace cobuild;
using Clock = std::chrono::steady_clock;

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

models::World CubeWorld(int n) {
  models::World world;
  world.blueprint = std::make_shared<models::Blueprint>(models::Blueprint::Build(worlds::StackGrid(n, n, n)));
  world.site = models::DefaultSite(*world.blueprint);
  world.depot = models::DefaultDepot(world.site);
  return world;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 10;
  const int naive_every = argc > 2 ? std::atoi(argv[2]) : 20;
  const models::World world = CubeWorld(n);
  const int parts = world.blueprint->size();
  // StackGrid lists parts layer by layer: a valid build order
  engine::StabilitySettings local_settings = engine::StabilitySettings::FromWorld(world.physics);
  engine::StabilitySettings naive_settings = local_settings;
  naive_settings.early_stop = false;
  engine::StabilitySettings unscreened_settings = local_settings;
  unscreened_settings.screen = false;
  engine::Structure local(world, local_settings);
  engine::Structure unscreened(world, unscreened_settings);
  engine::Structure naive(world, naive_settings);
  std::vector<double> local_ms, unscreened_ms, naive_ms, local_at_sample, local_steps, local_dynamic, local_fixed;
  int unstable_local = 0, unstable_unscreened = 0, unstable_naive = 0, disagree = 0, whole = 0;
  std::uint64_t hash = 0xcbf29ce484222325ULL, unscreened_hash = hash;
  for (models::PartIndex v = 0; v < parts; ++v) {
    // the two placement checks in turn, each first every other placement
    engine::CheckResult r, u;
    double ms = 0.0;
    auto screened = [&] {
      const auto t0 = Clock::now();
      r = local.Place(v);
      ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    };
    auto plain = [&] {
      const auto t0 = Clock::now();
      u = unscreened.Place(v);
      unscreened_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    };
    if (v % 2 == 0) {
      screened();
      plain();
    } else {
      plain();
      screened();
    }
    unstable_unscreened += !u.stable;
    unscreened_hash = (unscreened_hash ^ (u.stable ? 1u : 2u)) * 0x100000001b3ULL;
    whole += r.screen == engine::ScreenVerdict::kNoEquilibrium;
    local_ms.push_back(ms);
    local_steps.push_back(std::round(r.simulated_s / local_settings.scene.dt));
    local_dynamic.push_back(r.dynamic_parts);
    local_fixed.push_back(r.fixed_parts);
    unstable_local += !r.stable;
    hash = (hash ^ (r.stable ? 1u : 2u)) * 0x100000001b3ULL;
    naive.Add(v);
    if ((v + 1) % naive_every == 0) {
      const auto t1 = Clock::now();
      const engine::CheckResult full = naive.CheckAll();
      naive_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t1).count());
      local_at_sample.push_back(ms);
      unstable_naive += !full.stable;
      disagree += full.stable != r.stable;
    }
  }
  const double lm = Median(local_ms), nm = Median(naive_ms), ls = Median(local_at_sample), um = Median(unscreened_ms);
  std::printf("cube %dx%dx%d = %d parts, settle %.2f s, dt %.6f s\n", n, n, n, parts, local_settings.settle,
              local_settings.scene.dt);
  std::printf("| scheme | checks | median ms/placement | unstable verdicts |\n| --- | ---: | ---: | ---: |\n");
  std::printf("| local (2 hops, early stop) and the screen | %zu | %.3f | %d |\n", local_ms.size(), lm, unstable_local);
  std::printf("| local without the screen | %zu | %.3f | %d |\n", unscreened_ms.size(), um, unstable_unscreened);
  std::printf("| local, at the naive samples | %zu | %.3f | |\n", local_at_sample.size(), ls);
  std::printf("| naive (all placed parts dynamic, full settle) | %zu | %.3f | %d |\n", naive_ms.size(), nm, unstable_naive);
  std::printf("ratio naive/local at the same placements: %.1fx; verdicts that disagree: %d; verdict hash %016llx\n",
              nm / ls, disagree, static_cast<unsigned long long>(hash));
  std::printf("screen/no screen: %.2fx; full checks the screen asked for: %d; verdict hash without the screen %016llx\n",
              lm / um, whole, static_cast<unsigned long long>(unscreened_hash));
  std::printf("local checks, medians: %.0f steps, %.0f dynamic and %.0f fixed parts; decided by the quick solver "
              "(%d iterations) %d, checked again (%d iterations) %d\n",
              Median(local_steps), Median(local_dynamic), Median(local_fixed), local_settings.quick_iterations,
              local.quick_verdicts(), local_settings.local_scene.solver_iterations, local.rechecked());

  // random offset stacks (3-14 blocks of 0.2 x 0.2 x 0.1 m, each up to 5 cm
  // off the one below), placed bottom up, both checks in turn; and, untimed,
  // the local checks without the quick solver (every check at the local
  // solver's iterations), whose verdicts the quick solver must not change
  {
    std::mt19937_64 rng(18);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> with_ms, without_ms;
    int differ = 0, placements = 0, quick_differ = 0, quick = 0, rechecked = 0;
    for (int k = 0; k < 200; ++k) {
      std::string text = "blueprint:\n  types:\n    b: {box: [0.2, 0.2, 0.1], mass: 1.0}\n  parts:\n";
      const int blocks = 3 + static_cast<int>(rng() % 12);
      double x = 0, y = 0;
      for (int i = 0; i < blocks; ++i) {
        char line[160];
        std::snprintf(line, sizeof line, "    - {id: s%02d, type: b, at: [%.4f, %.4f, %.4f]}\n", i, x, y, 0.05 + 0.1 * i);
        text += line;
        x += 0.05 * u(rng);
        y += 0.02 * u(rng);
      }
      const models::World stack = models::LoadWorldText(text, "stack.yaml", ".");
      engine::StabilitySettings on = engine::StabilitySettings::FromWorld(stack.physics), off = on;
      off.screen = false;
      engine::StabilitySettings accurate_only = on;
      accurate_only.quick_iterations = 0;
      engine::Structure screened(stack, on), plain(stack, off), accurate(stack, accurate_only);
      for (models::PartIndex v = 0; v < stack.blueprint->size(); ++v) {
        bool a = true, b = true;
        auto time = [&](engine::Structure& s, std::vector<double>& ms, bool& stable) {
          const auto t0 = Clock::now();
          stable = s.Place(v).stable;
          ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        };
        if (v % 2 == 0) {
          time(screened, with_ms, a);
          time(plain, without_ms, b);
        } else {
          time(plain, without_ms, b);
          time(screened, with_ms, a);
        }
        ++placements;
        differ += a != b;
        quick_differ += accurate.Place(v).stable != a;
        if (!a || !b) break;  // the rest would stand on a fallen stack
      }
      quick += screened.quick_verdicts();
      rechecked += screened.rechecked();
    }
    std::printf("random offset stacks: %d placements; median ms/placement with the screen %.3f, without %.3f "
                "(%.2fx); verdicts that differ %d\n",
                placements, Median(with_ms), Median(without_ms), Median(with_ms) / Median(without_ms), differ);
    std::printf("random offset stacks, local checks decided by the quick solver %d, checked again %d; verdicts that "
                "differ from the local solver's alone %d\n",
                quick, rechecked, quick_differ);
  }

  // a convex sweep in a 10^4-part world
  models::World wide;
  wide.blueprint = std::make_shared<models::Blueprint>(models::Blueprint::Build(worlds::StackGrid(100, 100, 1)));
  engine::BulletScene scene(wide, {});
  for (models::PartIndex v = 0; v < wide.blueprint->size(); ++v) {
    const auto& p = wide.blueprint->part(v);
    scene.AddPart(wide.blueprint->type_of(v), p.type, {p.position, p.rotation}, false);
  }
  std::vector<double> sweep_us, open_us, into_us;
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const double y = 0.05 + 0.1 * (k % 100);
    const Eigen::Vector2d from(-1.0, y), to(-0.2 + 0.001 * (k % 7), y);
    const auto t0 = Clock::now();
    const double f = scene.SweepFootprint(from, to, 0.0, 0.0, 0.04, 0.3, {0.05, 0.05, 0.05});
    open_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    sweep_us.push_back(open_us.back());
    hits += f < 1.0;
    const Eigen::Vector2d into(5.0, y);
    const auto t1 = Clock::now();
    hits += scene.SweepFootprint(from, into, 0.0, 0.0, 0.04, 0.3, {0.05, 0.05, 0.05}) < 1.0;
    into_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t1).count());
    sweep_us.push_back(into_us.back());
  }
  std::printf("convex sweep (robot + load) in a %d-part world: median %.1f us over %zu sweeps (%d hits); "
              "0.8 m on open floor %.1f us, 6 m into the structure %.1f us\n",
              wide.blueprint->size(), Median(sweep_us), sweep_us.size(), hits, Median(open_us), Median(into_us));
  return 0;
}
