#include "worlds/generators/shipped.h"

#include <algorithm>
#include <cmath>

#include "models/blueprint.h"
#include "controller/access_graph.h"
#include "controller/demanding_mass.h"
#include "models/blueprint_writer.h"
#include "models/load.h"
#include "worlds/generators/airplane.h"
#include "worlds/generators/world_text.h"

namespace cobuild::worlds {
namespace {

using models::FormatNumber;

std::string Id(const char* prefix, int x, int y, int z) {
  return std::string(prefix) + std::to_string(x) + "_" + std::to_string(y) + "_" + std::to_string(z);
}

// The world around a box of n x n blocks (side s) at the end of a hallway
// `width` metres wide: the box in the middle of it, as far from the closed
// end as from the sides (a 0.7 m lane for the default width; none when the
// box fills the hallway, the paper's Fig. 4), walls around, the depot at
// the hallway's mouth.
std::string HallwayWorld(const std::string& name, const std::string& blueprint_yaml, int n, double s, double width,
                         const std::string& note) {
  const double box = n * s;
  const double lane = 0.5 * (width - box);
  const double hall = 2.5;  // m of corridor before the box
  const double x0 = -hall, x1 = box + lane, y0 = -lane, y1 = box + lane;
  std::string walls;
  auto wall = [&](double cx, double cy, double ex, double ey) {
    walls += "  - {box: [" + FormatNumber(ex) + ", " + FormatNumber(ey) + ", 0.6], at: [" + FormatNumber(cx) + ", " +
             FormatNumber(cy) + ", 0.3]}\n";
  };
  wall(0.5 * (x0 + x1), y0 - 0.05, x1 - x0, 0.1);  // the hallway's sides, closed at the far end
  wall(0.5 * (x0 + x1), y1 + 0.05, x1 - x0, 0.1);
  wall(x1 + 0.05, 0.5 * (y0 + y1), 0.1, y1 - y0 + 0.2);
  return WorldHeader(name, note,
                     "{min: [" + FormatNumber(-0.5) + ", " + FormatNumber(y0) + "], max: [" + FormatNumber(x1) + ", " +
                         FormatNumber(y1) + "]}",
                     "[" + FormatNumber(x0 - 1.0) + ", " + FormatNumber(0.5 * box) + "]", walls,
                     "{assembly: 5, delivery: 4, radius: 0.12, speed: 0.5, place_time: 4.0, load_time: 1.0, reach: 0.85, "
                     "comm_radius: 4.0}") +
         Nested(blueprint_yaml);
}

// Gr for the world `text` (its blueprint's parts with any graph) read from
// its geometry and robots (controller/access_graph.h), written into `spec`;
// why the world cannot be built, when a part is then out of reach.
std::string DeriveAccess(const std::string& text, models::BlueprintSpec& spec) {
  const models::World world = models::LoadWorldText(text, spec.name + ".yaml", ".");
  const controller::DerivedAccess access = controller::DeriveAccess(world);
  const models::Blueprint& bp = *world.blueprint;
  for (models::PartIndex v = 0; v < bp.size(); ++v) {
    models::PartSpec& p = spec.parts[static_cast<std::size_t>(v)];
    p.entry = access.entry[v] != 0;
    p.has_access_from = true;
    p.access_from.clear();
    for (models::PartIndex w : access.access_from[v]) p.access_from.push_back(bp.part(w).id);
  }
  const models::Blueprint derived = models::Blueprint::Build(models::BlueprintSpec(spec));
  const std::vector<int> dist = controller::AccessDistance(derived);
  for (models::PartIndex v = 0; v < derived.size(); ++v) {
    if (dist[v] == controller::kUnreachable) {
      return "part " + derived.part(v).id + " is out of every robot's reach: no floor within " +
             FormatNumber(world.robots.reach) + " m of it that a robot carrying it can stand on (give a wider hallway)";
    }
  }
  return "";
}

// A box of stacked blocks; `hollow` leaves the inside empty (walls one block thick).
// Gp: each block needs the one under it. Gr: read from the geometry and the
// robots (DeriveAccess): a block is reached from floor that stays open, or
// from where a block of the bottom layer goes, within reach.
GeneratedWorld BoxWorld(const std::string& name, int n, int layers, bool hollow, double hallway_width) {
  constexpr int kMaxSize = 16, kMaxLayers = 8;
  if (n > kMaxSize || layers > kMaxLayers) {
    return {"a box is at most " + std::to_string(kMaxSize) + " blocks wide and " + std::to_string(kMaxLayers) + " layers high", "", {}};
  }
  const double s = 0.2;
  const double width = hallway_width > 0.0 ? hallway_width : n * s + 1.4;
  if (width < n * s - 1e-9) {
    return {"the hallway (" + FormatNumber(width) + " m) is narrower than the box (" + FormatNumber(n * s) + " m)", "", {}};
  }
  models::BlueprintSpec spec;
  spec.name = name;
  models::PartType block;
  block.name = "block";
  block.shape = models::Box{Eigen::Vector3d::Constant(s)};
  block.mass = 0.8;
  block.color = {0.8f, 0.55f, 0.3f};
  spec.types.push_back(block);
  auto inside = [&](int x, int y) { return hollow && x > 0 && y > 0 && x < n - 1 && y < n - 1; };
  for (int z = 0; z < layers; ++z) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        if (inside(x, y)) continue;
        models::PartSpec p;
        p.id = Id("b", x, y, z);
        p.type = "block";
        p.position = {s * (x + 0.5), s * (y + 0.5), s * (z + 0.5)};
        if (z > 0) p.needs.push_back(Id("b", x, y, z - 1));
        spec.parts.push_back(std::move(p));
      }
    }
  }
  const std::string note = std::string(hollow ? "An empty" : "A solid") + " box of " + std::to_string(n) + " x " +
                           std::to_string(n) + " x " + std::to_string(layers) +
                           " blocks at the end of a hallway: complex reachability, simple physical dependencies.";
  auto text = [&] { return HallwayWorld(name, models::BlueprintToYaml(models::Blueprint::Build(models::BlueprintSpec(spec))), n, s, width, note); };
  if (std::string refused = DeriveAccess(text(), spec); !refused.empty()) return {refused, "", {}};
  return {"", text(), {}};
}

