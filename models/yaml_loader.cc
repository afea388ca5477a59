// The one place where yaml-cpp is used: blueprint and world files (SPEC §2-3).
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <optional>
#include <sstream>

#include "models/load.h"
#include "models/mesh_loader.h"

namespace cobuild::models {
namespace {

namespace fs = std::filesystem;

// Reads typed values out of yaml-cpp nodes and turns every problem into an
// InputError at the node's line and column (yaml-cpp marks are 0-based).
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  SourceLocation At(const YAML::Node& node) const {
    const YAML::Mark mark = node.Mark();
    if (mark.is_null()) return {file_, 0, 0};
    return {file_, mark.line + 1, mark.column + 1};
  }

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& message) const {
    throw InputError(At(node), message);
  }

  void ExpectMap(const YAML::Node& node, const std::string& what) const {
    if (!node.IsMap()) Fail(node, what + " must be a mapping, got " + KindName(node));
  }
  void ExpectSeq(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence()) Fail(node, what + " must be a list, got " + KindName(node));
  }

  // Calls f(key, value) for each entry of `map`, refusing unknown and
  // repeated keys. `what` names the mapping in messages.
  template <class F>
  void ForEach(const YAML::Node& map, const std::string& what,
               std::initializer_list<std::string_view> allowed, F&& f) const {
    ExpectMap(map, what);
    std::vector<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;
      if (!key.IsScalar()) Fail(key, "keys of " + what + " must be plain names");
      const std::string& name = key.Scalar();
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        Fail(key, "unknown key '" + name + "' in " + what + " (allowed: " + list + ")");
      }
      if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
        Fail(key, "duplicate key '" + name + "' in " + what);
      }
      seen.push_back(name);
      f(name, it->second);
    }
  }

  void Require(const std::vector<std::string>& seen, const YAML::Node& map, const std::string& key,
               const std::string& what) const {
    if (std::find(seen.begin(), seen.end(), key) == seen.end()) {
      Fail(map, "missing required key '" + key + "' in " + what);
    }
  }

  double Number(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) Fail(node, "expected a number for " + what + ", got " + KindName(node));
    const std::string& text = node.Scalar();
    double value = 0.0;
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    if (!text.empty() && *begin == '+') ++begin;
    auto [ptr, ec] = std::from_chars(begin, end, value);
    if (node.Tag() == "!" || ec != std::errc() || ptr != end || text.empty()) {
      Fail(node, "expected a number for " + what + ", got '" + text + "'");
    }
    if (!std::isfinite(value)) Fail(node, what + " must be finite");
    return value;
  }

  double Positive(const YAML::Node& node, const std::string& what) const {
    const double value = Number(node, what);
    if (!(value > 0.0)) Fail(node, what + " must be positive, got " + node.Scalar());
    return value;
  }

  long Integer(const YAML::Node& node, const std::string& what, long lo, long hi) const {
    if (!node.IsScalar()) Fail(node, "expected an integer for " + what + ", got " + KindName(node));
    const std::string& text = node.Scalar();
    long value = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (node.Tag() == "!" || ec != std::errc() || ptr != text.data() + text.size() || text.empty()) {
      Fail(node, "expected an integer for " + what + ", got '" + text + "'");
    }
    if (value < lo || value > hi) {
      Fail(node, what + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                     "], got " + text);
    }
    return value;
  }

  bool Bool(const YAML::Node& node, const std::string& what) const {
    if (node.IsScalar() && node.Tag() != "!") {
      const std::string& t = node.Scalar();
      if (t == "true" || t == "True" || t == "TRUE") return true;
      if (t == "false" || t == "False" || t == "FALSE") return false;
    }
    Fail(node, "expected true or false for " + what);
  }

  std::string String(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) Fail(node, "expected a string for " + what + ", got " + KindName(node));
    return node.Scalar();
  }

  Eigen::VectorXd Numbers(const YAML::Node& node, const std::string& what, int count) const {
    if (!node.IsSequence() || static_cast<int>(node.size()) != count) {
      Fail(node, what + " must be a list of " + std::to_string(count) + " numbers");
    }
    Eigen::VectorXd out(count);
    for (int i = 0; i < count; ++i) out[i] = Number(node[i], what);
    return out;
  }

  Eigen::Vector3d Vec3(const YAML::Node& node, const std::string& what) const {
    return Numbers(node, what, 3);
  }
  Eigen::Vector2d Vec2(const YAML::Node& node, const std::string& what) const {
    return Numbers(node, what, 2);
  }

  // `rot: [roll, pitch, yaw]` in degrees, applied as Rz(yaw) Ry(pitch) Rx(roll).
  Eigen::Quaterniond Rpy(const YAML::Node& node, const std::string& what) const {
    const Eigen::Vector3d deg = Vec3(node, what);
    const Eigen::Vector3d rad = deg * (std::numbers::pi / 180.0);
    return Eigen::AngleAxisd(rad.z(), Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(rad.y(), Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(rad.x(), Eigen::Vector3d::UnitX());
  }

  // `quat: [w, x, y, z]`, normalized; must not be zero.
  Eigen::Quaterniond Quat(const YAML::Node& node, const std::string& what) const {
    const Eigen::VectorXd q = Numbers(node, what, 4);
    if (q.norm() < 1e-9) Fail(node, what + " must not be the zero quaternion");
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  }

  static std::string KindName(const YAML::Node& node) {
    switch (node.Type()) {
      case YAML::NodeType::Null: return "nothing";
      case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
      case YAML::NodeType::Sequence: return "a list";
      case YAML::NodeType::Map: return "a mapping";
      default: return "an undefined value";
    }
  }

 private:
  std::string file_;
};

YAML::Node ParseYaml(std::string_view text, const std::string& file) {
  try {
    std::string owned(text);
    YAML::Node root = YAML::Load(owned);
    if (root.IsNull()) throw InputError({file, 1, 1}, "file is empty; expected a mapping");
    return root;
  } catch (const YAML::DeepRecursion& e) {
    throw InputError({file, e.mark.line + 1, e.mark.column + 1},
                     "nesting is too deep (more than " + std::to_string(e.depth()) +
                         " levels); cobuild files need only a few");
  } catch (const YAML::Exception& e) {
    SourceLocation where{file, 0, 0};
    if (!e.mark.is_null()) where = {file, e.mark.line + 1, e.mark.column + 1};
    throw InputError(where, "malformed YAML: " + e.msg);
  }
}

void CheckFormatVersion(const Reader& r, const YAML::Node& node) {
  r.Integer(node, "'format_version'", 1, 1);
}

PartType ReadType(const Reader& r, const std::string& name, const YAML::Node& node,
                  const fs::path& base_dir) {
  PartType type;
  type.name = name;
  const std::string what = "part type '" + name + "'";
  int shapes = 0;
  double scale = 1.0;
  std::optional<YAML::Node> mesh_node;
  std::vector<std::string> seen;
  r.ForEach(node, what, {"box", "cylinder", "mesh", "scale", "mass", "friction", "color"},
            [&](const std::string& key, const YAML::Node& value) {
              seen.push_back(key);
              if (key == "box") {
                ++shapes;
                type.shape = Box{r.Vec3(value, "'box' of " + what)};
              } else if (key == "cylinder") {
                ++shapes;
                Cylinder c;
                std::vector<std::string> cseen;
                r.ForEach(value, "'cylinder' of " + what, {"radius", "length"},
                          [&](const std::string& ck, const YAML::Node& cv) {
                            cseen.push_back(ck);
                            (ck == "radius" ? c.radius : c.length) =
                                r.Number(cv, "'" + ck + "' of " + what);
                          });
                r.Require(cseen, value, "radius", "'cylinder' of " + what);
                r.Require(cseen, value, "length", "'cylinder' of " + what);
                type.shape = c;
              } else if (key == "mesh") {
                ++shapes;
                mesh_node = value;
              } else if (key == "scale") {
                scale = r.Positive(value, "'scale' of " + what);
              } else if (key == "mass") {
                type.mass = r.Number(value, "'mass' of " + what);
                if (!(type.mass > 0.0)) r.Fail(value, "mass of " + what + " must be positive, got " + value.Scalar());
              } else if (key == "friction") {
                type.friction = r.Number(value, "'friction' of " + what);
                if (type.friction < 0.0) r.Fail(value, "friction of " + what + " must be >= 0");
              } else if (key == "color") {
                const Eigen::Vector3d c = r.Vec3(value, "'color' of " + what);
                if ((c.array() < 0.0).any() || (c.array() > 1.0).any()) {
                  r.Fail(value, "color of " + what + " must have components in 0..1");
                }
                type.color = c.cast<float>();
              }
            });
  if (shapes != 1) r.Fail(node, what + " needs exactly one of 'box', 'cylinder', 'mesh'");
  r.Require(seen, node, "mass", what);
  if (mesh_node) {
    const std::string rel = r.String(*mesh_node, "'mesh' of " + what);
    const fs::path path = fs::path(rel).is_absolute() ? fs::path(rel) : base_dir / rel;
    TriangleMesh mesh = LoadMesh(path.string(), scale, r.At(*mesh_node));
    mesh.source_path = rel;
    type.shape = std::move(mesh);
  }
  return type;
}

PartSpec ReadPart(const Reader& r, const YAML::Node& node, std::size_t index) {
  PartSpec p;
  p.where = r.At(node);
  std::string what = "part #" + std::to_string(index + 1);
  std::vector<std::string> seen;
  bool has_rot = false;
  if (node.IsMap()) {
    // name the part by its id in messages as soon as we know it
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == "id" && it->second.IsScalar()) {
        what = "part '" + it->second.Scalar() + "'";
      }
    }
  }
  auto read_ids = [&](const YAML::Node& value, const std::string& key, std::vector<std::string>& ids,
                      std::vector<SourceLocation>& wheres) {
    r.ExpectSeq(value, "'" + key + "' of " + what);
    ids.reserve(value.size());
    wheres.reserve(value.size());
    for (const auto& item : value) {
      ids.push_back(r.String(item, "an id in '" + key + "' of " + what));
      wheres.push_back(r.At(item));
    }
  };
  r.ForEach(node, what,
            {"id", "type", "at", "rot", "quat", "needs", "entry", "access_from", "fasten"},
            [&](const std::string& key, const YAML::Node& value) {
              seen.push_back(key);
              if (key == "id") {
                p.id = r.String(value, "'id'");
                p.id_where = r.At(value);
              } else if (key == "type") {
                p.type = r.String(value, "'type' of " + what);
                p.type_where = r.At(value);
              } else if (key == "at") {
                p.position = r.Vec3(value, "'at' of " + what);
              } else if (key == "rot" || key == "quat") {
                if (has_rot) r.Fail(value, what + " may have only one of 'rot' and 'quat'");
                has_rot = true;
                p.rotation = key == "rot" ? r.Rpy(value, "'rot' of " + what)
                                          : r.Quat(value, "'quat' of " + what);
              } else if (key == "needs") {
                read_ids(value, key, p.needs, p.needs_where);
              } else if (key == "access_from") {
                p.has_access_from = true;
                read_ids(value, key, p.access_from, p.access_from_where);
              } else if (key == "entry") {
                p.entry = r.Bool(value, "'entry' of " + what);
              } else if (key == "fasten") {
                p.fasten = r.Bool(value, "'fasten' of " + what);
              }
            });
  r.Require(seen, node, "id", what);
  r.Require(seen, node, "type", what);
  r.Require(seen, node, "at", what);
  return p;
}

