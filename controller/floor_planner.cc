#include "controller/floor_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <tuple>

#include "models/geometry.h"

namespace cobuild::controller {
namespace {

using models::BoxDistance;
using models::Footprint;

// Whether the segment a-b passes through the inside of `box` (slab test).
bool SegmentCrosses(const Eigen::AlignedBox2d& box, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int i = 0; i < 2; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (a[i] <= box.min()[i] || a[i] >= box.max()[i]) return false;
      continue;
    }
    double lo = (box.min()[i] - a[i]) / d[i], hi = (box.max()[i] - a[i]) / d[i];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
    if (t0 >= t1) return false;
  }
  return true;
}

}  // namespace

double LoadedRadius(const models::World& world) {
  double r = world.robots.radius;
  for (const auto& type : world.blueprint->types()) {
    const Eigen::Vector3d size = models::ShapeBounds(type.shape).sizes();
    r = std::max(r, 0.5 * size.head<2>().norm());
  }
  return r;
}

FloorPlanner::FloorPlanner(const models::World& world, PlannerSettings settings)
    : world_(&world), settings_(settings) {
  if (settings_.radius <= 0.0) settings_.radius = world.robots.radius;
  Eigen::AlignedBox2d extent(world.site.min, world.site.max);
  extent.extend(world.depot);
  for (const auto& wall : world.walls) walls_.push_back(Footprint(models::WallBounds(wall)));
  for (const auto& wall : walls_) extent.extend(wall);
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
  placed_.assign(placed.begin(), placed.end());
  Rebuild();
}

void FloorPlanner::SetParked(std::vector<Eigen::Vector2d> robots) {
  parked_ = std::move(robots);
  Rebuild();
}

bool FloorPlanner::CanReach(const Eigen::Vector2d& spot, const Eigen::Vector2d& target, double reach) const {
  return (spot - target).norm() <= reach && InSight(spot, target);
}

bool FloorPlanner::InSight(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return std::none_of(walls_.begin(), walls_.end(), [&](const auto& wall) { return SegmentCrosses(wall, a, b); });
}

Eigen::Vector2d FloorPlanner::Centre(int x, int y) const {
  return origin_ + settings_.cell * Eigen::Vector2d(x + 0.5, y + 0.5);
}

void FloorPlanner::Rebuild() {
  blocked_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
  const double r = settings_.radius + settings_.clearance;
  auto mark_box = [&](const Eigen::AlignedBox2d& box) {
    const int x0 = std::max(0, static_cast<int>(std::floor((box.min().x() - r - origin_.x()) / settings_.cell)));
    const int x1 = std::min(nx_ - 1, static_cast<int>(std::floor((box.max().x() + r - origin_.x()) / settings_.cell)));
    const int y0 = std::max(0, static_cast<int>(std::floor((box.min().y() - r - origin_.y()) / settings_.cell)));
    const int y1 = std::min(ny_ - 1, static_cast<int>(std::floor((box.max().y() + r - origin_.y()) / settings_.cell)));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (BoxDistance(box, Centre(x, y)) <= r) blocked_[Index(x, y)] = 1;
      }
    }
  };
  for (const auto& wall : walls_) mark_box(wall);
  for (std::size_t v = 0; v < placed_.size(); ++v) {
    if (placed_[v] && InTheWayOfRobots(bounds_[v])) mark_box(Footprint(bounds_[v]));
  }
  const double rr = world_->robots.radius;
  for (const auto& p : parked_) mark_box({p - Eigen::Vector2d(rr, rr), p + Eigen::Vector2d(rr, rr)});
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
                                   const Eigen::AlignedBox2d* keep_clear) const {
  const int cx = static_cast<int>(std::floor((target.x() - origin_.x()) / settings_.cell));
  const int cy = static_cast<int>(std::floor((target.y() - origin_.y()) / settings_.cell));
  const int range = static_cast<int>(std::ceil(reach / settings_.cell));
  for (int y = std::max(0, cy - range); y <= std::min(ny_ - 1, cy + range); ++y) {
    for (int x = std::max(0, cx - range); x <= std::min(nx_ - 1, cx + range); ++x) {
      const Eigen::Vector2d c = Centre(x, y);
      if (blocked_[Index(x, y)] || !cells[Index(x, y)] || !CanReach(c, target, reach)) continue;
      if (keep_clear == nullptr || BoxDistance(*keep_clear, c) > settings_.radius + settings_.clearance) return true;
    }
  }
  return false;
}

