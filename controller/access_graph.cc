#include "controller/access_graph.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "controller/floor_planner.h"
#include "models/geometry.h"

namespace cobuild::controller {

DerivedAccess DeriveAccess(const models::World& world) {
  const models::Blueprint& bp = *world.blueprint;
  const std::vector<Eigen::AlignedBox3d> bounds = models::PartBounds(bp);
  const double reach = world.robots.reach;
  DerivedAccess out;
  out.access_from.assign(static_cast<std::size_t>(bp.size()), {});
  out.entry.assign(static_cast<std::size_t>(bp.size()), 0);

  // entries: spots on the lasting floor (everything built, no robots)
  FloorPlanner planner(world);
  planner.SetPlaced(std::vector<char>(static_cast<std::size_t>(bp.size()), 1));
  const Eigen::AlignedBox2d nothing(Eigen::Vector2d(1e9, 1e9), Eigen::Vector2d(1e9, 1e9));
  const std::vector<char> lasting = planner.ConnectedCells(world.depot, nothing);
  for (PartIndex u = 0; u < bp.size(); ++u) {
    const Eigen::AlignedBox2d foot = models::Footprint(bounds[u]);
    const Eigen::AlignedBox2d* keep = InTheWayOfRobots(bounds[u]) ? &foot : nullptr;
    out.entry[u] = planner.AnyStandingSpot(lasting, bp.part(u).position.head<2>(), reach, keep) ? 1 : 0;
  }

  // standing places: the parts on the floor, where a robot fits among the walls
  planner.SetPlaced(std::vector<char>(static_cast<std::size_t>(bp.size()), 0));
  std::map<std::pair<long, long>, std::vector<PartIndex>> buckets;  // standing places by reach-sized cell
  auto bucket = [&](const Eigen::Vector2d& p) {
    return std::pair{static_cast<long>(std::floor(p.x() / reach)), static_cast<long>(std::floor(p.y() / reach))};
  };
  std::vector<Eigen::Vector2d> spot(static_cast<std::size_t>(bp.size()));
  for (PartIndex w = 0; w < bp.size(); ++w) {
    if (bounds[w].min().z() > kOnTheFloor || !InTheWayOfRobots(bounds[w])) continue;
    spot[w] = models::Footprint(bounds[w]).center();
    if (planner.Free(spot[w])) buckets[bucket(spot[w])].push_back(w);
  }
  for (PartIndex u = 0; u < bp.size(); ++u) {
    const Eigen::Vector2d at = bp.part(u).position.head<2>();
    const Eigen::Vector2d load = LoadExtent(bp.type_of(u));
    const auto [bx, by] = bucket(at);
    for (long dy = -1; dy <= 1; ++dy) {
      for (long dx = -1; dx <= 1; ++dx) {
        const auto it = buckets.find({bx + dx, by + dy});
        if (it == buckets.end()) continue;
        for (PartIndex w : it->second) {
          if (w == u || !planner.CanReach(spot[w], at, reach)) continue;
          bool fits = false;
          for (int k = 0; k < FloorPlanner::kHeadings && !fits; ++k) {
            fits = planner.FreeCarrying(spot[w], k * M_PI / FloorPlanner::kHeadings, load);
          }
          if (fits) out.access_from[u].push_back(w);
        }
      }
    }
    std::sort(out.access_from[u].begin(), out.access_from[u].end());
  }
  return out;
}

}  // namespace cobuild::controller
