#include "controller/floor_planner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <tuple>

#include "models/geometry.h"

namespace cobuild::controller {
namespace {

using models::BoxDistance;
using models::Footprint;

// The open list of a best-first search: (f, index) pairs popped smallest
// first, ties by index (a total order, so the same items pop in the same
// order whatever the heap's layout), in a vector whose storage outlives
// the search.
template <class Index>
class OpenList {
 public:
  using Item = std::pair<double, Index>;
  explicit OpenList(std::vector<Item>& storage) : items_(storage) { items_.clear(); }
  bool empty() const { return items_.empty(); }
  void push(double f, Index at) {
    items_.push_back({f, at});
    std::push_heap(items_.begin(), items_.end(), Later{});
  }
  Item pop() {
    std::pop_heap(items_.begin(), items_.end(), Later{});
    const Item top = items_.back();
    items_.pop_back();
    return top;
  }

 private:
  struct Later {  // a type, not a function pointer: the heap's comparisons inline
    bool operator()(const Item& a, const Item& b) const {
      return a.first > b.first || (a.first == b.first && a.second > b.second);
    }
  };
  std::vector<Item>& items_;
};

// The 8 grid neighbours of cell `at` (nx cells a row) that `open` accepts,
// with no corner cut between two it does not, each with the length of the
// step to it: visit(q, length).
template <class Open, class Visit>
void ForEachStep(int at, int nx, int ny, double cell, const Open& open, const Visit& visit) {
  const int x = at % nx, y = at / nx;
  const double diagonal = std::sqrt(2.0) * cell;
  // the four sides, each asked once: a diagonal step needs both sides it passes open
  const bool left = x > 0 && open(at - 1), right = x + 1 < nx && open(at + 1);
  const bool below = y > 0 && open(at - nx), above = y + 1 < ny && open(at + nx);
  if (below) {
    if (left && open(at - nx - 1)) visit(at - nx - 1, diagonal);
    visit(at - nx, cell);
    if (right && open(at - nx + 1)) visit(at - nx + 1, diagonal);
  }
  if (left) visit(at - 1, cell);
  if (right) visit(at + 1, cell);
  if (above) {
    if (left && open(at + nx - 1)) visit(at + nx - 1, diagonal);
    visit(at + nx, cell);
    if (right && open(at + nx + 1)) visit(at + nx + 1, diagonal);
  }
}

// A heading as its (cos, sin), worked out once for the many offsets turned by it.
Eigen::Vector2d HeadingOf(double heading) { return {std::cos(heading), std::sin(heading)}; }

// How far a load at p along u (cos, sin) is from a held load: the widest
// gap on one of their axes (separating axes of two rectangles; not above
// `enough`, which it returns at once when their discs are that far apart).
double LoadsGap(const Eigen::Vector2d& p, const Eigen::Vector2d& u, const Eigen::Vector2d& load,
                const FloorPlanner::HeldLoad& o, double enough) {
  const Eigen::Vector2d between = o.at - p;
  const double far_apart = 0.5 * (load.norm() + o.extent.norm()) + enough;
  if (between.squaredNorm() > far_apart * far_apart) return enough;
  const Eigen::Vector2d v(-u.y(), u.x()), ov(-o.u.y(), o.u.x());
  double gap = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& n : {u, v, o.u, ov}) {
    const double ra = 0.5 * (load.x() * std::abs(u.dot(n)) + load.y() * std::abs(v.dot(n)));
    const double rb = 0.5 * (o.extent.x() * std::abs(o.u.dot(n)) + o.extent.y() * std::abs(ov.dot(n)));
    gap = std::max(gap, std::abs(between.dot(n)) - ra - rb);
  }
  return std::min(gap, enough);
}

// How far a disc of `radius` at p is from a held load (not above `enough`;
// inside it, minus the radius).
double DiscGap(const Eigen::Vector2d& p, double radius, const FloorPlanner::HeldLoad& o, double enough) {
  const Eigen::Vector2d between = p - o.at;
  const double far_apart = radius + 0.5 * o.extent.norm() + enough;
  if (between.squaredNorm() > far_apart * far_apart) return enough;
  const Eigen::Vector2d ov(-o.u.y(), o.u.x());
  const Eigen::Vector2d local(std::abs(between.dot(o.u)) - 0.5 * o.extent.x(), std::abs(between.dot(ov)) - 0.5 * o.extent.y());
  return std::min(local.cwiseMax(0.0).norm() - radius, enough);
}

// An offset from a robot in the frame of the load it carries at `heading`
// (HeadingOf): turned by minus the heading.
Eigen::Vector2d IntoLoadFrame(const Eigen::Vector2d& v, const Eigen::Vector2d& heading) {
  const double c = heading.x(), s = heading.y();
  return {c * v.x() + s * v.y(), -s * v.x() + c * v.y()};
}

}  // namespace

Eigen::Vector2d LoadExtent(const models::PartType& type) {
  return models::ShapeBounds(type.shape).sizes().head<2>().cwiseMax(Eigen::Vector2d::Constant(1e-3));
}

double LoadTurn(double a, double b) {
  double d = std::remainder(b - a, M_PI);  // in [-pi/2, pi/2]
  if (d <= -0.5 * M_PI) d += M_PI;
  return d;
}

AlongWay DistanceToWay(const Eigen::Vector2d& p, const FloorPath& way) {
  AlongWay best{(p - way.points.front()).norm(), 0.0};
  double arc = 0.0;
  for (std::size_t k = 1; k < way.points.size(); ++k) {
    const Eigen::Vector2d a = way.points[k - 1], ab = way.points[k] - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    const double d = (p - (a + t * ab)).norm();
    if (d < best.distance) best = {d, arc + t * ab.norm()};
    arc += ab.norm();
  }
  return best;
}

bool FootprintMeets(const FloorPath& way, const WayFootprint& footprint, const Eigen::Vector2d& p, double other) {
  const double d = DistanceToWay(p, way).distance;
  if (d < footprint.body + other) return true;  // the body's sweep
  const double radius = footprint.radius();
  if (radius <= footprint.body || d >= radius + other) return false;  // no load beyond the body, or too far for it
  const Eigen::AlignedBox2d rect(-0.5 * footprint.load, 0.5 * footprint.load);
  const double cell = PlannerSettings{}.cell, degrees5 = M_PI / 36.0;
  auto heading = [&](std::size_t k) { return way.headings.empty() ? footprint.heading : way.headings[k]; };
  auto meets = [&](const Eigen::Vector2d& at, double h, double spare) {
    return BoxDistance(rect, IntoLoadFrame(p - at, HeadingOf(h))) < other + spare;
  };
  if (way.points.size() == 1) return meets(way.points.front(), heading(0), 0.0);
  for (std::size_t k = 1; k < way.points.size(); ++k) {
    const Eigen::Vector2d a = way.points[k - 1], ab = way.points[k] - a;
    const double from = heading(k - 1), turn = LoadTurn(from, heading(k));
    const int n = std::max({1, static_cast<int>(std::ceil(ab.norm() / cell)),
                            static_cast<int>(std::ceil(std::abs(turn) / degrees5))});
    // from one sample to the next a point of the load moves at most this
    // far: more than a sample can miss
    const double spare = (ab.norm() + 0.5 * footprint.load.norm() * std::abs(turn)) / n;
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      if (meets(a + t * ab, from + t * turn, spare)) return true;
    }
  }
  return false;
}

double LoadedRadius(const models::World& world) {
  double r = world.robots.radius;
  for (const auto& type : world.blueprint->types()) {
    const Eigen::Vector3d size = models::ShapeBounds(type.shape).sizes();
    r = std::max(r, EnclosingRadius(world.robots.radius, size.head<2>()));
  }
  return r;
}

FloorPlanner::FloorPlanner(const models::World& world, PlannerSettings settings)
    : world_(&world), settings_(settings) {
  if (settings_.radius <= 0.0) settings_.radius = world.robots.radius;
  Eigen::AlignedBox2d extent(world.site.min, world.site.max);
  extent.extend(world.depot);
  for (const auto& wall : world.walls) walls_.push_back(models::WallShadow(wall));
  for (const auto& wall : walls_) extent.extend(wall.bounds());
  bounds_ = models::PartBounds(*world.blueprint);
  for (const auto& box : bounds_) extent.extend(Footprint(box));
  const Eigen::Vector2d margin = Eigen::Vector2d::Constant(1.0 + world.robots.radius);
  origin_ = extent.min() - margin;
  const Eigen::Vector2d size = extent.sizes() + 2 * margin;
  nx_ = std::max(1, static_cast<int>(std::ceil(size.x() / settings_.cell)));
  ny_ = std::max(1, static_cast<int>(std::ceil(size.y() / settings_.cell)));
  placed_.assign(static_cast<std::size_t>(world.blueprint->size()), 0);
  Rebuild();
}

void FloorPlanner::SetPlaced(std::span<const char> placed) {
  if (placed_.size() == placed.size() && std::equal(placed.begin(), placed.end(), placed_.begin())) return;
  if (placed_.size() != placed.size()) {
    static_grids_.clear();
    lattice_static_.clear();
  } else {
    // the grids built so far follow the parts that came and went, and the
    // lattice forgets what it found about the states near them
    for (std::size_t v = 0; v < placed.size(); ++v) {
      if (static_cast<bool>(placed[v]) == static_cast<bool>(placed_[v]) || !InTheWayOfRobots(bounds_[v])) continue;
      const models::FloorShadow shadow = models::PartShadow(*world_->blueprint, static_cast<PartIndex>(v));
      for (StaticLayer& layer : static_grids_) MarkFootprint(layer, shadow, placed[v] ? 1 : -1);
      ForgetLatticeNear(Footprint(bounds_[v]));
    }
  }
  placed_.assign(placed.begin(), placed.end());
  Rebuild();
}

