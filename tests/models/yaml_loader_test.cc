// The YAML loaders (SPEC §2-3): blueprints and worlds, every error with
// its FILE:LINE:COL, and the fast path for one-line parts against yaml-cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include <filesystem>
#include <fstream>
#include <string>

#include "models/blueprint_writer.h"
#include "models/load.h"

namespace cobuild::models {
namespace {

const std::string kData = COBUILD_TEST_DATA;

Blueprint Load(const std::string& text) { return LoadBlueprintText(text, "bp.yaml", kData); }

// Loads `text` and expects an InputError at `line:col` whose message contains `needle`.
void ExpectError(const std::string& text, int line, int col, const std::string& needle) {
  try {
    Load(text);
    FAIL() << "no error; expected: " << needle;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "bp.yaml");
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_EQ(e.where().column, col) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    const std::string prefix = "bp.yaml:" + std::to_string(line) + ":" + std::to_string(col) + ": error: ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

const char* kTower = R"(format_version: 1
name: tower-3
types:
  block:
    box: [0.2, 0.2, 0.1]
    mass: 1.0
    color: [0.8, 0.5, 0.2]
  peg:
    cylinder: {radius: 0.02, length: 0.3}
    mass: 0.1
    friction: 0.5
parts:
  - id: b0
    type: block
    at: [0, 0, 0.05]
    rot: [0, 0, 90]
  - {id: b1, type: block, at: [0, 0, 0.15], needs: [b0]}
  - {id: b2, type: peg, at: [0, 0, 0.35], needs: [b1], fasten: true}
)";

TEST(BlueprintLoad, TowerWithDefaults) {
  const Blueprint bp = Load(kTower);
  EXPECT_EQ(bp.name(), "tower-3");
  ASSERT_EQ(bp.size(), 3);
  ASSERT_EQ(bp.types().size(), 2u);
  EXPECT_DOUBLE_EQ(bp.types()[0].friction, 0.8);  // default
  EXPECT_DOUBLE_EQ(bp.types()[1].friction, 0.5);
  EXPECT_FLOAT_EQ(bp.types()[0].color.x(), 0.8f);
  const auto& peg = std::get<Cylinder>(bp.types()[1].shape);
  EXPECT_DOUBLE_EQ(peg.radius, 0.02);
  EXPECT_DOUBLE_EQ(peg.length, 0.3);
  // no access_from anywhere: every part is an entry (SPEC §2)
  for (const Part& p : bp.parts()) EXPECT_TRUE(p.entry);
  // rot: yaw 90 degrees turns x into y
  const Eigen::Vector3d x = bp.part(0).rotation * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(x.y(), 1.0, 1e-12);
  EXPECT_EQ(bp.part(2).fasten, true);
  ASSERT_EQ(bp.GpParents(1).size(), 1u);
  EXPECT_EQ(bp.GpParents(1)[0], 0);
  ASSERT_EQ(bp.GpChildren(0).size(), 1u);
  EXPECT_EQ(bp.GpChildren(0)[0], 1);
  EXPECT_EQ(bp.GpEdgeCount(), 2u);
  EXPECT_EQ(bp.candidate_bound(), 1);
  EXPECT_EQ(bp.part(1).where.line, 17);
  EXPECT_EQ(bp.Find("b2"), std::optional<PartIndex>(2));
  EXPECT_EQ(bp.Find("nope"), std::nullopt);
}

// yaml-cpp notices the unclosed '{' on the next line; the error points at it
TEST(BlueprintErrors, MalformedYaml) {
  ExpectError("types: {t: {box: [1, 1, 1], mass: 1}\nparts: [\n", 1, 8, "malformed YAML: this '{' is never closed");
}

// a second document would be dropped without a word: it is an error, at
// its '---' (yaml-cpp's parse and the fast path for parts alike)
TEST(BlueprintErrors, ASecondDocumentIsAnError) {
  ExpectError("types: {t: {box: [1, 1, 1], mass: 1}}\nparts:\n  - {id: a, type: t, at: [0, 0, 0.5]}\n---\n"
              "types: {u: {box: [1, 1, 1], mass: 1}}\n",
              4, 1, "a second YAML document");
  ExpectError("---\ntypes: {t: {box: [1, 1, 1], mass: 1}}\n---\nparts: []\n", 3, 1, "a second YAML document");
}

TEST(BlueprintErrors, DeepNesting) {
  const std::string deep = "types: " + std::string(3000, '[') + std::string(3000, ']') + "\n";
  try {
    Load(deep);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nesting is too deep"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().line, 1);
    EXPECT_GT(e.where().column, 1);
  }
}

TEST(BlueprintErrors, UnknownKey) {
  ExpectError("types: {t: {box: [1, 1, 1], mass: 1}}\nparts:\n  - {id: a, type: t, at: [0, 0, 0], colour: 1}\n",
              3, 37, "unknown key 'colour' in part 'a'");
}

TEST(BlueprintErrors, WrongType) {
  ExpectError("types:\n  t: {box: [1, 1, 1], mass: heavy}\nparts:\n  - {id: a, type: t, at: [0, 0, 0]}\n", 2,
              29, "expected a number for 'mass' of part type 't', got 'heavy'");
  // a quoted number is a string
  ExpectError("types:\n  t: {box: [1, 1, 1], mass: \"2\"}\nparts:\n  - {id: a, type: t, at: [0, 0, 0]}\n",
              2, 29, "expected a number");
}

TEST(BlueprintErrors, MissingRequiredKeyPointsAtParent) {
  ExpectError("types:\n  t:\n    box: [1, 1, 1]\nparts:\n  - {id: a, type: t, at: [0, 0, 0]}\n", 3, 5,
              "missing required key 'mass' in part type 't'");
  ExpectError("types: {t: {box: [1, 1, 1], mass: 1}}\nparts:\n  - id: a\n    type: t\n", 3, 5,
              "missing required key 'at' in part 'a'");
}

TEST(BlueprintErrors, DuplicateId) {
  ExpectError("types: {t: {box: [1, 1, 1], mass: 1}}\nparts:\n  - {id: a, type: t, at: [0, 0, 0]}\n"
              "  - {id: a, type: t, at: [1, 0, 0]}\n",
              4, 10, "duplicate part id 'a' (first defined at line 3)");
}

TEST(BlueprintErrors, UnknownPartType) {
  ExpectError("types: {block: {box: [1, 1, 1], mass: 1}}\nparts:\n  - {id: a, type: bolck, at: [0, 0, 0]}\n",
              3, 19, "unknown part type 'bolck' of part 'a'");
}

TEST(BlueprintErrors, UnknownIdInNeeds) {
  ExpectError("types: {t: {box: [1, 1, 1], mass: 1}}\nparts:\n"
              "  - {id: a, type: t, at: [0, 0, 0], needs: [a0]}\n",
              3, 45, "unknown part id 'a0' in 'needs' of part 'a'");
}

TEST(BlueprintErrors, UnknownIdInAccessFrom) {
  ExpectError("types: {t: {box: [1, 1, 1], mass: 1}}\nparts:\n"
              "  - {id: a, type: t, at: [0, 0, 0], entry: true}\n"
              "  - {id: b, type: t, at: [1, 0, 0], access_from: [a, zz]}\n",
              4, 54, "unknown part id 'zz' in 'access_from' of part 'b'");
}

TEST(BlueprintErrors, CycleNamesIds) {
  try {
    Load("types: {t: {box: [1, 1, 1], mass: 1}}\nparts:\n"
         "  - {id: a, type: t, at: [0, 0, 0], needs: [c]}\n"
         "  - {id: b, type: t, at: [0, 0, 1], needs: [a]}\n"
         "  - {id: c, type: t, at: [0, 0, 2], needs: [b]}\n"
         "  - {id: d, type: t, at: [0, 0, 3], needs: [c]}\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().column, 45);
    EXPECT_NE(std::string(e.what()).find("dependency cycle in Gp: a -> b -> c -> a"), std::string::npos)
        << e.what();
    EXPECT_EQ(e.cycle, (std::vector<std::string>{"a", "b", "c"}));
  }
}

TEST(BlueprintErrors, NonPositiveMassAndExtent) {
  ExpectError("types:\n  t: {box: [1, 1, 1], mass: 0}\nparts:\n  - {id: a, type: t, at: [0, 0, 0]}\n", 2, 29,
              "mass of part type 't' must be positive");
  ExpectError("types:\n  t: {box: [1, -1, 1], mass: 1}\nparts:\n  - {id: a, type: t, at: [0, 0, 0]}\n", 2, 3,
              "box extent of type 't' must be positive");
  ExpectError("types:\n  t: {box: [1, 1, 5000], mass: 1}\nparts:\n  - {id: a, type: t, at: [0, 0, 0]}\n", 2, 3,
              "outside the allowed range");
}

TEST(BlueprintErrors, MissingMeshFile) {
  ExpectError("types:\n  p: {mesh: nothere.stl, mass: 1}\nparts:\n  - {id: a, type: p, at: [0, 0, 0]}\n", 2, 13,
              "cannot read mesh '" + kData + "/nothere.stl'");
}

TEST(BlueprintErrors, UnreadableMesh) {
  ExpectError("types:\n  p: {mesh: garbage.stl, mass: 1}\nparts:\n  - {id: a, type: p, at: [0, 0, 0]}\n", 2, 13,
              "cannot load mesh '" + kData + "/garbage.stl'");
}

TEST(BlueprintErrors, DegenerateMesh) {
  ExpectError("types:\n  p: {mesh: needle.obj, mass: 1}\nparts:\n  - {id: a, type: p, at: [0, 0, 0]}\n", 2, 13,
              "needle.obj' is degenerate");
}

// The cradle (tests/data/cradle.obj, by hand: (0.3 x 0.2 - 0.1 x 0.1) x 0.2 =
// 0.01 m^3) and the same file wound inward: both closed, the same volume,
// the second's triangles reversed on loading so that each faces out.
TEST(Meshes, InwardWindingIsRepairedOnLoading) {
  const Blueprint outward = Load("types:\n  p: {mesh: cradle.obj, mass: 1}\nparts:\n  - {id: a, type: p, at: [0, 0, 0]}\n");
  const Blueprint inward =
      Load("types:\n  p: {mesh: bad/inward_cradle.obj, mass: 1}\nparts:\n  - {id: a, type: p, at: [0, 0, 0]}\n");
  const auto& a = std::get<TriangleMesh>(outward.types()[0].shape);
  const auto& b = std::get<TriangleMesh>(inward.types()[0].shape);
  EXPECT_TRUE(a.closed);
  EXPECT_FALSE(a.winding_reversed);
  EXPECT_NEAR(a.volume, 0.01, 1e-6);
  EXPECT_TRUE(b.closed);
  EXPECT_TRUE(b.winding_reversed);
  EXPECT_NEAR(b.volume, 0.01, 1e-6);
  // the same faces, wound the same way: each as its corners from the smallest
  auto faces = [](const TriangleMesh& m) {
    std::vector<std::array<std::array<float, 3>, 3>> out;
    for (const auto& t : m.triangles) {
      std::array<std::array<float, 3>, 3> f;
      for (int k = 0; k < 3; ++k) f[k] = {m.vertices[t[k]].x(), m.vertices[t[k]].y(), m.vertices[t[k]].z()};
      std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
      out.push_back(f);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  EXPECT_EQ(faces(a), faces(b));
}

TEST(Meshes, AnOpenMeshIsNotClosed) {
  const Blueprint bp =
      Load("types:\n  p: {mesh: bad/open_box.obj, mass: 1}\nparts:\n  - {id: a, type: p, at: [0, 0, 0]}\n");
  EXPECT_FALSE(std::get<TriangleMesh>(bp.types()[0].shape).closed);
}

TEST(BlueprintErrors, UnsupportedMeshFormat) {
  ExpectError("types:\n  p: {mesh: model.blend, mass: 1}\nparts:\n  - {id: a, type: p, at: [0, 0, 0]}\n", 2, 13,
              "unsupported format '.blend'");
}

TEST(BlueprintErrors, AbsurdMeshScale) {
  ExpectError("types:\n  p: {mesh: cube.obj, scale: 1000, mass: 1}\nparts:\n  - {id: a, type: p, at: [0, 0, 0]}\n",
              2, 13, "m across (limit 100");
  // echoed at a readable precision, not as a 300-digit number
  ExpectError("types:\n  p: {mesh: cube.obj, scale: 1e300, mass: 1}\nparts:\n  - {id: a, type: p, at: [0, 0, 0]}\n",
              2, 13, "' is 1e+300 m across (limit 100 m); check 'scale'");
}

TEST(BlueprintErrors, FileOverSizeCap) {
  const std::string path = testing::TempDir() + "/huge.yaml";
  {
    std::ofstream out(path);
    out << "types: {}\n";
  }
  std::filesystem::resize_file(path, kMaxInputFileBytes + 1);  // sparse: costs no disk
  try {
    LoadBlueprintFile(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": error: file is"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("over the limit"), std::string::npos);
  }
  std::filesystem::remove(path);
}

TEST(WorldErrors, MissingBlueprintPath) {
  try {
    LoadWorldText("name: w\nseed: 3\nblueprint: nowhere/bp.yaml\n", "w.yaml", kData);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().column, 12);
    EXPECT_NE(std::string(e.what()).find("blueprint file '" + kData + "/nowhere/bp.yaml' does not exist"),
              std::string::npos)
        << e.what();
  }
}

// The world fuzzer's first find: a file name longer than the system allows
// made std::filesystem throw past the loader. Now it is an input error.
TEST(WorldErrors, FileNamesTooLongAreNamed) {
  const std::string long_name(5000, 'x');
  try {
    LoadWorldText("blueprint: " + long_name + ".yaml\n", "w.yaml", kData);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_EQ(e.where().column, 12);
    EXPECT_NE(std::string(e.what()).find("File name too long"), std::string::npos) << e.what();
  }
  try {
    Load("types: {t: {mesh: " + long_name + ".obj, mass: 1}}\nparts: [{id: a, type: t, at: [0, 0, 0]}]\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 1) << e.what();
  }
}

TEST(WorldLoad, DefaultsAndOverrides) {
  const World w = LoadWorldText(R"(name: w
blueprint:
  types: {t: {box: [1, 1, 1], mass: 1}}
  parts: [{id: a, type: t, at: [0, 0, 0.5]}]
robots: {assembly: 5, speed: 0.25}
controller: {ordering: uniform, gamma: -1}
walls:
  - {box: [6, 0.1, 1.0], at: [3, -0.55, 0.5]}
)",
                                "w.yaml", kData);
  EXPECT_EQ(w.robots.assembly, 5);
  EXPECT_EQ(w.robots.delivery, 2);  // default
  EXPECT_DOUBLE_EQ(w.robots.speed, 0.25);
  EXPECT_EQ(w.controller.ordering, Ordering::kUniform);
  EXPECT_EQ(w.controller.gamma, -1);
  EXPECT_DOUBLE_EQ(w.physics.settle, 0.5);
  ASSERT_EQ(w.walls.size(), 1u);
  EXPECT_EQ(w.blueprint->size(), 1);
  // default site: the floor bounds of the parts grown by 0.5 m
  EXPECT_LT(w.site.min.x(), -0.5);
  EXPECT_GT(w.site.max.x(), 0.5);
  EXPECT_GT(w.depot.x(), w.site.max.x());
}

TEST(WorldErrors, BadControllerValue) {
  try {
    LoadWorldText("blueprint: {types: {t: {box: [1, 1, 1], mass: 1}}, parts: [{id: a, type: t, at: [0, 0, 0.5]}]}\n"
                  "controller: {gamma: 2}\n",
                  "w.yaml", kData);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 21);
    EXPECT_NE(std::string(e.what()).find("'controller.gamma' must be in [-1, 1]"), std::string::npos) << e.what();
  }
}

TEST(WorldLoad, Faults) {
  const World w = LoadWorldText(R"(blueprint: {types: {t: {box: [1, 1, 1], mass: 1}}, parts: [{id: a, type: t, at: [0, 0, 0.5]}]}
faults:
  lose_robot: [{robot: a1, t: 600}, {robot: d12, t: 0}]
  message_loss: 0.1
  message_delay: 0.5
)",
                                "w.yaml", kData);
  ASSERT_EQ(w.faults.lose_robot.size(), 2u);
  EXPECT_FALSE(w.faults.lose_robot[0].delivery);
  EXPECT_EQ(w.faults.lose_robot[0].index, 1);
  EXPECT_DOUBLE_EQ(w.faults.lose_robot[0].t, 600.0);
  EXPECT_EQ(w.faults.lose_robot[0].at.line, 3);
  EXPECT_TRUE(w.faults.lose_robot[1].delivery);
  EXPECT_EQ(w.faults.lose_robot[1].index, 12);
  EXPECT_DOUBLE_EQ(w.faults.message_loss, 0.1);
  EXPECT_DOUBLE_EQ(w.faults.message_delay, 0.5);
  EXPECT_TRUE(w.faults.any());
  EXPECT_FALSE(World{}.faults.any());  // none by default
}

TEST(WorldErrors, BadFaults) {
  const std::string bp = "blueprint: {types: {t: {box: [1, 1, 1], mass: 1}}, parts: [{id: a, type: t, at: [0, 0, 0.5]}]}\n";
  const struct {
    std::string faults;
    int line, column;
    std::string message;
  } cases[] = {
      {"faults: {message_loss: 1}", 2, 24, "'faults.message_loss' is a probability in [0, 1), got 1"},
      {"faults: {message_loss: -0.1}", 2, 24, "'faults.message_loss' is a probability in [0, 1), got -0.1"},
      {"faults: {message_delay: 5000}", 2, 25, "'faults.message_delay' must lie in [0, 3600] s, got 5000"},
      {"faults: {lose_robots: []}", 2, 10, "unknown key 'lose_robots' in 'faults' (allowed: lose_robot, message_loss, message_delay)"},
      {"faults: {lose_robot: [{robot: b1, t: 3}]}", 2, 31, "'robot' of a lost robot must name one, as a0 or d1, got 'b1'"},
      {"faults: {lose_robot: [{robot: a01, t: 3}]}", 2, 31, "must name one, as a0 or d1, got 'a01'"},
      {"faults: {lose_robot: [{robot: a1, t: -3}]}", 2, 38, "'t' of a lost robot must not be negative, got -3"},
      {"faults: {lose_robot: [{robot: a1}]}", 2, 23, "missing required key 't' in a lost robot"},
  };
  for (const auto& c : cases) {
    try {
      LoadWorldText(bp + c.faults + "\n", "w.yaml", kData);
      ADD_FAILURE() << "accepted: " << c.faults;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().line, c.line) << e.what();
      EXPECT_EQ(e.where().column, c.column) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
}

// A part cannot stand inside a wall; one that touches it, or a wall turned
// away from it, is fine.
TEST(WorldErrors, APartInsideAWall) {
  const std::string bp =
      "blueprint:\n  types: {t: {box: [1, 1, 1], mass: 1}}\n  parts:\n    - {id: a, type: t, at: [0, 0, 0.5]}\n"
      "    - {id: b, type: t, at: [3, 0, 0.5]}\n";
  try {
    LoadWorldText(bp + "walls:\n  - {box: [0.1, 4, 1], at: [-0.55, 0, 0.5]}\n  - {box: [0.2, 4, 1], at: [3.4, 0, 0.5]}\n",
                  "w.yaml", kData);
    ADD_FAILURE() << "accepted a part inside a wall";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 5) << e.what();
    EXPECT_EQ(e.where().column, 7) << e.what();
    EXPECT_NE(std::string(e.what()).find("part 'b' overlaps wall 2 (line 8) by 0.2 m at its target"), std::string::npos)
        << e.what();
  }
  // a column half inside a wall
  try {
    LoadWorldText("blueprint:\n  types: {c: {cylinder: {radius: 0.5, length: 1}, mass: 1}}\n  parts:\n"
                  "    - {id: col, type: c, at: [0, 0, 0.5]}\nwalls:\n  - {box: [0.2, 4, 1], at: [0.3, 0, 0.5]}\n",
                  "w.yaml", kData);
    ADD_FAILURE() << "accepted a column inside a wall";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("part 'col' overlaps wall 1 (line 6) by at least"), std::string::npos) << e.what();
  }
  // touching (a), and a wall turned 45 degrees whose edge stays clear of b's corner
  EXPECT_NO_THROW(LoadWorldText(
      bp + "walls:\n  - {box: [0.1, 4, 1], at: [-0.55, 0, 0.5]}\n  - {box: [0.2, 4, 1], at: [4.2, 0.8, 0.5], rot: [0, 0, 45]}\n",
      "w.yaml", kData));
}

// The fast path (one flow-style line per part) and yaml-cpp give equal blueprints.
TEST(BlueprintLoad, FastPathEqualsYamlCpp) {
  const std::string fast = R"(format_version: 1
name: paths
types:
  t: {box: [1, 1, 1], mass: 1}
parts:
  # a comment line
  - {id: a, type: t, at: [0, -1.5e-1, +2], entry: true, access_from: []}

  - {id: b, type: t, at: [1, 0, 0.5], rot: [0, 0, 45], needs: [a], access_from: [a]}   # trailing
  - {id: c.1, type: t, at: [2.5, 0, 0.5], quat: [1, 0, 0, 1], needs: [a, b], access_from: [b, a], fasten: true}
)";
  std::string slow = fast;
  slow.replace(slow.find("\nparts:\n"), 8, "\nparts:  \n");  // not the fast path's line
  const Blueprint x = Load(fast), y = Load(slow);
  ASSERT_EQ(x.size(), 3);
  ASSERT_EQ(y.size(), 3);
  for (PartIndex v = 0; v < 3; ++v) {
    EXPECT_EQ(x.part(v).id, y.part(v).id);
    EXPECT_EQ(x.part(v).position, y.part(v).position);
    EXPECT_TRUE(x.part(v).rotation.isApprox(y.part(v).rotation, 0.0));
    EXPECT_EQ(x.part(v).needs, y.part(v).needs);
    EXPECT_EQ(x.part(v).access_from, y.part(v).access_from);
    EXPECT_EQ(x.part(v).entry, y.part(v).entry);
    EXPECT_EQ(x.part(v).fasten, y.part(v).fasten);
    EXPECT_EQ(x.part(v).where.line, y.part(v).where.line);
    EXPECT_EQ(x.part(v).where.column, y.part(v).where.column);
  }
  EXPECT_DOUBLE_EQ(x.part(0).position.y(), -0.15);
}