Blueprint ReadBlueprint(const Reader& r, const YAML::Node& root, const fs::path& base_dir) {
  BlueprintSpec spec;
  spec.where = r.At(root);
  if (spec.where.line == 0) spec.where = {r.file(), 1, 1};
  spec.name = fs::path(r.file()).stem().string();
  std::vector<std::string> seen;
  r.ForEach(root, "blueprint", {"format_version", "name", "types", "parts"},
            [&](const std::string& key, const YAML::Node& value) {
              seen.push_back(key);
              if (key == "format_version") {
                CheckFormatVersion(r, value);
              } else if (key == "name") {
                spec.name = r.String(value, "'name'");
              } else if (key == "types") {
                r.ExpectMap(value, "'types'");
                for (auto it = value.begin(); it != value.end(); ++it) {
                  const std::string name = r.String(it->first, "a type name");
                  for (const auto& t : spec.types) {
                    if (t.name == name) r.Fail(it->first, "duplicate part type '" + name + "'");
                  }
                  spec.types.push_back(ReadType(r, name, it->second, base_dir));
                  spec.types_where.push_back(r.At(it->first));
                }
              } else if (key == "parts") {
                r.ExpectSeq(value, "'parts'");
                if (value.size() > BlueprintLimits::kMaxParts) {
                  r.Fail(value, "too many parts: " + std::to_string(value.size()) + " (limit " +
                                    std::to_string(BlueprintLimits::kMaxParts) + ")");
                }
                spec.parts.reserve(value.size());
                std::size_t index = 0;
                for (const auto& item : value) spec.parts.push_back(ReadPart(r, item, index++));
              }
            });
  r.Require(seen, root, "types", "blueprint");
  r.Require(seen, root, "parts", "blueprint");
  return Blueprint::Build(std::move(spec));
}

