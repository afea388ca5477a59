#include "controller/partition_geometry.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace cobuild::controller {
namespace {

__extension__ typedef __int128 i128;
using Grid = std::array<long long, 2>;
constexpr double kGridPerMetre = 1e6;  // 1 µm
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTouch3d = 1e-9;  // m: 3-D hulls this close count as touching

i128 Cross(const Grid& o, const Grid& a, const Grid& b) {
  return static_cast<i128>(a[0] - o[0]) * (b[1] - o[1]) - static_cast<i128>(a[1] - o[1]) * (b[0] - o[0]);
}

// Separating-axis test on closed convex polygons, segments and points, in
// exact integer arithmetic. Axes: every edge normal and edge direction of both
// (the directions cover collinear segments), and the offset between the first
// vertices (for two points). Bounding boxes first: most pairs part there.
bool Intersect2(const std::vector<Grid>& grid, std::span<const int> a, std::span<const int> b) {
  if (a.empty() || b.empty()) return false;
  auto box = [&](std::span<const int> poly) {
    std::array<long long, 4> bb{grid[poly[0]][0], grid[poly[0]][0], grid[poly[0]][1], grid[poly[0]][1]};
    for (int s : poly) {
      bb[0] = std::min(bb[0], grid[s][0]);
      bb[1] = std::max(bb[1], grid[s][0]);
      bb[2] = std::min(bb[2], grid[s][1]);
      bb[3] = std::max(bb[3], grid[s][1]);
    }
    return bb;
  };
  const auto ba = box(a), bb = box(b);
  if (ba[1] < bb[0] || bb[1] < ba[0] || ba[3] < bb[2] || bb[3] < ba[2]) return false;
  auto separated_along = [&](long long ax, long long ay) {
    if (ax == 0 && ay == 0) return false;
    auto range = [&](std::span<const int> poly) {
      const auto dot = [&](int s) { return static_cast<i128>(ax) * grid[s][0] + static_cast<i128>(ay) * grid[s][1]; };
      i128 lo = dot(poly[0]), hi = lo;
      for (int s : poly) {
        const i128 d = dot(s);
        lo = std::min(lo, d);
        hi = std::max(hi, d);
      }
      return std::pair{lo, hi};
    };
    const auto [alo, ahi] = range(a);
    const auto [blo, bhi] = range(b);
    return ahi < blo || bhi < alo;
  };
  for (const auto poly : {a, b}) {
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n && n > 1; ++i) {
      const Grid& p = grid[poly[i]];
      const Grid& q = grid[poly[(i + 1) % n]];
      const long long dx = q[0] - p[0], dy = q[1] - p[1];
      if (separated_along(-dy, dx) || (n == 2 && separated_along(dx, dy))) return false;
    }
  }
  const Grid& pa = grid[a[0]];
  const Grid& pb = grid[b[0]];
  return !separated_along(pb[0] - pa[0], pb[1] - pa[1]);
}

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// ---- 3-D: GJK distance between convex hulls of point sets ----

// The point of the convex hull of `simplex` (1-4 points) nearest the origin,
// by trying every face of the simplex (15 at most).
Eigen::Vector3d NearestOnSimplex(std::vector<Eigen::Vector3d>& simplex) {
  const int n = static_cast<int>(simplex.size());
  double best = kInf;
  Eigen::Vector3d best_point = simplex[0];
  int best_mask = 1;
  for (int mask = 1; mask < (1 << n); ++mask) {
    std::vector<Eigen::Vector3d> s;
    for (int i = 0; i < n; ++i) {
      if (mask & (1 << i)) s.push_back(simplex[i]);
    }
    // minimize |s0 + Σ t_k (s_k - s0)| over the affine hull, then require barycentric weights > 0
    const int k = static_cast<int>(s.size()) - 1;
    Eigen::VectorXd w(k + 1);
    Eigen::Vector3d p = s[0];
    if (k > 0) {
      Eigen::MatrixXd e(3, k);
      for (int j = 0; j < k; ++j) e.col(j) = s[j + 1] - s[0];
      const Eigen::MatrixXd gram = e.transpose() * e;
      if (std::abs(gram.determinant()) < 1e-30) continue;  // degenerate face
      const Eigen::VectorXd t = gram.ldlt().solve(-e.transpose() * s[0]);
      w[0] = 1.0 - t.sum();
      w.tail(k) = t;
      if ((w.array() <= 0.0).any()) continue;
      p = s[0] + e * t;
    }
    const double d = p.squaredNorm();
    if (d < best) {
      best = d;
      best_point = p;
      best_mask = mask;
    }
  }
  std::vector<Eigen::Vector3d> kept;
  for (int i = 0; i < n; ++i) {
    if (best_mask & (1 << i)) kept.push_back(simplex[i]);
  }
  simplex = kept;
  return best_point;
}

