// The construction run without physics (issue #6): controller work per
// placement (ordering, partitioning, agents, the event loop) on a world
// given as a file, loaded once and run `repeats` times in this process so
// that loading does not count. Prints the medians of the wall time and of
// each share, and placements per second at the median.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/run.h"
#include "models/error.h"
#include "models/load.h"

namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: construction_bench WORLD.yaml [REPEATS]\n");
    return 2;
  }
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 9;
  cobuild::models::World world;
  try {
    world = cobuild::models::LoadWorldFile(argv[1]);
  } catch (const cobuild::models::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  cobuild::engine::RunOptions options;
  options.physics = false;
  std::vector<double> wall, partition, ordering, rest;
  cobuild::engine::RunReport last;
  for (int k = 0; k < repeats; ++k) {
    last = cobuild::engine::RunConstruction(world, options);
    wall.push_back(last.wall_s);
    partition.push_back(last.partition_s);
    ordering.push_back(last.ordering_s);
    rest.push_back(last.wall_s - last.partition_s - last.ordering_s);
  }
  const double w = Median(wall);
  std::printf("%s without physics, %d runs: %d of %d parts placed, %lld events, %lld messages\n", last.world.c_str(),
              repeats, last.placed, last.parts, static_cast<long long>(last.events),
              static_cast<long long>(last.messages));
  std::printf("medians: wall %.4f s -> %.0f placements/s; partitioning %.4f s, ordering %.4f s, the rest %.4f s\n", w,
              w > 0.0 ? last.placed / w : 0.0, Median(partition), Median(ordering), Median(rest));
  return last.complete ? 0 : 1;
}
