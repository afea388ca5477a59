#include "models/blueprint.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "models/geometry.h"

namespace cobuild::models {
namespace {

bool ValidId(std::string_view id) {
  if (id.empty()) return false;
  return std::all_of(id.begin(), id.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
           ch == '_' || ch == '.' || ch == '-';
  });
}

SourceLocation Or(const SourceLocation& specific, const SourceLocation& fallback) {
  return specific.file.empty() ? fallback : specific;
}

// Finds one cycle in Gp (edges parent -> child) with an iterative depth-first
// search; returns it as a vertex list v0, v1, ..., vk with an edge from each to
// the next and from vk to v0, or an empty list when Gp is acyclic.
std::vector<PartIndex> FindCycle(const std::vector<Part>& parts, const Adjacency& children) {
  const auto n = static_cast<PartIndex>(parts.size());
  enum : std::uint8_t { kNew, kOnStack, kDone };
  std::vector<std::uint8_t> state(n, kNew);
  std::vector<std::pair<PartIndex, std::size_t>> stack;  // vertex, next child slot
  for (PartIndex root = 0; root < n; ++root) {
    if (state[root] != kNew) continue;
    stack.push_back({root, 0});
    state[root] = kOnStack;
    while (!stack.empty()) {
      auto& [v, slot] = stack.back();
      const auto kids = children[v];
      if (slot == kids.size()) {
        state[v] = kDone;
        stack.pop_back();
        continue;
      }
      const PartIndex w = kids[slot++];
      if (state[w] == kOnStack) {
        std::vector<PartIndex> cycle;
        auto it = std::find_if(stack.begin(), stack.end(),
                               [w](const auto& frame) { return frame.first == w; });
        for (; it != stack.end(); ++it) cycle.push_back(it->first);
        return cycle;
      }
      if (state[w] == kNew) {
        state[w] = kOnStack;
        stack.push_back({w, 0});
      }
    }
  }
  return {};
}

// Two solid parts cannot fill the same space: box parts that overlap at
// their targets by more than BlueprintLimits::kMaxOverlap are an error, named
// at the later one (of the pair that comes first in the file). The bounding boxes are hashed into cubic cells of the
// parts' median size (a pair is tested in the first cell the two share),
// boxes wider than 4 cells against every box; pairs whose bounding boxes
// overlap are tested on the boxes' separating axes. Cylinders and meshes are
// not checked (their bounding boxes overlap where they do not).
void CheckNoOverlaps(const std::vector<Part>& parts, const std::vector<PartType>& types,
                     const std::vector<Eigen::AlignedBox3d>& bounds) {
  constexpr double tol = BlueprintLimits::kMaxOverlap;
  // the parts with an inner box (boxes and cylinders; meshes are not tested)
  std::vector<PartIndex> boxes;
  std::vector<double> sizes;
  for (PartIndex v = 0; v < static_cast<PartIndex>(parts.size()); ++v) {
    if (std::holds_alternative<TriangleMesh>(types[parts[v].type].shape)) continue;
    boxes.push_back(v);
    sizes.push_back(bounds[v].sizes().maxCoeff());
  }
  auto inner = [&](PartIndex v) { return *InnerBox(types[parts[v].type], parts[v].position, parts[v].rotation); };
  if (boxes.size() < 2) return;
  std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
  const double h = std::max(sizes[sizes.size() / 2], 0.01);
  // a box's cells: its bounding box shrunk by the tolerance (boxes that only touch share none)
  auto cells = [&](PartIndex v) {
    const Eigen::Vector3d lo = ((bounds[v].min().array() + tol) / h).floor().matrix();
    const Eigen::Vector3d hi = ((bounds[v].max().array() - tol) / h).floor().matrix();
    return std::pair{lo.cast<std::int64_t>().eval(), hi.cwiseMax(lo).cast<std::int64_t>().eval()};
  };
  // a cell's hash (two cells with one hash only cost a few more pair tests)
  auto key = [](const Eigen::Matrix<std::int64_t, 3, 1>& c) {
    return (static_cast<std::uint64_t>(c.x()) * 0x9E3779B97F4A7C15ull) ^
           (static_cast<std::uint64_t>(c.y()) * 0xC2B2AE3D27D4EB4Full) ^
           (static_cast<std::uint64_t>(c.z()) * 0x165667B19E3779F9ull);
  };
  // the overlapping pair named: the one whose later part comes first in the file
  struct Found {
    PartIndex later{std::numeric_limits<PartIndex>::max()}, earlier{0};
    double depth{0.0};
  } found;
  auto test = [&](PartIndex v, PartIndex w) {
    const Eigen::Array3d shared =
        bounds[v].max().cwiseMin(bounds[w].max()).array() - bounds[v].min().cwiseMax(bounds[w].min()).array();
    if ((shared <= tol).any()) return;
    const PartIndex later = std::max(v, w), earlier = std::min(v, w);
    if (std::pair{later, earlier} >= std::pair{found.later, found.earlier}) return;
    const double depth = BoxPenetration(inner(v), inner(w));
    if (depth > tol) found = {later, earlier, depth};
  };
  std::vector<std::pair<std::uint64_t, PartIndex>> in_cells;
  std::vector<PartIndex> wide;
  std::vector<char> is_wide(parts.size(), 0);
  for (PartIndex v : boxes) {
    const auto [lo, hi] = cells(v);
    if (((hi - lo).array() >= 4).any()) {
      wide.push_back(v);
      is_wide[v] = 1;
      continue;
    }
    for (std::int64_t x = lo.x(); x <= hi.x(); ++x) {
      for (std::int64_t y = lo.y(); y <= hi.y(); ++y) {
        for (std::int64_t z = lo.z(); z <= hi.z(); ++z) in_cells.push_back({key({x, y, z}), v});
      }
    }
  }
  std::sort(in_cells.begin(), in_cells.end());
  for (std::size_t i = 0; i < in_cells.size();) {
    std::size_t j = i;
    while (j < in_cells.size() && in_cells[j].first == in_cells[i].first) ++j;
    for (std::size_t a = i; a < j; ++a) {
      for (std::size_t b = a + 1; b < j; ++b) {
        const PartIndex v = in_cells[a].second, w = in_cells[b].second;
        // the first cell both are in, so that a pair is tested once
        const auto [lv, hv] = cells(v);
        const auto [lw, hw] = cells(w);
        if (key(lv.cwiseMax(lw)) == in_cells[i].first) test(v, w);
      }
    }
    i = j;
  }
  for (PartIndex v : wide) {
    for (PartIndex w : boxes) {
      if (!is_wide[w] || w > v) test(v, w);  // two wide ones once
    }
  }
  if (found.later == std::numeric_limits<PartIndex>::max()) return;
  const Part& later = parts[found.later];
  const Part& earlier = parts[found.earlier];
  const std::string line = earlier.where.line > 0 ? " (line " + std::to_string(earlier.where.line) + ")" : "";
  // a cylinder's inner box is smaller than it: the overlap is at least that deep
  const bool exact = std::holds_alternative<Box>(types[later.type].shape) && std::holds_alternative<Box>(types[earlier.type].shape);
  throw InputError(later.where, "part '" + later.id + "' overlaps part '" + earlier.id + "'" + line + " by " +
                                    (exact ? "" : "at least ") + Readable(found.depth) +
                                    " m at their targets: two parts cannot fill the same space");
}

// A part cannot stand inside the ground: one whose lowest point at its
// target is more than BlueprintLimits::kMaxOverlap below z = 0 is an error,
// named at the first such part in the file. Its bounding box (its shape's
// local box turned) is tested first; a turned mesh or cylinder whose box
// reaches down that far is then tested by its own lowest point.
void CheckAboveTheGround(const std::vector<Part>& parts, const std::vector<PartType>& types,
                         const std::vector<Eigen::AlignedBox3d>& bounds) {
  constexpr double tol = BlueprintLimits::kMaxOverlap;
  for (std::size_t v = 0; v < parts.size(); ++v) {
    if (bounds[v].min().z() >= -tol) continue;
    const Part& part = parts[v];
    const Eigen::Matrix3d r = part.rotation.toRotationMatrix();
    double lowest = bounds[v].min().z();  // exact for a box
    if (const auto* cylinder = std::get_if<Cylinder>(&types[part.type].shape)) {
      // the rim's lowest point: half the length along the axis, the radius across it
      const double up = std::abs(r(2, 2));
      lowest = part.position.z() - 0.5 * cylinder->length * up - cylinder->radius * std::sqrt(std::max(0.0, 1.0 - up * up));
    } else if (const auto* mesh = std::get_if<TriangleMesh>(&types[part.type].shape)) {
      lowest = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3f& p : mesh->vertices) lowest = std::min(lowest, part.position.z() + r.row(2).dot(p.cast<double>()));
    }
    if (lowest >= -tol) continue;
    throw InputError(part.where, "part '" + part.id + "' reaches " + Readable(-lowest) +
                                     " m below the ground (z = 0) at its target: a part cannot stand inside the ground");
  }
}