models::PartType Board(const std::string& name, double length, double width, double thickness) {
  models::PartType t;
  t.name = name;
  t.shape = models::Box{Eigen::Vector3d(length, width, thickness)};
  t.mass = 0.6;
  t.color = {0.75f, 0.6f, 0.4f};
  return t;
}

// The paper's physical experiment (V-B): a multi-layer box of boards, log
// cabin style: each layer's two boards rest across the ends of the two below
// and need both of them (physical constraints); every board is reachable.
std::string BoardBoxWorld(int layers) {
  const double side = 1.0, w = 0.1, t = 0.05;
  models::BlueprintSpec spec;
  spec.name = "board-box";
  spec.types.push_back(Board("board", side + w, w, t));
  for (int k = 0; k < layers; ++k) {
    for (int s = 0; s < 2; ++s) {
      models::PartSpec p;
      p.id = "L" + std::to_string(k) + (s ? "b" : "a");
      p.type = "board";
      const double offset = (s ? 0.5 : -0.5) * side;
      const double z = t * (k + 0.5);
      if (k % 2 == 0) {
        p.position = {0.0, offset, z};  // along x
      } else {
        p.position = {offset, 0.0, z};  // along y
        p.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
      }
      if (k > 0) {
        p.needs = {"L" + std::to_string(k - 1) + "a", "L" + std::to_string(k - 1) + "b"};
      }
      p.entry = true;
      spec.parts.push_back(std::move(p));
    }
  }
  const models::Blueprint bp = models::Blueprint::Build(std::move(spec));
  return WorldHeader("board-box", "A box of " + std::to_string(layers) + " layers of boards (paper V-B, physical constraints).",
                     "{min: [-1.2, -1.2], max: [1.2, 1.2]}", "[2.5, 0.0]", "",
                     "{assembly: 2, delivery: 2, radius: 0.12, speed: 0.5, place_time: 4.0, load_time: 1.0, reach: 0.85, comm_radius: 4.0}") +
         Nested(models::BlueprintToYaml(bp));
}