void ReadRobots(const Reader& r, const YAML::Node& node, RobotsConfig& robots) {
  r.ForEach(node, "'robots'",
            {"assembly", "delivery", "radius", "speed", "place_time", "load_time", "reach",
             "comm_radius"},
            [&](const std::string& key, const YAML::Node& value) {
              const std::string what = "'robots." + key + "'";
              if (key == "assembly") robots.assembly = static_cast<int>(r.Integer(value, what, 1, 1000));
              else if (key == "delivery") robots.delivery = static_cast<int>(r.Integer(value, what, 1, 1000));
              else if (key == "radius") robots.radius = r.Positive(value, what);
              else if (key == "speed") robots.speed = r.Positive(value, what);
              else if (key == "place_time") robots.place_time = r.Positive(value, what);
              else if (key == "load_time") robots.load_time = r.Positive(value, what);
              else if (key == "reach") robots.reach = r.Positive(value, what);
              else if (key == "comm_radius") robots.comm_radius = r.Positive(value, what);
            });
}

void ReadController(const Reader& r, const YAML::Node& node, ControllerConfig& controller) {
  r.ForEach(node, "'controller'", {"ordering", "gamma", "partition_space"},
            [&](const std::string& key, const YAML::Node& value) {
              if (key == "ordering") {
                const std::string s = r.String(value, "'controller.ordering'");
                if (s == "mass") controller.ordering = Ordering::kMass;
                else if (s == "uniform") controller.ordering = Ordering::kUniform;
                else r.Fail(value, "'controller.ordering' must be 'mass' or 'uniform', got '" + s + "'");
              } else if (key == "gamma") {
                controller.gamma = static_cast<int>(r.Integer(value, "'controller.gamma'", -1, 1));
              } else if (key == "partition_space") {
                const std::string s = r.String(value, "'controller.partition_space'");
                if (s == "floor") controller.partition_space = PartitionSpace::kFloor;
                else if (s == "cones3d") controller.partition_space = PartitionSpace::kCones3d;
                else r.Fail(value, "'controller.partition_space' must be 'floor' or 'cones3d', got '" + s + "'");
              }
            });
}

