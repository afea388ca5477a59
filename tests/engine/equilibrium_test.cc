// The static screen's rigid-block equilibrium on hand-worked structures.
#include "engine/equilibrium.h"

#include <gtest/gtest.h>

#include <random>

#include "models/geometry.h"
#include "models/load.h"

namespace cobuild::engine {
namespace {

// parts as "id type x y z[ fasten]" lines; types: block 0.2 x 0.2 x 0.1 m,
// 1 kg; plank 1.0 x 0.2 x 0.05 m, 2 kg; post 0.1 x 0.1 x 0.5 m, 1 kg; pier
// 0.2 x 0.2 x 0.6 m, 50 kg
models::World Parts(const std::vector<std::string>& parts) {
  std::string text =
      "blueprint:\n  types:\n    block: {box: [0.2, 0.2, 0.1], mass: 1.0}\n"
      "    plank: {box: [1.0, 0.2, 0.05], mass: 2.0}\n    post: {box: [0.1, 0.1, 0.5], mass: 1.0}\n"
      "    pier: {box: [0.2, 0.2, 0.6], mass: 50.0}\n  parts:\n";
  for (const std::string& p : parts) text += "    - " + p + "\n";
  return models::LoadWorldText(text, "w.yaml", ".");
}

// Adds the parts in index order; each rests on the parts listed for it.
class Screen {
 public:
  explicit Screen(const models::World& world, EquilibriumScreen::Settings settings = {})
      : world_(world), bounds_(models::PartBounds(*world.blueprint)), screen_(*world.blueprint, bounds_, settings) {}
  bool Add(models::PartIndex v, std::vector<models::PartIndex> on, bool fastened = false) {
    screen_.Add(v, on, fastened);
    return screen_.Feasible();
  }
  EquilibriumScreen& screen() { return screen_; }

