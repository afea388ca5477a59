#include "engine/derivation.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <numeric>

#include "controller/access_graph.h"
#include "controller/floor_planner.h"
#include "engine/stability.h"
#include "models/blueprint_writer.h"
#include "models/geometry.h"

namespace cobuild::engine {
namespace {

constexpr double kContact = 0.005;  // m between a part's bottom and a support's top

// Whether u holds v up from below: their boxes overlap in x-y over an area,
// and u's top is within kContact of v's bottom (u is lower).
bool RestsOn(const Eigen::AlignedBox3d& v, const Eigen::AlignedBox3d& u) {
  const Eigen::Vector2d overlap =
      v.max().head<2>().cwiseMin(u.max().head<2>()) - v.min().head<2>().cwiseMax(u.min().head<2>());
  if ((overlap.array() <= 1e-4).any()) return false;
  return std::abs(u.max().z() - v.min().z()) <= kContact && u.center().z() < v.center().z();
}

std::string Number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", x);
  return buf;
}

}  // namespace

Derivation DeriveGraphs(const models::World& world) {
  const models::Blueprint& bp = *world.blueprint;
  const std::vector<Eigen::AlignedBox3d>& bounds = models::PartBounds(bp);
  Derivation d;
  d.needs.assign(static_cast<std::size_t>(bp.size()), {});
  // bottom up: every parent comes before its child (Gp stays acyclic)
  std::vector<PartIndex> order(static_cast<std::size_t>(bp.size()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](PartIndex a, PartIndex b) {
    return bounds[a].min().z() < bounds[b].min().z() ||
           (bounds[a].min().z() == bounds[b].min().z() && bounds[a].center().z() < bounds[b].center().z());
  });
  std::vector<int> rank(static_cast<std::size_t>(bp.size()));
  for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = static_cast<int>(k);
  auto ancestors = [&](const std::vector<PartIndex>& parents, PartIndex skip_below) {
    // the derived ancestors through `parents`, leaving out skip_below and what rests on it
    std::vector<signed char> on_skip(static_cast<std::size_t>(bp.size()), -1);  // -1 unknown, 0 no, 1 yes
    std::function<bool(PartIndex)> rests_on_skip = [&](PartIndex x) {
      if (on_skip[x] < 0) {
        on_skip[x] = x == skip_below ? 1 : 0;
        for (PartIndex y : d.needs[x]) on_skip[x] = static_cast<signed char>(on_skip[x] || rests_on_skip(y));
      }
      return on_skip[x] == 1;
    };
    std::vector<char> seen(static_cast<std::size_t>(bp.size()), 0);
    std::vector<PartIndex> stack(parents.begin(), parents.end()), out;
    while (!stack.empty()) {
      const PartIndex u = stack.back();
      stack.pop_back();
      if (seen[u]) continue;
      seen[u] = 1;
      if (skip_below >= 0 && rests_on_skip(u)) continue;
      out.push_back(u);
      for (PartIndex w : d.needs[u]) stack.push_back(w);
    }
    return out;
  };
  Structure s(world, StabilitySettings::FromWorld(world.physics));
  auto stands_on = [&](const std::vector<PartIndex>& support, PartIndex v) {
    s.Clear();
    for (PartIndex u : support) s.Add(u);
    return s.Place(v).stable;
  };
  for (PartIndex v : order) {
    std::vector<PartIndex> below;
    for (PartIndex u : s.Touching(v)) {
      if (rank[u] < rank[v] && RestsOn(bounds[v], bounds[u])) below.push_back(u);
    }
    std::sort(below.begin(), below.end());
    std::vector<PartIndex>& parents = d.needs[v];
    parents = below;
    if (bounds[v].min().z() <= kContact && below.empty()) continue;  // on the ground
    if (!stands_on(ancestors(parents, -1), v)) {
      // not on what is below it: the parts beside it that come before it too
      for (PartIndex u : s.Touching(v)) {
        if (rank[u] < rank[v] && std::find(parents.begin(), parents.end(), u) == parents.end()) parents.push_back(u);
      }
      std::sort(parents.begin(), parents.end());
      if (!stands_on(ancestors(parents, -1), v)) {
        d.not_stable.push_back(bp.part(v).id);
        parents = below;
        continue;
      }
    }
    // drop each parent it stands without (validate's superfluous-edge test)
    for (std::size_t k = parents.size(); k-- > 0;) {
      const PartIndex u = parents[k];
      if (stands_on(ancestors(parents, u), v)) parents.erase(parents.begin() + static_cast<std::ptrdiff_t>(k));
    }
  }
  const controller::DerivedAccess access = controller::DeriveAccess(world);
  d.access_from = access.access_from;
  d.entry = access.entry;
  return d;
}