void CheckExtent(double value, const SourceLocation& where, const std::string& what) {
  if (!(value > 0.0)) throw InputError(where, what + " must be positive, got " + std::to_string(value));
  if (value < BlueprintLimits::kMinExtent || value > BlueprintLimits::kMaxExtent) {
    throw InputError(where, what + " " + std::to_string(value) + " m is outside the allowed range [" +
                                std::to_string(BlueprintLimits::kMinExtent) + ", " +
                                std::to_string(BlueprintLimits::kMaxExtent) + "] m");
  }
}

void CheckType(const PartType& type, const SourceLocation& where) {
  const std::string name = "type '" + type.name + "'";
  if (!(type.mass > 0.0)) {
    throw InputError(where, "mass of " + name + " must be positive, got " + std::to_string(type.mass));
  }
  if (type.mass > BlueprintLimits::kMaxMass) {
    throw InputError(where, "mass of " + name + " is absurd: " + std::to_string(type.mass) + " kg");
  }
  if (!(type.friction >= 0.0) || !std::isfinite(type.friction)) {
    throw InputError(where, "friction of " + name + " must be >= 0");
  }
  if (const auto* box = std::get_if<Box>(&type.shape)) {
    for (int i = 0; i < 3; ++i) CheckExtent(box->extents[i], where, "box extent of " + name);
  } else if (const auto* cylinder = std::get_if<Cylinder>(&type.shape)) {
    CheckExtent(cylinder->radius, where, "cylinder radius of " + name);
    CheckExtent(cylinder->length, where, "cylinder length of " + name);
  }
  const double length = ShapeBounds(type.shape).sizes().head<2>().maxCoeff();
  if (length > BlueprintLimits::kMaxLoadLength) {
    throw InputError(where, name + " is " + Readable(length) + " m long; robots carry parts of at most " +
                                Readable(BlueprintLimits::kMaxLoadLength) + " m");
  }
}

}  // namespace

