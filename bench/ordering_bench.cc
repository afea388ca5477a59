// The demanding mass's local updates (issue #3): the cost of one placement on
// a 10^3- and a 10^5-part blueprint side by side, and the part-mass updates
// (φ recomputations) per second that the placements cause.
#include <benchmark/benchmark.h>

#include "controller/demanding_mass.h"
#include "worlds/generators/scenes.h"

namespace {

using namespace cobuild;

struct Scene {
  models::Blueprint blueprint;
  std::vector<models::PartIndex> order;  // a valid build order
};

// n x n stacks of 10 blocks; a valid order: layer by layer, far column first.
const Scene& MakeScene(int n) {
  static std::map<int, Scene> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  Scene scene{models::Blueprint::Build(worlds::StackGrid(n, n, 10)), {}};
  for (int z = 0; z < 10; ++z) {
    for (int x = n - 1; x >= 0; --x) {
      for (int y = 0; y < n; ++y) scene.order.push_back((z * n + y) * n + x);
    }
  }
  return cache.emplace(n, std::move(scene)).first->second;
}

void BM_PlaceAll(benchmark::State& state) {
  const Scene& scene = MakeScene(static_cast<int>(state.range(0)));
  std::uint64_t evaluations = 0, placements = 0;
  for (auto _ : state) {
    state.PauseTiming();
    controller::DemandingMass mass(scene.blueprint, {});
    state.ResumeTiming();
    for (models::PartIndex v : scene.order) {
      mass.Place(v);
      benchmark::DoNotOptimize(mass.remaining());
    }
    evaluations += mass.mass_evaluations();
    placements += scene.order.size();
  }
  state.counters["parts"] = static_cast<double>(scene.order.size());
  state.counters["ns/placement"] = benchmark::Counter(
      static_cast<double>(placements), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["placements/s"] = benchmark::Counter(static_cast<double>(placements), benchmark::Counter::kIsRate);
  state.counters["mass_updates/s"] = benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kIsRate);
  state.counters["updates/placement"] = static_cast<double>(evaluations) / static_cast<double>(placements);
}
BENCHMARK(BM_PlaceAll)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond)->MinTime(1.0);

// The same placements with a mass query of every part after each of them: what
// a full recomputation per placement costs (the non-local baseline), 10^3 only.
void BM_PlaceAllFullRecompute(benchmark::State& state) {
  const Scene& scene = MakeScene(static_cast<int>(state.range(0)));
  std::uint64_t placements = 0;
  std::vector<controller::PartStatus> statuses(scene.order.size(), controller::PartStatus::kUnplaced);
  for (auto _ : state) {
    std::fill(statuses.begin(), statuses.end(), controller::PartStatus::kUnplaced);
    for (models::PartIndex v : scene.order) {
      statuses[v] = controller::PartStatus::kPlaced;
      const auto fresh = controller::DemandingMass::FromStatuses(scene.blueprint, {}, statuses);
      for (models::PartIndex u = 0; u < scene.blueprint.size(); ++u) benchmark::DoNotOptimize(fresh.Mass(u));
    }
    placements += scene.order.size();
  }
  state.counters["ns/placement"] = benchmark::Counter(
      static_cast<double>(placements), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PlaceAllFullRecompute)->Arg(10)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
