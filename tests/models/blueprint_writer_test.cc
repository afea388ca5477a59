#include "models/blueprint_writer.h"

#include <gtest/gtest.h>

#include "models/load.h"

namespace cobuild::models {
namespace {

const std::string kData = COBUILD_TEST_DATA;

Blueprint Load(const std::string& text) { return LoadBlueprintText(text, "bp.yaml", kData); }

TEST(BlueprintWriter, MeshTypeAndRoundTrip) {
  const std::string text = R"(name: with-mesh
types:
  panel: {mesh: cube.obj, scale: 0.5, mass: 2}
  block: {box: [0.2, 0.3, 0.1], mass: 1.25, friction: 0.3}
parts:
  - {id: p0, type: panel, at: [1, 2, 0.25], quat: [0.5, 0.5, 0.5, 0.5], entry: true}
  - {id: p1, type: block, at: [0.1, 0.7, 0.55], needs: [p0], access_from: [p0]}
  - {id: p2, type: block, at: [0.3, -1e-3, 0.55], needs: [p0], access_from: [p1, p0], fasten: true}
)";
  const Blueprint a = Load(text);
  const auto& mesh = std::get<TriangleMesh>(a.types()[0].shape);
  EXPECT_EQ(mesh.vertices.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_NEAR(mesh.bounds.sizes().x(), 0.5, 1e-6);
  EXPECT_EQ(mesh.source_path, "cube.obj");

  const std::string written = BlueprintToYaml(a);
  const Blueprint b = Load(written);
  ASSERT_EQ(b.size(), a.size());
  EXPECT_EQ(b.name(), a.name());
  for (PartIndex v = 0; v < a.size(); ++v) {
    const Part& p = a.part(v);
    const Part& q = b.part(v);
    EXPECT_EQ(q.id, p.id);
    EXPECT_EQ(q.type, p.type);
    EXPECT_EQ(q.position, p.position);  // exact: shortest round-trip numbers
    EXPECT_TRUE(q.rotation.isApprox(p.rotation, 1e-15));
    EXPECT_EQ(q.needs, p.needs);
    EXPECT_EQ(q.access_from, p.access_from);
    EXPECT_EQ(q.entry, p.entry);
    EXPECT_EQ(q.fasten, p.fasten);
  }
  for (std::size_t t = 0; t < a.types().size(); ++t) {
    EXPECT_EQ(b.types()[t].name, a.types()[t].name);
    EXPECT_EQ(b.types()[t].mass, a.types()[t].mass);
    EXPECT_EQ(b.types()[t].friction, a.types()[t].friction);
    EXPECT_EQ(b.types()[t].color, a.types()[t].color);
    EXPECT_EQ(b.types()[t].shape.index(), a.types()[t].shape.index());
  }
  EXPECT_EQ(BlueprintToYaml(b), written);  // a fixed point
}

}  // namespace
}  // namespace cobuild::models
