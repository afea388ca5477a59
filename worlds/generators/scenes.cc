#include "worlds/generators/scenes.h"

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace cobuild::worlds {
namespace {

models::PartType Block(const std::string& name, double side) {
  models::PartType type;
  type.name = name;
  type.shape = models::Box{Eigen::Vector3d::Constant(side)};
  type.mass = 0.5;
  return type;
}

std::string Id(const char* prefix, int x, int y, int z) {
  return std::string(prefix) + std::to_string(x) + "_" + std::to_string(y) + "_" + std::to_string(z);
}

void Access(models::PartSpec& p, std::string from) {
  p.has_access_from = true;
  p.access_from.push_back(std::move(from));
}

// Gr of a floor grid: accessed from the 4 neighbours of (x, y) inside nx x ny.
template <class IdOf>
void GridAccess(models::PartSpec& p, int x, int y, int nx, int ny, IdOf id_of) {
  p.has_access_from = true;
  if (x > 0) Access(p, id_of(x - 1, y));
  if (x + 1 < nx) Access(p, id_of(x + 1, y));
  if (y > 0) Access(p, id_of(x, y - 1));
  if (y + 1 < ny) Access(p, id_of(x, y + 1));
}

}  // namespace

models::BlueprintSpec StackGrid(int nx, int ny, int layers) {
  models::BlueprintSpec spec;
  spec.name = "stack-grid-" + std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(layers);
  spec.types.push_back(Block("block", 0.1));
  spec.parts.reserve(static_cast<std::size_t>(nx) * ny * layers);
  for (int z = 0; z < layers; ++z) {
    for (int y = 0; y < ny; ++y) {
      for (int x = 0; x < nx; ++x) {
        models::PartSpec p;
        p.id = Id("s", x, y, z);
        p.type = "block";
        p.position = {0.1 * x, 0.1 * y, 0.05 + 0.1 * z};
        if (z > 0) p.needs.push_back(Id("s", x, y, z - 1));
        p.entry = x == 0;
        GridAccess(p, x, y, nx, ny, [&](int qx, int qy) { return Id("s", qx, qy, z); });
        spec.parts.push_back(std::move(p));
      }
    }
  }
  return spec;
}

models::BlueprintSpec Hallway(int n) {
  models::BlueprintSpec spec;
  spec.name = "hallway-" + std::to_string(n);
  spec.types.push_back(Block("tile", 0.3));
  for (int i = 0; i < n; ++i) {
    models::PartSpec p;
    p.id = "h" + std::to_string(i);
    p.type = "tile";
    p.position = {0.3 * i, 0.0, 0.15};
    p.entry = i == 0;
    p.has_access_from = true;
    if (i > 0) Access(p, "h" + std::to_string(i - 1));
    if (i + 1 < n) Access(p, "h" + std::to_string(i + 1));
    spec.parts.push_back(std::move(p));
  }
  return spec;
}

models::BlueprintSpec DeadEndRoom(int hall, int w, int h) {
  auto room_id = [](int x, int y) { return "r" + std::to_string(x) + "_" + std::to_string(y); };
  models::BlueprintSpec spec = Hallway(hall);
  spec.name = "dead-end-room";
  Access(spec.parts.back(), room_id(0, h / 2));  // the hallway's last tile opens into the room
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      models::PartSpec p;
      p.id = room_id(x, y);
      p.type = "tile";
      p.position = {0.3 * (hall + x), 0.3 * (y - h / 2), 0.15};
      p.has_access_from = true;
      if (x == 0 && y == h / 2) Access(p, "h" + std::to_string(hall - 1));
      GridAccess(p, x, y, w, h, room_id);
      spec.parts.push_back(std::move(p));
    }
  }
  return spec;
}

models::BlueprintSpec Spiral(int n) {
  models::BlueprintSpec spec;
  spec.name = "spiral-" + std::to_string(n);
  spec.types.push_back(Block("tile", 0.3));
  // walk a square of side x side cells inward, turning left where the next
  // cell is outside the square or already walked: each cell once
  int side = 1;
  while (side * side < n) ++side;
  std::vector<char> walked(static_cast<std::size_t>(side) * side, 0);
  int x = 0, y = 0, dir = 0;
  const int dx[4] = {1, 0, -1, 0}, dy[4] = {0, 1, 0, -1};
  auto open = [&](int cx, int cy) { return cx >= 0 && cy >= 0 && cx < side && cy < side && !walked[cy * side + cx]; };
  for (int i = 0; i < n; ++i) {
    models::PartSpec p;
    p.id = "s" + std::to_string(i);
    p.type = "tile";
    p.position = {0.3 * x, 0.3 * y, 0.15};
    p.entry = i == 0;
    p.has_access_from = true;
    if (i > 0) Access(p, "s" + std::to_string(i - 1));
    if (i + 1 < n) Access(p, "s" + std::to_string(i + 1));
    spec.parts.push_back(std::move(p));
    walked[y * side + x] = 1;
    if (!open(x + dx[dir], y + dy[dir])) dir = (dir + 1) % 4;
    x += dx[dir];
    y += dy[dir];
  }
  return spec;
}

models::BlueprintSpec RandomLayered(std::uint64_t seed, int width, int depth, int layers) {
  std::mt19937_64 rng(seed);
  models::BlueprintSpec spec;
  spec.name = "random-layered-" + std::to_string(seed);
  spec.types.push_back(Block("block", 0.1));
  for (int z = 0; z < layers; ++z) {
    for (int y = 0; y < depth; ++y) {
      for (int x = 0; x < width; ++x) {
        models::PartSpec p;
        p.id = Id("r", x, y, z);
        p.type = "block";
        p.position = {0.1 * x, 0.1 * y, 0.05 + 0.1 * z};
        if (z > 0) {
          // 1-3 distinct supports among the cells within one step below
          std::vector<std::string> candidates;
          for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
              const int sx = x + dx, sy = y + dy;
              if (sx >= 0 && sx < width && sy >= 0 && sy < depth) candidates.push_back(Id("r", sx, sy, z - 1));
            }
          }
          std::shuffle(candidates.begin(), candidates.end(), rng);
          const int k = 1 + static_cast<int>(rng() % 3);
          for (int i = 0; i < k && i < static_cast<int>(candidates.size()); ++i) p.needs.push_back(candidates[i]);
        }
        p.entry = x == 0;
        GridAccess(p, x, y, width, depth, [&](int qx, int qy) { return Id("r", qx, qy, z); });
        if (z > 0) Access(p, Id("r", x, y, z - 1));
        spec.parts.push_back(std::move(p));
      }
    }
  }
  return spec;
}

}  // namespace cobuild::worlds