// The paper's reachability experiment (V-B): rows of boards on the floor
// between two walls; a robot places a row standing where the next row (towards
// the depot) goes, so the rows must be laid from the far end.
std::string BoardRowsWorld(int rows) {
  const double length = 0.6, w = 0.5, t = 0.03;
  const int per_row = 3;
  models::BlueprintSpec spec;
  spec.name = "board-rows";
  spec.types.push_back(Board("board", w, length, t));  // w along x (across the rows), length along y
  auto id = [](int r, int c) { return "r" + std::to_string(r) + "c" + std::to_string(c); };
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < per_row; ++c) {
      models::PartSpec p;
      p.id = id(r, c);
      p.type = "board";
      p.position = {w * (r + 0.5), 0.02 + length * (c + 0.5), 0.5 * t};
      p.entry = r == 0;
      p.has_access_from = true;
      if (r > 0) p.access_from.push_back(id(r - 1, c));
      if (r + 1 < rows) p.access_from.push_back(id(r + 1, c));
      spec.parts.push_back(std::move(p));
    }
  }
  const models::Blueprint bp = models::Blueprint::Build(std::move(spec));
  const double gap = 0.02;  // m between the boards and the walls
  const double depth = w * rows + gap, width = length * per_row + 2 * gap;
  auto num = [](double x) { return FormatNumber(x); };
  // the walls run along the rows and 0.5 m beyond the first; in front of
  // them, open floor with the depot, where robots wait and pass each other
  const double lead = 0.5;
  const std::string walls = "  - {box: [" + num(depth + lead) + ", 0.1, 0.6], at: [" + num(0.5 * (depth - lead)) + ", -0.05, 0.3]}\n" +
                            "  - {box: [" + num(depth + lead) + ", 0.1, 0.6], at: [" + num(0.5 * (depth - lead)) + ", " + num(width + 0.05) + ", 0.3]}\n" +
                            "  - {box: [0.1, " + num(width + 0.2) + ", 0.6], at: [" + num(depth + 0.05) + ", " + num(0.5 * width) + ", 0.3]}\n";
  return WorldHeader("board-rows", "Rows of boards (paper V-B, reachability constraints): laid from the far end.",
                     "{min: [-0.5, 0.0], max: [" + num(depth) + ", " + num(width) + "]}", "[-2.5, " + num(0.5 * width) + "]",
                     walls, "{assembly: 2, delivery: 2, radius: 0.12, speed: 0.5, place_time: 4.0, load_time: 1.0, reach: 0.85, comm_radius: 4.0}") +
         Nested(models::BlueprintToYaml(bp));
}

}  // namespace

std::vector<std::pair<std::string, std::string>> GeneratorNames() {
  return {{"solid-box", "a solid box of stacked blocks at the end of a hallway (--size N: 5, 2..16; --layers L: 4, 1..8;\n"
                        "             --hallway-width W: the box + 1.4 m, down to the box's width)"},
          {"empty-box", "a hollow box of stacked blocks at the end of a hallway (--size N: 6, 3..16; --layers L: 4, 1..8;\n"
                        "             --hallway-width W)"},
          {"board-box", "a log-cabin box of boards, 2 assembly + 2 delivery robots (--layers L: 6)"},
          {"board-rows", "rows of boards on the floor between walls, laid from the far end (--layers ROWS: 5)"},
          {"airplane", "the model airplane: scaffolding, mesh skin and wings (--size STATIONS: 18, --layers STOREYS: 4)"}};
}

std::optional<GeneratedWorld> GenerateWorld(const std::string& name, const GenerateOptions& o) {
  auto or_default = [](int value, int fallback) { return value > 0 ? value : fallback; };
  if (name == "solid-box") return BoxWorld(name, or_default(o.size, 5), or_default(o.layers, 4), false, o.hallway_width);
  if (name == "empty-box") return BoxWorld(name, or_default(o.size, 6), or_default(o.layers, 4), true, o.hallway_width);
  if (name == "board-box") return GeneratedWorld{"", BoardBoxWorld(or_default(o.layers, 6)), {}};
  if (name == "board-rows") return GeneratedWorld{"", BoardRowsWorld(or_default(o.layers, 5)), {}};
  if (name == "airplane") return AirplaneWorld(std::max(6, or_default(o.size, 18)), or_default(o.layers, 4));
  return std::nullopt;
}

}  // namespace cobuild::worlds