double Distance3(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  if (a.empty() || b.empty()) return kInf;
  auto support = [&](const Eigen::Vector3d& d) {
    const Eigen::Vector3d* pa = &a[0];
    for (const auto& p : a) {
      if (p.dot(d) > pa->dot(d)) pa = &p;
    }
    const Eigen::Vector3d* pb = &b[0];
    for (const auto& p : b) {
      if (p.dot(d) < pb->dot(d)) pb = &p;
    }
    return Eigen::Vector3d(*pa - *pb);
  };
  std::vector<Eigen::Vector3d> simplex{a[0] - b[0]};
  Eigen::Vector3d x = simplex[0];
  for (int iteration = 0; iteration < 64; ++iteration) {
    const double x2 = x.squaredNorm();
    if (x2 < kTouch3d * kTouch3d) return 0.0;
    const Eigen::Vector3d s = support(-x);
    // no point of the Minkowski difference is nearer the origin than x, by more than a tolerance
    if (x2 - x.dot(s) <= 1e-12 * x2 + 1e-24) break;
    if (std::any_of(simplex.begin(), simplex.end(), [&](const Eigen::Vector3d& q) { return (q - s).norm() < 1e-15; })) break;
    simplex.push_back(s);
    x = NearestOnSimplex(simplex);
    if (simplex.size() == 4) return 0.0;  // the origin is inside a tetrahedron
  }
  return x.norm();
}

}  // namespace

PartitionGeometry::PartitionGeometry(std::vector<Eigen::Vector3d> points, bool planar)
    : points_(std::move(points)), planar_(planar) {
  if (planar_) {
    grid_.reserve(points_.size());
    for (auto& p : points_) {
      p.z() = 0.0;
      grid_.push_back({std::llround(p.x() * kGridPerMetre), std::llround(p.y() * kGridPerMetre)});
    }
  }
}

std::vector<int> PartitionGeometry::Hull(std::span<const int> sites) const {
  std::vector<int> pts(sites.begin(), sites.end());
  if (planar_) {
    // Andrew's monotone chain; collinear points are dropped (strict turns only)
    std::sort(pts.begin(), pts.end(), [&](int a, int b) {
      const Grid& p = grid_[a];
      const Grid& q = grid_[b];
      if (p[0] != q[0]) return p[0] < q[0];
      if (p[1] != q[1]) return p[1] < q[1];
      return a < b;
    });
    pts.erase(std::unique(pts.begin(), pts.end(),
                          [&](int a, int b) { return grid_[a][0] == grid_[b][0] && grid_[a][1] == grid_[b][1]; }),
              pts.end());
    if (pts.size() <= 2) return pts;
    std::vector<int> hull(2 * pts.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      while (k >= 2 && Cross(grid_[hull[k - 2]], grid_[hull[k - 1]], grid_[pts[i]]) <= 0) --k;
      hull[k++] = pts[i];
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
      while (k >= t && Cross(grid_[hull[k - 2]], grid_[hull[k - 1]], grid_[pts[i - 1]]) <= 0) --k;
      hull[k++] = pts[i - 1];
    }
    hull.resize(k - 1);
    return hull;  // all collinear: the two end points
  }
  // 3-D: a site is a vertex when it lies outside the hull of the others
  std::sort(pts.begin(), pts.end());
  if (pts.size() <= 2) return pts;
  std::vector<int> out;
  std::vector<Eigen::Vector3d> others, self(1);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    others.clear();
    for (std::size_t j = 0; j < pts.size(); ++j) {
      if (j != i) others.push_back(points_[pts[j]]);
    }
    self[0] = points_[pts[i]];
    if (Distance3(self, others) > kTouch3d) out.push_back(pts[i]);
  }
  return out;
}