std::vector<char> FloorPlanner::ConnectedCells(const Eigen::Vector2d& from, const Eigen::AlignedBox2d& extra) const {
  const double r = settings_.radius + settings_.clearance;
  auto open = [&](int x, int y) { return !blocked_[Index(x, y)] && BoxDistance(extra, Centre(x, y)) > r; };
  std::vector<char> seen(blocked_.size(), 0);
  const int sx = std::clamp(static_cast<int>(std::floor((from.x() - origin_.x()) / settings_.cell)), 0, nx_ - 1);
  const int sy = std::clamp(static_cast<int>(std::floor((from.y() - origin_.y()) / settings_.cell)), 0, ny_ - 1);
  if (!open(sx, sy)) return seen;
  std::vector<int> stack{Index(sx, sy)};
  seen[Index(sx, sy)] = 1;
  while (!stack.empty()) {
    const int at = stack.back();
    stack.pop_back();
    const int x = at % nx_, y = at / nx_;
    const int nbr[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& d : nbr) {
      const int qx = x + d[0], qy = y + d[1];
      if (qx < 0 || qy < 0 || qx >= nx_ || qy >= ny_) continue;
      const int q = Index(qx, qy);
      if (!seen[q] && open(qx, qy)) {
        seen[q] = 1;
        stack.push_back(q);
      }
    }
  }
  return seen;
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

std::optional<FloorPath> FloorPlanner::Plan(const Eigen::Vector2d& from, const Eigen::Vector2d& target,
                                            double reach, const Eigen::AlignedBox2d* keep_clear,
                                            const std::vector<char>* goal_cells) const {
  auto cell_of = [&](const Eigen::Vector2d& p) {
    return std::pair{std::clamp(static_cast<int>(std::floor((p.x() - origin_.x()) / settings_.cell)), 0, nx_ - 1),
                     std::clamp(static_cast<int>(std::floor((p.y() - origin_.y()) / settings_.cell)), 0, ny_ - 1)};
  };
  auto [sx, sy] = cell_of(from);
  if (blocked_[Index(sx, sy)]) {
    // the robot stands where its footprint (with a load, say) does not quite
    // fit: it may shuffle a few centimetres to the nearest free cell, no more
    constexpr double kShuffle = 0.1;  // m
    const auto start = NearestFree(from, kShuffle);
    if (!start) return std::nullopt;
    std::tie(sx, sy) = cell_of(*start);
  }
  auto is_goal = [&](int x, int y) {
    const Eigen::Vector2d c = Centre(x, y);
    if (!CanReach(c, target, reach)) return false;
    if (goal_cells != nullptr && !(*goal_cells)[Index(x, y)]) return false;
    return keep_clear == nullptr || BoxDistance(*keep_clear, c) > settings_.radius + settings_.clearance;
  };
  auto heuristic = [&](int x, int y) { return std::max(0.0, (Centre(x, y) - target).norm() - reach); };
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_;
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const int start = Index(sx, sy);
  cost[start] = 0.0;
  open.push({heuristic(sx, sy), start});
  int goal = -1;
  const double diagonal = std::sqrt(2.0) * settings_.cell;
  while (!open.empty()) {
    const auto [f, at] = open.top();
    open.pop();
    const int x = at % nx_, y = at / nx_;
    if (f > cost[at] + heuristic(x, y) + 1e-12) continue;  // stale
    if (is_goal(x, y)) {
      goal = at;
      break;
    }
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int qx = x + dx, qy = y + dy;
        if (qx < 0 || qy < 0 || qx >= nx_ || qy >= ny_) continue;
        const int q = Index(qx, qy);
        if (blocked_[q]) continue;
        // no corner cutting between two blocked cells
        if (dx != 0 && dy != 0 && (blocked_[Index(x + dx, y)] || blocked_[Index(x, y + dy)])) continue;
        const double c = cost[at] + (dx != 0 && dy != 0 ? diagonal : settings_.cell);
        if (c < cost[q]) {
          cost[q] = c;
          parent[q] = at;
          open.push({c + heuristic(qx, qy), q});
        }
      }
    }
  }
  if (goal < 0) return std::nullopt;
  std::vector<Eigen::Vector2d> cells;
  for (int at = goal; at >= 0; at = parent[at]) cells.push_back(Centre(at % nx_, at / nx_));
  std::reverse(cells.begin(), cells.end());
  cells.insert(cells.begin(), from);
  // shortcut: keep a waypoint only where the straight line to the next would leave free cells
  auto line_free = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const int samples = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.25 * settings_.cell))));
    for (int k = 0; k <= samples; ++k) {
      if (!Free(a + (b - a) * (static_cast<double>(k) / samples))) return false;
    }
    return true;
  };
  FloorPath path;
  path.points.push_back(cells.front());
  std::size_t i = 0;
  while (i + 1 < cells.size()) {
    std::size_t j = cells.size() - 1;
    while (j > i + 1 && !line_free(cells[i], cells[j])) --j;
    path.points.push_back(cells[j]);
    i = j;
  }
  for (std::size_t k = 1; k < path.points.size(); ++k) path.length += (path.points[k] - path.points[k - 1]).norm();
  return path;
}

}  // namespace cobuild::controller