void FloorPlanner::ForgetLatticeNear(const Eigen::AlignedBox2d& box) const {
  for (LatticeLoad& entry : lattice_static_) {
    // a state's load meets the cells within its half diagonal and a cell of
    // the robot's (PlanLattice's stamps), and the box marks the cells within
    // the clearance of it: a cell more to spare for the cells' own extent
    std::vector<std::uint8_t>& flags = entry.flags;
    const double grow = settings_.clearance + 0.5 * entry.load.norm() + 3 * settings_.cell;
    const CellSpan span = CellsNear(box, grow);
    for (int y = span.y0; y <= span.y1; ++y) {
      for (int x = span.x0; x <= span.x1; ++x) {
        std::fill_n(flags.begin() + static_cast<std::ptrdiff_t>(Index(x, y)) * kHeadings, kHeadings, 0);
      }
    }
  }
}

void FloorPlanner::SetParked(std::vector<Eigen::Vector2d> robots) {
  robots.insert(robots.end(), fixed_.begin(), fixed_.end());
  if (robots == parked_) return;  // the same floor
  parked_ = std::move(robots);
  Rebuild();
}

void FloorPlanner::SetFixed(std::vector<Eigen::Vector2d> robots) {
  std::vector<Eigen::Vector2d> parked(parked_.begin(), parked_.end() - static_cast<std::ptrdiff_t>(fixed_.size()));
  fixed_ = std::move(robots);
  SetParked(std::move(parked));
}

bool FloorPlanner::CanReach(const Eigen::Vector2d& spot, const Eigen::Vector2d& target, double reach) const {
  // far beyond reach (a margin for the square's rounding): no square root
  const double d2 = (spot - target).squaredNorm();
  if (d2 > reach * reach * (1.0 + 1e-9) + 1e-300) return false;
  return std::sqrt(d2) <= reach && InSight(spot, target);
}

bool FloorPlanner::InSight(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return std::none_of(walls_.begin(), walls_.end(), [&](const auto& wall) { return wall.SegmentCrosses(a, b); });
}

Eigen::Vector2d FloorPlanner::Centre(int x, int y) const {
  return origin_ + settings_.cell * Eigen::Vector2d(x + 0.5, y + 0.5);
}

void FloorPlanner::MarkFootprint(StaticLayer& layer, const models::FloorShadow& shadow, int delta) const {
  const double r = layer.radius + settings_.clearance;
  const CellSpan span = CellsNear(shadow.bounds(), r);
  for (int y = span.y0; y <= span.y1; ++y) {
    for (int x = span.x0; x <= span.x1; ++x) {
      if (shadow.Distance(Centre(x, y)) > r) continue;
      const int i = Index(x, y);
      layer.count[i] = static_cast<std::uint16_t>(layer.count[i] + delta);
      layer.grid[i] = layer.count[i] > 0 ? 1 : 0;
    }
  }
  layer.sums_stale = true;
}

bool FloorPlanner::AnyObstacle(const StaticLayer& layer, int x0, int x1, int y0, int y1) const {
  const int w = nx_ + 1;
  if (layer.sums_stale) {
    layer.sums.assign(static_cast<std::size_t>(w) * (ny_ + 1), 0);
    for (int y = 0; y < ny_; ++y) {
      for (int x = 0; x < nx_; ++x) {
        layer.sums[(y + 1) * w + x + 1] = layer.grid[Index(x, y)] + layer.sums[y * w + x + 1] +
                                          layer.sums[(y + 1) * w + x] - layer.sums[y * w + x];
      }
    }
    layer.sums_stale = false;
  }
  const auto& t = layer.sums;
  return t[(y1 + 1) * w + x1 + 1] - t[y0 * w + x1 + 1] - t[(y1 + 1) * w + x0] + t[y0 * w + x0] > 0;
}

const FloorPlanner::StaticLayer& FloorPlanner::Layer(double radius) const {
  for (const StaticLayer& layer : static_grids_) {
    if (std::abs(layer.radius - radius) < 1e-9) return layer;
  }
  StaticLayer& layer = static_grids_.emplace_back();
  layer.radius = radius;
  layer.count.assign(static_cast<std::size_t>(nx_) * ny_, 0);
  layer.grid.assign(layer.count.size(), 0);
  for (const auto& wall : walls_) MarkFootprint(layer, wall, 1);
  for (std::size_t v = 0; v < placed_.size(); ++v) {
    if (placed_[v] && InTheWayOfRobots(bounds_[v])) {
      MarkFootprint(layer, models::PartShadow(*world_->blueprint, static_cast<PartIndex>(v)), 1);
    }
  }
  return layer;
}

bool FloorPlanner::ParkedClear(const Eigen::Vector2d& p, double radius) const {
  const double d = radius + world_->robots.radius + settings_.clearance;
  return std::all_of(parked_.begin(), parked_.end(), [&](const Eigen::Vector2d& q) { return (p - q).squaredNorm() > d * d; });
}

int FloorPlanner::CellOf(double v, int axis) const {
  return static_cast<int>(std::floor((v - origin_[axis]) / settings_.cell));
}

FloorPlanner::CellSpan FloorPlanner::CellsNear(const Eigen::AlignedBox2d& box, double grow) const {
  // clamped before the cast: a box far off the grid (kNoExtraObstacle) spans no cell
  auto cell = [&](double v, int axis, int n) {
    return static_cast<int>(std::clamp(std::floor((v - origin_[axis]) / settings_.cell), -1.0, static_cast<double>(n)));
  };
  return {std::max(0, cell(box.min().x() - grow, 0, nx_)), std::min(nx_ - 1, cell(box.max().x() + grow, 0, nx_)),
          std::max(0, cell(box.min().y() - grow, 1, ny_)), std::min(ny_ - 1, cell(box.max().y() + grow, 1, ny_))};
}

void FloorPlanner::Rebuild() {
  blocked_ = StaticGrid(settings_.radius);
  // parked robots: discs of the robot radius, grown by this radius
  const double r = settings_.radius + world_->robots.radius + settings_.clearance;
  for (const auto& p : parked_) {
    const CellSpan span = CellsNear(Eigen::AlignedBox2d(p, p), r);
    for (int y = span.y0; y <= span.y1; ++y) {
      for (int x = span.x0; x <= span.x1; ++x) {
        if ((Centre(x, y) - p).squaredNorm() <= r * r) blocked_[Index(x, y)] = 1;
      }
    }
  }
}

std::optional<Eigen::Vector2d> FloorPlanner::NearestFree(const Eigen::Vector2d& p, double search,
                                                        const std::vector<char>* cells, const Eigen::Vector2d* from,
                                                        const std::function<bool(const Eigen::Vector2d&)>& accept) const {
  auto seen = [&](const Eigen::Vector2d& q) { return (from == nullptr || InSight(*from, q)) && (!accept || accept(q)); };
  if (Free(p) && (cells == nullptr || InCells(*cells, p)) && seen(p)) return p;
  const int cx = static_cast<int>(std::floor((p.x() - origin_.x()) / settings_.cell));
  const int cy = static_cast<int>(std::floor((p.y() - origin_.y()) / settings_.cell));
  const int range = static_cast<int>(std::ceil(search / settings_.cell));
  double best = std::numeric_limits<double>::infinity();
  std::optional<Eigen::Vector2d> out;
  for (int y = std::max(0, cy - range); y <= std::min(ny_ - 1, cy + range); ++y) {
    for (int x = std::max(0, cx - range); x <= std::min(nx_ - 1, cx + range); ++x) {
      const double d = (Centre(x, y) - p).norm();
      if (!blocked_[Index(x, y)] && (cells == nullptr || (*cells)[Index(x, y)]) && d < best && seen(Centre(x, y))) {
        best = d;
        out = Centre(x, y);
      }
    }
  }
  return out;
}

bool FloorPlanner::AnyStandingSpot(const std::vector<char>& cells, const Eigen::Vector2d& target, double reach,
                                   const models::FloorShadow* keep_clear) const {
  const int cx = static_cast<int>(std::floor((target.x() - origin_.x()) / settings_.cell));
  const int cy = static_cast<int>(std::floor((target.y() - origin_.y()) / settings_.cell));
  const int range = static_cast<int>(std::ceil(reach / settings_.cell));
  for (int y = std::max(0, cy - range); y <= std::min(ny_ - 1, cy + range); ++y) {
    for (int x = std::max(0, cx - range); x <= std::min(nx_ - 1, cx + range); ++x) {
      const Eigen::Vector2d c = Centre(x, y);
      if (blocked_[Index(x, y)] || !cells[Index(x, y)] || !CanReach(c, target, reach)) continue;
      if (keep_clear == nullptr || keep_clear->Distance(c) > settings_.radius + settings_.clearance) return true;
    }
  }
  return false;
}