void ReadPhysics(const Reader& r, const YAML::Node& node, PhysicsConfig& physics) {
  r.ForEach(node, "'physics'", {"dt", "settle", "tol_position", "tol_angle_deg"},
            [&](const std::string& key, const YAML::Node& value) {
              const std::string what = "'physics." + key + "'";
              const double x = r.Positive(value, what);
              if (key == "dt") {
                if (x > 0.1) r.Fail(value, what + " of " + value.Scalar() + " s is too coarse (limit 0.1 s)");
                physics.dt = x;
              } else if (key == "settle") {
                if (x > 600.0) r.Fail(value, what + " is absurd (limit 600 s)");
                physics.settle = x;
              } else if (key == "tol_position") {
                physics.tol_position = x;
              } else {
                physics.tol_angle_deg = x;
              }
            });
}

Wall ReadWall(const Reader& r, const YAML::Node& node) {
  Wall wall;
  std::vector<std::string> seen;
  r.ForEach(node, "a wall", {"box", "at", "rot"}, [&](const std::string& key, const YAML::Node& value) {
    seen.push_back(key);
    if (key == "box") {
      wall.extents = r.Vec3(value, "'box' of a wall");
      if ((wall.extents.array() <= 0.0).any()) r.Fail(value, "wall extents must be positive");
    } else if (key == "at") {
      wall.position = r.Vec3(value, "'at' of a wall");
    } else {
      wall.rotation = r.Rpy(value, "'rot' of a wall");
    }
  });
  r.Require(seen, node, "box", "a wall");
  r.Require(seen, node, "at", "a wall");
  return wall;
}

