// Blueprint and world files (SPEC §2-3): from the parsed tree to the model.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <optional>

#include "models/geometry.h"
#include "models/load.h"
#include "models/mesh_loader.h"
#include "models/yaml_tree.h"

namespace cobuild::models {
namespace {

namespace fs = std::filesystem;
using yaml::Kind;
using YNode = yaml::Node;

// What a value is, for messages: "'mass' of part type 'block'". Built only
// when a message needs it, so that loading 10^5 parts builds no messages.
struct What {
  std::string_view key;      // a key name (quoted in messages) or a description
  std::string_view owner{};  // "part 'b0'", or empty
  bool quote{true};
  std::string str() const {
    std::string out = quote ? "'" + std::string(key) + "'" : std::string(key);
    if (!owner.empty()) out += " of " + std::string(owner);
    return out;
  }
};

What Described(std::string_view description) { return {description, {}, false}; }

// Reads typed values out of the parsed tree and turns every problem into an
// InputError at the node's line and column.
class Reader {
 public:
  Reader(const std::string& file, const yaml::Tree& tree) : file_(file), tree_(tree) {}

  const std::string& file() const { return file_; }
  const YNode& Item(const YNode& node, std::size_t i) const { return tree_.node(node.items[i]); }
  SourceLocation At(const YNode& node) const { return {file_, node.line, node.column}; }

  [[noreturn]] void Fail(const YNode& node, const std::string& message) const {
    throw InputError(At(node), message);
  }

  void ExpectMap(const YNode& node, const What& what) const {
    if (node.kind != Kind::kMap) Fail(node, what.str() + " must be a mapping, got " + KindName(node));
  }
  void ExpectSeq(const YNode& node, const What& what) const {
    if (node.kind != Kind::kSequence) Fail(node, what.str() + " must be a list, got " + KindName(node));
  }

  // Calls f(key, value) for each entry of `map`, refusing unknown and
  // repeated keys.
  template <class F>
  void ForEach(const YNode& map, const What& what, std::initializer_list<std::string_view> allowed,
               F&& f) const {
    ExpectMap(map, what);
    for (std::size_t i = 0; i + 1 < map.items.size(); i += 2) {
      const YNode& key = Item(map, i);
      if (key.kind != Kind::kScalar) Fail(key, "keys of " + what.str() + " must be plain names");
      const std::string& name = key.text;
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        Fail(key, "unknown key '" + name + "' in " + what.str() + " (allowed: " + list + ")");
      }
      for (std::size_t j = 0; j < i; j += 2) {
        if (Item(map, j).text == name) Fail(key, "duplicate key '" + name + "' in " + what.str());
      }
      f(name, Item(map, i + 1));
    }
  }

  bool Has(const YNode& map, std::string_view key) const {
    for (std::size_t i = 0; i + 1 < map.items.size(); i += 2) {
      if (Item(map, i).text == key) return true;
    }
    return false;
  }

  // A missing key has no place of its own: report its parent mapping's.
  void Require(const YNode& map, std::string_view key, const What& what) const {
    if (!Has(map, key)) Fail(map, "missing required key '" + std::string(key) + "' in " + what.str());
  }

  double Number(const YNode& node, const What& what) const {
    if (node.kind != Kind::kScalar) Fail(node, "expected a number for " + what.str() + ", got " + KindName(node));
    const std::string& text = node.text;
    double value = 0.0;
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    if (!text.empty() && *begin == '+') ++begin;
    auto [ptr, ec] = std::from_chars(begin, end, value);
    if (node.quoted || ec != std::errc() || ptr != end || text.empty()) {
      Fail(node, "expected a number for " + what.str() + ", got '" + text + "'");
    }
    if (!std::isfinite(value)) Fail(node, what.str() + " must be finite");
    return value;
  }

  double Positive(const YNode& node, const What& what) const {
    const double value = Number(node, what);
    if (!(value > 0.0)) Fail(node, what.str() + " must be positive, got " + node.text);
    return value;
  }