std::vector<char> FloorPlanner::ConnectedCells(const Eigen::Vector2d& from, const models::FloorShadow& extra) const {
  // The floor reached without `extra`, less the cells `extra` blocks (B),
  // when that leaves the rest connected, as it does when the reached cells
  // beside B are connected to each other round B within a few cells of it:
  // a way through B from any reached cell enters and leaves it at such
  // cells. Else (or when the robot stands in B) the whole floor is flooded.
  const double r = settings_.radius + settings_.clearance;
  const CellSpan span = CellsNear(extra.bounds(), r);
  if (!connected_base_.Holds(from, blocked_)) {
    connected_base_ = {from, connected_.Holds(from, blocked_) ? connected_.cells : Flood(from, kNoExtraObstacle), blocked_};
  }
  std::vector<char> out = connected_base_.cells;
  if (span.x0 > span.x1 || span.y0 > span.y1) return out;  // B is empty
  const int sx = std::clamp(CellOf(from.x(), 0), 0, nx_ - 1), sy = std::clamp(CellOf(from.y(), 1), 0, ny_ - 1);
  // the window: B's span and kMargin cells round it
  constexpr int kMargin = 4;
  const int wx0 = std::max(0, span.x0 - kMargin), wx1 = std::min(nx_ - 1, span.x1 + kMargin);
  const int wy0 = std::max(0, span.y0 - kMargin), wy1 = std::min(ny_ - 1, span.y1 + kMargin);
  const int ww = wx1 - wx0 + 1, wh = wy1 - wy0 + 1;
  // per window cell: 0 open, 1 in B, 2 blocked or not reached, 3 flooded
  std::vector<char> state(static_cast<std::size_t>(ww) * wh);
  auto in_window = [&](int x, int y) { return x >= wx0 && x <= wx1 && y >= wy0 && y <= wy1; };
  auto cell = [&](int x, int y) -> char& { return state[static_cast<std::size_t>(y - wy0) * ww + (x - wx0)]; };
  bool any_reached_in_b = false;
  for (int y = wy0; y <= wy1; ++y) {
    for (int x = wx0; x <= wx1; ++x) {
      const int at = Index(x, y);
      char& c = cell(x, y);
      const bool in_b = x >= span.x0 && x <= span.x1 && y >= span.y0 && y <= span.y1 && extra.Distance(Centre(x, y)) <= r;
      c = in_b ? 1 : out[at] ? 0 : 2;
      if (in_b && out[at]) any_reached_in_b = true;
      if (in_b && x == sx && y == sy) return Flood(from, extra);  // it starts in B
    }
  }
  if (!any_reached_in_b) return out;  // B takes nothing from the reached floor
  // the reached cells beside B, flooded round B within the window from the first of them
  auto beside_b = [&](int x, int y) {
    const auto in_b = [&](int qx, int qy) { return in_window(qx, qy) && cell(qx, qy) == 1; };
    return in_b(x - 1, y) || in_b(x + 1, y) || in_b(x, y - 1) || in_b(x, y + 1);
  };
  std::vector<std::pair<int, int>> stack;
  int beside = 0;
  for (int y = wy0; y <= wy1; ++y) {
    for (int x = wx0; x <= wx1; ++x) {
      if (cell(x, y) != 0 || !beside_b(x, y)) continue;
      if (beside++ == 0) stack.push_back({x, y});
    }
  }
  int flooded_beside = 0;
  while (!stack.empty()) {
    const auto [x, y] = stack.back();
    stack.pop_back();
    char& c = cell(x, y);
    if (c != 0) continue;
    c = 3;
    if (beside_b(x, y)) ++flooded_beside;
    for (const auto& [qx, qy] : {std::pair{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}}) {
      if (in_window(qx, qy) && cell(qx, qy) == 0) stack.push_back({qx, qy});
    }
  }
  if (flooded_beside != beside) return Flood(from, extra);  // B may cut the floor: flood it all
  for (int y = span.y0; y <= span.y1; ++y) {
    for (int x = span.x0; x <= span.x1; ++x) {
      if (cell(x, y) == 1) out[Index(x, y)] = 0;
    }
  }
  return out;
}

std::vector<char> FloorPlanner::Flood(const Eigen::Vector2d& from, const models::FloorShadow& extra) const {
  // 0 open, 1 reached, 2 blocked (by the grid, or within reach of `extra`)
  std::vector<char> state(blocked_.size());
  std::transform(blocked_.begin(), blocked_.end(), state.begin(), [](char b) { return static_cast<char>((b != 0) * 2); });
  const double r = settings_.radius + settings_.clearance;
  const CellSpan span = CellsNear(extra.bounds(), r);
  for (int y = span.y0; y <= span.y1; ++y) {
    for (int x = span.x0; x <= span.x1; ++x) {
      if (extra.Distance(Centre(x, y)) <= r) state[Index(x, y)] = 2;
    }
  }
  const int sx = std::clamp(CellOf(from.x(), 0), 0, nx_ - 1);
  const int sy = std::clamp(CellOf(from.y(), 1), 0, ny_ - 1);
  // 4-connected, a row's open stretch at a time: fill it, then seed each
  // open stretch beside it in the rows above and below
  const int n = static_cast<int>(state.size());
  std::vector<int> stack{Index(sx, sy)};
  while (!stack.empty()) {
    const int at = stack.back();
    stack.pop_back();
    if (state[at] != 0) continue;
    const int row = at - at % nx_;
    int lo = at, hi = at;
    while (lo > row && state[lo - 1] == 0) --lo;
    while (hi + 1 < row + nx_ && state[hi + 1] == 0) ++hi;
    std::fill(state.begin() + lo, state.begin() + hi + 1, 1);
    for (const int other : {row - nx_, row + nx_}) {
      if (other < 0 || other >= n) continue;
      bool in_stretch = false;
      for (int q = lo - row + other; q <= hi - row + other; ++q) {
        const bool open = state[q] == 0;
        if (open && !in_stretch) stack.push_back(q);
        in_stretch = open;
      }
    }
  }
  for (char& c : state) c = c == 1 ? 1 : 0;  // the reached cells
  return state;
}

const std::vector<char>& FloorPlanner::ConnectedCellsNow(const Eigen::Vector2d& from) const {
  if (!connected_.Holds(from, blocked_)) {
    connected_ = {from, connected_base_.Holds(from, blocked_) ? connected_base_.cells : Flood(from, kNoExtraObstacle), blocked_};
  }
  return connected_.cells;
}

std::vector<std::vector<Eigen::Vector2d>> FloorPlanner::RegionsOutside(const std::vector<char>& cells) const {
  std::vector<std::vector<Eigen::Vector2d>> regions;
  std::vector<char> seen(blocked_.size(), 0);
  auto open = [&](int i) { return !blocked_[i] && !cells[i] && !seen[i]; };
  for (int start = 0; start < static_cast<int>(blocked_.size()); ++start) {
    if (!open(start)) continue;
    std::vector<Eigen::Vector2d>& region = regions.emplace_back();
    std::vector<int> stack{start};
    seen[start] = 1;
    while (!stack.empty()) {
      const int at = stack.back();
      stack.pop_back();
      const int x = at % nx_, y = at / nx_;
      region.push_back(Centre(x, y));
      const int nbr[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& d : nbr) {
        const int qx = x + d[0], qy = y + d[1];
        if (qx < 0 || qy < 0 || qx >= nx_ || qy >= ny_ || !open(Index(qx, qy))) continue;
        seen[Index(qx, qy)] = 1;
        stack.push_back(Index(qx, qy));
      }
    }
  }
  return regions;
}

Eigen::AlignedBox2d FloorPlanner::CellBounds(const std::vector<char>& cells) const {
  Eigen::AlignedBox2d box;  // empty
  for (int y = 0; y < ny_; ++y) {
    for (int x = 0; x < nx_; ++x) {
      if (cells[Index(x, y)]) box.extend(Centre(x, y));
    }
  }
  return box;
}

std::vector<char> FloorPlanner::CellsWhere(const std::function<bool(const Eigen::Vector2d&)>& keep) const {
  std::vector<char> out(static_cast<std::size_t>(nx_) * ny_, 0);
  for (int y = 0; y < ny_; ++y) {
    for (int x = 0; x < nx_; ++x) out[Index(x, y)] = keep(Centre(x, y)) ? 1 : 0;
  }
  return out;
}

bool FloorPlanner::InCells(const std::vector<char>& cells, const Eigen::Vector2d& p) const {
  const int x = static_cast<int>(std::floor((p.x() - origin_.x()) / settings_.cell));
  const int y = static_cast<int>(std::floor((p.y() - origin_.y()) / settings_.cell));
  if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return false;
  // a robot fills more than one cell: any connected cell within a cell of p counts
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int qx = x + dx, qy = y + dy;
      if (qx >= 0 && qy >= 0 && qx < nx_ && qy < ny_ && cells[Index(qx, qy)]) return true;
    }
  }
  return false;
}

bool FloorPlanner::Free(const Eigen::Vector2d& p) const {
  const int x = static_cast<int>(std::floor((p.x() - origin_.x()) / settings_.cell));
  const int y = static_cast<int>(std::floor((p.y() - origin_.y()) / settings_.cell));
  if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return false;
  return !blocked_[Index(x, y)];
}

bool FloorPlanner::IsGoal(int at, const Eigen::Vector2d& target, double reach, const models::FloorShadow* keep_clear,
                          const std::vector<char>* goal_cells) const {
  const Eigen::Vector2d c = Centre(at % nx_, at / nx_);
  if (!CanReach(c, target, reach)) return false;
  if (goal_cells != nullptr && !(*goal_cells)[at]) return false;
  return keep_clear == nullptr || keep_clear->Distance(c) > settings_.radius + settings_.clearance;
}

double FloorPlanner::DistanceBeyond(int at, const Eigen::Vector2d& target, double reach) const {
  return std::max(0.0, (Centre(at % nx_, at / nx_) - target).norm() - reach);
}

