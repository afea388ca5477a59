#include "engine/validation.h"

#include <algorithm>
#include <cstdio>
#include <random>
#include <set>

#include "controller/demanding_mass.h"
#include "controller/floor_planner.h"
#include "engine/bullet_scene.h"
#include "engine/stability.h"
#include "models/geometry.h"
#include "models/json_writer.h"

namespace cobuild::engine {

ValidationReport ValidateStructure(const models::World& world) {
  const models::Blueprint& bp = *world.blueprint;
  ValidationReport report;
  report.source = world.source;
  report.parts = bp.size();
  report.gp_edges = bp.GpEdgeCount();
  report.gr_edges = bp.GrEdgeCount();
  const std::vector<int> dist = controller::AccessDistance(bp);
  for (models::PartIndex v = 0; v < bp.size(); ++v) {
    if (dist[v] == controller::kUnreachable) report.unreachable.push_back(bp.part(v).id);
  }
  report.ok = report.unreachable.empty();
  return report;
}

ValidationReport FailedLoadReport(const std::string& source, const models::InputError& error) {
  ValidationReport report;
  report.source = source;
  report.ok = false;
  report.error = error.what();
  if (!error.cycle.empty()) report.cycles.push_back(error.cycle);
  return report;
}

std::string ValidationReportJson(const ValidationReport& report) {
  models::JsonWriter json;
  json.BeginObject();
  json.Key("ok").Bool(report.ok);
  json.Key("parts").Integer(report.parts);
  json.Key("missing").BeginArray();
  for (const auto& m : report.missing) {
    json.BeginObject().Key("part").String(m.part).Key("detail").String(m.detail).EndObject();
  }
  json.EndArray();
  json.Key("superfluous").BeginArray();
  for (const auto& s : report.superfluous) {
    json.BeginObject().Key("from").String(s.from).Key("to").String(s.to).EndObject();
  }
  json.EndArray();
  json.Key("cycles").BeginArray();
  for (const auto& cycle : report.cycles) {
    json.BeginArray();
    for (const auto& id : cycle) json.String(id);
    json.EndArray();
  }
  json.EndArray();
  json.Key("unreachable").BeginArray();
  for (const auto& id : report.unreachable) json.String(id);
  json.EndArray();
  json.Key("unstable").BeginArray();
  for (const auto& id : report.unstable) json.String(id);
  json.EndArray();
  json.Key("unreachable_detail").BeginArray();
  for (const auto& d : report.unreachable_detail) json.String(d);
  json.EndArray();
  json.Key("unstable_orders").BeginArray();
  for (const auto& o : report.unstable_orders) {
    json.BeginObject().Key("order").Integer(o.order).Key("part").String(o.part).Key("detail").String(o.detail);
    json.Key("prefix").BeginArray();
    for (const auto& id : o.prefix) json.String(id);
    json.EndArray().EndObject();
  }
  json.EndArray();
  json.Key("source").String(report.source);
  json.Key("gp_edges").Integer(static_cast<std::int64_t>(report.gp_edges));
  json.Key("gr_edges").Integer(static_cast<std::int64_t>(report.gr_edges));
  json.Key("physics_checked").Bool(report.physics_checked);
  if (!report.error.empty()) json.Key("error").String(report.error);
  json.EndObject();
  return json.str() + "\n";
}

std::string ValidationSummary(const ValidationReport& report) {
  std::string out;
  if (!report.error.empty()) return report.error + "\n";
  out += report.source + ": " + std::to_string(report.parts) + " parts, " +
         std::to_string(report.gp_edges) + " Gp edges, " + std::to_string(report.gr_edges) +
         " Gr edges\n";
  if (report.unreachable_detail.empty()) {
    for (const auto& id : report.unreachable) out += "  unreachable: " + id + " (no access chain to an entry part)\n";
  }
  for (const auto& d : report.unreachable_detail) out += "  unreachable: " + d + "\n";
  for (const auto& m : report.missing) out += "  missing dependency: " + m.part + ": " + m.detail + "\n";
  for (const auto& s : report.superfluous) out += "  superfluous edge: " + s.from + " -> " + s.to + "\n";
  for (const auto& o : report.unstable_orders) {
    std::string prefix;
    const std::size_t shown = std::min<std::size_t>(o.prefix.size(), 12);
    for (std::size_t k = o.prefix.size() - shown; k < o.prefix.size(); ++k) prefix += (prefix.empty() ? "" : ",") + o.prefix[k];
    if (shown < o.prefix.size()) prefix = "...," + prefix;
    out += "  unstable: build order " + std::to_string(o.order) + " fails at " + o.part + " (prefix of " +
           std::to_string(o.prefix.size()) + ": " + prefix + "): " + o.detail + "\n";
  }
  if (!report.physics_checked) out += "  note: structural checks only (--no-physics)\n";
  out += report.ok ? "ok\n" : "FAILED\n";
  return out;
}

}  // namespace cobuild::engine