// Error positions agree between the two paths.
TEST(BlueprintLoad, FastPathErrorsMatchYamlCpp) {
  const std::string fast = "types: {t: {box: [1, 1, 1], mass: 1}}\nparts:\n"
                           "  - {id: a, type: t, at: [0, 0, 0]}\n"
                           "  - {id: b, type: t, at: [0, 0, x1], needs: [a]}\n";
  std::string slow = fast;
  slow.replace(slow.find("\nparts:\n"), 8, "\nparts: \n");
  for (const std::string& text : {fast, slow}) {
    try {
      Load(text);
      FAIL();
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().line, 4);
      EXPECT_EQ(e.where().column, 33) << e.what();
      EXPECT_NE(std::string(e.what()).find("expected a number for 'at' of part 'b', got 'x1'"), std::string::npos)
          << e.what();
    }
  }
}

// A line the fast path does not understand (a quoted string) sends the whole
// file to yaml-cpp, which reads it right.
TEST(BlueprintLoad, FastPathFallsBack) {
  const Blueprint bp = Load("types: {t: {box: [1, 1, 1], mass: 1}}\nparts:\n"
                            "  - {id: a, type: t, at: [0, 0, 0.5]}\n"
                            "  - {id: \"b\", type: t, at: [0, 0, 1.5], needs: [a]}\n"
                            "  - id: c\n    type: t\n    at: [0, 0, 2.5]\n");
  EXPECT_EQ(bp.size(), 3);
  EXPECT_EQ(bp.part(1).id, "b");
  EXPECT_EQ(bp.part(2).where.line, 5);
}

