// The golden runs: a fixed set of worlds, robot counts and seeds, each with
// the hash of its report (wall times left out). A change that is meant to
// change no decision must keep every hash; one that is meant to change the
// behaviour rewrites them (the list in tests/data/golden/runs.txt):
//   COBUILD_UPDATE_GOLDENS=1 ./build/tests/cobuild_tests --gtest_filter='GoldenRuns.*'
// and the commit says why the reports changed.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/run.h"
#include "models/atomic_file.h"
#include "models/load.h"

namespace cobuild::engine {
namespace {

const std::string kSource = COBUILD_SOURCE_DIR;
const std::string kHashes = std::string(COBUILD_TEST_DATA) + "/golden/runs.txt";

struct GoldenRun {
  std::string world;
  std::string controller;
  int assembly, delivery;
  std::uint64_t seed;
  bool physics;
};

std::string Key(const GoldenRun& g) {
  return g.world + " " + g.controller + " " + std::to_string(g.assembly) + "+" + std::to_string(g.delivery) + " seed " +
         std::to_string(g.seed) + (g.physics ? " physics" : " no-physics");
}

void PrintTo(const GoldenRun& g, std::ostream* os) { *os << Key(g); }

std::vector<GoldenRun> Runs() {
  std::vector<GoldenRun> out;
  for (const char* controller : {"paper", "centralized"}) {
    const std::string c = controller;
    for (std::uint64_t seed : {1u, 2u}) {
      out.push_back({"worlds/examples/tower3.yaml", c, 1, 1, seed, true});
      out.push_back({"worlds/examples/hallway_world.yaml", c, 2, 2, seed, true});
      out.push_back({"tests/data/worlds/two_rooms.yaml", c, 3, 2, seed, true});
      out.push_back({"tests/data/worlds/cradle.yaml", c, 1, 1, seed, true});
      out.push_back({"worlds/solid_box.yaml", c, 3, 2, seed, true});
      out.push_back({"worlds/empty_box.yaml", c, 2, 3, seed, true});
      out.push_back({"worlds/board_box.yaml", c, 2, 2, seed, true});
      out.push_back({"worlds/board_rows.yaml", c, 2, 2, seed, true});
      out.push_back({"worlds/airplane.yaml", c, 3, 2, seed, false});
    }
    out.push_back({"worlds/airplane.yaml", c, 3, 2, 1, true});
    out.push_back({"worlds/solid_box.yaml", c, 5, 4, 3, true});
    out.push_back({"worlds/board_rows.yaml", c, 5, 4, 3, false});
  }
  return out;
}

// FNV-1a, 64 bits: the same on every machine.
std::uint64_t Fnv1a(const std::string& s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::map<std::string, std::string> ReadHashes() {
  std::map<std::string, std::string> out;
  std::ifstream in(kHashes);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto colon = line.rfind(": ");
    if (colon != std::string::npos) out[line.substr(0, colon)] = line.substr(colon + 2);
  }
  return out;
}

class GoldenRuns : public testing::TestWithParam<GoldenRun> {};

TEST_P(GoldenRuns, ReportHashIsUnchanged) {
  const GoldenRun& g = GetParam();
  const models::World world = models::LoadWorldOrBlueprintFile(kSource + "/" + g.world);
  RunOptions options;
  options.assembly = g.assembly;
  options.delivery = g.delivery;
  options.seed = g.seed;
  options.physics = g.physics;
  options.controller = g.controller;
  RunReport r = RunConstruction(world, options);
  EXPECT_TRUE(r.ok()) << RunSummary(r);
  r.wall_s = r.physics_s = r.paths_s = r.ordering_s = r.partition_s = r.final_check_s = r.path_checks_s = 0.0;
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(Fnv1a(RunReportJson(r))));
  if (std::getenv("COBUILD_UPDATE_GOLDENS") != nullptr) {
    // run the test binary once (not ctest -j): the runs share this file
    std::map<std::string, std::string> all = ReadHashes();
    all[Key(g)] = hash;
    std::string text = "# test: GoldenRuns (tests/engine/golden_runs_test.cc); report hashes without wall times\n";
    for (const auto& [key, value] : all) text += key + ": " + value + "\n";
    std::string error;
    ASSERT_TRUE(models::WriteFileAtomically(kHashes, text, &error)) << error;
    return;
  }
  const std::map<std::string, std::string> all = ReadHashes();
  const auto it = all.find(Key(g));
  ASSERT_NE(it, all.end()) << "no hash for '" << Key(g) << "' in " << kHashes << ": run with COBUILD_UPDATE_GOLDENS=1";
  EXPECT_EQ(it->second, hash) << Key(g) << ": the report changed (" << RunSummary(r) << ")";
}

INSTANTIATE_TEST_SUITE_P(Set, GoldenRuns, testing::ValuesIn(Runs()));

}  // namespace
}  // namespace cobuild::engine