template <class BlockedFn, class GoalFn>
std::vector<int> FloorPlanner::Search(int start, const BlockedFn& blocked, const GoalFn& is_goal,
                                      const Eigen::Vector2d& target, double reach) const {
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_;
  // the cells' costs, heuristics and parents, reused between searches: a
  // cell's are this search's when its stamp is
  if (search_.size() != n) search_.assign(n, {});
  if (flood_.size() != n) flood_.assign(n, 0);
  if (++search_stamp_ == 0) {  // the stamps wrapped round: forget them all
    search_.assign(n, {});
    flood_.assign(n, 0);
    search_stamp_ = 1;
  }
  // a cell of this search: on first sight, cost infinite and its heuristic
  // (the distance left beyond reach) worked out once
  auto cell = [&](int at) -> SearchCell& {
    SearchCell& c = search_[at];
    if (c.stamp != search_stamp_) {
      c = {search_stamp_, std::numeric_limits<double>::infinity(), DistanceBeyond(at, target, reach), -1};
    }
    return c;
  };
  // the open cells by (cost + heuristic, index)
  OpenList<int> open(open_);
  SearchCell& first = cell(start);
  first.cost = 0.0;
  open.push(first.h, start);
  // A search that finds no goal pops every cell it reaches. When the goal
  // cells are shut in a smaller pocket (behind robots, or parts), a flood
  // from them runs out first: once the search has popped kFloodAfter cells,
  // a flood back from the goals (the same steps, taken back; the start
  // counts as open) takes a cell a pop beside it, and its running out
  // without meeting the start ends the search, with the answer it would
  // have given. A flood that meets the start stops; the search goes on.
  constexpr int kFloodAfter = 4096;
  constexpr int kMostGoalCells = 4096;  // more to seed from: no flood
  int popped = 0;
  bool flooding = false;
  std::size_t flooded = 0;  // flood_queue_[flooded..] are yet to take their steps
  auto seed_flood = [&] {
    const CellSpan near = CellsNear(Eigen::AlignedBox2d(target, target), reach);
    if (static_cast<std::int64_t>(near.x1 - near.x0 + 1) * (near.y1 - near.y0 + 1) > kMostGoalCells) return false;
    flood_queue_.clear();
    flooded = 0;
    for (int y = near.y0; y <= near.y1; ++y) {
      for (int x = near.x0; x <= near.x1; ++x) {
        const int at = Index(x, y);
        if (DistanceBeyond(at, target, reach) != 0.0 || !is_goal(at)) continue;
        if (at == start) return false;  // (the search ended at its first pop) never flood from the start
        if (blocked(at)) continue;
        flood_[at] = search_stamp_;
        flood_queue_.push_back(at);
      }
    }
    return true;
  };
  // one cell of the flood takes its steps; met_start once one reaches the start
  bool met_start = false;
  auto flood_step = [&] {
    const int at = flood_queue_[flooded++];
    ForEachStep(at, nx_, ny_, settings_.cell, [&](int q) { return q == start || !blocked(q); }, [&](int q, double) {
      if (q == start) met_start = true;
      if (flood_[q] == search_stamp_) return;
      flood_[q] = search_stamp_;
      flood_queue_.push_back(q);
    });
  };
  int goal = -1;
  while (!open.empty()) {
    const auto top = open.pop();
    const int at = top.second;
    const SearchCell& here = search_[at];
    if (top.first > here.cost + here.h + 1e-12) continue;  // stale
    if (here.h == 0.0 && is_goal(at)) {  // a goal is within reach: its heuristic is 0
      goal = at;
      break;
    }
    if (++popped == kFloodAfter) flooding = seed_flood();
    if (flooding) {
      if (flooded == flood_queue_.size()) break;  // the goals' pocket is all flooded: the start is not in it
      flood_step();
      if (met_start) flooding = false;
    }
    const double base = here.cost;
    ForEachStep(at, nx_, ny_, settings_.cell, [&](int q) { return !blocked(q); }, [&](int q, double step) {
      const double c = base + step;
      SearchCell& next = cell(q);
      if (c < next.cost) {
        next.cost = c;
        next.parent = at;
        open.push(c + next.h, q);
      }
    });
  }
  std::vector<int> cells;
  for (int at = goal; at >= 0; at = search_[at].parent) cells.push_back(at);
  std::reverse(cells.begin(), cells.end());
  return cells;
}

template <class FreeFn>
FloorPath FloorPlanner::Shortcut(const Eigen::Vector2d& from, const std::vector<int>& cells, const FreeFn& free) const {
  std::vector<Eigen::Vector2d> points{from};
  for (int at : cells) points.push_back(Centre(at % nx_, at / nx_));
  // keep a waypoint only where the straight line to the next would leave
  // free cells. The lines from one waypoint are tried longest first, and the
  // next one tried, a cell shorter, mostly meets the obstacle the last one
  // met about as far along: the samples there go first (a line is free when
  // every sample is, whatever the order they are asked in).
  double blocked_at = -1.0;  // m along the last line refused, or -1
  auto line_free = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double length = (b - a).norm();
    const int samples = std::max(1, static_cast<int>(std::ceil(length / (0.25 * settings_.cell))));
    const auto free_at = [&](int k) {
      if (free(a + (b - a) * (static_cast<double>(k) / samples))) return true;
      blocked_at = length * k / samples;
      return false;
    };
    if (blocked_at >= 0.0 && length > 0.0) {
      constexpr int kNear = 4;  // samples each side of where the last line was refused
      const int at = std::clamp(static_cast<int>(std::lround(blocked_at / length * samples)), 0, samples);
      for (int k = std::max(0, at - kNear); k <= std::min(samples, at + kNear); ++k) {
        if (!free_at(k)) return false;
      }
    }
    for (int k = 0; k <= samples; ++k) {
      if (!free_at(k)) return false;
    }
    return true;
  };
  FloorPath path;
  path.points.push_back(points.front());
  std::size_t i = 0;
  while (i + 1 < points.size()) {
    blocked_at = -1.0;
    std::size_t j = points.size() - 1;
    while (j > i + 1 && !line_free(points[i], points[j])) --j;
    path.points.push_back(points[j]);
    i = j;
  }
  for (std::size_t k = 1; k < path.points.size(); ++k) path.length += (path.points[k] - path.points[k - 1]).norm();
  return path;
}

std::optional<int> FloorPlanner::StartCell(const Eigen::Vector2d& from) const {
  int sx = std::clamp(CellOf(from.x(), 0), 0, nx_ - 1), sy = std::clamp(CellOf(from.y(), 1), 0, ny_ - 1);
  if (blocked_[Index(sx, sy)]) {
    // the robot stands where its footprint (with a load, say) does not quite
    // fit: it may shuffle a few centimetres to the nearest free cell, no more
    constexpr double kShuffle = 0.1;  // m
    const auto start = NearestFree(from, kShuffle);
    if (!start) return std::nullopt;
    sx = std::clamp(CellOf(start->x(), 0), 0, nx_ - 1);
    sy = std::clamp(CellOf(start->y(), 1), 0, ny_ - 1);
  }
  return Index(sx, sy);
}

std::vector<int> FloorPlanner::PlanCells(const Eigen::Vector2d& from, const Eigen::Vector2d& target, double reach,
                                         const models::FloorShadow* keep_clear,
                                         const std::vector<char>* goal_cells) const {
  const std::optional<int> start = StartCell(from);
  if (!start) return {};
  return Search(
      *start, [&](int q) { return blocked_[q] != 0; },
      [&](int at) { return IsGoal(at, target, reach, keep_clear, goal_cells); }, target, reach);
}

FloorPlanner::KnownPlan FloorPlanner::Query(int kind, const Eigen::Vector2d& from, const Eigen::Vector2d& target,
                                            double reach, const Eigen::Vector2d& load, double heading,
                                            const models::FloorShadow* keep_clear,
                                            const std::vector<char>* goal_cells) const {
  KnownPlan q;
  q.numbers = {static_cast<double>(kind), from.x(), from.y(), target.x(), target.y(), reach, load.x(), load.y(), heading};
  if (keep_clear == nullptr) {
    q.numbers.push_back(-1.0);
  } else {
    q.numbers.insert(q.numbers.end(), {static_cast<double>(keep_clear->vertices().size()), keep_clear->aligned() ? 1.0 : 0.0});
    for (const Eigen::Vector2d& v : keep_clear->vertices()) q.numbers.insert(q.numbers.end(), {v.x(), v.y()});
  }
  for (const Eigen::Vector2d& r : parked_) q.numbers.insert(q.numbers.end(), {r.x(), r.y()});
  if (kind == 1) {  // a carried load keeps clear of the held ones
    for (const HeldLoad& o : parked_loads_) q.numbers.insert(q.numbers.end(), {o.at.x(), o.at.y(), o.heading, o.extent.x(), o.extent.y()});
  }
  // FNV-1a over the numbers' bits (compared bit for bit, as the hash reads them)
  std::uint64_t h = 1469598103934665603ull;
  for (const double x : q.numbers) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    h = (h ^ bits) * 1099511628211ull;
  }
  q.hash = h ^ static_cast<std::uint64_t>(goal_cells != nullptr);
  return q;
}

const FloorPlanner::KnownPlan* FloorPlanner::Known(const KnownPlan& q, const std::vector<char>* goal_cells) const {
  for (const KnownPlan& k : known_) {
    if (k.hash == q.hash && k.numbers.size() == q.numbers.size() &&
        std::memcmp(k.numbers.data(), q.numbers.data(), q.numbers.size() * sizeof(double)) == 0 &&
        (k.goals != nullptr) == (goal_cells != nullptr) && *k.placed == placed_ &&
        (goal_cells == nullptr || *k.goals == *goal_cells)) {
      return &k;
    }
  }
  return nullptr;
}

