// Property: the placement check (Structure::Place: the static screen, then
// the local check or the full one) sees every collapse the full check sees.
// Random offset stacks, bridges, cantilevers with and without joints and
// seesaws, each placed in a random order allowed by its Gp, are judged at
// every placement both ways. The Bullet world for real.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "engine/stability.h"
#include "engine/validation.h"
#include "models/load.h"

namespace cobuild::engine {
namespace {

struct Box {
  std::string type;
  double x, y, z;  // centre
  double sx, sy, sz;
  bool fasten{false};
};

// A blueprint of boxes; each needs the boxes its bottom face rests on.
std::string ToYaml(const std::vector<Box>& boxes, double pier_mass) {
  std::string text =
      "blueprint:\n  types:\n    block: {box: [0.2, 0.2, 0.1], mass: 1.0}\n    post: {box: [0.1, 0.1, 0.3], mass: 1.0}\n"
      "    plank: {box: [1.0, 0.2, 0.05], mass: 2.0}\n    pier: {box: [0.2, 0.2, 0.3], mass: " +
      std::to_string(pier_mass) + "}\n  parts:\n";
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Box& b = boxes[i];
    std::string needs;
    for (std::size_t j = 0; j < boxes.size(); ++j) {
      const Box& u = boxes[j];
      const bool on = std::abs((u.z + u.sz / 2) - (b.z - b.sz / 2)) < 1e-6 && std::abs(u.x - b.x) < (u.sx + b.sx) / 2 - 1e-6 &&
                      std::abs(u.y - b.y) < (u.sy + b.sy) / 2 - 1e-6;
      if (on) needs += (needs.empty() ? "" : ", ") + std::string("p") + std::to_string(j);
    }
    char at[96];
    std::snprintf(at, sizeof at, "[%.4f, %.4f, %.4f]", b.x, b.y, b.z);
    text += "    - {id: p" + std::to_string(i) + ", type: " + b.type + ", at: " + at +
            (needs.empty() ? "" : ", needs: [" + needs + "]") + (b.fasten ? ", fasten: true" : "") + "}\n";
  }
  return text;
}

Box Block(double x, double y, double z) { return {"block", x, y, z, 0.2, 0.2, 0.1}; }

// kind 0: offset stack; 1: bridge on two posts; 2: cantilever off a pier,
// joined or not; 3: seesaw on one post. Loads of blocks at random spots.
std::string RandomStructure(std::mt19937_64& rng, int kind) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Box> boxes;
  double pier_mass = 20.0;
  auto loads_on_plank = [&](double plank_x, double top) {
    const int n = static_cast<int>(rng() % 4);
    std::vector<double> laid;
    for (int k = 0; k < n; ++k) {
      const double x = plank_x + 0.4 * u(rng);
      // side by side, overlapping none laid before
      if (std::any_of(laid.begin(), laid.end(), [&](double other) { return std::abs(x - other) < 0.21; })) continue;
      boxes.push_back(Block(x, 0, top + 0.05));
      laid.push_back(x);
    }
  };
  if (kind == 0) {
    const int n = 3 + static_cast<int>(rng() % 12);
    double x = 0, y = 0;
    for (int k = 0; k < n; ++k) {
      boxes.push_back(Block(x, y, 0.05 + 0.1 * k));
      x += 0.05 * u(rng);
      y += 0.02 * u(rng);
    }
  } else if (kind == 1) {
    const double half = 0.2 + 0.25 * (u(rng) + 1.0) / 2.0;
    boxes.push_back({"post", -half, 0, 0.15, 0.1, 0.1, 0.3});
    boxes.push_back({"post", half, 0, 0.15, 0.1, 0.1, 0.3});
    const double shift = 0.3 * u(rng);
    boxes.push_back({"plank", shift, 0, 0.325, 1.0, 0.2, 0.05});
    loads_on_plank(shift, 0.35);
  } else if (kind == 2) {
    pier_mass = 2.0 + 40.0 * (u(rng) + 1.0) / 2.0;
    boxes.push_back({"pier", 0, 0, 0.15, 0.2, 0.2, 0.3});
    const double overhang = 0.15 + 0.3 * (u(rng) + 1.0) / 2.0;  // plank centre past the pier's centre
    Box plank{"plank", overhang, 0, 0.325, 1.0, 0.2, 0.05};
    plank.fasten = rng() % 2 == 0;
    boxes.push_back(plank);
    loads_on_plank(overhang, 0.35);
  } else {
    boxes.push_back({"post", 0, 0, 0.15, 0.1, 0.1, 0.3});
    const double shift = 0.06 * u(rng);
    boxes.push_back({"plank", shift, 0, 0.325, 1.0, 0.2, 0.05});
    loads_on_plank(shift, 0.35);
  }
  return ToYaml(boxes, pier_mass);
}

struct Tally {
  int placements{0}, misses{0}, false_alarms{0}, collapses{0}, whole_checks{0};
};

// The sample judged both ways; `screen` false: local checks only.
Tally Judge(int structures, bool screen) {
  std::mt19937_64 rng(18);
  Tally t;
  for (int k = 0; k < structures; ++k) {
    const std::string yaml = RandomStructure(rng, k % 4);
    const models::World world = models::LoadWorldText(yaml, "random.yaml", ".");
    const models::Blueprint& bp = *world.blueprint;
    StabilitySettings settings = StabilitySettings::FromWorld(world.physics);
    settings.screen = screen;
    Structure fast(world, settings);
    std::vector<PartIndex> placed;
    for (PartIndex v : RandomBuildOrder(bp, rng)) {
      placed.push_back(v);
      const CheckResult r = fast.Place(v);
      t.whole_checks += r.screen == ScreenVerdict::kNoEquilibrium;
      Structure full(world, settings);
      for (PartIndex u : placed) full.Add(u);
      const bool full_stable = full.CheckAll().stable;
      ++t.placements;
      if (!full_stable && r.stable) {
        ++t.misses;
        if (screen) ADD_FAILURE() << "missed: structure " << k << " (kind " << k % 4 << ") at " << bp.part(v).id << "\n" << yaml;
      }
      t.false_alarms += full_stable && !r.stable;
      if (!full_stable || !r.stable) {
        t.collapses += !full_stable;
        break;  // the rest would be built on a fallen structure
      }
    }
  }
  std::printf("%s: %d structures, %d placements, %d collapses (full check), %d misses, %d false alarms, %d whole checks\n",
              screen ? "with the screen" : "local checks only", structures, t.placements, t.collapses, t.misses,
              t.false_alarms, t.whole_checks);
  return t;
}

TEST(StabilityProperty, ThePlacementCheckMissesNoCollapseTheFullCheckSees) {
  constexpr int kStructures = 240;
  const Tally t = Judge(kStructures, true);
  RecordProperty("misses", t.misses);
  RecordProperty("false_alarms", t.false_alarms);
  EXPECT_EQ(t.misses, 0);
  EXPECT_GT(t.collapses, kStructures / 10);  // the sample has collapses to miss
  EXPECT_LT(t.collapses, kStructures);       // and structures that stand
  // and collapses far from the new part: local checks alone miss some
  EXPECT_GT(Judge(kStructures, false).misses, 0);
}

}  // namespace
}  // namespace cobuild::engine