World ReadWorld(const Reader& r, const YAML::Node& root, const fs::path& base_dir) {
  World world;
  world.source = r.file();
  world.name = fs::path(r.file()).stem().string();
  std::vector<std::string> seen;
  bool has_site = false, has_depot = false;
  r.ForEach(root, "world",
            {"format_version", "name", "blueprint", "seed", "site", "depot", "walls", "robots",
             "controller", "physics"},
            [&](const std::string& key, const YAML::Node& value) {
              seen.push_back(key);
              if (key == "format_version") {
                CheckFormatVersion(r, value);
              } else if (key == "name") {
                world.name = r.String(value, "'name'");
              } else if (key == "blueprint") {
                if (value.IsMap()) {
                  world.blueprint = std::make_shared<Blueprint>(ReadBlueprint(r, value, base_dir));
                } else {
                  const std::string rel = r.String(value, "'blueprint'");
                  const fs::path path = fs::path(rel).is_absolute() ? fs::path(rel) : base_dir / rel;
                  if (!fs::exists(path)) {
                    r.Fail(value, "blueprint file '" + path.string() + "' does not exist");
                  }
                  world.blueprint = std::make_shared<Blueprint>(LoadBlueprintFile(path.string()));
                }
              } else if (key == "seed") {
                world.seed = static_cast<std::uint64_t>(r.Integer(value, "'seed'", 0, 0x7fffffffL));
              } else if (key == "site") {
                has_site = true;
                std::vector<std::string> sseen;
                r.ForEach(value, "'site'", {"min", "max"}, [&](const std::string& k, const YAML::Node& v) {
                  sseen.push_back(k);
                  (k == "min" ? world.site.min : world.site.max) = r.Vec2(v, "'site." + k + "'");
                });
                r.Require(sseen, value, "min", "'site'");
                r.Require(sseen, value, "max", "'site'");
                if ((world.site.max.array() <= world.site.min.array()).any()) {
                  r.Fail(value, "'site.max' must exceed 'site.min' in x and y");
                }
              } else if (key == "depot") {
                has_depot = true;
                world.depot = r.Vec2(value, "'depot'");
              } else if (key == "walls") {
                r.ExpectSeq(value, "'walls'");
                for (const auto& item : value) world.walls.push_back(ReadWall(r, item));
              } else if (key == "robots") {
                ReadRobots(r, value, world.robots);
              } else if (key == "controller") {
                ReadController(r, value, world.controller);
              } else if (key == "physics") {
                ReadPhysics(r, value, world.physics);
              }
            });
  r.Require(seen, root, "blueprint", "world");
  if (!has_site) world.site = DefaultSite(*world.blueprint);
  if (!has_depot) world.depot = DefaultDepot(world.site);
  return world;
}

fs::path BaseDir(const std::string& path) {
  fs::path dir = fs::path(path).parent_path();
  return dir.empty() ? fs::path(".") : dir;
}

bool LooksLikeWorld(const YAML::Node& root) {
  return root.IsMap() && root["blueprint"].IsDefined();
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

Blueprint LoadBlueprintText(std::string_view text, const std::string& file_name,
                            const std::string& base_dir) {
  const Reader r(file_name);
  return ReadBlueprint(r, ParseYaml(text, file_name), base_dir);
}

Blueprint LoadBlueprintFile(const std::string& path) {
  return LoadBlueprintText(ReadInputFile(path), path, BaseDir(path).string());
}

World LoadWorldText(std::string_view text, const std::string& file_name, const std::string& base_dir) {
  const Reader r(file_name);
  return ReadWorld(r, ParseYaml(text, file_name), base_dir);
}

World LoadWorldFile(const std::string& path) {
  return LoadWorldText(ReadInputFile(path), path, BaseDir(path).string());
}

World LoadWorldOrBlueprintFile(const std::string& path) {
  const std::string text = ReadInputFile(path);
  const YAML::Node root = ParseYaml(text, path);
  const Reader r(path);
  if (LooksLikeWorld(root)) return ReadWorld(r, root, BaseDir(path));
  World world;
  world.source = path;
  world.blueprint = std::make_shared<Blueprint>(ReadBlueprint(r, root, BaseDir(path)));
  world.name = world.blueprint->name();
  world.site = DefaultSite(*world.blueprint);
  world.depot = DefaultDepot(world.site);
  return world;
}

}  // namespace cobuild::models