const std::optional<FloorPath>& FloorPlanner::Remember(KnownPlan q, const std::vector<char>* goal_cells,
                                                       std::optional<FloorPath> path) const {
  // plans asked in a row mostly share the placed parts and goal cells: one copy for them
  const KnownPlan* last = known_.empty() ? nullptr : &known_[(known_next_ + known_.size() - 1) % known_.size()];
  q.placed = last != nullptr && *last->placed == placed_ ? last->placed : std::make_shared<const std::vector<char>>(placed_);
  if (goal_cells != nullptr) {
    q.goals = last != nullptr && last->goals != nullptr && *last->goals == *goal_cells
                  ? last->goals
                  : std::make_shared<const std::vector<char>>(*goal_cells);
  }
  q.path = std::move(path);
  if (known_.size() < kKnownPlans) {
    known_.push_back(std::move(q));
    return known_.back().path;
  }
  KnownPlan& slot = known_[known_next_];
  known_next_ = (known_next_ + 1) % kKnownPlans;
  slot = std::move(q);
  return slot.path;
}

std::optional<FloorPath> FloorPlanner::Plan(const Eigen::Vector2d& from, const Eigen::Vector2d& target,
                                            double reach, const models::FloorShadow* keep_clear,
                                            const std::vector<char>* goal_cells) const {
  KnownPlan query = Query(0, from, target, reach, Eigen::Vector2d::Zero(), 0.0, keep_clear, goal_cells);
  if (const KnownPlan* known = Known(query, goal_cells)) return known->path;
  const std::vector<int> cells = PlanCells(from, target, reach, keep_clear, goal_cells);
  if (cells.empty()) return Remember(std::move(query), goal_cells, std::nullopt);
  return Shortcut(from, cells, [&](const Eigen::Vector2d& p) { return Free(p); });  // quickly found again
}

bool FloorPlanner::Reachable(const Eigen::Vector2d& from, const Eigen::Vector2d& target, double reach) const {
  const std::optional<int> start = StartCell(from);
  if (!start) return false;
  // the search finds a way iff a goal cell is connected to the start (a
  // diagonal step needs both sides it passes free: 4-connected regions): the
  // target's own cell, when it is a goal, is asked of the cells connected to
  // it, kept while the floor stays; else the search decides
  const int tx = CellOf(target.x(), 0), ty = CellOf(target.y(), 1);
  if (tx >= 0 && ty >= 0 && tx < nx_ && ty < ny_ && IsGoal(Index(tx, ty), target, reach, nullptr, nullptr) &&
      ConnectedCellsNow(target)[*start]) {
    return true;
  }
  return !PlanCells(from, target, reach, nullptr, nullptr).empty();
}

bool FloorPlanner::LoadCellTouched(const Eigen::Vector2d& offset, const Eigen::Vector2d& heading,
                                   const Eigen::Vector2d& load, double grow) const {
  // the cell (its centre at `offset` from the robot) meets the load when its
  // centre is within half a cell diagonal of the load's rectangle; an
  // obstacle in that cell is then within the grid's clearance of the centre
  const Eigen::AlignedBox2d rect(-0.5 * load, 0.5 * load);
  return BoxDistance(rect, IntoLoadFrame(offset, heading)) <= std::sqrt(0.5) * settings_.cell + grow;
}

bool FloorPlanner::LoadParkedClear(const Eigen::Vector2d& p, double heading, const Eigen::Vector2d& load) const {
  return (parked_.empty() && parked_loads_.empty()) || LoadParkedClear(p, HeadingOf(heading), load);
}

bool FloorPlanner::LoadParkedClear(const Eigen::Vector2d& p, const Eigen::Vector2d& heading,
                                   const Eigen::Vector2d& load) const {
  const Eigen::AlignedBox2d rect(-0.5 * load, 0.5 * load);
  const double d = world_->robots.radius + settings_.clearance;
  // a robot farther than the load's half diagonal and d is clear of it at
  // any heading (1 nm spare for rounding): the turned test only for the near ones
  const double far = 0.5 * load.norm() + d + 1e-9;
  const bool bodies = std::all_of(parked_.begin(), parked_.end(), [&](const Eigen::Vector2d& q) {
    return (q - p).squaredNorm() > far * far || BoxDistance(rect, IntoLoadFrame(q - p, heading)) > d;
  });
  // and the loads they hold
  return bodies && std::all_of(parked_loads_.begin(), parked_loads_.end(), [&](const HeldLoad& o) {
           return LoadsGap(p, heading, load, o, o.gap) >= o.gap;
         });
}

bool FloorPlanner::HeldLoadsClear(const Eigen::Vector2d& p, double radius) const {
  return std::all_of(parked_loads_.begin(), parked_loads_.end(),
                     [&](const HeldLoad& o) { return DiscGap(p, radius, o, o.disc_gap) >= o.disc_gap; });
}

void FloorPlanner::SetParkedLoads(std::vector<HeldLoad> loads, const Eigen::Vector2d& from, double heading,
                                  const Eigen::Vector2d& load, bool parting) {
  parked_loads_.clear();
  if (!(load.array() > 0.0).all()) return;  // an empty robot passes under them all
  // kept the clearance from each, or what it keeps now when that is less
  // (a hair less: it may part, not come closer)
  constexpr double kHair = 1e-3;
  const double enclosing = EnclosingRadius(settings_.radius, load);
  const Eigen::Vector2d u = HeadingOf(heading);
  // where it stands, and the centre of its cell, where the searches set off
  const int x = CellOf(from.x(), 0), y = CellOf(from.y(), 1);
  const Eigen::Vector2d centre = x >= 0 && y >= 0 && x < nx_ && y < ny_ ? Centre(x, y) : from;
  for (HeldLoad& o : loads) {
    o.u = HeadingOf(o.heading);
    const double gap = std::min(LoadsGap(from, u, load, o, settings_.clearance), LoadsGap(centre, u, load, o, settings_.clearance));
    const double disc = std::min(DiscGap(from, enclosing, o, settings_.clearance), DiscGap(centre, enclosing, o, settings_.clearance));
    o.gap = parting ? std::min(settings_.clearance, gap - kHair) : settings_.clearance;
    o.disc_gap = parting ? std::min(settings_.clearance, disc - kHair) : settings_.clearance;
    parked_loads_.push_back(o);
  }
}

bool FloorPlanner::FreeCarrying(const Eigen::Vector2d& p, double heading, const Eigen::Vector2d& load,
                                double grow, bool load_among_robots) const {
  if (!Free(p)) return false;
  if (EnclosingRadius(settings_.radius, load) <= settings_.radius) return true;
  const StaticLayer& layer = Layer(0.0);
  const std::vector<char>& raw = layer.grid;
  const double reach = 0.5 * load.norm() + settings_.cell + grow;
  const int x0 = CellOf(p.x() - reach, 0), x1 = CellOf(p.x() + reach, 0);
  const int y0 = CellOf(p.y() - reach, 1), y1 = CellOf(p.y() + reach, 1);
  // no obstacle near: nothing for the load to meet but the parked robots
  const bool inside = x0 >= 0 && y0 >= 0 && x1 < nx_ && y1 < ny_;
  if (inside && !AnyObstacle(layer, x0, x1, y0, y1)) return !load_among_robots || LoadParkedClear(p, heading, load);
  const Eigen::Vector2d h = HeadingOf(heading);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      // a free cell, or one off the grid (it covers every wall and part with
      // a metre to spare: nothing stands beyond it): nothing for the load to meet
      const bool outside = x < 0 || y < 0 || x >= nx_ || y >= ny_;
      if (outside || !raw[Index(x, y)]) continue;
      const Eigen::Vector2d c = origin_ + settings_.cell * Eigen::Vector2d(x + 0.5, y + 0.5);
      if (LoadCellTouched(c - p, h, load, grow)) return false;
    }
  }
  return !load_among_robots || LoadParkedClear(p, heading, load);
}

bool FloorPlanner::FreeCarryingAmongRobots(const Eigen::Vector2d& p, double heading, const Eigen::Vector2d& load,
                                           bool load_among_robots) const {
  if (!Free(p)) return false;
  return EnclosingRadius(settings_.radius, load) <= settings_.radius || !load_among_robots ||
         LoadParkedClear(p, heading, load);
}