  long Integer(const YNode& node, const What& what, long lo, long hi) const {
    if (node.kind != Kind::kScalar) Fail(node, "expected an integer for " + what.str() + ", got " + KindName(node));
    const std::string& text = node.text;
    long value = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (node.quoted || ec != std::errc() || ptr != text.data() + text.size() || text.empty()) {
      Fail(node, "expected an integer for " + what.str() + ", got '" + text + "'");
    }
    if (value < lo || value > hi) {
      Fail(node, what.str() + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + text);
    }
    return value;
  }

  bool Bool(const YNode& node, const What& what) const {
    if (node.kind == Kind::kScalar && !node.quoted) {
      const std::string& t = node.text;
      if (t == "true" || t == "True" || t == "TRUE") return true;
      if (t == "false" || t == "False" || t == "FALSE") return false;
    }
    Fail(node, "expected true or false for " + what.str());
  }

  const std::string& String(const YNode& node, const What& what) const {
    if (node.kind != Kind::kScalar) Fail(node, "expected a string for " + what.str() + ", got " + KindName(node));
    return node.text;
  }

  template <int N>
  Eigen::Matrix<double, N, 1> Numbers(const YNode& node, const What& what) const {
    if (node.kind != Kind::kSequence || node.items.size() != N) {
      Fail(node, what.str() + " must be a list of " + std::to_string(N) + " numbers");
    }
    Eigen::Matrix<double, N, 1> out;
    for (int i = 0; i < N; ++i) out[i] = Number(Item(node, i), what);
    return out;
  }
  Eigen::Vector3d Vec3(const YNode& node, const What& what) const { return Numbers<3>(node, what); }
  Eigen::Vector2d Vec2(const YNode& node, const What& what) const { return Numbers<2>(node, what); }

