#include "controller/access_graph.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "controller/floor_planner.h"
#include "models/geometry.h"

namespace cobuild::controller {

namespace {

// Closing floor: free floor that the finished structure cuts off from the
// depot but that is open to it before anything is built (the inside of a
// hollow box, a room behind its door). A robot reaches it, while a way in
// is open, through where the floor parts between it and the lasting floor
// go (its doors). A part that no robot reaches from the lasting floor or
// from a part's place, but does from there (carrying it, with everything
// built round it), is accessible from each door: so it is reached while a
// door is unplaced, and eq. 9 keeps the last door for it. Only for such
// parts: a door stands for the whole way in, not for where a robot stands.
void AddClosingFloor(const models::World& world, const std::vector<Eigen::AlignedBox3d>& bounds,
                     const std::vector<char>& lasting, DerivedAccess& out) {
  const models::Blueprint& bp = *world.blueprint;
  std::vector<PartIndex> unreached;
  for (PartIndex u = 0; u < bp.size(); ++u) {
    if (!out.entry[u] && out.access_from[u].empty()) unreached.push_back(u);
  }
  if (unreached.empty()) return;
  FloorPlanner built(world);  // everything built: the closing floor at its narrowest
  built.SetPlaced(std::vector<char>(static_cast<std::size_t>(bp.size()), 1));
  const std::vector<std::vector<Eigen::Vector2d>> cut_off = built.RegionsOutside(lasting);
  if (cut_off.empty()) return;
  FloorPlanner bare(world);  // nothing built: what is open to the depot at the start
  const std::vector<char> open = bare.ConnectedCells(world.depot, kNoExtraObstacle);
  // a door's footprint, grown by a robot and a cell, meets both sides
  const double margin = world.robots.radius + PlannerSettings{}.clearance + 1.5 * PlannerSettings{}.cell;
  std::vector<char> not_lasting(lasting.size());
  for (std::size_t i = 0; i < lasting.size(); ++i) not_lasting[i] = !lasting[i];
  std::vector<Eigen::Vector2d> outside;  // the lasting floor's cells
  for (const auto& region : built.RegionsOutside(not_lasting)) outside.insert(outside.end(), region.begin(), region.end());
  auto meets = [&](const models::FloorShadow& foot, const std::vector<Eigen::Vector2d>& centres) {
    return std::any_of(centres.begin(), centres.end(),
                       [&](const Eigen::Vector2d& c) { return foot.Distance(c) <= margin; });
  };
  for (const auto& region : cut_off) {
    if (!std::any_of(region.begin(), region.end(), [&](const Eigen::Vector2d& c) { return bare.InCells(open, c); })) {
      continue;  // walled in from the start: no way in
    }
    std::vector<PartIndex> doors;
    for (PartIndex w = 0; w < bp.size(); ++w) {
      if (bounds[w].min().z() > kOnTheFloor || !InTheWayOfRobots(bounds[w])) continue;
      const models::FloorShadow foot = models::PartShadow(bp, w);
      if (meets(foot, region) && meets(foot, outside)) doors.push_back(w);
    }
    for (PartIndex u : unreached) {
      const Eigen::Vector2d at = bp.part(u).position.head<2>();
      const Eigen::Vector2d load = LoadExtent(bp.type_of(u));
      const bool reached = std::any_of(region.begin(), region.end(), [&](const Eigen::Vector2d& c) {
        return built.CanReach(c, at, world.robots.reach) && built.FreeCarryingAtSomeHeading(c, load);
      });
      if (!reached) continue;
      for (PartIndex w : doors) {
        if (w != u) out.access_from[u].push_back(w);
      }
    }
  }
  for (PartIndex u : unreached) {
    std::vector<PartIndex>& from = out.access_from[u];
    std::sort(from.begin(), from.end());
    from.erase(std::unique(from.begin(), from.end()), from.end());
  }
}

}  // namespace

DerivedAccess DeriveAccess(const models::World& world) {
  const models::Blueprint& bp = *world.blueprint;
  const std::vector<Eigen::AlignedBox3d>& bounds = models::PartBounds(bp);
  const double reach = world.robots.reach;
  DerivedAccess out;
  out.access_from.assign(static_cast<std::size_t>(bp.size()), {});
  out.entry.assign(static_cast<std::size_t>(bp.size()), 0);

  // entries: spots on the lasting floor (everything built, no robots)
  FloorPlanner planner(world);
  planner.SetPlaced(std::vector<char>(static_cast<std::size_t>(bp.size()), 1));
  const std::vector<char> lasting = planner.ConnectedCells(world.depot, kNoExtraObstacle);
  for (PartIndex u = 0; u < bp.size(); ++u) {
    const models::FloorShadow foot = models::PartShadow(bp, u);
    const models::FloorShadow* keep = InTheWayOfRobots(bounds[u]) ? &foot : nullptr;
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
          if (planner.FreeCarryingAtSomeHeading(spot[w], load)) out.access_from[u].push_back(w);
        }
      }
    }
    std::sort(out.access_from[u].begin(), out.access_from[u].end());
  }
  AddClosingFloor(world, bounds, lasting, out);
  return out;
}

}  // namespace cobuild::controller