// Two solid parts cannot fill the same space: box parts overlapping at
// their targets are named at the later one, with how deep they overlap.
TEST(BlueprintErrors, OverlappingParts) {
  const std::string types = "types: {t: {box: [1, 1, 1], mass: 1}, plank: {box: [2, 0.2, 0.1], mass: 1}}\nparts:\n";
  // 0.3 m side by side
  ExpectError(types + "  - {id: a, type: t, at: [0, 0, 0.5]}\n  - {id: b, type: t, at: [0.7, 0, 0.5]}\n", 4, 5,
              "part 'b' overlaps part 'a' (line 3) by 0.3 m at their targets");
  // one inside the other, among others that touch
  ExpectError(types + "  - {id: a, type: t, at: [0, 0, 0.5]}\n  - {id: b, type: t, at: [1, 0, 0.5]}\n"
                      "  - {id: c, type: plank, at: [1, 0, 0.5]}\n",
              5, 5, "part 'c' overlaps part 'a' (line 3) by 0.5 m");
  // a plank turned 45 degrees whose end enters a block's corner
  ExpectError(types + "  - {id: a, type: t, at: [0, 0, 0.5]}\n  - {id: p, type: plank, at: [1.2, 1.2, 0.5], rot: [0, 0, 45]}\n",
              4, 5, "part 'p' overlaps part 'a'");
  // a wide part (many cells of the parts' median size) meets a small one
  std::string row = types;
  for (int i = 0; i < 8; ++i) row += "  - {id: s" + std::to_string(i) + ", type: t, at: [" + std::to_string(i) + ", 0, 0.5]}\n";
  row += "  - {id: long, type: t, at: [20, 0, 0.5]}\n";
  ExpectError(types.substr(0, types.find("plank")) + "long: {box: [9, 1, 0.2], mass: 1}, " +
                  types.substr(types.find("plank")) + row.substr(types.size()) + "  - {id: slab, type: long, at: [3.5, 0, 1.05]}\n",
              12, 5, "part 'slab' overlaps part 's0' (line 3) by 0.05 m");
  // cylinders: a block's corner 0.42 m from a column's axis (radius 0.5), two
  // columns in one place; how deep is measured to the square inscribed in
  // the column, so it is a lower bound
  const std::string columns = "types: {c: {cylinder: {radius: 0.5, length: 1}, mass: 1}, t: {box: [1, 1, 1], mass: 1}}\nparts:\n";
  ExpectError(columns + "  - {id: a, type: c, at: [0, 0, 0.5]}\n  - {id: b, type: t, at: [0.8, 0.8, 0.5]}\n", 4, 5,
              "part 'b' overlaps part 'a' (line 3) by at least 0.0535534 m at their targets");
  ExpectError(columns + "  - {id: a, type: c, at: [0, 0, 0.5]}\n  - {id: b, type: c, at: [0.2, 0, 0.5], rot: [0, 0, 30]}\n",
              4, 5, "part 'b' overlaps part 'a' (line 3) by at least");
}