std::vector<int> PartitionGeometry::HullWith(const std::vector<int>& hull, int site) const {
  const std::size_t n = hull.size();
  if (!planar_ || n < 3) {
    std::vector<int> all = hull;
    all.push_back(site);
    return Hull(all);
  }
  // the edges of the counter-clockwise hull that `site` sees (strictly on their
  // right... their outer side) form one chain; replace it by the site
  const Grid& p = grid_[site];
  std::vector<char> visible(n);
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    visible[i] = Cross(grid_[hull[i]], grid_[hull[(i + 1) % n]], p) <= 0;  // collinear counts: drop the middle point
    any = any || visible[i];
  }
  if (!any) return hull;  // inside
  bool all = true;
  for (char v : visible) all = all && v;
  if (all) {
    std::vector<int> pts = hull;
    pts.push_back(site);
    return Hull(pts);
  }
  // first visible edge after an invisible one
  std::size_t start = 0;
  while (!(visible[start] && !visible[(start + n - 1) % n])) ++start;
  std::size_t end = start;
  while (visible[end % n]) ++end;  // edges start .. end-1 are visible
  std::vector<int> out;
  // keep vertices from the end of the visible chain around to its start
  for (std::size_t k = end; k <= start + n; ++k) out.push_back(hull[k % n]);
  out.push_back(site);
  // a kept vertex can end up collinear with the site and its neighbour: drop it
  for (bool changed = true; changed && out.size() > 2;) {
    changed = false;
    for (std::size_t k = 0; k < out.size() && out.size() > 2; ++k) {
      const std::size_t m = out.size();
      if (Cross(grid_[out[(k + m - 1) % m]], grid_[out[k]], grid_[out[(k + 1) % m]]) == 0) {
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(k));
        changed = true;
      }
    }
  }
  // canonical order: Hull() starts at the lowest-leftmost point
  std::size_t first = 0;
  for (std::size_t k = 1; k < out.size(); ++k) {
    const Grid& a = grid_[out[k]];
    const Grid& b = grid_[out[first]];
    if (a[0] < b[0] || (a[0] == b[0] && a[1] < b[1])) first = k;
  }
  std::rotate(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
  return out;
}

bool PartitionGeometry::Intersect(std::span<const int> a, std::span<const int> b) const {
  if (a.empty() || b.empty()) return false;
  if (planar_) {
    return Intersect2(grid_, a, b);
  }
  return Distance(a, b) <= kTouch3d;
}

double PartitionGeometry::Distance(std::span<const int> a, std::span<const int> b) const {
  if (a.empty() || b.empty()) return kInf;
  if (!planar_) {
    std::vector<Eigen::Vector3d> pa, pb;
    for (int s : a) pa.push_back(points_[s]);
    for (int s : b) pb.push_back(points_[s]);
    return Distance3(pa, pb);
  }
  if (Intersect(a, b)) return 0.0;
  double best = kInf;
  for (int s : a) best = std::min(best, PointDistance(points_[s], b));
  for (int s : b) best = std::min(best, PointDistance(points_[s], a));
  return best;
}

double PartitionGeometry::PointDistance(const Eigen::Vector3d& p, std::span<const int> hull) const {
  if (hull.empty()) return kInf;
  if (!planar_) {
    std::vector<Eigen::Vector3d> ph;
    for (int s : hull) ph.push_back(points_[s]);
    return Distance3({p}, ph);
  }
  const Eigen::Vector2d q = p.head<2>();
  const std::size_t n = hull.size();
  if (n == 1) return (q - points_[hull[0]].head<2>()).norm();
  bool inside = n >= 3;
  double best = kInf;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = points_[hull[i]].head<2>(), b = points_[hull[(i + 1) % n]].head<2>();
    best = std::min(best, SegmentDistance(q, a, b));
    const Eigen::Vector2d e = b - a, w = q - a;
    if (e.x() * w.y() - e.y() * w.x() < 0) inside = false;  // hull is counter-clockwise
  }
  return inside ? 0.0 : best;
}

}  // namespace cobuild::controller
