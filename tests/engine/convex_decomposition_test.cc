// Concave meshes are simulated as HACD's convex pieces, for real (Bullet, no mocks).
#include "engine/convex_decomposition.h"

#include <gtest/gtest.h>

#include "engine/bullet_scene.h"
#include "engine/stability.h"
#include "models/error.h"
#include "models/load.h"

namespace cobuild::engine {
namespace {

const std::string kData = COBUILD_TEST_DATA;

models::World CradleWorld(const std::string& block_at) {
  return models::LoadWorldText(
      "blueprint:\n"
      "  types:\n"
      "    cradle: {mesh: cradle.obj, mass: 2.0}\n"
      "    block: {box: [0.08, 0.15, 0.08], mass: 0.5}\n"
      "  parts:\n"
      "    - {id: c, type: cradle, at: [0, 0, 0]}\n"
      "    - {id: b, type: block, at: " + block_at + ", needs: [c]}\n",
      "w.yaml", kData);
}

const models::TriangleMesh& MeshOf(const models::World& world, int part) {
  return std::get<models::TriangleMesh>(world.blueprint->type_of(part).shape);
}

TEST(ConvexDecomposition, VolumesOfACubeAndACradle) {
  const models::World cube = models::LoadWorldText(
      "blueprint:\n  types:\n    p: {mesh: cube.obj, mass: 1}\n  parts:\n    - {id: a, type: p, at: [0, 0, 0.5]}\n", "w.yaml",
      kData);
  // the unit cube: its own hull
  ASSERT_TRUE(MeshOf(cube, 0).closed);
  EXPECT_NEAR(MeshOf(cube, 0).volume, 1.0, 1e-9);
  EXPECT_NEAR(HullVolume(MeshOf(cube, 0)), 1.0, 1e-9);
  EXPECT_FALSE(IsConcave(MeshOf(cube, 0)));
  EXPECT_EQ(ConvexPieces(MeshOf(cube, 0), Eigen::Vector3d::Zero()).size(), 1u);
  // the cradle, by hand: (0.3 x 0.2 - 0.1 x 0.1) x 0.2 = 0.01 m^3; its hull 0.3 x 0.2 x 0.2 = 0.012 m^3
  const models::World world = CradleWorld("[0, 0, 0.14]");
  const models::TriangleMesh& cradle = MeshOf(world, 0);
  ASSERT_TRUE(cradle.closed);
  EXPECT_NEAR(cradle.volume, 0.01, 1e-6);
  EXPECT_NEAR(HullVolume(cradle), 0.012, 1e-6);
  EXPECT_TRUE(IsConcave(cradle));
}

TEST(ConvexDecomposition, CradlePiecesLeaveTheNotchFree) {
  const models::World world = CradleWorld("[0, 0, 0.14]");
  const auto pieces = ConvexPieces(MeshOf(world, 0), Eigen::Vector3d::Zero());
  ASSERT_GE(pieces.size(), 2u);
  Eigen::AlignedBox3d all;
  for (const auto& piece : pieces) {
    Eigen::AlignedBox3d box;
    for (const auto& p : piece) box.extend(p);
    all.extend(box);
    // no piece reaches into the notch (|x| < 0.05, z > 0.1)
    EXPECT_FALSE(box.contains(Eigen::Vector3d(0.0, 0.0, 0.15))) << box.min().transpose() << " .. " << box.max().transpose();
  }
  // together they span the whole cradle
  EXPECT_TRUE(all.isApprox(Eigen::AlignedBox3d(Eigen::Vector3d(-0.15, -0.1, 0.0), Eigen::Vector3d(0.15, 0.1, 0.2)), 1e-6));
}

TEST(ConvexDecomposition, BlockRestsInTheCradlesNotch) {
  // on the notch's floor (z = 0.1): inside the cradle's convex hull, so a
  // hull would push it out
  const models::World world = CradleWorld("[0, 0, 0.14]");
  Structure structure(world, StabilitySettings::FromWorld(world.physics));
  const CheckResult cradle = structure.Place(0);
  EXPECT_TRUE(cradle.stable) << cradle.Describe(*world.blueprint);
  const CheckResult block = structure.Place(1);
  EXPECT_TRUE(block.stable) << block.Describe(*world.blueprint);
}

// Parts overlap as the physics checks simulate them: the block in the notch
// is inside the cradle's convex hull but clear of its pieces; one pushed into
// the cradle's side is not.
TEST(ConvexDecomposition, PartsOverlapAsTheirPiecesDo) {
  EXPECT_NO_THROW(CheckSolidsApart(CradleWorld("[0, 0, 0.14]")));
  EXPECT_NO_THROW(CheckSolidsApart(CradleWorld("[0, 0, 0.24]")));  // on the hull's top: touching nothing
  try {
    CheckSolidsApart(CradleWorld("[0.1, 0, 0.14]"));
    ADD_FAILURE() << "no overlap found";
  } catch (const models::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("part 'b' overlaps part 'c'"), std::string::npos) << what;
    EXPECT_EQ(e.where().line, 7) << what;  // at the later part
  }
  // the block, 8 cm wide, sits inside the side column (x 0.05..0.15): 9 cm
  // to push it out sideways
  const models::World world = CradleWorld("[0.1, 0, 0.14]");
  BulletScene scene(world, {});
  for (models::PartIndex v = 0; v < 2; ++v) {
    const models::Part& part = world.blueprint->part(v);
    scene.AddPart(world.blueprint->type_of(v), part.type, {part.position, part.rotation}, false);
  }
  const std::vector<BulletScene::Overlap> overlaps = scene.OverlapsOf(1, 1e-3);
  ASSERT_EQ(overlaps.size(), 1u);
  EXPECT_EQ(overlaps[0].other, 0);
  EXPECT_FALSE(overlaps[0].wall);
  EXPECT_NEAR(overlaps[0].depth, 0.09, 0.005);
}

TEST(ConvexDecomposition, NarrowBlockAcrossTheNotchFallsIn) {
  // on the hull's top (z = 0.2 + 0.04) it would rest; the block is narrower
  // than the notch, so on the real cradle it drops in
  const models::World world = CradleWorld("[0, 0, 0.24]");
  Structure structure(world, StabilitySettings::FromWorld(world.physics));
  ASSERT_TRUE(structure.Place(0).stable);
  const CheckResult r = structure.Place(1);
  ASSERT_FALSE(r.stable);
  ASSERT_FALSE(r.moved.empty());
  EXPECT_EQ(r.moved[0].part, 1);
}

}  // namespace
}  // namespace cobuild::engine