// A part cannot stand inside the ground: one whose lowest point is more
// than 1 mm below z = 0 is named, with how far; a turned part is measured by
// its own lowest point, not its bounding box's.
TEST(BlueprintErrors, PartsBelowTheGround) {
  const std::string types =
      "types: {t: {box: [0.2, 0.2, 0.2], mass: 1}, c: {cylinder: {radius: 0.1, length: 0.4}, mass: 1}}\nparts:\n";
  ExpectError(types + "  - {id: a, type: t, at: [0, 0, 0.1]}\n  - {id: b, type: t, at: [1, 0, 0]}\n", 4, 5,
              "part 'b' reaches 0.1 m below the ground (z = 0) at its target: a part cannot stand inside the ground");
  // a block turned 45 degrees about x with its centre 0.1 m up: its edge 0.0414 m down
  ExpectError(types + "  - {id: a, type: t, at: [0, 0, 0.1], rot: [45, 0, 0]}\n", 3, 5,
              "part 'a' reaches 0.0414214 m below the ground");
  // pressed 0.5 mm into it: within the 1 mm allowed
  EXPECT_EQ(Load(types + "  - {id: a, type: t, at: [0, 0, 0.0995]}\n").size(), 1);
  // a cylinder lying along the floor's diagonal, on it: its bounding box
  // (the turned local box) reaches 0.041 m down, the cylinder does not
  EXPECT_EQ(Load(types + "  - {id: a, type: c, at: [0, 0, 0.1], quat: [0.70710678, 0.5, 0.5, 0]}\n").size(), 1);
  ExpectError(types + "  - {id: a, type: c, at: [0, 0, 0.09], quat: [0.70710678, 0.5, 0.5, 0]}\n", 3, 5,
              "part 'a' reaches 0.01");
}