  // `rot: [roll, pitch, yaw]` in degrees, applied as Rz(yaw) Ry(pitch) Rx(roll).
  Eigen::Quaterniond Rpy(const YNode& node, const What& what) const {
    const Eigen::Vector3d rad = Vec3(node, what) * (std::numbers::pi / 180.0);
    return Eigen::AngleAxisd(rad.z(), Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(rad.y(), Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(rad.x(), Eigen::Vector3d::UnitX());
  }

  // `quat: [w, x, y, z]`, normalized; must not be zero.
  Eigen::Quaterniond Quat(const YNode& node, const What& what) const {
    const Eigen::Vector4d q = Numbers<4>(node, what);
    if (q.norm() < 1e-9) Fail(node, what.str() + " must not be the zero quaternion");
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  }

  static std::string KindName(const YNode& node) {
    switch (node.kind) {
      case Kind::kNull: return "nothing";
      case Kind::kScalar: return "'" + node.text + "'";
      case Kind::kSequence: return "a list";
      case Kind::kMap: return "a mapping";
    }
    return "?";
  }

  const std::string& tree_file() const { return file_; }
  const yaml::Tree& tree() const { return tree_; }

 private:
  const std::string& file_;
  const yaml::Tree& tree_;
};

void CheckFormatVersion(const Reader& r, const YNode& node) {
  r.Integer(node, {"format_version"}, 1, 1);
}

fs::path Resolve(const std::string& rel, const fs::path& base_dir) {
  return fs::path(rel).is_absolute() ? fs::path(rel) : base_dir / rel;
}

PartType ReadType(const Reader& r, const std::string& name, const YNode& node, const fs::path& base_dir) {
  PartType type;
  type.name = name;
  const std::string owner = "part type '" + name + "'";
  int shapes = 0;
  double scale = 1.0;
  const YNode* mesh_node = nullptr;
  r.ForEach(node, Described(owner), {"box", "cylinder", "mesh", "scale", "mass", "friction", "color"},
            [&](const std::string& key, const YNode& value) {
              const What what{key, owner};
              if (key == "box") {
                ++shapes;
                type.shape = Box{r.Vec3(value, what)};
              } else if (key == "cylinder") {
                ++shapes;
                Cylinder c;
                const std::string cylinder_owner = "'cylinder' of " + owner;
                r.ForEach(value, Described(cylinder_owner), {"radius", "length"},
                          [&](const std::string& ck, const YNode& cv) {
                            (ck == "radius" ? c.radius : c.length) = r.Number(cv, {ck, owner});
                          });
                r.Require(value, "radius", Described(cylinder_owner));
                r.Require(value, "length", Described(cylinder_owner));
                type.shape = c;
              } else if (key == "mesh") {
                ++shapes;
                mesh_node = &value;
              } else if (key == "scale") {
                scale = r.Positive(value, what);
              } else if (key == "mass") {
                type.mass = r.Number(value, what);
                if (!(type.mass > 0.0)) r.Fail(value, "mass of " + owner + " must be positive, got " + value.text);
              } else if (key == "friction") {
                type.friction = r.Number(value, what);
                if (type.friction < 0.0) r.Fail(value, "friction of " + owner + " must be >= 0");
              } else if (key == "color") {
                const Eigen::Vector3d c = r.Vec3(value, what);
                if ((c.array() < 0.0).any() || (c.array() > 1.0).any()) {
                  r.Fail(value, "color of " + owner + " must have components in 0..1");
                }
                type.color = c.cast<float>();
              }
            });
  if (shapes != 1) r.Fail(node, owner + " needs exactly one of 'box', 'cylinder', 'mesh'");
  r.Require(node, "mass", Described(owner));
  if (mesh_node != nullptr) {
    const std::string& rel = r.String(*mesh_node, {"mesh", owner});
    TriangleMesh mesh = LoadMesh(Resolve(rel, base_dir).string(), scale, r.At(*mesh_node));
    mesh.source_path = rel;
    type.shape = std::move(mesh);
  }
  return type;
}

PartSpec ReadPart(const Reader& r, const YNode& node, std::size_t index) {
  PartSpec p;
  p.where = r.At(node);
  // name the part by its id in messages as soon as we know it
  std::string owner = "part #" + std::to_string(index + 1);
  if (node.kind == Kind::kMap) {
    for (std::size_t i = 0; i + 1 < node.items.size(); i += 2) {
      const YNode& value = r.Item(node, i + 1);
      if (r.Item(node, i).text == "id" && value.kind == Kind::kScalar) owner = "part '" + value.text + "'";
    }
  }
  auto read_ids = [&](const YNode& value, const std::string& key, std::vector<std::string>& ids,
                      std::vector<SourceLocation>& wheres) {
    r.ExpectSeq(value, {key, owner});
    ids.reserve(value.items.size());
    wheres.reserve(value.items.size());
    for (std::size_t i = 0; i < value.items.size(); ++i) {
      const YNode& item = r.Item(value, i);
      ids.push_back(r.String(item, {key, owner}));
      wheres.push_back(r.At(item));
    }
  };
  bool has_rot = false;
  r.ForEach(node, Described(owner), {"id", "type", "at", "rot", "quat", "needs", "entry", "access_from", "fasten"},
            [&](const std::string& key, const YNode& value) {
              const What what{key, owner};
              if (key == "id") {
                p.id = r.String(value, what);
                p.id_where = r.At(value);
              } else if (key == "type") {
                p.type = r.String(value, what);
                p.type_where = r.At(value);
              } else if (key == "at") {
                p.position = r.Vec3(value, what);
              } else if (key == "rot" || key == "quat") {
                if (has_rot) r.Fail(value, owner + " may have only one of 'rot' and 'quat'");
                has_rot = true;
                p.rotation = key == "rot" ? r.Rpy(value, what) : r.Quat(value, what);
              } else if (key == "needs") {
                read_ids(value, key, p.needs, p.needs_where);
              } else if (key == "access_from") {
                p.has_access_from = true;
                read_ids(value, key, p.access_from, p.access_from_where);
              } else if (key == "entry") {
                p.entry = r.Bool(value, what);
              } else if (key == "fasten") {
                p.fasten = r.Bool(value, what);
              }
            });
  r.Require(node, "id", Described(owner));
  r.Require(node, "type", Described(owner));
  r.Require(node, "at", Described(owner));
  return p;
}

Blueprint ReadBlueprint(const Reader& r, const YNode& root, const fs::path& base_dir) {
  BlueprintSpec spec;
  spec.where = r.At(root);
  if (spec.where.line == 0) spec.where = {r.file(), 1, 1};
  spec.name = fs::path(r.file()).stem().string();
  r.ForEach(root, Described("blueprint"), {"format_version", "name", "types", "parts"},
            [&](const std::string& key, const YNode& value) {
              if (key == "format_version") {
                CheckFormatVersion(r, value);
              } else if (key == "name") {
                spec.name = r.String(value, {"name"});
              } else if (key == "types") {
                r.ExpectMap(value, {"types"});
                for (std::size_t i = 0; i + 1 < value.items.size(); i += 2) {
                  const YNode& name_node = r.Item(value, i);
                  const std::string& name = r.String(name_node, Described("a type name"));
                  for (const auto& t : spec.types) {
                    if (t.name == name) r.Fail(name_node, "duplicate part type '" + name + "'");
                  }
                  spec.types.push_back(ReadType(r, name, r.Item(value, i + 1), base_dir));
                  spec.types_where.push_back(r.At(name_node));
                }
              } else if (key == "parts") {
                r.ExpectSeq(value, {"parts"});
                const yaml::Tree& tree = r.tree();
                const bool deferred = tree.deferred_parts() >= 0 && &tree.node(tree.deferred_parts()) == &value;
                const std::size_t count = deferred ? tree.part_lines().size() : value.items.size();
                if (count > BlueprintLimits::kMaxParts) {
                  r.Fail(value, "too many parts: " + std::to_string(count) + " (limit " +
                                    std::to_string(BlueprintLimits::kMaxParts) + ")");
                }
                if (deferred) {
                  // the fast path: one flow-style line per part, read one at a time
                  const auto& lines = tree.part_lines();
                  spec.parts.reserve(lines.size());
                  yaml::Tree scratch;
                  const Reader line_reader(r.file(), scratch);
                  for (std::size_t i = 0; i < lines.size(); ++i) {
                    const int item = yaml::ParsePartLine(lines[i], scratch);
                    spec.parts.push_back(ReadPart(line_reader, scratch.node(item), i));
                  }
                  return;
                }
                spec.parts.reserve(value.items.size());
                for (std::size_t i = 0; i < value.items.size(); ++i) {
                  spec.parts.push_back(ReadPart(r, r.Item(value, i), i));
                }
              }
            });
  r.Require(root, "types", Described("blueprint"));
  r.Require(root, "parts", Described("blueprint"));
  return Blueprint::Build(std::move(spec));
}

void ReadRobots(const Reader& r, const YNode& node, RobotsConfig& robots) {
  r.ForEach(node, {"robots"},
            {"assembly", "delivery", "radius", "speed", "place_time", "load_time", "reach", "comm_radius", "sense_radius", "turn_rate"},
            [&](const std::string& key, const YNode& value) {
              const What what{key, "'robots'"};
              if (key == "assembly") robots.assembly = static_cast<int>(r.Integer(value, what, 1, 1000));
              else if (key == "delivery") robots.delivery = static_cast<int>(r.Integer(value, what, 1, 1000));
              else if (key == "radius") robots.radius = r.Positive(value, what);
              else if (key == "speed") robots.speed = r.Positive(value, what);
              else if (key == "place_time") robots.place_time = r.Positive(value, what);
              else if (key == "load_time") robots.load_time = r.Positive(value, what);
              else if (key == "reach") robots.reach = r.Positive(value, what);
              else if (key == "comm_radius") robots.comm_radius = r.Positive(value, what);
              else if (key == "sense_radius") robots.sense_radius = r.Positive(value, what);
              else if (key == "turn_rate") robots.turn_rate = r.Positive(value, what);
            });
}

void ReadController(const Reader& r, const YNode& node, ControllerConfig& controller) {
  r.ForEach(node, {"controller"}, {"name", "ordering", "gamma", "partition_space"},
            [&](const std::string& key, const YNode& value) {
              const std::string full = "controller." + key;
              if (key == "name") {
                const std::string& s = r.String(value, {full});
                const bool word = !s.empty() && s.size() <= 64 && std::all_of(s.begin(), s.end(), [](char c) {
                  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
                });
                if (!word) r.Fail(value, "'controller.name' must be a controller's name ([A-Za-z0-9_-]+), got '" + s + "'");
                controller.name = s;
                controller.name_at = r.At(value);
              } else if (key == "ordering") {
                const std::string& s = r.String(value, {full});
                if (s == "mass") controller.ordering = Ordering::kMass;
                else if (s == "uniform") controller.ordering = Ordering::kUniform;
                else r.Fail(value, "'controller.ordering' must be 'mass' or 'uniform', got '" + s + "'");
              } else if (key == "gamma") {
                controller.gamma = static_cast<int>(r.Integer(value, {full}, -1, 1));
              } else if (key == "partition_space") {
                const std::string& s = r.String(value, {full});
                if (s == "floor") controller.partition_space = PartitionSpace::kFloor;
                else if (s == "cones3d") controller.partition_space = PartitionSpace::kCones3d;
                else r.Fail(value, "'controller.partition_space' must be 'floor' or 'cones3d', got '" + s + "'");
              }
            });
}

void ReadPhysics(const Reader& r, const YNode& node, PhysicsConfig& physics) {
  r.ForEach(node, {"physics"}, {"dt", "settle", "tol_position", "tol_angle_deg", "screen"},
            [&](const std::string& key, const YNode& value) {
              const std::string full = "physics." + key;
              if (key == "screen") {
                physics.screen = r.Bool(value, {full});
                return;
              }
              const double x = r.Positive(value, {full});
              if (key == "dt") {
                if (x > 0.1) r.Fail(value, "'" + full + "' of " + value.text + " s is too coarse (limit 0.1 s)");
                physics.dt = x;
              } else if (key == "settle") {
                if (x > 600.0) r.Fail(value, "'" + full + "' is absurd (limit 600 s)");
                physics.settle = x;
              } else if (key == "tol_position") {
                physics.tol_position = x;
              } else {
                physics.tol_angle_deg = x;
              }
            });
}

void ReadFaults(const Reader& r, const YNode& node, FaultsConfig& faults) {
  r.ForEach(node, {"faults"}, {"lose_robot", "message_loss", "message_delay"}, [&](const std::string& key, const YNode& value) {
    if (key == "lose_robot") {
      r.ExpectSeq(value, {"faults.lose_robot"});
      for (std::size_t i = 0; i < value.items.size(); ++i) {
        const YNode& item = r.Item(value, i);
        FaultsConfig::LostRobot lost;
        r.ForEach(item, Described("a lost robot"), {"robot", "t"}, [&](const std::string& k, const YNode& v) {
          if (k == "robot") {
            const auto robot = ParseRobotName(r.String(v, {"robot", "a lost robot"}));
            if (!robot) r.Fail(v, "'robot' of a lost robot must name one, as a0 or d1, got '" + v.text + "'");
            lost.delivery = robot->delivery;
            lost.index = robot->index;
            lost.at = r.At(v);
          } else {
            lost.t = r.Number(v, {"t", "a lost robot"});
            if (lost.t < 0.0) r.Fail(v, "'t' of a lost robot must not be negative, got " + v.text);
          }
        });
        r.Require(item, "robot", Described("a lost robot"));
        r.Require(item, "t", Described("a lost robot"));
        faults.lose_robot.push_back(lost);
      }
    } else if (key == "message_loss") {
      faults.message_loss = r.Number(value, {"faults.message_loss"});
      if (!(faults.message_loss >= 0.0 && faults.message_loss < 1.0)) {
        r.Fail(value, "'faults.message_loss' is a probability in [0, 1), got " + value.text);
      }
    } else {
      faults.message_delay = r.Number(value, {"faults.message_delay"});
      if (!(faults.message_delay >= 0.0 && faults.message_delay <= FaultsConfig::kMaxDelay)) {
        r.Fail(value, "'faults.message_delay' must lie in [0, 3600] s, got " + value.text);
      }
    }
  });
}

Wall ReadWall(const Reader& r, const YNode& node) {
  Wall wall;
  r.ForEach(node, Described("a wall"), {"box", "at", "rot"}, [&](const std::string& key, const YNode& value) {
    const What what{key, "a wall"};
    if (key == "box") {
      wall.extents = r.Vec3(value, what);
      if ((wall.extents.array() <= 0.0).any()) r.Fail(value, "wall extents must be positive");
    } else if (key == "at") {
      wall.position = r.Vec3(value, what);
    } else {
      wall.rotation = r.Rpy(value, what);
    }
  });
  r.Require(node, "box", Described("a wall"));
  r.Require(node, "at", Described("a wall"));
  return wall;
}

// A part cannot stand inside a wall: a box part that overlaps a wall at its
// target by more than BlueprintLimits::kMaxOverlap is an error, named at the
// part (as two overlapping parts are, Blueprint::Build).
void CheckPartsClearOfWalls(const World& world, const std::vector<SourceLocation>& walls_at) {
  const Blueprint& bp = *world.blueprint;
  constexpr double tol = BlueprintLimits::kMaxOverlap;
  for (std::size_t k = 0; k < world.walls.size(); ++k) {
    const Wall& wall = world.walls[k];
    const Eigen::AlignedBox3d wb = WallBounds(wall);
    const OrientedBox w{wall.position, wall.rotation.toRotationMatrix(), 0.5 * wall.extents};
    for (PartIndex v = 0; v < bp.size(); ++v) {
      const Eigen::AlignedBox3d& pb = bp.part_bounds()[v];
      if ((pb.max().cwiseMin(wb.max()) - pb.min().cwiseMax(wb.min())).minCoeff() <= tol) continue;
      const Part& part = bp.part(v);
      const std::optional<OrientedBox> inner = InnerBox(bp.type_of(v), part.position, part.rotation);
      if (!inner) continue;  // meshes are not tested
      const double depth = BoxPenetration(*inner, w);
      if (depth <= tol) continue;
      const int line = k < walls_at.size() ? walls_at[k].line : 0;
      const bool exact = std::holds_alternative<Box>(bp.type_of(v).shape);  // a cylinder's inner box is smaller
      throw InputError(part.where, "part '" + part.id + "' overlaps wall " + std::to_string(k + 1) +
                                       (line > 0 ? " (line " + std::to_string(line) + ")" : "") + " by " +
                                       (exact ? "" : "at least ") + Readable(depth) +
                                       " m at its target: a part cannot stand inside a wall");
    }
  }
}

// Where to point at when the floor is too large and no site was given: the
// part farthest from the parts' centre.
SourceLocation FarthestPart(const Blueprint& bp) {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (PartIndex v = 0; v < bp.size(); ++v) centre += bp.part(v).position.head<2>();
  centre /= static_cast<double>(std::max<PartIndex>(1, bp.size()));
  PartIndex far = 0;
  for (PartIndex v = 1; v < bp.size(); ++v) {
    if ((bp.part(v).position.head<2>() - centre).norm() > (bp.part(far).position.head<2>() - centre).norm()) far = v;
  }
  return bp.size() > 0 ? bp.part(far).where : SourceLocation{};
}

World ReadWorld(const Reader& r, const YNode& root, const fs::path& base_dir) {
  World world;
  world.source = r.file();
  world.name = fs::path(r.file()).stem().string();
  bool has_site = false, has_depot = false;
  SourceLocation site_at;
  std::vector<SourceLocation> walls_at;
  r.ForEach(root, Described("world"),
            {"format_version", "name", "blueprint", "seed", "site", "depot", "walls", "robots", "controller",
             "physics", "faults"},
            [&](const std::string& key, const YNode& value) {
              if (key == "format_version") {
                CheckFormatVersion(r, value);
              } else if (key == "name") {
                world.name = r.String(value, {"name"});
              } else if (key == "blueprint") {
                if (value.kind == Kind::kMap) {
                  world.blueprint = std::make_shared<Blueprint>(ReadBlueprint(r, value, base_dir));
                } else {
                  const fs::path path = Resolve(r.String(value, {"blueprint"}), base_dir);
                  std::error_code exists_ec;
                  const bool exists = fs::exists(path, exists_ec);
                  if (exists_ec) r.Fail(value, "blueprint file '" + path.string() + "': " + exists_ec.message());
                  if (!exists) r.Fail(value, "blueprint file '" + path.string() + "' does not exist");
                  std::error_code same_ec;
                  if (fs::equivalent(path, r.file(), same_ec)) {
                    r.Fail(value, "'blueprint' names this world file itself; give the blueprint's own file, "
                                  "or the blueprint inline (a mapping of types and parts)");
                  }
                  world.blueprint = std::make_shared<Blueprint>(LoadBlueprintFile(path.string()));
                }
              } else if (key == "seed") {
                world.seed = static_cast<std::uint64_t>(r.Integer(value, {"seed"}, 0, 0x7fffffffL));
              } else if (key == "site") {
                has_site = true;
                site_at = r.At(value);
                r.ForEach(value, {"site"}, {"min", "max"}, [&](const std::string& k, const YNode& v) {
                  (k == "min" ? world.site.min : world.site.max) = r.Vec2(v, {k, "'site'"});
                });
                r.Require(value, "min", {"site"});
                r.Require(value, "max", {"site"});
                if ((world.site.max.array() <= world.site.min.array()).any()) {
                  r.Fail(value, "'site.max' must exceed 'site.min' in x and y");
                }
              } else if (key == "depot") {
                has_depot = true;
                world.depot = r.Vec2(value, {"depot"});
              } else if (key == "walls") {
                r.ExpectSeq(value, {"walls"});
                for (std::size_t i = 0; i < value.items.size(); ++i) {
                  world.walls.push_back(ReadWall(r, r.Item(value, i)));
                  walls_at.push_back(r.At(r.Item(value, i)));
                }
              } else if (key == "robots") {
                ReadRobots(r, value, world.robots);
              } else if (key == "controller") {
                ReadController(r, value, world.controller);
              } else if (key == "physics") {
                ReadPhysics(r, value, world.physics);
              } else if (key == "faults") {
                ReadFaults(r, value, world.faults);
              }
            });
  r.Require(root, "blueprint", Described("world"));
  if (!has_site) world.site = DefaultSite(*world.blueprint);
  if (!has_depot) world.depot = DefaultDepot(world.site);
  CheckFloorLimits(world, has_site ? site_at : FarthestPart(*world.blueprint));
  CheckPartsClearOfWalls(world, walls_at);
  return world;
}

fs::path BaseDir(const std::string& path) {
  fs::path dir = fs::path(path).parent_path();
  return dir.empty() ? fs::path(".") : dir;
}

}  // namespace

std::string ReadInputFile(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError({path, 0, 0}, "no such file");
  if (fs::is_directory(path, ec)) throw InputError({path, 0, 0}, "is a directory, not a file");
  const auto bytes = fs::file_size(path, ec);
  if (ec) throw InputError({path, 0, 0}, "cannot read: " + ec.message());
  if (bytes > kMaxInputFileBytes) {
    throw InputError({path, 0, 0}, "file is " + std::to_string(bytes) + " bytes, over the limit of " +
                                       std::to_string(kMaxInputFileBytes) + " bytes");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open for reading");
  std::string text(static_cast<std::size_t>(bytes), '\0');
  in.read(text.data(), static_cast<std::streamsize>(bytes));
  if (!in) throw InputError({path, 0, 0}, "read failed");
  return text;
}

Blueprint LoadBlueprintText(std::string_view text, const std::string& file_name, const std::string& base_dir) {
  const yaml::Tree tree = yaml::Parse(text, file_name);
  const Reader r(file_name, tree);
  return ReadBlueprint(r, tree.node(tree.root()), base_dir);
}

Blueprint LoadBlueprintFile(const std::string& path) {
  return LoadBlueprintText(ReadInputFile(path), path, BaseDir(path).string());
}

World LoadWorldText(std::string_view text, const std::string& file_name, const std::string& base_dir) {
  const yaml::Tree tree = yaml::Parse(text, file_name);
  const Reader r(file_name, tree);
  return ReadWorld(r, tree.node(tree.root()), base_dir);
}

World LoadWorldFile(const std::string& path) {
  return LoadWorldText(ReadInputFile(path), path, BaseDir(path).string());
}

World LoadWorldOrBlueprintFile(const std::string& path) {
  const std::string text = ReadInputFile(path);
  const yaml::Tree tree = yaml::Parse(text, path);
  const Reader r(path, tree);
  const YNode& root = tree.node(tree.root());
  if (root.kind == Kind::kMap && r.Has(root, "blueprint")) return ReadWorld(r, root, BaseDir(path));
  World world;
  world.source = path;
  world.blueprint = std::make_shared<Blueprint>(ReadBlueprint(r, root, BaseDir(path)));
  world.name = world.blueprint->name();
  world.site = DefaultSite(*world.blueprint);
  world.depot = DefaultDepot(world.site);
  CheckFloorLimits(world, FarthestPart(*world.blueprint));
  return world;
}

}  // namespace cobuild::models
