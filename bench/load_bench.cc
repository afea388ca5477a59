// Loading a 10^5-part generated blueprint (issue #2): the YAML text is made
// in memory by the same scene builder the tests use, written by the
// blueprint writer (one flow-style line per part, as generators write).
#include <benchmark/benchmark.h>

#include "models/blueprint_writer.h"
#include "models/load.h"
#include "worlds/generators/scenes.h"

namespace {

using namespace cobuild;

const std::string& Text(int parts) {
  static std::map<int, std::string> cache;
  auto& text = cache[parts];
  if (text.empty()) {
    // 100 x (parts / 1000) stacks of 10 blocks
    const models::Blueprint bp = models::Blueprint::Build(worlds::StackGrid(100, parts / 1000, 10));
    text = models::BlueprintToYaml(bp);
  }
  return text;
}

void BM_LoadBlueprint(benchmark::State& state) {
  const int parts = static_cast<int>(state.range(0));
  const std::string& text = Text(parts);
  for (auto _ : state) {
    const models::Blueprint bp = models::LoadBlueprintText(text, "gen.yaml", ".");
    benchmark::DoNotOptimize(bp.size());
  }
  state.counters["parts"] = parts;
  state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
  state.SetItemsProcessed(state.iterations() * parts);
}
BENCHMARK(BM_LoadBlueprint)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->MinTime(1.0);

// The same text with the fast path off (a trailing space after `parts:`
// sends the file to yaml-cpp): the baseline the fast path is compared with.
void BM_LoadBlueprintYamlCpp(benchmark::State& state) {
  const int parts = static_cast<int>(state.range(0));
  std::string text = Text(parts);
  text.replace(text.find("\nparts:\n"), 8, "\nparts: \n");
  for (auto _ : state) {
    const models::Blueprint bp = models::LoadBlueprintText(text, "gen.yaml", ".");
    benchmark::DoNotOptimize(bp.size());
  }
  state.counters["parts"] = parts;
  state.SetItemsProcessed(state.iterations() * parts);
}
BENCHMARK(BM_LoadBlueprintYamlCpp)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
