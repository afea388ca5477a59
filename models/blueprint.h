#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <variant>
#include <vector>

#include "models/error.h"

namespace cobuild::models {

/// Index of a part in its blueprint (0-based, in file order).
using PartIndex = std::int32_t;

/// A box; the part frame is at its centre.
struct Box {
  Eigen::Vector3d extents{Eigen::Vector3d::Ones()};  ///< full extents, m, each > 0
};

/// A cylinder whose axis is the local z axis; the part frame is at its centre.
struct Cylinder {
  double radius{0.05};  ///< m, > 0
  double length{0.1};   ///< m, > 0
};

/// A triangle mesh loaded with assimp; vertices are in the part frame, scaled.
struct TriangleMesh {
  std::string path;                               ///< resolved file path
  std::string source_path;                        ///< as written in the blueprint
  double scale{1.0};                              ///< applied to the vertices
  std::vector<Eigen::Vector3f> vertices;          ///< m, part frame
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< indices into vertices
  Eigen::AlignedBox3d bounds;                     ///< of the vertices, m
  /// a closed surface: every edge shared by exactly two triangles, which run
  /// it in opposite directions (consistently wound); only then is `volume` its volume
  bool closed{false};
  double volume{0.0};          ///< m³, enclosed (the winding made outward on loading)
  bool winding_reversed{false};  ///< the file's triangles faced inward (flipped on loading)
  SourceLocation where;          ///< where the blueprint names the file
};

/// What a part type looks like: exactly one of these.
using Shape = std::variant<Box, Cylinder, TriangleMesh>;

/// Axis-aligned bounding box of a shape in its own frame, m.
Eigen::AlignedBox3d ShapeBounds(const Shape& shape);

/// A kind of part; many parts share one type.
struct PartType {
  std::string name;
  Shape shape;
  double mass{1.0};      ///< kg, > 0
  double friction{0.8};  ///< Coulomb coefficient, >= 0
  Eigen::Vector3f color{0.7f, 0.7f, 0.7f};  ///< RGB in 0..1
};

/// One part of a blueprint, references resolved to indices.
struct Part {
  std::string id;
  int type{0};                       ///< index into Blueprint::types()
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};  ///< m, world frame
  Eigen::Quaterniond rotation{Eigen::Quaterniond::Identity()};
  bool entry{false};                 ///< reachable from outside the site (dist = 1)
  bool fasten{false};                ///< joined to the placed parts it touches
  std::vector<PartIndex> needs;      ///< Gp parents: (u, this) in Ep
  std::vector<PartIndex> access_from;  ///< Gr: (this, w) in Er for each w
  SourceLocation where;              ///< of the part's mapping in its file
};

/// A part as a user writes it: references by name, with their file
/// locations for error messages. Generators fill these too.
struct PartSpec {
  std::string id;
  std::string type;
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond rotation{Eigen::Quaterniond::Identity()};
  std::vector<std::string> needs;
  bool entry{false};
  bool has_access_from{false};  ///< the key was present (SPEC §2 default rule)
  std::vector<std::string> access_from;
  bool fasten{false};
  SourceLocation where, id_where, type_where;
  std::vector<SourceLocation> needs_where, access_from_where;
};

/// A blueprint as a user writes it (the YAML file's content).
struct BlueprintSpec {
  std::string name;
  std::vector<PartType> types;
  std::vector<SourceLocation> types_where;
  std::vector<PartSpec> parts;
  SourceLocation where;  ///< of the file (for errors that have no better place)
};

/// Limits that keep absurd input from exhausting the machine.
struct BlueprintLimits {
  static constexpr std::size_t kMaxParts = 2'000'000;
  static constexpr std::size_t kMaxTypes = 10'000;
  static constexpr double kMaxCoordinate = 1.0e4;  ///< m, |x|, |y|, |z|
  static constexpr double kMaxExtent = 1.0e3;      ///< m, any shape size
  static constexpr double kMinExtent = 1.0e-5;     ///< m
  static constexpr double kMaxMass = 1.0e6;        ///< kg
  /// m, a part's longest side in x or y: robots carry every part, and the
  /// planners sweep its footprint over the floor
  static constexpr double kMaxLoadLength = 10.0;
  /// m, how deep two box parts may overlap at their targets (rounding, a
  /// deliberate press fit); deeper, they cannot both be there
  static constexpr double kMaxOverlap = 1.0e-3;
};

/// Compressed adjacency lists (CSR): row v lists the neighbours of v.
class Adjacency {
 public:
  Adjacency() = default;
  /// Builds from per-vertex lists.
  explicit Adjacency(const std::vector<std::vector<PartIndex>>& rows);
  /// The neighbours of v.
  std::span<const PartIndex> operator[](PartIndex v) const {
    return {targets_.data() + offsets_[v], targets_.data() + offsets_[v + 1]};
  }
  std::size_t size() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  std::size_t edge_count() const { return targets_.size(); }

 private:
  std::vector<std::int64_t> offsets_;
  std::vector<PartIndex> targets_;
};

/// A loaded, checked, immutable blueprint: parts, types, and the two graphs
/// Gp (physical dependency) and Gr (reachability) of SPEC §1.
class Blueprint {
 public:
  /// Resolves names, checks the rules of SPEC §2 (unique ids, known types and
  /// ids, Gp acyclic, limits) and builds the graphs.
  /// Throws InputError naming the file, line and column of the first problem.
  static Blueprint Build(BlueprintSpec spec);

  const std::string& name() const { return name_; }
  const std::vector<PartType>& types() const { return types_; }
  const std::vector<Part>& parts() const { return parts_; }
  const Part& part(PartIndex v) const { return parts_[v]; }
  const PartType& type_of(PartIndex v) const { return types_[parts_[v].type]; }
  PartIndex size() const { return static_cast<PartIndex>(parts_.size()); }
  /// The part with this id, if any.
  std::optional<PartIndex> Find(std::string_view id) const;

  /// Gp parents of v (the parts v needs).
  std::span<const PartIndex> GpParents(PartIndex v) const { return parts_[v].needs; }
  /// Gp children of v (the parts that need v).
  std::span<const PartIndex> GpChildren(PartIndex v) const { return gp_children_[v]; }
  /// access_from(v) = {w : (v, w) in Er}: where a robot may stand to access v.
  std::span<const PartIndex> AccessFrom(PartIndex v) const { return parts_[v].access_from; }
  /// Accessors(w) = {u : (u, w) in Er}: the parts accessible from w's location.
  std::span<const PartIndex> Accessors(PartIndex w) const { return gr_accessors_[w]; }
  std::size_t GpEdgeCount() const { return gp_children_.edge_count(); }
  std::size_t GrEdgeCount() const { return gr_accessors_.edge_count(); }

  /// c of SPEC §4: the largest candidate-set size, max over v of
  /// max(|Gp children of v|, |Accessors(v)|), at least 1.
  int candidate_bound() const { return candidate_bound_; }
  /// The world-frame bounding box of every part at its target pose (PartBounds).
  const std::vector<Eigen::AlignedBox3d>& part_bounds() const { return part_bounds_; }

 private:
  std::string name_;
  std::vector<PartType> types_;
  std::vector<Part> parts_;
  std::unordered_map<std::string, PartIndex> index_;
  Adjacency gp_children_;
  Adjacency gr_accessors_;
  int candidate_bound_{1};
  std::vector<Eigen::AlignedBox3d> part_bounds_;
};

/// Which parts need u, directly or through the parts they need (Gp), u
/// among them: a mask by part.
std::vector<char> GpDescendantMask(const Blueprint& blueprint, PartIndex u);

}  // namespace cobuild::models