namespace cobuild::engine {
namespace {

using models::PartIndex;

// The Gp ancestors of v, in ascending index order.
std::vector<PartIndex> Ancestors(const models::Blueprint& bp, PartIndex v) {
  std::vector<char> seen(bp.size(), 0);
  std::vector<PartIndex> stack(bp.GpParents(v).begin(), bp.GpParents(v).end()), out;
  while (!stack.empty()) {
    const PartIndex u = stack.back();
    stack.pop_back();
    if (seen[u]) continue;
    seen[u] = 1;
    out.push_back(u);
    for (PartIndex w : bp.GpParents(u)) stack.push_back(w);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// From nothing placed, places `support` (any order: Add does not check),
// then checks v locally.
CheckResult StandsOn(Structure& s, const std::vector<PartIndex>& support, PartIndex v) {
  s.Clear();
  for (PartIndex u : support) s.Add(u);
  return s.Place(v);
}


}  // namespace

ValidationReport ValidateWorld(const models::World& world, const PhysicalValidationOptions& options) {
  CheckSolidsForPhysics(world);
  std::vector<UnstableOrder>* orders = nullptr;  // set below
  ValidationReport report = ValidateStructure(world);
  const models::Blueprint& bp = *world.blueprint;
  const StabilitySettings settings = StabilitySettings::FromWorld(world.physics);
  report.physics_checked = true;
  std::vector<std::vector<PartIndex>> ancestors(bp.size());
  for (PartIndex v = 0; v < bp.size(); ++v) ancestors[v] = Ancestors(bp, v);
  Structure geometry(world, settings);  // its contact graph, and the structure the checks reuse

  // 1. sufficiency: exactly the ancestors, then the part
  for (PartIndex v = 0; v < bp.size(); ++v) {
    const CheckResult r = StandsOn(geometry, ancestors[v], v);
    if (r.stable) continue;
    MissingDependency m{bp.part(v).id, "not stable with its Gp ancestors placed: " + r.Describe(bp)};
    report.unstable_checks.push_back({v, ancestors[v]});
    if (options.suggest_supports) {
      // candidates: parts within two contact hops that are neither above v in Gp nor already below it
      const std::vector<char> below_v = models::GpDescendantMask(bp, v);
      std::vector<PartIndex> candidates;
      std::vector<char> seen(bp.size(), 0);
      seen[v] = 1;
      std::vector<PartIndex> frontier{v};
      for (int hop = 0; hop < 2; ++hop) {
        std::vector<PartIndex> next;
        for (PartIndex x : frontier) {
          for (PartIndex u : geometry.Touching(x)) {
            if (seen[u]) continue;
            seen[u] = 1;
            next.push_back(u);
            if (!below_v[u] && !std::binary_search(ancestors[v].begin(), ancestors[v].end(), u)) candidates.push_back(u);
          }
        }
        frontier = std::move(next);
      }
      std::sort(candidates.begin(), candidates.end());
      constexpr std::size_t kMaxCandidates = 16;
      if (candidates.size() > kMaxCandidates) candidates.resize(kMaxCandidates);
      std::vector<std::string> would;
      for (PartIndex u : candidates) {
        std::vector<PartIndex> support = ancestors[v];
        support.push_back(u);
        for (PartIndex a : ancestors[u]) support.push_back(a);
        if (std::binary_search(ancestors[u].begin(), ancestors[u].end(), v)) continue;
        if (StandsOn(geometry, support, v).stable) would.push_back(bp.part(u).id);
      }
      if (!would.empty()) {
        m.detail += "; stable once any of these is placed too:";
        for (const auto& id : would) m.detail += " " + id;
      } else {
        m.detail += "; no single nearby part makes it stable";
      }
    }
    report.missing.push_back(std::move(m));
  }

  // 2. necessity: each edge (u, v); v's ancestors without u and what depends on u
  for (PartIndex v = 0; v < bp.size(); ++v) {
    for (PartIndex u : bp.GpParents(v)) {
      const std::vector<char> below_u = models::GpDescendantMask(bp, u);
      std::vector<PartIndex> support;
      for (PartIndex a : ancestors[v]) {
        if (!below_u[a]) support.push_back(a);
      }
      if (StandsOn(geometry, support, v).stable) {
        report.superfluous.push_back({bp.part(u).id, bp.part(v).id});
      }
    }
  }

  // 3. random build orders allowed by Gp, each placement checked, then the whole
  std::mt19937_64 rng(options.seed);
  std::set<std::string> unstable;
  orders = &report.unstable_orders;
  for (int k = 0; k < options.random_orders; ++k) {
    const std::vector<PartIndex> order = RandomBuildOrder(bp, rng);
    Structure& s = geometry;
    s.Clear();
    std::vector<std::string> prefix;
    std::vector<PartIndex> before;
    bool failed = false;
    for (PartIndex v : order) {
      prefix.push_back(bp.part(v).id);
      const CheckResult r = s.Place(v);
      if (!r.stable) {
        unstable.insert(bp.part(v).id);
        orders->push_back({k, prefix, bp.part(v).id, r.Describe(bp)});
        report.unstable_checks.push_back({v, before});
        failed = true;
        break;
      }
      before.push_back(v);
    }
    // 4. the final structure, every part dynamic
    if (!failed) {
      const CheckResult r = s.CheckAll();
      if (!r.stable) {
        for (const auto& m : r.moved) unstable.insert(bp.part(m.part).id);
        orders->push_back({k, prefix, "final check", r.Describe(bp)});
        report.unstable_checks.push_back({-1, before});
      }
    }
  }
  report.unstable.assign(unstable.begin(), unstable.end());

  // 5. physical reachability along the build order the mass function picks,
  // with the run's model of a robot (controller/floor_planner.h): before each
  // placement, can a robot carrying the part drive from the depot to a spot
  // within reach of it, clear of the part's own footprint when the part is
  // low enough to be in its way? As in the run, the part placed next is the
  // placeable part of highest mass that can be reached and whose placement
  // shuts no other placeable part out (else the highest that can be
  // reached); when none can be reached, the highest is unreachable.
  if (report.unreachable.empty()) {
    controller::DemandingMass mass(bp, {world.controller.ordering, world.controller.gamma});
    controller::FloorPlanner loaded(world, {.radius = controller::LoadedRadius(world)});
    const std::vector<Eigen::AlignedBox3d>& bounds = models::PartBounds(bp);
    std::vector<char> placed(bp.size(), 0);
    auto keep_clear = [&](PartIndex v, models::FloorShadow* foot) -> const models::FloorShadow* {
      *foot = models::PartShadow(bp, v);
      return controller::InTheWayOfRobots(bounds[v]) ? foot : nullptr;
    };
    // the run's robot model: where a robot with any load fits (a disc round
    // the widest), else the robot as it is, its load at the headings it
    // takes (controller::FloorPlanner::PlanCarrying), from the depot, with
    // `extra` (a part about to go down) placed too
    controller::FloorPlanner body(world);
    auto reaches = [&](const std::vector<char>& cells, PartIndex v, PartIndex extra) {
      models::FloorShadow foot;
      const Eigen::Vector2d target = bp.part(v).position.head<2>();
      if (loaded.AnyStandingSpot(cells, target, world.robots.reach, keep_clear(v, &foot))) return true;
      if (extra >= 0) placed[extra] = 1;
      body.SetPlaced(placed);
      const bool planned = body.PlanCarrying(world.depot, 0.0, controller::LoadExtent(bp.type_of(v)), target,
                                             world.robots.reach, keep_clear(v, &foot))
                               .has_value();
      if (extra >= 0) placed[extra] = 0;
      return planned;
    };
    while (mass.remaining() > 0) {
      std::vector<PartIndex> candidates;  // the placeable parts, highest mass first
      for (PartIndex v = 0; v < bp.size(); ++v) {
        if (mass.status(v) == controller::PartStatus::kUnplaced && mass.Mass(v).is_positive()) candidates.push_back(v);
      }
      if (candidates.empty()) break;  // blocked by the rules: the structural checks say so
      std::sort(candidates.begin(), candidates.end(), [&](PartIndex x, PartIndex y) {
        return mass.Mass(x) > mass.Mass(y) || (mass.Mass(x) == mass.Mass(y) && x < y);
      });
      const std::vector<char> before = loaded.ConnectedCells(world.depot, controller::kNoExtraObstacle);
      std::vector<char> reached(candidates.size());  // which candidates a robot can reach now
      for (std::size_t k = 0; k < candidates.size(); ++k) reached[k] = reaches(before, candidates[k], -1);
      std::optional<PartIndex> next, fallback;
      for (std::size_t k = 0; k < candidates.size(); ++k) {
        if (!reached[k]) continue;
        const PartIndex v = candidates[k];
        if (!fallback) fallback = v;
        models::FloorShadow foot;
        const models::FloorShadow* clear = keep_clear(v, &foot);
        // without a footprint in the way, v's placement leaves the floor as it is
        if (clear == nullptr) {
          next = v;
          break;
        }
        const std::vector<char> after = loaded.ConnectedCells(world.depot, *clear);
        bool shuts_out = false;
        for (std::size_t m = 0; m < candidates.size() && !shuts_out; ++m) {
          shuts_out = m != k && reached[m] && !reaches(after, candidates[m], v);
        }
        if (!shuts_out) {
          next = v;
          break;
        }
      }
      if (!next) next = fallback;
      if (!next) {
        next = candidates.front();
        report.unreachable.push_back(bp.part(*next).id);
        char radius[32];
        std::snprintf(radius, sizeof radius, "%.3f", body.radius());
        report.unreachable_detail.push_back(bp.part(*next).id + ": no robot carrying it (radius " + radius +
                                            " m, its load at any heading) can drive from the depot to within " +
                                            std::to_string(world.robots.reach) + " m of it once " +
                                            std::to_string(mass.blueprint().size() - mass.remaining()) +
                                            " parts are placed, nor to any other part that may be placed then");
      }
      mass.Place(*next);
      placed[*next] = 1;
      loaded.SetPlaced(placed);
    }
  }
  report.ok = report.unreachable.empty() && report.missing.empty() && report.unstable.empty();
  return report;
}

std::vector<PartIndex> RandomBuildOrder(const models::Blueprint& bp, std::mt19937_64& rng) {
  std::vector<int> missing(bp.size());
  std::vector<PartIndex> ready, order;
  for (PartIndex v = 0; v < bp.size(); ++v) {
    missing[v] = static_cast<int>(bp.GpParents(v).size());
    if (missing[v] == 0) ready.push_back(v);
  }
  while (!ready.empty()) {
    const std::size_t k = rng() % ready.size();
    const PartIndex v = ready[k];
    ready[k] = ready.back();
    ready.pop_back();
    order.push_back(v);
    for (PartIndex c : bp.GpChildren(v)) {
      if (--missing[c] == 0) ready.push_back(c);
    }
  }
  return order;
}

}  // namespace cobuild::engine