Eigen::AlignedBox3d ShapeBounds(const Shape& shape) {
  if (const auto* box = std::get_if<Box>(&shape)) {
    return {-0.5 * box->extents, 0.5 * box->extents};
  }
  if (const auto* cylinder = std::get_if<Cylinder>(&shape)) {
    const Eigen::Vector3d half(cylinder->radius, cylinder->radius, 0.5 * cylinder->length);
    return {-half, half};
  }
  return std::get<TriangleMesh>(shape).bounds;
}

Adjacency::Adjacency(const std::vector<std::vector<PartIndex>>& rows) {
  offsets_.reserve(rows.size() + 1);
  offsets_.push_back(0);
  std::size_t total = 0;
  for (const auto& row : rows) total += row.size();
  targets_.reserve(total);
  for (const auto& row : rows) {
    targets_.insert(targets_.end(), row.begin(), row.end());
    offsets_.push_back(static_cast<std::int64_t>(targets_.size()));
  }
}

std::optional<PartIndex> Blueprint::Find(std::string_view id) const {
  auto it = index_.find(std::string(id));
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

Blueprint Blueprint::Build(BlueprintSpec spec) {
  Blueprint bp;
  bp.name_ = spec.name;
  if (spec.parts.size() > BlueprintLimits::kMaxParts) {
    throw InputError(spec.where, "too many parts: " + std::to_string(spec.parts.size()) +
                                     " (limit " + std::to_string(BlueprintLimits::kMaxParts) + ")");
  }
  if (spec.types.size() > BlueprintLimits::kMaxTypes) {
    throw InputError(spec.where, "too many part types: " + std::to_string(spec.types.size()));
  }
  if (spec.parts.empty()) throw InputError(spec.where, "blueprint has no parts");

  std::unordered_map<std::string, int> type_index;
  for (std::size_t t = 0; t < spec.types.size(); ++t) {
    const SourceLocation where = t < spec.types_where.size() ? spec.types_where[t] : spec.where;
    CheckType(spec.types[t], where);
    if (!type_index.emplace(spec.types[t].name, static_cast<int>(t)).second) {
      throw InputError(where, "duplicate part type '" + spec.types[t].name + "'");
    }
  }

  // ids first, so that references may point forward
  const auto n = static_cast<PartIndex>(spec.parts.size());
  bp.index_.reserve(spec.parts.size());
  for (PartIndex v = 0; v < n; ++v) {
    const PartSpec& p = spec.parts[v];
    const SourceLocation where = Or(p.id_where, Or(p.where, spec.where));
    if (!ValidId(p.id)) {
      throw InputError(where, "invalid part id '" + p.id + "' (allowed characters: A-Z a-z 0-9 _ . -)");
    }
    auto [it, fresh] = bp.index_.emplace(p.id, v);
    if (!fresh) {
      const SourceLocation& first = spec.parts[it->second].where;
      throw InputError(where, "duplicate part id '" + p.id + "' (first defined at line " +
                                  std::to_string(first.line) + ")");
    }
  }

  const bool any_access = std::any_of(spec.parts.begin(), spec.parts.end(),
                                      [](const PartSpec& p) { return p.has_access_from; });
  auto resolve = [&](const std::string& id, const SourceLocation& where, const std::string& key,
                     const std::string& owner) {
    auto it = bp.index_.find(id);
    if (it == bp.index_.end()) {
      throw InputError(where, "unknown part id '" + id + "' in '" + key + "' of part '" + owner + "'");
    }
    return it->second;
  };

  bp.parts_.resize(spec.parts.size());
  std::vector<std::vector<PartIndex>> children(n), accessors(n);
  for (PartIndex v = 0; v < n; ++v) {
    PartSpec& p = spec.parts[v];
    Part& part = bp.parts_[v];
    const SourceLocation where = Or(p.where, spec.where);
    part.id = std::move(p.id);
    part.where = where;
    auto type_it = type_index.find(p.type);
    if (type_it == type_index.end()) {
      throw InputError(Or(p.type_where, where),
                       "unknown part type '" + p.type + "' of part '" + part.id + "'");
    }
    part.type = type_it->second;
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(p.position[i]) || std::abs(p.position[i]) > BlueprintLimits::kMaxCoordinate) {
        throw InputError(where, "position of part '" + part.id + "' is outside +-" +
                                    std::to_string(BlueprintLimits::kMaxCoordinate) + " m");
      }
    }
    part.position = p.position;
    part.rotation = p.rotation.normalized();
    part.entry = p.entry || !any_access;
    part.fasten = p.fasten;
    part.needs.reserve(p.needs.size());
    for (std::size_t k = 0; k < p.needs.size(); ++k) {
      const SourceLocation at = k < p.needs_where.size() ? p.needs_where[k] : where;
      const PartIndex u = resolve(p.needs[k], at, "needs", part.id);
      if (u == v) throw InputError(at, "part '" + part.id + "' needs itself");
      if (std::find(part.needs.begin(), part.needs.end(), u) != part.needs.end()) {
        throw InputError(at, "part '" + part.id + "' lists '" + p.needs[k] + "' twice in 'needs'");
      }
      part.needs.push_back(u);
      children[u].push_back(v);
    }
    part.access_from.reserve(p.access_from.size());
    for (std::size_t k = 0; k < p.access_from.size(); ++k) {
      const SourceLocation at = k < p.access_from_where.size() ? p.access_from_where[k] : where;
      const PartIndex w = resolve(p.access_from[k], at, "access_from", part.id);
      if (w == v) throw InputError(at, "part '" + part.id + "' lists itself in 'access_from'");
      if (std::find(part.access_from.begin(), part.access_from.end(), w) != part.access_from.end()) {
        throw InputError(at, "part '" + part.id + "' lists '" + p.access_from[k] +
                                 "' twice in 'access_from'");
      }
      part.access_from.push_back(w);
      accessors[w].push_back(v);
    }
  }
  bp.gp_children_ = Adjacency(children);
  bp.gr_accessors_ = Adjacency(accessors);
  bp.types_ = std::move(spec.types);

  if (auto cycle = FindCycle(bp.parts_, bp.gp_children_); !cycle.empty()) {
    std::string text;
    std::vector<std::string> ids;
    for (PartIndex v : cycle) {
      ids.push_back(bp.parts_[v].id);
      text += bp.parts_[v].id + " -> ";
    }
    text += bp.parts_[cycle.front()].id;
    // point at the 'needs' entry of the cycle's first part that closes it
    const PartIndex first = cycle.front();
    const PartIndex last = cycle.back();
    SourceLocation at = bp.parts_[first].where;
    const PartSpec& first_spec = spec.parts[first];
    for (std::size_t k = 0; k < bp.parts_[first].needs.size(); ++k) {
      if (bp.parts_[first].needs[k] == last && k < first_spec.needs_where.size()) {
        at = first_spec.needs_where[k];
      }
    }
    InputError error(at, "dependency cycle in Gp: " + text + " (each part needs the one before it)");
    error.cycle = std::move(ids);
    throw error;
  }

  std::size_t bound = 1;
  for (PartIndex v = 0; v < n; ++v) {
    bound = std::max({bound, bp.gp_children_[v].size(), bp.gr_accessors_[v].size()});
  }
  bp.candidate_bound_ = static_cast<int>(bound);
  // the parts' bounding boxes at their targets: every planner and check asks for them
  bp.part_bounds_.reserve(bp.parts_.size());
  for (PartIndex v = 0; v < n; ++v) {
    const Eigen::AlignedBox3d local = ShapeBounds(bp.type_of(v).shape);
    Eigen::AlignedBox3d box;
    for (int corner = 0; corner < 8; ++corner) {
      box.extend(bp.parts_[v].position + bp.parts_[v].rotation * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
    }
    bp.part_bounds_.push_back(box);
  }
  CheckAboveTheGround(bp.parts_, bp.types_, bp.part_bounds_);
  CheckNoOverlaps(bp.parts_, bp.types_, bp.part_bounds_);
  return bp;
}

std::vector<char> GpDescendantMask(const Blueprint& bp, PartIndex u) {
  std::vector<char> mask(static_cast<std::size_t>(bp.size()), 0);
  std::vector<PartIndex> stack{u};
  while (!stack.empty()) {
    const PartIndex x = stack.back();
    stack.pop_back();
    if (mask[x]) continue;
    mask[x] = 1;
    for (PartIndex c : bp.GpChildren(x)) stack.push_back(c);
  }
  return mask;
}

}  // namespace cobuild::models