std::string DerivedBlueprintYaml(const models::Blueprint& bp, const Derivation& derived) {
  models::BlueprintSpec spec;
  spec.name = bp.name();
  spec.types = bp.types();
  for (PartIndex v = 0; v < bp.size(); ++v) {
    const models::Part& p = bp.part(v);
    models::PartSpec q;
    q.id = p.id;
    q.type = bp.types()[p.type].name;
    q.position = p.position;
    q.rotation = p.rotation;
    q.fasten = p.fasten;
    for (PartIndex u : derived.needs[v]) q.needs.push_back(bp.part(u).id);
    q.entry = derived.entry[v] != 0;
    q.has_access_from = true;
    for (PartIndex w : derived.access_from[v]) q.access_from.push_back(bp.part(w).id);
    spec.parts.push_back(std::move(q));
  }
  return models::BlueprintToYaml(models::Blueprint::Build(std::move(spec)));
}

std::string DerivationDiff(const models::World& world, const Derivation& derived) {
  const models::Blueprint& bp = *world.blueprint;
  const std::vector<Eigen::AlignedBox3d>& bounds = models::PartBounds(bp);
  std::size_t gp = 0, gr = 0, entries = 0, hand_entries = 0;
  for (PartIndex v = 0; v < bp.size(); ++v) {
    gp += derived.needs[v].size();
    gr += derived.access_from[v].size();
    entries += derived.entry[v] != 0;
    hand_entries += bp.part(v).entry;
  }
  std::string lines;
  std::size_t gp_added = 0, gp_removed = 0, gr_added = 0, gr_removed = 0, entry_changed = 0;
  auto has = [](std::span<const PartIndex> list, PartIndex x) { return std::find(list.begin(), list.end(), x) != list.end(); };
  for (PartIndex v = 0; v < bp.size(); ++v) {
    const std::string& id = bp.part(v).id;
    for (PartIndex u : derived.needs[v]) {
      if (has(bp.GpParents(v), u)) continue;
      ++gp_added;
      lines += "+ needs " + id + " <- " + bp.part(u).id + ": it rests on it and is not stable without it\n";
    }
    for (PartIndex u : bp.GpParents(v)) {
      if (has(derived.needs[v], u)) continue;
      ++gp_removed;
      const bool touches = RestsOn(bounds[v], bounds[u]);
      lines += "- needs " + id + " <- " + bp.part(u).id +
               (touches ? ": it stands without it (physics)\n" : ": it does not rest on it (no contact from below)\n");
    }
    for (PartIndex w : derived.access_from[v]) {
      if (has(bp.AccessFrom(v), w)) continue;
      ++gr_added;
      lines += "+ access " + id + " from " + bp.part(w).id + ": a robot standing where it goes reaches it (" +
               Number((models::Footprint(bounds[w]).center() - bp.part(v).position.head<2>()).norm()) + " m)\n";
    }
    for (PartIndex w : bp.AccessFrom(v)) {
      if (has(derived.access_from[v], w)) continue;
      ++gr_removed;
      const double far = (models::Footprint(bounds[w]).center() - bp.part(v).position.head<2>()).norm();
      std::string why;
      if (bounds[w].min().z() > 0.01) why = "it does not stand on the floor: a robot cannot stand where it goes";
      else if (far > world.robots.reach) why = "out of reach from where it goes (" + Number(far) + " m > " + Number(world.robots.reach) + " m)";
      else why = "a robot carrying it does not fit where it goes, or a wall is between";
      lines += "- access " + id + " from " + bp.part(w).id + ": " + why + "\n";
    }
    if ((derived.entry[v] != 0) != bp.part(v).entry) {
      ++entry_changed;
      lines += derived.entry[v] ? "+ entry " + id + ": reachable from floor that stays open to the depot\n"
                                : "- entry " + id + ": no floor open to the depot is within reach\n";
    }
  }
  std::string out = world.source + ": Gp " + std::to_string(bp.GpEdgeCount()) + " -> " + std::to_string(gp) +
                    " edges (+" + std::to_string(gp_added) + " -" + std::to_string(gp_removed) + "), Gr " +
                    std::to_string(bp.GrEdgeCount()) + " -> " + std::to_string(gr) + " edges (+" +
                    std::to_string(gr_added) + " -" + std::to_string(gr_removed) + "), entries " +
                    std::to_string(hand_entries) + " -> " + std::to_string(entries) + " (" +
                    std::to_string(entry_changed) + " changed)\n";
  for (const std::string& id : derived.not_stable) out += "! " + id + ": not stable on the parts it touches: fasten it or add a support\n";
  return out + lines;
}

}  // namespace cobuild::engine
