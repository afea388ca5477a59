// cobuild derive: Gp and Gr read from the geometry and the robots.
#include "engine/derivation.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "engine/run.h"
#include "engine/validation.h"
#include "models/load.h"
#include "worlds/generators/shipped.h"

namespace cobuild::engine {
namespace {

const std::string kSource = COBUILD_SOURCE_DIR;

// The world with its blueprint's graphs replaced by the derived ones.
models::World WithDerivedGraphs(const models::World& world, const Derivation& d) {
  models::World out = world;
  out.blueprint = std::make_shared<const models::Blueprint>(
      models::LoadBlueprintText(DerivedBlueprintYaml(*world.blueprint, d), "derived.yaml", kSource + "/worlds"));
  return out;
}

// On the shipped boxes and the board box, every Gp edge is a contact from
// below that physics needs, and nothing else is: derive writes the same Gp.
TEST(Derive, ReproducesTheShippedWorldsGp) {
  for (const char* file : {"solid_box.yaml", "board_box.yaml", "board_rows.yaml"}) {
    const models::World world = models::LoadWorldFile(kSource + "/worlds/" + file);
    const Derivation d = DeriveGraphs(world);
    EXPECT_TRUE(d.not_stable.empty()) << file;
    for (PartIndex v = 0; v < world.blueprint->size(); ++v) {
      std::vector<PartIndex> hand(world.blueprint->GpParents(v).begin(), world.blueprint->GpParents(v).end());
      std::sort(hand.begin(), hand.end());
      EXPECT_EQ(d.needs[v], hand) << file << " " << world.blueprint->part(v).id;
    }
    // the diff's first line counts the edges
    const std::string diff = DerivationDiff(world, d);
    const std::string gp = std::to_string(world.blueprint->GpEdgeCount());
    EXPECT_NE(diff.find("Gp " + gp + " -> " + gp + " edges (+0 -0)"), std::string::npos) << diff.substr(0, 200);
  }
}

// A blueprint with no needs and no access_from: derive gives the plank both
// posts, the posts nothing; with those graphs it validates and builds.
TEST(Derive, WritesGraphsThatValidateAndBuild) {
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/posts_and_plank.yaml");
  const Derivation d = DeriveGraphs(world);
  const models::Blueprint& bp = *world.blueprint;
  const PartIndex plank = *bp.Find("plank");
  EXPECT_EQ(d.needs[plank], (std::vector<PartIndex>{*bp.Find("left"), *bp.Find("right")}));
  EXPECT_TRUE(d.needs[*bp.Find("left")].empty());
  const models::World derived = WithDerivedGraphs(world, d);
  PhysicalValidationOptions quick;
  quick.random_orders = 2;
  const ValidationReport v = ValidateWorld(derived, quick);
  EXPECT_TRUE(v.ok) << ValidationSummary(v);
  EXPECT_TRUE(v.superfluous.empty()) << ValidationSummary(v);
  const RunReport r = RunConstruction(derived, {});
  EXPECT_TRUE(r.ok()) << RunSummary(r);
  EXPECT_EQ(r.refusals, 0) << RunSummary(r);
  // the diff names the two edges it added
  const std::string diff = DerivationDiff(world, d);
  EXPECT_NE(diff.find("+ needs plank <- left: it rests on it and is not stable without it"), std::string::npos) << diff;
}

// tests/data/worlds/turned_corridor.yaml with derive's Gr: validate finds an
// order and the run builds it (it stopped with a beam shut out, 7 of 8
// parts placed, when a slab could go down before the beam's posts).
TEST(Derive, TheCorridorWithDerivedGraphsValidatesAndBuilds) {
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/turned_corridor.yaml");
  const models::World derived = WithDerivedGraphs(world, DeriveGraphs(world));
  PhysicalValidationOptions quick;
  quick.random_orders = 2;
  EXPECT_TRUE(ValidateWorld(derived, quick).ok);
  const RunReport r = RunConstruction(derived, {});
  EXPECT_TRUE(r.ok()) << RunSummary(r);
}

// A part that stands on nothing it touches is named, not given a support.
TEST(Derive, NamesAPartThatStandsOnNothing) {
  const models::World world = models::LoadWorldText(R"(blueprint:
  types:
    b: {box: [0.2, 0.2, 0.2], mass: 1.0}
  parts:
    - {id: low, type: b, at: [0, 0, 0.1]}
    - {id: off, type: b, at: [0.17, 0, 0.3]}
)",
                                                    "overhang.yaml", ".");
  const Derivation d = DeriveGraphs(world);
  EXPECT_EQ(d.not_stable, (std::vector<std::string>{"off"}));
  EXPECT_NE(DerivationDiff(world, d).find("! off: not stable"), std::string::npos);
}

// Floor that the finished structure closes off is reached through its
// doors: in the two rooms, room 2 (behind its door) through the door; in a
// hollow box six blocks wide that fills its hallway, the back wall (1 m from
// the mouth, beyond reach from outside) through the four front blocks
// between the corners. With those graphs both validate and build.
TEST(Derive, ClosingFloorIsReachedThroughItsDoors) {
  {
    const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/two_rooms.yaml");
    const models::Blueprint& bp = *world.blueprint;
    const Derivation d = DeriveGraphs(world);
    const std::vector<PartIndex> door{*bp.Find("door")};
    EXPECT_EQ(d.access_from[*bp.Find("r2a")], door);
    EXPECT_EQ(d.access_from[*bp.Find("r2b")], door);
    EXPECT_FALSE(d.entry[*bp.Find("r2a")]);
    const models::World derived = WithDerivedGraphs(world, d);
    PhysicalValidationOptions quick;
    quick.random_orders = 2;
    const ValidationReport v = ValidateWorld(derived, quick);
    EXPECT_TRUE(v.ok) << ValidationSummary(v);
    const RunReport r = RunConstruction(derived, {});
    EXPECT_TRUE(r.ok()) << RunSummary(r);
  }
  const std::optional<worlds::GeneratedWorld> generated =
      worlds::GenerateWorld("empty-box", {.size = 6, .layers = 2, .hallway_width = 1.2});
  ASSERT_TRUE(generated.has_value());
  ASSERT_TRUE(generated->refused.empty()) << generated->refused;
  const models::World world = models::LoadWorldText(generated->yaml, "box.yaml", kSource);
  const models::Blueprint& bp = *world.blueprint;
  const Derivation d = DeriveGraphs(world);
  std::vector<PartIndex> front;
  for (const char* id : {"b0_1_0", "b0_2_0", "b0_3_0", "b0_4_0"}) front.push_back(*bp.Find(id));
  for (const char* id : {"b5_0_0", "b5_3_0", "b5_5_1"}) {
    EXPECT_EQ(d.access_from[*bp.Find(id)], front) << id;
    EXPECT_FALSE(d.entry[*bp.Find(id)]) << id;
  }
  PhysicalValidationOptions quick;
  quick.random_orders = 2;
  const ValidationReport v = ValidateWorld(world, quick);
  EXPECT_TRUE(v.ok) << ValidationSummary(v);
  RunOptions options;
  options.assembly = 2;
  options.delivery = 2;
  const RunReport r = RunConstruction(world, options);
  EXPECT_TRUE(r.ok()) << RunSummary(r);
}

}  // namespace
}  // namespace cobuild::engine