bool FloorPlanner::SweepClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double heading,
                              const Eigen::Vector2d& load) const {
  // FreeCarrying's cell test (LoadCellTouched): an obstacle cell meets the
  // load when its centre is within half a cell diagonal of the load's
  // rectangle, so within the rectangle grown by that much on each side (1 nm
  // more for rounding). Swept from a to b, that rectangle covers a convex
  // polygon whose sides face the load's two axes and the normal of the move:
  // n . (c - a) <= support(n) for those six directions n. Each grid row's
  // stretch of it is asked of the summed-area table of the obstacles; cells
  // off the grid hold nothing, as in FreeCarrying.
  const StaticLayer& layer = Layer(0.0);
  const Eigen::Vector2d u = HeadingOf(heading), v(-u.y(), u.x());
  const Eigen::Vector2d half = 0.5 * load + Eigen::Vector2d::Constant(std::sqrt(0.5) * settings_.cell + 1e-9);
  const Eigen::Vector2d d = b - a;
  std::array<Eigen::Vector2d, 6> normals{u, -u, v, -v, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  std::size_t count = 4;
  if (d.norm() > 0.0) {
    const Eigen::Vector2d w = Eigen::Vector2d(-d.y(), d.x()) / d.norm();
    normals[count++] = w;
    normals[count++] = -w;
  }
  std::array<double, 6> bound{};  // n . c <= bound for a centre c of the polygon
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Vector2d& n = normals[k];
    bound[k] = n.dot(a) + half.x() * std::abs(n.dot(u)) + half.y() * std::abs(n.dot(v)) + std::max(0.0, n.dot(d));
  }
  // the cells whose centre lies in [lo, hi] along an axis, clamped to the grid
  const auto cells = [&](double lo, double hi, int axis, int size) {
    const double first = std::ceil((lo - origin_[axis]) / settings_.cell - 0.5);
    const double last = std::floor((hi - origin_[axis]) / settings_.cell - 0.5);
    return std::pair{static_cast<int>(std::clamp(first, 0.0, static_cast<double>(size))),
                     static_cast<int>(std::clamp(last, -1.0, static_cast<double>(size - 1)))};
  };
  const double reach_y = half.x() * std::abs(u.y()) + half.y() * std::abs(v.y());
  const auto [y0, y1] = cells(std::min(a.y(), b.y()) - reach_y, std::max(a.y(), b.y()) + reach_y, 1, ny_);
  for (int y = y0; y <= y1; ++y) {
    const double yc = origin_.y() + (y + 0.5) * settings_.cell;
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < count; ++k) {
      const Eigen::Vector2d& n = normals[k];
      const double rest = bound[k] - n.y() * yc;  // n.x * x <= rest
      if (n.x() > 1e-12) {
        hi = std::min(hi, rest / n.x());
      } else if (n.x() < -1e-12) {
        lo = std::max(lo, rest / n.x());
      } else if (rest < -1e-9) {
        lo = hi + 1.0;  // a side along the row that the row's centres lie beyond
      }
    }
    if (!(lo <= hi)) continue;
    const auto [x0, x1] = cells(lo, hi, 0, nx_);
    if (x0 <= x1 && AnyObstacle(layer, x0, x1, y, y)) return false;
  }
  return true;
}

bool FloorPlanner::MoveClearExactly(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double heading,
                                    const Eigen::Vector2d& load, double margin) const {
  const Eigen::Vector2d u = HeadingOf(heading), v(-u.y(), u.x()), d = b - a;
  // the load's corners at both ends: their hull is the swept rectangle
  std::array<Eigen::Vector2d, 8> corners;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d c = ((k & 1) ? 0.5 : -0.5) * load.x() * u + ((k & 2) ? 0.5 : -0.5) * load.y() * v;
    corners[k] = a + c;
    corners[k + 4] = b + c;
  }
  std::array<Eigen::Vector2d, 3> load_axes{u, v, Eigen::Vector2d(-d.y(), d.x())};
  const std::size_t load_axis_count = d.squaredNorm() > 0.0 ? 3 : 2;
  const double reach = 0.5 * load.norm() + d.norm() + margin;
  Eigen::AlignedBox2d near(a, a);
  near.extend(b);
  near.min() -= Eigen::Vector2d::Constant(std::max(reach, settings_.radius + margin));
  near.max() += Eigen::Vector2d::Constant(std::max(reach, settings_.radius + margin));
  auto clear_of = [&](const models::FloorShadow& shadow) {
    if (!near.intersects(shadow.bounds())) return true;
    const std::span<const Eigen::Vector2d> poly = shadow.vertices();
    // the body: its disc swept along a-b is apart by more than the margin
    double body = shadow.SegmentCrosses(a, b) ? 0.0 : std::min(shadow.Distance(a), shadow.Distance(b));
    for (const Eigen::Vector2d& q : poly) {
      const double t = d.squaredNorm() > 0.0 ? std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
      body = std::min(body, (q - (a + t * d)).norm());
    }
    if (body <= settings_.radius + margin) return false;
    if (EnclosingRadius(settings_.radius, load) <= settings_.radius) return true;
    // the load: some axis (the swept rectangle's sides, the shadow's) parts them by more than the margin
    auto apart_along = [&](Eigen::Vector2d n) {
      if (n.squaredNorm() == 0.0) return false;
      n.normalize();
      constexpr double kInf = std::numeric_limits<double>::infinity();
      double lo = kInf, hi = -kInf, plo = kInf, phi = -kInf;
      for (const Eigen::Vector2d& c : corners) {
        lo = std::min(lo, n.dot(c));
        hi = std::max(hi, n.dot(c));
      }
      for (const Eigen::Vector2d& q : poly) {
        plo = std::min(plo, n.dot(q));
        phi = std::max(phi, n.dot(q));
      }
      return plo - hi > margin || lo - phi > margin;
    };
    for (std::size_t k = 0; k < load_axis_count; ++k) {
      if (apart_along(load_axes[k])) return true;
    }
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Eigen::Vector2d e = poly[(k + 1) % poly.size()] - poly[k];
      if (apart_along(Eigen::Vector2d(-e.y(), e.x()))) return true;
    }
    return false;
  };
  if (!std::all_of(walls_.begin(), walls_.end(), clear_of)) return false;
  for (std::size_t w = 0; w < placed_.size(); ++w) {
    if (!placed_[w] || !InTheWayOfRobots(bounds_[w]) || !near.intersects(models::Footprint(bounds_[w]))) continue;
    if (!clear_of(models::PartShadow(*world_->blueprint, static_cast<PartIndex>(w)))) return false;
  }
  return true;
}

bool FloorPlanner::FreeCarryingAtSomeHeading(const Eigen::Vector2d& p, const Eigen::Vector2d& load) const {
  for (int k = 0; k < kHeadings; ++k) {
    if (FreeCarrying(p, k * M_PI / kHeadings, load)) return true;
  }
  return false;
}

std::optional<FloorPath> FloorPlanner::PlanCarrying(const Eigen::Vector2d& from, double heading,
                                                    const Eigen::Vector2d& load, const Eigen::Vector2d& target,
                                                    double reach, const models::FloorShadow* keep_clear,
                                                    const std::vector<char>* goal_cells) const {
  const double enclosing = EnclosingRadius(settings_.radius, load);
  if (enclosing <= settings_.radius) return Plan(from, target, reach, keep_clear, goal_cells);
  KnownPlan query = Query(1, from, target, reach, load, heading, keep_clear, goal_cells);
  if (const KnownPlan* known = Known(query, goal_cells)) return known->path;
  bool lattice = false;
  std::optional<FloorPath> path = PlanCarryingOnce(from, heading, load, target, reach, keep_clear, goal_cells, &lattice);
  if (path && !lattice) return path;  // the disc's way: quickly found again
  return Remember(std::move(query), goal_cells, std::move(path));
}

std::optional<FloorPath> FloorPlanner::PlanCarryingOnce(const Eigen::Vector2d& from, double heading,
                                                        const Eigen::Vector2d& load, const Eigen::Vector2d& target,
                                                        double reach, const models::FloorShadow* keep_clear,
                                                        const std::vector<char>* goal_cells, bool* lattice) const {
  const double enclosing = EnclosingRadius(settings_.radius, load);
  // as a disc that holds the load at any heading
  const std::vector<char>& grid = StaticGrid(enclosing);
  // the robots' tests once a cell a plan: the search asks a cell again from each of its neighbours
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_;
  if (disc_memo_.size() != n || disc_stamp_ == (std::numeric_limits<std::uint32_t>::max() >> 1)) {
    disc_memo_.assign(n, 0);
    disc_stamp_ = 0;
  }
  const std::uint32_t stamp = ++disc_stamp_ << 1;
  auto blocked = [&](int q) {
    if (grid[q] || blocked_[q]) return true;
    std::uint32_t& memo = disc_memo_[static_cast<std::size_t>(q)];
    if ((memo & ~1u) != stamp) {
      const Eigen::Vector2d c = Centre(q % nx_, q / nx_);
      memo = stamp | (ParkedClear(c, enclosing) && HeldLoadsClear(c, enclosing) ? 0u : 1u);
    }
    return (memo & 1u) != 0;
  };
  auto free = [&](const Eigen::Vector2d& p) {
    const int x = CellOf(p.x(), 0), y = CellOf(p.y(), 1);
    return x >= 0 && y >= 0 && x < nx_ && y < ny_ && !blocked(Index(x, y));
  };
  if (free(from)) {
    const std::vector<int> cells = Search(
        Index(CellOf(from.x(), 0), CellOf(from.y(), 1)), blocked,
        [&](int at) { return IsGoal(at, target, reach, keep_clear, goal_cells); }, target, reach);
    if (!cells.empty()) {
      FloorPath path = Shortcut(from, cells, free);
      path.headings.assign(path.points.size(), heading);
      return path;
    }
  }
  // no way for its body alone: none with the load either
  if (PlanCells(from, target, reach, keep_clear, goal_cells).empty()) return std::nullopt;
  *lattice = true;
  return PlanLattice(from, heading, load, target, reach, keep_clear, goal_cells);
}

template <class FreeFn>
bool FloorPlanner::AnyFreeGoalState(const Eigen::Vector2d& target, double reach, const models::FloorShadow* keep_clear,
                                    const std::vector<char>* goal_cells, const FreeFn& free_state) const {
  // the goal cells lie within reach of the target (IsGoal)
  const CellSpan near = CellsNear(Eigen::AlignedBox2d(target, target), reach);
  for (int y = near.y0; y <= near.y1; ++y) {
    for (int x = near.x0; x <= near.x1; ++x) {
      const int at = Index(x, y);
      if (!IsGoal(at, target, reach, keep_clear, goal_cells)) continue;
      for (int k = 0; k < kHeadings; ++k) {
        if (free_state(at, k)) return true;
      }
    }
  }
  return false;
}