 private:
  const models::World& world_;
  std::vector<Eigen::AlignedBox3d> bounds_;
  EquilibriumScreen screen_;
};

std::string Block(int k, double x, double z) {
  return "{id: b" + std::to_string(10 + k) + ", type: block, at: [" + std::to_string(x) + ", 0, " + std::to_string(z) + "]}";
}

// A block's centre of mass over its support's contact face stands; past the
// face's edge it tips. Bottom block x in [-0.1, 0.1]; a top block offset by
// d touches it over [d - 0.1, 0.1]: its centre (at d) is inside for d < 0.1.
TEST(Equilibrium, ABlockStandsWhileItsCentreIsOverItsSupport) {
  for (const auto& [offset, stands] : {std::pair{0.0, true}, {0.09, true}, {0.11, false}}) {
    const models::World world = Parts({Block(0, 0, 0.05), Block(1, offset, 0.15)});
    Screen s(world);
    EXPECT_TRUE(s.Add(0, {}));
    EXPECT_EQ(s.Add(1, {0}), stands) << "offset " << offset;
  }
}

// Issue #18's tower: 0.2 m blocks, each 3 cm further along. With k blocks
// above the first, their centre of mass is 1.5 (k + 1) cm from the first's
// centre: inside its 10 cm half-width for k = 5 (9 cm), outside for k = 6
// (10.5 cm). Every higher interface holds (its load is centred 9 cm or less
// from the face's lower block). So the 7th block is the first that tips it.
TEST(Equilibrium, TheLeaningTowerTipsAtItsSeventhBlock) {
  std::vector<std::string> parts;
  for (int k = 0; k < 20; ++k) parts.push_back(Block(k, 0.03 * k, 0.05 + 0.1 * k));
  const models::World world = Parts(parts);
  Screen s(world);
  EXPECT_TRUE(s.Add(0, {}));
  for (int k = 1; k < 20; ++k) EXPECT_EQ(s.Add(k, {k - 1}), k < 6) << "with block " << k + 1;
  // The vertical load path carries block k's weight straight down from its
  // centre (x = 0.03 k); the face of block j on block j - 1 spans x up to
  // 0.03 (j - 1) + 0.1, so it holds that line while 0.03 k <= 0.03 (j - 1) + 0.1
  // for every j >= 1: k <= 3. Blocks 0-3 are carried down; 4 and 5 need the
  // programme to shift the older forces; from block 7 on there is no balance
  // to extend.
  EXPECT_EQ(s.screen().carried_down(), 4);
}

// The load path is a shortcut to the programmes' verdict, never another
// verdict: random brick walls (running bond, random offsets and gaps) and
// offset stacks, each part's verdict with and without it.
TEST(Equilibrium, TheLoadPathGivesTheProgrammesVerdicts) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int carried = 0, verdicts = 0, unbalanced = 0;
  for (int wall = 0; wall < 60; ++wall) {
    std::vector<std::string> parts;
    std::vector<std::vector<models::PartIndex>> on;
    const int courses = 2 + static_cast<int>(rng() % 5), bricks = 1 + static_cast<int>(rng() % 4);
    for (int c = 0; c < courses; ++c) {
      const double shift = (c % 2 ? 0.1 : 0.0) + 0.04 * u(rng);
      for (int b = 0; b < bricks; ++b) {
        const int id = static_cast<int>(parts.size());
        parts.push_back("{id: w" + std::to_string(id) + ", type: block, at: [" + std::to_string(0.2 * b + shift) +
                        ", " + std::to_string(0.02 * u(rng)) + ", " + std::to_string(0.05 + 0.1 * c) + "]}");
        on.emplace_back();
        if (c > 0) {
          for (int k = id - bricks - b; k < id - b; ++k) on.back().push_back(k);  // the course below
        }
      }
    }
    const models::World world = Parts(parts);
    EquilibriumScreen::Settings without;
    without.load_path = false;
    Screen fast(world), exact(world, without);
    const std::vector<Eigen::AlignedBox3d>& bounds = models::PartBounds(*world.blueprint);
    for (models::PartIndex v = 0; v < static_cast<models::PartIndex>(parts.size()); ++v) {
      // the neighbours a face joins to v: the bricks below that overlap it over an area
      std::vector<models::PartIndex> touching;
      for (models::PartIndex w : on[v]) {
        const Eigen::Vector2d overlap = bounds[v].max().head<2>().cwiseMin(bounds[w].max().head<2>()) -
                                        bounds[v].min().head<2>().cwiseMax(bounds[w].min().head<2>());
        if (overlap.minCoeff() > 1e-6) touching.push_back(w);
      }
      const bool a = fast.Add(v, touching), b = exact.Add(v, touching);
      EXPECT_EQ(a, b) << "wall " << wall << ", part " << v;
      ++verdicts;
      unbalanced += !b;
    }
    carried += fast.screen().carried_down();
    EXPECT_EQ(exact.screen().carried_down(), 0);
  }
  EXPECT_GT(carried, verdicts / 2);  // the shortcut is taken, mostly
  EXPECT_GT(unbalanced, 0);          // and the walls include ones that fall
}

// A bridge stands on two posts; on one post (at its end) it does not; a
// seesaw (the plank centred on one post, 0.1 m of it supported) stands
// empty, tips with a block on one end, stands again with one on each end.
TEST(Equilibrium, BridgeAndSeesaw) {
  const models::World bridge = Parts({"{id: l, type: post, at: [-0.45, 0, 0.25]}", "{id: r, type: post, at: [0.45, 0, 0.25]}",
                                      "{id: p, type: plank, at: [0, 0, 0.525]}"});
  Screen both(bridge);
  both.Add(0, {});
  both.Add(1, {});
  EXPECT_TRUE(both.Add(2, {0, 1}));
  Screen one(bridge);
  one.Add(0, {});
  EXPECT_FALSE(one.Add(2, {0}));

  const models::World seesaw = Parts({"{id: c, type: post, at: [0, 0, 0.25]}", "{id: p, type: plank, at: [0, 0, 0.525]}",
                                      Block(0, -0.4, 0.6), Block(1, 0.4, 0.6)});
  Screen s(seesaw);
  s.Add(0, {});
  EXPECT_TRUE(s.Add(1, {0}));
  EXPECT_FALSE(s.Add(2, {1}));
  EXPECT_TRUE(s.Add(3, {1}));
}

// A plank (2 kg) resting 0.2 m deep on a pier, its centre of mass 0.3 m
// past the pier's edge: pushing only, the contact cannot hold its moment;
// fastened, the joint pulls at the far corners (about 30 N, far under the
// joint's strength) and the pier, 50 kg, keeps the whole upright
// (their centre of mass 8 cm inside its base). When the joint breaks, it
// tips again. On a light post of 1 kg the joint holds but the post tips.
TEST(Equilibrium, ACantileverNeedsItsJointAndAHeavyRoot) {
  const models::World world = Parts({"{id: l, type: pier, at: [-0.4, 0, 0.3]}", "{id: p, type: plank, at: [0, 0, 0.625]}"});
  Screen pushing(world);
  pushing.Add(0, {});
  EXPECT_FALSE(pushing.Add(1, {0}));
  Screen joined(world);
  joined.Add(0, {});
  EXPECT_TRUE(joined.Add(1, {0}, true));
  joined.screen().Unfasten(0, 1);
  EXPECT_FALSE(joined.screen().Feasible());
  const models::World light = Parts({"{id: l, type: post, at: [-0.45, 0, 0.25]}", "{id: p, type: plank, at: [0, 0, 0.525]}"});
  Screen post(light);
  post.Add(0, {});
  EXPECT_FALSE(post.Add(1, {0}, true));
}

// The screen is a necessary condition only: rigid blocks may wedge. A block
// held between two piers' sides passes it (each side may push as hard as
// friction needs: 2 mu N = m g, mu = 0.64), though nothing presses it and it
// falls in Bullet; that fall starts at the block itself, which the local
// check moves. Held on one side only, it has no equilibrium.
TEST(Equilibrium, RigidBlocksMayWedge) {
  const models::World world = Parts({"{id: l, type: pier, at: [-0.2, 0, 0.3]}", "{id: r, type: pier, at: [0.2, 0, 0.3]}",
                                     Block(0, 0, 0.4)});
  Screen s(world);
  s.Add(0, {});
  s.Add(1, {});
  EXPECT_TRUE(s.Add(2, {0, 1}));
  Screen one_side(world);
  one_side.Add(0, {});
  EXPECT_FALSE(one_side.Add(2, {0}));
  one_side.screen().Clear();
  EXPECT_TRUE(one_side.screen().Feasible());
  EXPECT_EQ(one_side.screen().blocks(), 0);
}

}  // namespace
}  // namespace cobuild::engine
