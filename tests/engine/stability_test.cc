// The Bullet world for real: no mocks.
#include "engine/stability.h"

#include <gtest/gtest.h>

#include "models/geometry.h"
#include "models/load.h"
#include "worlds/generators/scenes.h"

namespace cobuild::engine {
namespace {

models::World WorldOf(const std::string& blueprint_yaml) {
  return models::LoadWorldText("blueprint:\n" + blueprint_yaml, "w.yaml", ".");
}

// indent a blueprint to nest it under `blueprint:`
std::string Nest(const std::string& text) {
  std::string out = "  ";
  for (char ch : text) {
    out += ch;
    if (ch == '\n') out += "  ";
  }
  return out;
}

models::World Blueprint(const std::string& text) { return WorldOf(Nest(text)); }

const char* kBlock = "types:\n  b: {box: [0.2, 0.2, 0.1], mass: 1.0}\n";

TEST(BulletScene, FreeFallMatchesHalfGTSquared) {
  const models::World world = Blueprint(std::string(kBlock) + "parts:\n  - {id: a, type: b, at: [0, 0, 5]}\n");
  BulletScene scene(world, {});
  const int body = scene.AddPart(world.blueprint->type_of(0), 0, {{0, 0, 10}, Eigen::Quaterniond::Identity()}, true);
  for (int i = 0; i < 120; ++i) scene.Step();  // 0.5 s
  const double t = scene.time();
  EXPECT_NEAR(t, 0.5, 1e-12);
  const double fallen = 10.0 - scene.PoseOf(body).position.z();
  // ½ g t² = 1.22625 m; symplectic Euler adds ½ g dt t = 0.0102 m
  EXPECT_NEAR(fallen, 0.5 * 9.81 * t * t, 0.015);
  EXPECT_NEAR(scene.LinearVelocity(body).z(), -9.81 * t, 1e-9);
}

TEST(Stability, BoxRestsOnTheGroundForTenSeconds) {
  const models::World world = Blueprint(std::string(kBlock) + "parts:\n  - {id: a, type: b, at: [0, 0, 0.05]}\n");
  StabilitySettings s = StabilitySettings::FromWorld(world.physics);
  s.settle = 10.0;
  s.early_stop = false;
  Structure structure(world, s);
  const CheckResult r = structure.Place(0);
  EXPECT_TRUE(r.stable) << r.Describe(*world.blueprint);
  EXPECT_NEAR(r.simulated_s, 10.0, 1e-9);
}

TEST(Stability, FloatingBlockFallsAndIsNamed) {
  const models::World world = Blueprint(std::string(kBlock) + "parts:\n  - {id: high, type: b, at: [0, 0, 0.5]}\n");
  Structure structure(world, StabilitySettings::FromWorld(world.physics));
  const CheckResult r = structure.Place(0);
  ASSERT_FALSE(r.stable);
  ASSERT_EQ(r.moved.size(), 1u);
  EXPECT_EQ(r.moved[0].part, 0);
  EXPECT_GT(r.moved[0].moved_m, 0.3);
  // it leaves the 2 mm tolerance after about sqrt(2·0.002/g) = 0.02 s
  EXPECT_NEAR(r.moved[0].t_s, 0.02, 0.01);
}

std::string LeaningTower(int n, double lean) {
  std::string text = "types:\n  b: {box: [0.1, 0.1, 0.1], mass: 1.0}\nparts:\n";
  for (int i = 0; i < n; ++i) {
    text += "  - {id: t" + std::to_string(100 + i) + ", type: b, at: [" + std::to_string(lean * i) + ", 0, " +
            std::to_string(0.05 + 0.1 * i) + "]" + (i ? ", needs: [t" + std::to_string(99 + i) + "]" : "") + "}\n";
  }
  return text;
}

// The sleeping trap: a 20-box tower leaning more and more collapses; the
// check looks at poses against the targets, with deactivation off, so the
// collapse is caught, and it would be caught even with Bullet's sleeping on.
TEST(Stability, CollapsingTowerIsCaughtWithOrWithoutSleeping) {
  const models::World world = Blueprint(LeaningTower(20, 0.012));
  for (const bool sleeping : {false, true}) {
    StabilitySettings s = StabilitySettings::FromWorld(world.physics);
    s.scene.allow_sleeping = sleeping;
    s.settle = 3.0;
    Structure structure(world, s);
    for (PartIndex v = 0; v < 20; ++v) structure.Add(v);
    const CheckResult r = structure.CheckAll();
    EXPECT_FALSE(r.stable) << "sleeping " << sleeping;
    EXPECT_GE(r.moved.size(), 5u);
  }
  // a straight tower of 20 stands
  const models::World straight = Blueprint(LeaningTower(20, 0.0));
  Structure structure(straight, StabilitySettings::FromWorld(straight.physics));
  for (PartIndex v = 0; v < 20; ++v) structure.Add(v);
  const CheckResult r = structure.CheckAll();
  EXPECT_TRUE(r.stable) << r.Describe(*straight.blueprint);
}

// A local check holds fixed the placed parts in face contact with the moving
// ones, not those beside them at an edge or a corner only (they carry next to
// nothing), unless a joint holds them to a moving part.
std::string BlockCorner(bool fasten) {
  return "types:\n  c: {box: [0.1, 0.1, 0.1], mass: 1.0}\nparts:\n"
         "  - {id: face, type: c, at: [0.1, 0, 0.05]}\n"
         "  - {id: edge, type: c, at: [0.1, 0.1, 0.05]}\n"
         "  - {id: corner, type: c, at: [0.1, 0.1, 0.15], needs: [edge]}\n"
         "  - {id: new, type: c, at: [0, 0, 0.05]" +
         std::string(fasten ? ", fasten: true" : "") + "}\n";
}

TEST(Stability, ALocalCheckHoldsFixedThePartsItsMovingPartsBearOn) {
  for (const bool fasten : {false, true}) {
    const models::World world = Blueprint(BlockCorner(fasten));
    StabilitySettings s = StabilitySettings::FromWorld(world.physics);
    s.local_hops = 0;  // only the new part moves
    Structure structure(world, s);
    for (PartIndex v = 0; v < 4; ++v) structure.Add(v);
    ASSERT_EQ(structure.Touching(3).size(), 3u);  // face, edge and corner touch the new part
    const CheckResult r = structure.CheckLocal(3);
    EXPECT_TRUE(r.stable) << r.Describe(*world.blueprint);
    EXPECT_EQ(r.dynamic_parts, 1);
    // the face neighbour alone; all three when the new part is fastened to them
    EXPECT_EQ(r.fixed_parts, fasten ? 3 : 1) << "fasten " << fasten;
  }
}

TEST(Stability, LocalVerdictsAgreeWithFullChecks) {
  for (const double lean : {0.0, 0.03}) {
    const models::World world = Blueprint(LeaningTower(12, lean));
    Structure local(world, StabilitySettings::FromWorld(world.physics));
    int disagreements = 0, unstable = 0;
    for (PartIndex v = 0; v < world.blueprint->size(); ++v) {
      const bool local_stable = local.Place(v).stable;
      Structure full(world, StabilitySettings::FromWorld(world.physics));
      for (PartIndex u = 0; u <= v; ++u) full.Add(u);
      const bool full_stable = full.CheckAll().stable;
      disagreements += local_stable != full_stable;
      unstable += !full_stable;
    }
    EXPECT_EQ(disagreements, 0) << "lean " << lean;
    if (lean > 0) {
      EXPECT_GT(unstable, 0);
    } else {
      EXPECT_EQ(unstable, 0);
    }
  }
}

TEST(Stability, SameChecksSameHash) {
  const models::World world = Blueprint(LeaningTower(8, 0.02));
  std::uint64_t hashes[2];
  for (auto& h : hashes) {
    Structure s(world, StabilitySettings::FromWorld(world.physics));
    for (PartIndex v = 0; v < 8; ++v) s.Add(v);
    h = s.CheckAll().pose_hash;
  }
  EXPECT_EQ(hashes[0], hashes[1]);
}

// a cantilever beam sticking out of a wall block: it stands only when fastened
std::string Cantilever(bool fasten, double tip_mass) {
  return "types:\n"
         "  post: {box: [0.2, 0.2, 0.6], mass: 50.0}\n"
         "  beam: {box: [0.8, 0.1, 0.1], mass: 1.0}\n"
         "  weight: {box: [0.1, 0.1, 0.1], mass: " + std::to_string(tip_mass) + "}\n"
         "parts:\n"
         "  - {id: post, type: post, at: [0, 0, 0.3]}\n"
         "  - {id: beam, type: beam, at: [0.5, 0, 0.55], needs: [post]" + (fasten ? ", fasten: true" : "") + "}\n"
         "  - {id: tip, type: weight, at: [0.85, 0, 0.65], needs: [beam], fasten: true}\n";
}

TEST(Stability, CantileverStandsOnlyWhenFastened) {
  for (const bool fasten : {false, true}) {
    const models::World world = Blueprint(Cantilever(fasten, 0.2));
    Structure s(world, StabilitySettings::FromWorld(world.physics));
    EXPECT_TRUE(s.Place(0).stable);
    const CheckResult beam = s.Place(1);
    EXPECT_EQ(beam.stable, fasten) << beam.Describe(*world.blueprint);
  }
}

TEST(Stability, OverloadedJointBreaks) {
  const models::World world = Blueprint(Cantilever(true, 200.0));
  Structure s(world, StabilitySettings::FromWorld(world.physics));
  s.Place(0);
  EXPECT_TRUE(s.Place(1).stable);
  const CheckResult r = s.Place(2);  // 200 kg at the tip: about 1 kN·m on the joint
  EXPECT_FALSE(r.stable);
  EXPECT_FALSE(r.broken_joints.empty()) << r.Describe(*world.blueprint);
}

// A long plank across a narrow pivot, its centre of mass `offset` to one
// side: it turns about the pivot, slowly at first.
models::World Plank(double offset) {
  return Blueprint("types:\n  pivot: {box: [0.02, 0.2, 0.1], mass: 1.0}\n  plank: {box: [1.0, 0.2, 0.02], mass: 1.0}\n"
                   "parts:\n  - {id: pivot, type: pivot, at: [0, 0, 0.05]}\n"
                   "  - {id: plank, type: plank, at: [" + std::to_string(offset) + ", 0, 0.11], needs: [pivot]}\n");
}

// The early stop must not take a slow start for rest. With its centre of
// mass 2 mm beyond the pivot's edge the plank turns at about 0.24 rad/s^2:
// its ends stay under the rest threshold (0.005 m/s) for the first 0.04 s,
// it passes 1 degree after about 0.3 s. (An early stop after 6 steps at rest,
// without asking that the motion slow down, called it stable at 0.046 s.)
TEST(Stability, SlowTipIsNotTakenForRest) {
  const models::World world = Plank(0.012);
  Structure s(world, StabilitySettings::FromWorld(world.physics));
  ASSERT_TRUE(s.Place(0).stable);
  const CheckResult r = s.Place(1);
  EXPECT_FALSE(r.stable);
  ASSERT_FALSE(r.moved.empty());
  EXPECT_EQ(r.moved[0].part, 1);
  EXPECT_GT(r.moved[0].turned_deg, 1.0);
  EXPECT_GT(r.moved[0].t_s, 0.1) << r.Describe(*world.blueprint);
  // 1 mm inside the edge it stands, and the check stops early
  const models::World inside = Plank(0.009);
  Structure t(inside, StabilitySettings::FromWorld(inside.physics));
  ASSERT_TRUE(t.Place(0).stable);
  const CheckResult ok = t.Place(1);
  EXPECT_TRUE(ok.stable) << ok.Describe(*inside.blueprint);
  EXPECT_LT(ok.simulated_s, 0.25);
}

// A local check runs first with the quick solver (fewer iterations); only a
// stable verdict that settled in time, no joint broken, stands: every other
// verdict is the local solver's own. On a tower that leans over, a plank
// that tips slowly and one that stands, an overloaded joint and a seesaw
// weighed at both ends (which 20, 30 or 40 iterations alone let jitter on), the
// verdicts, the parts named and the joints broken are the local solver's alone.
TEST(Stability, TheQuickSolverDecidesOnlyVerdictsThatStand) {
  const std::string seesaw =
      "types:\n  pivot: {box: [0.1, 0.1, 0.2], mass: 5.0}\n  plank: {box: [1.0, 0.1, 0.04], mass: 0.5}\n"
      "  weight: {box: [0.1, 0.1, 0.1], mass: 2.0}\nparts:\n  - {id: pivot, type: pivot, at: [0, 0, 0.1]}\n"
      "  - {id: plank, type: plank, at: [0, 0, 0.22], needs: [pivot]}\n"
      "  - {id: wr, type: weight, at: [0.45, 0, 0.29], needs: [plank]}\n"
      "  - {id: wl, type: weight, at: [-0.45, 0, 0.29], needs: [plank]}\n";
  const std::vector<models::World> worlds{Blueprint(LeaningTower(12, 0.03)), Plank(0.012), Plank(0.009),
                                          Blueprint(Cantilever(true, 200.0)), Blueprint(seesaw)};
  int quick = 0, rechecked = 0, unstable = 0;
  for (const models::World& world : worlds) {
    StabilitySettings accurate_only = StabilitySettings::FromWorld(world.physics);
    ASSERT_GT(accurate_only.quick_iterations, 0);
    ASSERT_LT(accurate_only.quick_iterations, accurate_only.local_scene.solver_iterations);
    accurate_only.quick_iterations = 0;
    Structure two_tier(world, StabilitySettings::FromWorld(world.physics)), reference(world, accurate_only);
    for (PartIndex v = 0; v < world.blueprint->size(); ++v) {
      // the seesaw with both weights: checked at wl with wr already placed
      if (world.blueprint->size() == 4 && v == 2) {
        two_tier.Add(v);
        reference.Add(v);
        continue;
      }
      const int rechecked_before = two_tier.rechecked();
      const CheckResult a = two_tier.Place(v), b = reference.Place(v);
      const std::string what = world.blueprint->part(v).id + ": " + a.Describe(*world.blueprint);
      EXPECT_EQ(a.stable, b.stable) << what;
      EXPECT_EQ(a.Describe(*world.blueprint), b.Describe(*world.blueprint)) << what;
      EXPECT_EQ(a.broken_joints, b.broken_joints) << what;
      if (!a.stable) {
        ++unstable;
        EXPECT_EQ(two_tier.rechecked(), rechecked_before + 1) << what;  // never the quick solver's verdict
      }
    }
    EXPECT_EQ(reference.quick_verdicts() + reference.rechecked(), 0);
    quick += two_tier.quick_verdicts();
    rechecked += two_tier.rechecked();
  }
  EXPECT_GE(rechecked, unstable);
  EXPECT_GT(unstable, 2);
  EXPECT_GT(quick, 5) << "quick " << quick << ", checked again " << rechecked << ", unstable " << unstable;
}

// Issue #18's tower: 0.2 m blocks, 0.1 m high, each 3 cm further along. By
// statics the 7th block tips it (engine/equilibrium_test.cc): the first
// block's top face gives way, six blocks above the placed one, out of the
// local check's reach. The screen finds no equilibrium, so the full check
// decides: unstable at the 7th placement, b01 first to give way, off b00.
// Without the screen the local check holds b03 fixed and approves it. A
// straight tower of 20 is stable at every placement.
std::string OffsetTower(int n, double offset) {
  std::string text = "types:\n  b: {box: [0.2, 0.2, 0.1], mass: 1.0}\nparts:\n";
  for (int i = 0; i < n; ++i) {
    text += "  - {id: b" + std::to_string(10 + i) + ", type: b, at: [" + std::to_string(offset * i) + ", 0, " +
            std::to_string(0.05 + 0.1 * i) + "]}\n";
  }
  return text;
}

TEST(Stability, TheScreenSeesTheTowerTipFarBelowTheNewBlock) {
  const models::World world = Blueprint(OffsetTower(20, 0.03));
  for (const bool screen : {true, false}) {
    StabilitySettings settings = StabilitySettings::FromWorld(world.physics);
    settings.screen = screen;
    Structure s(world, settings);
    for (PartIndex v = 0; v < 6; ++v) ASSERT_TRUE(s.Place(v).stable) << "block " << v + 1;
    const CheckResult seventh = s.Place(6);
    EXPECT_EQ(seventh.stable, !screen) << seventh.Describe(*world.blueprint);
    if (!screen) continue;
    EXPECT_EQ(seventh.screen, ScreenVerdict::kNoEquilibrium);
    EXPECT_EQ(seventh.gave_way, 1);
    EXPECT_EQ(seventh.gave_way_on, std::vector<PartIndex>{0});
    EXPECT_NE(seventh.Describe(*world.blueprint).find("first to give way: b11 (it rested on b10)"), std::string::npos);
  }
  const models::World straight = Blueprint(OffsetTower(20, 0.0));
  Structure s(straight, StabilitySettings::FromWorld(straight.physics));
  for (PartIndex v = 0; v < 20; ++v) {
    const CheckResult r = s.Place(v);
    EXPECT_TRUE(r.stable) << "block " << v + 1 << ": " << r.Describe(*straight.blueprint);
    EXPECT_EQ(r.screen, ScreenVerdict::kEquilibrium);
  }
  EXPECT_TRUE(s.CheckAll().stable);
}

// A full check tells creep from a fall: with a tolerance far under what
// contacts settle by, the straight tower "moves" in the full check, by a
// few tolerances, comes to rest, and statics finds equilibrium: drift, not
// unstable. The leaning tower with the same tolerance falls.
TEST(Stability, AFullCheckTellsDriftFromAFall) {
  for (const double offset : {0.0, 0.03}) {
    const models::World world = Blueprint(OffsetTower(10, offset));
    StabilitySettings settings = StabilitySettings::FromWorld(world.physics);
    settings.tol_position = 2e-6;
    settings.drift_factor = 1e6;  // any small motion that dies out in equilibrium
    Structure s(world, settings);
    for (PartIndex v = 0; v < 10; ++v) s.Add(v);
    const CheckResult r = s.CheckAll();
    if (offset == 0.0) {
      EXPECT_TRUE(r.stable) << r.Describe(*world.blueprint);
      EXPECT_FALSE(r.drifted.empty());
    } else {
      EXPECT_FALSE(r.stable);
      EXPECT_TRUE(r.drifted.empty());
    }
  }
}

// A full check of a structure the static screen finds balanced stops once
// the motion has died out, though a large stack at rest jitters and never
// slows down six steps in a row: the 5 x 5 x 4 cube comes to rest within a
// fraction of the settle time, as stable as after the whole of it (screen
// off: no certificate, the whole settle time).
TEST(Stability, AFullCheckOfABalancedStructureStopsOnceItsMotionDiesOut) {
  models::World world;
  world.blueprint = std::make_shared<models::Blueprint>(models::Blueprint::Build(worlds::StackGrid(5, 5, 4)));
  world.site = models::DefaultSite(*world.blueprint);
  world.depot = models::DefaultDepot(world.site);
  for (const bool screen : {true, false}) {
    StabilitySettings settings = StabilitySettings::FromWorld(world.physics);
    settings.screen = screen;
    Structure s(world, settings);
    for (PartIndex v = 0; v < world.blueprint->size(); ++v) s.Add(v);
    const CheckResult r = s.CheckAll();
    EXPECT_TRUE(r.stable) << r.Describe(*world.blueprint);
    EXPECT_EQ(r.dynamic_parts, 100);
    if (screen) {
      EXPECT_LT(r.simulated_s, 0.5 * settings.settle);
    } else {
      EXPECT_NEAR(r.simulated_s, settings.settle, 1e-9);
    }
  }
}

// The screen reads a rotated part as its bounding box, so it finds a rod
// standing 5 degrees off the vertical on one edge balanced (its centre of
// mass is over its box's footprint). Bullet tips it over, slowly at first
// (about 1.3 rad/s^2: at rest for the first 0.04 s): the early stop of the
// balanced full check must not take that for rest.
TEST(Stability, ABalancedFullCheckDoesNotTakeASlowTipForRest) {
  // corners of the 0.1 x 0.1 x 1 m rod reach 0.5 cos 5 + 0.05 sin 5 below its centre
  const models::World world = Blueprint(
      "types:\n  rod: {box: [0.1, 0.1, 1.0], mass: 1.0}\n"
      "parts:\n  - {id: r, type: rod, at: [0, 0, 0.502456], rot: [0, 5, 0]}\n");
  const std::vector<Eigen::AlignedBox3d>& bounds = models::PartBounds(*world.blueprint);
  EquilibriumScreen screen(*world.blueprint, bounds, {});
  screen.Add(0, {}, false);
  ASSERT_TRUE(screen.Feasible());
  Structure s(world, StabilitySettings::FromWorld(world.physics));
  s.Add(0);
  const CheckResult r = s.CheckAll();
  EXPECT_FALSE(r.stable) << "stopped at t = " << r.simulated_s << " s";
  ASSERT_EQ(r.moved.size(), 1u);
  EXPECT_GT(r.moved[0].turned_deg, 1.0);
  EXPECT_GT(r.moved[0].t_s, 0.1) << r.Describe(*world.blueprint);
}

// What a part that gave way stood on, said as it is: a deck across two
// walls stands on them; one too short for the gap between them falls with
// nothing under it; a tower's first block stands on the ground.
TEST(Stability, WhatAFallenPartRestedOnIsNamed) {
  auto deck = [](double length) {
    return models::LoadWorldText(
        "blueprint:\n  types: {deck: {box: [" + std::to_string(length) +
            ", 0.3, 0.05], mass: 2.0}}\n  parts: [{id: deck, type: deck, at: [0, 0, 0.425]}]\n"
            "walls:\n  - {box: [0.2, 1.2, 0.4], at: [-0.5, 0, 0.2]}\n  - {box: [0.2, 1.2, 0.4], at: [0.5, 0, 0.2]}\n",
        "deck.yaml", ".");
  };
  const models::World across = deck(1.2);
  EXPECT_TRUE(Structure(across, StabilitySettings::FromWorld(across.physics)).Place(0).stable);
  const models::World short_deck = deck(0.7);
  const CheckResult fell = Structure(short_deck, StabilitySettings::FromWorld(short_deck.physics)).Place(0);
  EXPECT_FALSE(fell.stable);
  EXPECT_NE(fell.Describe(*short_deck.blueprint).find("first to give way: deck (it rested on nothing: no part or wall is under it)"),
            std::string::npos)
      << fell.Describe(*short_deck.blueprint);
  Structure on_walls(across, StabilitySettings::FromWorld(across.physics));
  EXPECT_EQ(on_walls.WhatIsUnder(0), "a wall");
  const models::World tower = Blueprint(OffsetTower(2, 0.0));
  EXPECT_EQ(Structure(tower, StabilitySettings::FromWorld(tower.physics)).WhatIsUnder(0), "the ground");
}

}  // namespace
}  // namespace cobuild::engine