std::optional<FloorPath> FloorPlanner::PlanLattice(const Eigen::Vector2d& from, double heading,
                                                   const Eigen::Vector2d& load, const Eigen::Vector2d& target,
                                                   double reach, const models::FloorShadow* keep_clear,
                                                   const std::vector<char>* goal_cells) const {
  constexpr int K = kHeadings;
  const double step = M_PI / K;
  // fine headings: S between two lattice headings, so that the load's far
  // corner moves at most half a cell from one to the next
  const int S = std::max(1, static_cast<int>(std::ceil(step * 0.5 * load.norm() / (0.5 * settings_.cell))));
  // per fine heading, the cells (offsets from the robot's) its load meets:
  // at the lattice's headings as FreeCarrying finds them, and during a turn
  // grown by how far the load moves between two fine headings' halfway
  // (its far corner a quarter cell), so that the samples of a turn cover
  // the whole of it
  const StaticLayer& raw_layer = Layer(0.0);  // obstacles grown by the clearance only
  const std::vector<char>& raw = raw_layer.grid;
  const double turn_grow = 0.25 * settings_.cell;
  const int span = static_cast<int>(std::ceil((0.5 * load.norm() + settings_.cell + turn_grow) / settings_.cell));
  std::vector<Eigen::Vector2d> fine(static_cast<std::size_t>(K * S));  // the fine headings' (cos, sin)
  std::array<Eigen::Vector2d, K> lattice_headings;                      // and the lattice's
  for (int k = 0; k < K; ++k) lattice_headings[k] = HeadingOf(k * step);
  for (int j = 0; j < K * S; ++j) fine[j] = HeadingOf(j * step / S);
  auto stamps_for = [&](double grow) {
    LoadStamps out{std::vector<std::vector<std::pair<int, int>>>(static_cast<std::size_t>(K * S)),
                   std::vector<CellSpan>(static_cast<std::size_t>(K * S), {0, -1, 0, -1})};
    for (int j = 0; j < K * S; ++j) {
      CellSpan& b = out.bounds[j];
      for (int dy = -span; dy <= span; ++dy) {
        for (int dx = -span; dx <= span; ++dx) {
          if (!LoadCellTouched(settings_.cell * Eigen::Vector2d(dx, dy), fine[j], load, grow)) continue;
          if (out.cells[j].empty()) b = {dx, dx, dy, dy};
          b = {std::min(b.x0, dx), std::max(b.x1, dx), std::min(b.y0, dy), std::max(b.y1, dy)};
          out.cells[j].push_back({dx, dy});
        }
      }
    }
    return out;
  };
  const std::size_t states = static_cast<std::size_t>(nx_) * ny_ * K;
  auto cached = std::find_if(lattice_static_.begin(), lattice_static_.end(),
                             [&](const LatticeLoad& entry) { return entry.load == load; });
  if (cached == lattice_static_.end()) {
    // a few loads at a time (a byte per state each): the one used longest ago goes first
    constexpr std::size_t kLoadsKept = 8;
    if (lattice_static_.size() >= kLoadsKept) lattice_static_.erase(lattice_static_.begin());
    cached = lattice_static_.insert(lattice_static_.end(),
                                    {load, stamps_for(0.0), stamps_for(turn_grow), std::vector<std::uint8_t>(states, 0)});
  } else if (cached + 1 != lattice_static_.end()) {
    std::rotate(cached, cached + 1, lattice_static_.end());  // the most recent last
    cached = lattice_static_.end() - 1;
  }
  std::vector<std::uint8_t>& flags = cached->flags;
  const LoadStamps& at_rest = cached->at_rest;
  const LoadStamps& turning = cached->turning;
  // whether the load at cell `at` is clear of walls and placed parts at fine
  // heading j: at once when no obstacle stands in the box round its cells
  // (on the grid: nothing stands off it), else cell by cell
  const std::vector<char>& body = StaticGrid(settings_.radius);
  auto clear = [&](int at, int j, const LoadStamps& stamps) {
    if (body[at]) return false;
    j = ((j % (K * S)) + K * S) % (K * S);
    const int x = at % nx_, y = at / nx_;
    const CellSpan& b = stamps.bounds[j];
    const int x0 = std::max(0, x + b.x0), x1 = std::min(nx_ - 1, x + b.x1);
    const int y0 = std::max(0, y + b.y0), y1 = std::min(ny_ - 1, y + b.y1);
    if (x0 > x1 || y0 > y1 || !AnyObstacle(raw_layer, x0, x1, y0, y1)) return true;
    for (const auto& [dx, dy] : stamps.cells[j]) {
      const int qx = x + dx, qy = y + dy;
      const bool outside = qx < 0 || qy < 0 || qx >= nx_ || qy >= ny_;  // nothing stands off the grid
      if (!outside && raw[Index(qx, qy)]) return false;
    }
    return true;
  };
  enum : std::uint8_t { kTested = 1, kFree = 2, kTurnTested = 4, kTurnFree = 8 };
  auto static_free = [&](int at, int k) {
    std::uint8_t& f = flags[static_cast<std::size_t>(at) * K + k];
    if (!(f & kTested)) f = static_cast<std::uint8_t>(f | kTested | (clear(at, k * S, at_rest) ? kFree : 0));
    return (f & kFree) != 0;
  };
  if (lattice_.size() != states) lattice_.assign(states, {});
  if (lattice_h_.size() != static_cast<std::size_t>(nx_) * ny_) lattice_h_.assign(static_cast<std::size_t>(nx_) * ny_, {});
  // a new stamp: every state and heuristic of the last search is stale
  auto new_search = [&] {
    if (++lattice_stamp_ == 0) {
      std::fill(lattice_.begin(), lattice_.end(), LatticeState{});
      std::fill(lattice_h_.begin(), lattice_h_.end(), std::pair<std::uint32_t, double>{});
      lattice_stamp_ = 1;
    }
  };
  new_search();
  auto state = [&](std::int64_t s) -> LatticeState& {
    LatticeState& st = lattice_[static_cast<std::size_t>(s)];
    if (st.stamp != lattice_stamp_) st = {lattice_stamp_, std::numeric_limits<float>::infinity(), -1};
    return st;
  };
  // the robots: parked ones stand in the way of the body and the load (they
  // stand still while a plan is made: each state is tested once a plan)
  auto free_state = [&](int at, int k) {
    LatticeState& st = state(static_cast<std::int64_t>(at) * K + k);
    if (st.free == 0) {
      st.free = static_free(at, k) && !blocked_[at] && LoadParkedClear(Centre(at % nx_, at / nx_), lattice_headings[k], load) ? 1 : 2;
    }
    return st.free == 1;
  };
  // a turn of one lattice step at cell `at`, from k towards k + dk
  auto turn_free = [&](int at, int k, int dk) {
    const int lower = dk > 0 ? k : (k + K - 1) % K;  // the turn from `lower` to lower + 1
    std::uint8_t& f = flags[static_cast<std::size_t>(at) * K + lower];
    if (!(f & kTurnTested)) {
      bool ok = true;
      for (int m = 0; m <= S && ok; ++m) ok = clear(at, lower * S + m, turning);
      f = static_cast<std::uint8_t>(f | kTurnTested | (ok ? kTurnFree : 0));
    }
    if (!(f & kTurnFree) || !free_state(at, (k + dk + K) % K)) return false;
    if (parked_.empty() && parked_loads_.empty()) return true;
    LatticeState& st = state(static_cast<std::int64_t>(at) * K + lower);
    if (st.turn == 0) {
      const Eigen::Vector2d c = Centre(at % nx_, at / nx_);
      bool ok = true;
      for (int m = 1; m < S && ok; ++m) ok = LoadParkedClear(c, fine[lower * S + m], load);
      st.turn = ok ? 1 : 2;
    }
    return st.turn == 1;
  };
  const double turn_cost = step * world_->robots.speed / (world_->robots.turn_rate * M_PI / 180.0);  // m of driving
  int sx = CellOf(from.x(), 0), sy = CellOf(from.y(), 1);
  if (sx < 0 || sy < 0 || sx >= nx_ || sy >= ny_) return std::nullopt;
  if (blocked_[Index(sx, sy)]) {
    // as in Plan: it may shuffle a few centimetres to the nearest free cell
    constexpr double kShuffle = 0.1;  // m
    const auto start = NearestFree(from, kShuffle);
    if (!start) return std::nullopt;
    sx = CellOf(start->x(), 0);
    sy = CellOf(start->y(), 1);
  }
  // the heuristic by cell (the same at every heading): worked out once a search
  auto heuristic = [&](std::int64_t s) {
    const int at = static_cast<int>(s / K);
    auto& [stamp, h] = lattice_h_[static_cast<std::size_t>(at)];
    if (stamp != lattice_stamp_) {
      stamp = lattice_stamp_;
      h = DistanceBeyond(at, target, reach);
    }
    return h;
  };
  // The moves of a path: the straight move from one pose to the other,
  // turning evenly on the way, meets nothing, for sure. Its samples lie a
  // quarter cell apart (the load's far corner moves no more from one to the
  // next), and each is tested with the load grown by half that, so that
  // together they cover the whole move. A move without a turn whose sweep
  // meets no wall or placed part (SweepClear, which covers it whole) asks
  // each sample only the robot's cell and the parked robots.
  const double spacing = 0.25 * settings_.cell;
  auto move_free = [&](const std::pair<Eigen::Vector2d, double>& a, const std::pair<Eigen::Vector2d, double>& b,
                       bool load_among_robots = true) {
    const double turn = LoadTurn(a.second, b.second);
    const double sweep = (b.first - a.first).norm() + std::abs(turn) * 0.5 * load.norm();
    const int n = std::max(1, static_cast<int>(std::ceil(sweep / spacing)));
    const bool swept_clear = turn == 0.0 && SweepClear(a.first, b.first, a.second, load);
    for (int m = 0; m <= n; ++m) {
      const double t = static_cast<double>(m) / n;
      const Eigen::Vector2d p = a.first + t * (b.first - a.first);
      if (swept_clear ? !FreeCarryingAmongRobots(p, a.second, load, load_among_robots)
                      : !FreeCarrying(p, a.second + t * turn, load, 0.5 * spacing, load_among_robots)) {
        return false;
      }
    }
    return true;
  };
  // no goal cell where the load stands free at some lattice heading: no way
  // (every state the search reaches is free), found without the search
  if (!AnyFreeGoalState(target, reach, keep_clear, goal_cells, [&](int at, int k) { return free_state(at, k); })) {
    return std::nullopt;
  }
  // The start: on to a cell's centre at its own heading, its own cell's or,
  // when that move is not surely free, the nearest of the cells up to two
  // away whose is (by the grid, or exactly where the grid cannot tell); then the
  // lattice headings it turns to in place there with its load meeting
  // nothing on the way; the others, turning from there as the search does.
  // A load that surely moves to no such centre (it stands hemmed in within
  // the grid's clearance of walls or parts, one put down beside it since)
  // moves to its own cell's and turns to any heading free there: the
  // engine's sweep of those first moves decides. A robot that came up beside it since may
  // stand under its load, or nearer it than the clearance kept from robots
  // (loads pass over robots): then the first moves keep the load clear of
  // the walls and placed parts only, and the body clear of everything.
  const bool start_among_robots = LoadParkedClear(from, heading, load);
  int start_cell = Index(sx, sy);
  bool start_clear = false;
  {
    // the cells two or fewer from its own: a load the grid cannot vouch
    // for backs off a cell or two to where it can
    constexpr int kRing = 2;
    std::array<std::pair<double, int>, (2 * kRing + 1) * (2 * kRing + 1)> round{};
    std::size_t count = 0;
    for (int dy = -kRing; dy <= kRing; ++dy) {
      for (int dx = -kRing; dx <= kRing; ++dx) {
        const int x = sx + dx, y = sy + dy;
        if (x < 0 || y < 0 || x >= nx_ || y >= ny_ || blocked_[Index(x, y)]) continue;
        round[count++] = {(dx == 0 && dy == 0) ? -1.0 : (Centre(x, y) - from).squaredNorm(), Index(x, y)};
      }
    }
    std::sort(round.begin(), round.begin() + static_cast<std::ptrdiff_t>(count));
    // the grid's test of the move, or, for a load closer to something than
    // the grid tells, the exact one of the shapes it perceives, on to where
    // the grid's tests of the next moves hold
    constexpr double kExactMargin = 0.002;  // m: more than the engine's collision margins
    for (std::size_t c = 0; c < count && !start_clear; ++c) {
      const int at = round[c].second;
      const Eigen::Vector2d centre = Centre(at % nx_, at / nx_);
      // the robots, at samples a quarter cell apart (they keep more
      // clearance than that from the body and the load)
      auto among_robots = [&] {
        const int n = std::max(1, static_cast<int>(std::ceil((centre - from).norm() / spacing)));
        for (int m = 0; m <= n; ++m) {
          const Eigen::Vector2d p = from + (centre - from) * (static_cast<double>(m) / n);
          if (!ParkedClear(p, settings_.radius) || (start_among_robots && !LoadParkedClear(p, heading, load))) return false;
        }
        return true;
      };
      if (move_free({from, heading}, {centre, heading}, start_among_robots) ||
          (FreeCarrying(centre, heading, load, 0.5 * spacing, start_among_robots) && among_robots() &&
           MoveClearExactly(from, centre, heading, load, kExactMargin))) {
        start_cell = at;
        start_clear = true;
      }
    }
  }
  const Eigen::Vector2d start_centre = Centre(start_cell % nx_, start_cell / nx_);
  // A lattice way passes through cells where the load stands free at some
  // heading: when the cell search through such cells finds no goal (held
  // loads or parts closing the way round), neither would the lattice's,
  // which would first try every heading of every cell it reaches.
  auto no_free_heading = [&](int at) {
    for (int k = 0; k < K; ++k) {
      if (free_state(at, k)) return false;
    }
    return true;
  };
  auto is_goal = [&](int at) { return IsGoal(at, target, reach, keep_clear, goal_cells); };
  if (Search(start_cell, no_free_heading, is_goal, target, reach).empty()) return std::nullopt;
  // The search, and the path's check of the lattice's own steps: a step
  // between two lattice states that the check does not find surely free is
  // left out of the next search (rarely needed: the search's tests of the
  // load standing at a state and turning at a cell leave little between two
  // states untested), up to kRepairs times.
  constexpr int kRepairs = 16;
  std::vector<std::pair<std::int64_t, std::int64_t>> left_out;
  for (int attempt = 0; attempt <= kRepairs; ++attempt) {
    if (attempt > 0) new_search();
    // the open states by (cost + heuristic, index), as in Search
    OpenList<std::int64_t> open(lattice_open_);
    bool any_start = false;
    for (int k = 0; k < K; ++k) {
      if (!free_state(start_cell, k)) continue;
      if (start_clear && !move_free({start_centre, heading}, {start_centre, k * step}, start_among_robots)) continue;
      const std::int64_t s = static_cast<std::int64_t>(start_cell) * K + k;
      const double c = std::abs(LoadTurn(heading, k * step)) / step * turn_cost;
      state(s).cost = static_cast<float>(c);
      open.push(c + heuristic(s), s);
      any_start = true;
    }
    if (!any_start) return std::nullopt;  // its load turns to no lattice heading there
    std::int64_t goal = -1;
    while (!open.empty()) {
      const auto top = open.pop();
      const double f = top.first;
      const std::int64_t s = top.second;  // not a structured binding: a lambda below uses it
      const double g = state(s).cost;
      if (f > g + heuristic(s) + 1e-6) continue;  // stale
      const int at = static_cast<int>(s / K), k = static_cast<int>(s % K);
      if (heuristic(s) == 0.0 && is_goal(at)) {  // as in Search
        goal = s;
        break;
      }
      auto relax = [&](std::int64_t q, double c) {
        LatticeState& st = state(q);
        const float cf = static_cast<float>(c);  // compared as stored: a rounding never looks like a gain
        if (st.cost <= cf) return;
        if (!left_out.empty() && std::find(left_out.begin(), left_out.end(), std::pair{s, q}) != left_out.end()) return;
        st.cost = cf;
        st.parent = static_cast<std::int32_t>(s);
        open.push(c + heuristic(q), q);
      };
      for (int dk : {-1, 1}) {
        if (turn_free(at, k, dk)) relax(static_cast<std::int64_t>(at) * K + (k + dk + K) % K, g + turn_cost);
      }
      ForEachStep(at, nx_, ny_, settings_.cell, [&](int q) { return free_state(q, k); },
                  [&](int q, double length) { relax(static_cast<std::int64_t>(q) * K + k, g + length); });
    }
    if (goal < 0) return std::nullopt;
    // the poses, each with its lattice state (-1: the robot's own and the turn at the start)
    std::vector<std::pair<Eigen::Vector2d, double>> poses;
    std::vector<std::int64_t> of_state;
    for (std::int64_t s = goal; s >= 0; s = state(s).parent) {
      const int at = static_cast<int>(s / K);
      poses.push_back({Centre(at % nx_, at / nx_), static_cast<double>(s % K) * step});
      of_state.push_back(s);
    }
    if (std::abs(LoadTurn(heading, poses.back().second)) > 1e-9) {  // the turn at the start
      poses.push_back({poses.back().first, heading});
      of_state.push_back(-1);
    }
    poses.push_back({from, heading});
    of_state.push_back(-1);
    std::reverse(poses.begin(), poses.end());
    std::reverse(of_state.begin(), of_state.end());
    // shortcuts: from each kept pose, as far along as the straight move is
    // free; a lattice step kept as it is, checked the same way
    FloorPath path;
    path.points.push_back(poses.front().first);
    path.headings.push_back(poses.front().second);
    bool repaired = false;
    std::size_t i = 0;
    while (i + 1 < poses.size()) {
      std::size_t j = i + 1;
      while (j + 1 < poses.size() && move_free(poses[i], poses[j + 1])) ++j;
      if (j == i + 1 && of_state[i] >= 0 && !move_free(poses[i], poses[j])) {
        left_out.push_back({of_state[i], of_state[j]});
        repaired = true;
        break;
      }
      path.points.push_back(poses[j].first);
      path.headings.push_back(poses[j].second);
      i = j;
    }
    if (repaired) continue;
    for (std::size_t k = 1; k < path.points.size(); ++k) path.length += (path.points[k] - path.points[k - 1]).norm();
    return path;
  }
  return std::nullopt;  // no way whose every step is surely free
}

}  // namespace cobuild::controller