TEST(BlueprintLoad, PartsThatTouchOrPressFitAreNoOverlap) {
  const std::string types = "types: {t: {box: [1, 1, 1], mass: 1}, plank: {box: [2, 0.2, 0.1], mass: 1}}\nparts:\n";
  // a stack and a row that touch face to face, rounding off by 1e-16
  EXPECT_EQ(Load(types + "  - {id: a, type: t, at: [0, 0, 0.5]}\n  - {id: b, type: t, at: [0, 0, 1.5]}\n"
                         "  - {id: c, type: t, at: [1.0000000000000002, 0, 0.5]}\n  - {id: d, type: t, at: [0.3, 0, 2.5]}\n")
                .size(),
            4);
  // pressed 0.5 mm into each other (within the 1 mm allowed)
  EXPECT_EQ(Load(types + "  - {id: a, type: t, at: [0, 0, 0.5]}\n  - {id: b, type: t, at: [0.9995, 0, 0.5]}\n").size(), 2);
  // a plank turned 45 degrees beside a block: their bounding boxes overlap, they do not
  EXPECT_EQ(Load(types + "  - {id: a, type: t, at: [0, 0, 0.5]}\n  - {id: p, type: plank, at: [1.3, 1.3, 0.5], rot: [0, 0, 45]}\n")
                .size(),
            2);
  // a cylinder (tested by the square inscribed in it) beside a block's corner
  // 0.57 m from its axis, two cylinders side by side, one on a block
  EXPECT_EQ(Load("types: {c: {cylinder: {radius: 0.5, length: 1}, mass: 1}, t: {box: [1, 1, 1], mass: 1}}\nparts:\n"
                 "  - {id: a, type: c, at: [0, 0, 0.5]}\n  - {id: b, type: t, at: [0.9, 0.9, 0.5]}\n"
                 "  - {id: c, type: c, at: [-1, 0, 0.5], rot: [0, 0, 45]}\n  - {id: d, type: c, at: [0.9, 0.9, 1.5]}\n")
                .size(),
            4);
}

}  // namespace
}  // namespace cobuild::models
