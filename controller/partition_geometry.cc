#include "controller/partition_geometry.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "models/geometry.h"

namespace cobuild::controller {
namespace {

__extension__ typedef __int128 i128;
using Grid = std::array<long long, 2>;
constexpr double kGridPerMetre = 1e6;  // 1 µm
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTouch3d = 1e-9;  // m: 3-D hulls this close count as touching

// A flag per edge of a hull, on the stack for hulls of up to 64 vertices
// (the hot growth tests run once per candidate site).
class EdgeFlags {
 public:
  explicit EdgeFlags(std::size_t n) {
    if (n > kInline) heap_.resize(n);
  }
  char& operator[](std::size_t i) { return heap_.empty() ? inline_[i] : heap_[i]; }

 private:
  static constexpr std::size_t kInline = 64;
  std::array<char, kInline> inline_{};
  std::vector<char> heap_;
};

// The orientation of o -> a -> b, exactly: in `Wide` = 128 bits for any
// coordinates, or in 64 bits when they are within ±kNarrowLimit (then each
// product is below 2^60).
template <typename Wide = i128>
Wide Cross(const Grid& o, const Grid& a, const Grid& b) {
  return static_cast<Wide>(a[0] - o[0]) * (b[1] - o[1]) - static_cast<Wide>(a[1] - o[1]) * (b[0] - o[0]);
}
constexpr long long kNarrowLimit = 1LL << 29;  // µm: about 537 m

// Separating-axis test on closed convex polygons, segments and points, in
// exact integer arithmetic. Axes: every edge normal and edge direction of both
// (the directions cover collinear segments), and the offset between the first
// vertices (for two points). Bounding boxes first, except for two convex
// polygons vouched for (their calipers cost about what the boxes do).
// Whether `poly` lists a strictly convex polygon counter-clockwise (what
// Hull() returns, and any subsequence of it): every turn is to the left, and
// the edges turn once around, not more (a pentagram's turns are all left too):
// the x direction of the edges changes sign exactly twice.
bool StrictlyConvexCcw(const std::vector<Grid>& grid, std::span<const int> poly) {
  const std::size_t n = poly.size();
  if (n < 3) return false;
  int changes = 0, last = 0;
  for (std::size_t i = 0; i <= n; ++i) {
    if (i < n && Cross(grid[poly[i]], grid[poly[(i + 1) % n]], grid[poly[(i + 2) % n]]) <= 0) return false;
    const long long dx = grid[poly[(i + 1) % n]][0] - grid[poly[i % n]][0];
    const int sign = (dx > 0) - (dx < 0);
    if (sign == 0) continue;
    if (last != 0 && sign != last) ++changes;
    last = sign;
  }
  return changes == 2;
}

// Some edge of p has all of q strictly on its outer (right) side. The vertex
// of q that reaches furthest to an edge's inner side turns with the edge, so
// one pointer walks around q once while the edges walk around p: O(|p| + |q|)
// (rotating calipers) instead of projecting q on every edge.
template <typename Wide>
bool EdgeOfFirstSeparates(const std::vector<Grid>& grid, std::span<const int> p, std::span<const int> q) {
  const std::size_t n = p.size(), m = q.size();
  auto inner = [&](std::size_t i, std::size_t j) {
    return Cross<Wide>(grid[p[i]], grid[p[i + 1 < n ? i + 1 : 0]], grid[q[j < m ? j : j - m]]);
  };
  std::size_t j = 0;
  Wide best = inner(0, 0);
  for (std::size_t k = 1; k < m; ++k) {
    const Wide v = inner(0, k);
    if (v > best) {
      best = v;
      j = k;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    Wide here = inner(i, j);
    for (std::size_t steps = 0; steps < m; ++steps) {
      const Wide ahead = inner(i, j + 1);
      if (ahead < here) break;
      here = ahead;
      j = j + 1 < m ? j + 1 : 0;
    }
    if (here < 0) return true;
  }
  return false;
}

bool Intersect2(const std::vector<Grid>& grid, std::span<const int> a, std::span<const int> b, bool convex_ccw,
                bool narrow) {
  if (a.empty() || b.empty()) return false;
  // two convex polygons are apart iff an edge of one separates them
  const auto apart_by_an_edge = [&] {
    if (narrow) return EdgeOfFirstSeparates<long long>(grid, a, b) || EdgeOfFirstSeparates<long long>(grid, b, a);
    return EdgeOfFirstSeparates<i128>(grid, a, b) || EdgeOfFirstSeparates<i128>(grid, b, a);
  };
  // polygons vouched for go straight to the calipers
  if (convex_ccw && a.size() >= 3 && b.size() >= 3) return !apart_by_an_edge();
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
  if (!convex_ccw && StrictlyConvexCcw(grid, a) && StrictlyConvexCcw(grid, b)) return !apart_by_an_edge();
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

// The canonical order of a hull: Hull() starts at the lowest-leftmost point.
void StartAtLowestLeftmost(const std::vector<Grid>& grid, std::vector<int>& hull) {
  std::size_t first = 0;
  for (std::size_t k = 1; k < hull.size(); ++k) {
    const Grid& a = grid[hull[k]];
    const Grid& b = grid[hull[first]];
    if (a[0] < b[0] || (a[0] == b[0] && a[1] < b[1])) first = k;
  }
  std::rotate(hull.begin(), hull.begin() + static_cast<std::ptrdiff_t>(first), hull.end());
}

double SegmentSquaredDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).squaredNorm();
}

// ---- 3-D: GJK distance between convex hulls of point sets ----

// The point of the convex hull of `simplex` (1-4 points) nearest the origin,
// by trying every face of the simplex (15 at most): the nearest point of a
// face's affine hull counts when it lies inside the face. Barycentric
// weights come from signed areas and volumes (cross products and
// determinants of the points themselves, not a solve of the Gram matrix,
// whose squared condition number made nearly flat tetrahedra "contain" the
// origin: two hulls 3 cm apart were found to meet); a face thinner than a
// relative 1e-12 is degenerate and left to its sub-faces.
// A GJK simplex: 1-4 points, kept on the stack.
struct Simplex3 {
  std::array<Eigen::Vector3d, 4> p;
  int n{0};
};

Eigen::Vector3d NearestOnSimplex(Simplex3& simplex) {
  const int n = simplex.n;
  double best = kInf;
  Eigen::Vector3d best_point = simplex.p[0];
  int best_mask = 1;
  auto consider = [&](int mask, const Eigen::Vector3d& p) {
    const double d = p.squaredNorm();
    if (d < best) {
      best = d;
      best_point = p;
      best_mask = mask;
    }
  };
  for (int mask = 1; mask < (1 << n); ++mask) {
    std::array<Eigen::Vector3d, 4> s;
    int k = 0;
    for (int i = 0; i < n; ++i) {
      if (mask & (1 << i)) s[k++] = simplex.p[i];
    }
    if (k == 1) {
      consider(mask, s[0]);
    } else if (k == 2) {
      const Eigen::Vector3d ab = s[1] - s[0];
      const double len2 = ab.squaredNorm();
      if (len2 <= 0.0) continue;
      const double t = -s[0].dot(ab) / len2;
      if (t > 0.0 && t < 1.0) consider(mask, s[0] + t * ab);
    } else if (k == 3) {
      const Eigen::Vector3d ab = s[1] - s[0], ac = s[2] - s[0];
      const Eigen::Vector3d normal = ab.cross(ac);
      const double n2 = normal.squaredNorm();
      if (n2 <= 1e-24 * ab.squaredNorm() * ac.squaredNorm()) continue;  // a sliver
      const Eigen::Vector3d p = normal * (normal.dot(s[0]) / n2);  // the origin projected onto the plane
      // signed areas of the sub-triangles opposite each vertex
      const double wa = normal.dot((s[1] - p).cross(s[2] - p));
      const double wb = normal.dot((s[2] - p).cross(s[0] - p));
      const double wc = normal.dot((s[0] - p).cross(s[1] - p));
      if (wa > 0.0 && wb > 0.0 && wc > 0.0) consider(mask, p);
    } else {
      const Eigen::Vector3d ab = s[1] - s[0], ac = s[2] - s[0], ad = s[3] - s[0];
      const double volume = ab.dot(ac.cross(ad));
      if (std::abs(volume) <= 1e-12 * ab.norm() * ac.norm() * ad.norm()) continue;  // flat
      // the origin's barycentric weights: signed volumes with the origin
      // in place of each vertex, all of the whole's sign when it is inside
      const double wa = s[1].dot(s[2].cross(s[3])) * (volume > 0 ? 1.0 : -1.0);
      const double wb = (-s[0]).dot(ac.cross(ad)) * (volume > 0 ? 1.0 : -1.0);
      const double wc = ab.dot((-s[0]).cross(ad)) * (volume > 0 ? 1.0 : -1.0);
      const double wd = ab.dot(ac.cross(-s[0])) * (volume > 0 ? 1.0 : -1.0);
      if (wa > 0.0 && wb > 0.0 && wc > 0.0 && wd > 0.0) consider(mask, Eigen::Vector3d::Zero());
    }
  }
  Simplex3 kept;
  for (int i = 0; i < n; ++i) {
    if (best_mask & (1 << i)) kept.p[kept.n++] = simplex.p[i];
  }
  simplex = kept;
  return best_point;
}

// The points of a set for GJK, without copying them: points[index[k]] for
// every k but `skip`, in order (or the one point `single`).
struct Points3 {
  const std::vector<Eigen::Vector3d>* points{nullptr};
  std::span<const int> index{};
  int skip{-1};
  const Eigen::Vector3d* single{nullptr};

  bool empty() const { return single == nullptr && index.size() <= (skip >= 0 ? 1u : 0u); }
  // the first point, and the first one farthest along d (sign +1) or against it (-1)
  const Eigen::Vector3d& First() const { return single ? *single : (*points)[index[skip == 0 ? 1 : 0]]; }
  const Eigen::Vector3d& Extreme(const Eigen::Vector3d& d, double sign) const {
    if (single) return *single;
    const Eigen::Vector3d* best = &First();
    double best_dot = sign * best->dot(d);
    for (std::size_t k = 0; k < index.size(); ++k) {
      if (static_cast<int>(k) == skip) continue;
      const Eigen::Vector3d& q = (*points)[index[k]];
      const double dot = sign * q.dot(d);
      if (dot > best_dot) {
        best = &q;
        best_dot = dot;
      }
    }
    return *best;
  }
};

// The distance; `nearest`, when given, gets the nearest point x of the
// difference a - b that GJK ended with (zero when they meet).
double Distance3(const Points3& a, const Points3& b, Eigen::Vector3d* nearest = nullptr) {
  if (nearest != nullptr) nearest->setZero();
  if (a.empty() || b.empty()) return kInf;
  auto support = [&](const Eigen::Vector3d& d) { return Eigen::Vector3d(a.Extreme(d, 1.0) - b.Extreme(d, -1.0)); };
  Simplex3 simplex;
  simplex.p[simplex.n++] = a.First() - b.First();
  Eigen::Vector3d x = simplex.p[0];
  for (int iteration = 0; iteration < 64; ++iteration) {
    const double x2 = x.squaredNorm();
    if (x2 < kTouch3d * kTouch3d) return 0.0;
    const Eigen::Vector3d s = support(-x);
    // no point of the Minkowski difference is nearer the origin than x, by more than a tolerance
    if (x2 - x.dot(s) <= 1e-12 * x2 + 1e-24) break;
    if (std::any_of(simplex.p.begin(), simplex.p.begin() + simplex.n,
                    [&](const Eigen::Vector3d& q) { return (q - s).norm() < 1e-15; })) {
      break;
    }
    simplex.p[simplex.n++] = s;
    x = NearestOnSimplex(simplex);
    if (simplex.n == 4) return 0.0;  // the origin is inside a tetrahedron
  }
  if (nearest != nullptr) *nearest = x;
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
      narrow_ = narrow_ && std::abs(grid_.back()[0]) <= kNarrowLimit && std::abs(grid_.back()[1]) <= kNarrowLimit;
    }
  }
  if (planar_ && !points_.empty()) {
    Eigen::Vector2d lo = points_[0].head<2>(), hi = lo;
    for (const auto& p : points_) {
      lo = lo.cwiseMin(p.head<2>());
      hi = hi.cwiseMax(p.head<2>());
    }
    const Eigen::Vector2d extent = (hi - lo).cwiseMax(Eigen::Vector2d::Constant(1e-3));
    cell_size_ = std::sqrt(extent.x() * extent.y() * 2.0 / static_cast<double>(points_.size()));
    cell_size_ = std::max({cell_size_, extent.maxCoeff() / 4096.0, 1e-6});
    cell_origin_ = lo;
    cells_x_ = static_cast<int>(extent.x() / cell_size_) + 1;
    cells_y_ = static_cast<int>(extent.y() / cell_size_) + 1;
    std::vector<int> cell_of(points_.size());
    cell_start_.assign(static_cast<std::size_t>(cells_x_) * cells_y_ + 1, 0);
    for (std::size_t s = 0; s < points_.size(); ++s) {
      const int cx = std::min(cells_x_ - 1, static_cast<int>((points_[s].x() - lo.x()) / cell_size_));
      const int cy = std::min(cells_y_ - 1, static_cast<int>((points_[s].y() - lo.y()) / cell_size_));
      cell_of[s] = cy * cells_x_ + cx;
      ++cell_start_[static_cast<std::size_t>(cell_of[s]) + 1];
    }
    for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
    cell_sites_.resize(points_.size());
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t s = 0; s < points_.size(); ++s) cell_sites_[fill[cell_of[s]]++] = static_cast<int>(s);
  }
}

std::vector<int> PartitionGeometry::HullWithout(const std::vector<int>& hull, int site, std::span<const int> sites,
                                                const std::vector<char>& member) const {
  const auto at = std::find(hull.begin(), hull.end(), site);
  const std::size_t n = hull.size();
  auto everything_else = [&] {
    std::vector<int> rest;
    rest.reserve(sites.size());
    for (int s : sites) {
      if (s != site) rest.push_back(s);
    }
    return Hull(rest);
  };
  if (at == hull.end()) {
    // not a vertex: the hull stays, unless it was an inner point of a
    // degenerate (collinear) hull, which Hull() keeps as its two end points
    return n >= 3 ? hull : everything_else();
  }
  if (!planar_) {
    // a site within touching distance of the other vertices' hull lies
    // within it of every larger set's hull, so it is no vertex of the rest
    std::vector<int> candidates;
    candidates.reserve(sites.size());
    for (int s : hull) {
      if (s != site) candidates.push_back(s);
    }
    const std::size_t others = candidates.size();
    const std::span<const int> other_vertices(candidates.data(), others);
    std::vector<int> outside;
    for (int s : sites) {
      if (s == site || std::binary_search(hull.begin(), hull.end(), s)) continue;  // a 3-D hull is ascending
      if (PointDistance(points_[s], other_vertices) > kTouch3d) outside.push_back(s);
    }
    candidates.insert(candidates.end(), outside.begin(), outside.end());
    return Hull(candidates);
  }
  if (n < 3) return everything_else();
  const std::size_t k = static_cast<std::size_t>(at - hull.begin());
  const int prev = hull[(k + n - 1) % n], next = hull[(k + 1) % n];
  const Grid& a = grid_[prev];
  const Grid& b = grid_[site];
  const Grid& c = grid_[next];
  // the sites that can become vertices: prev, next and the partition's sites
  // in the triangle (for a triangle hull, that is all of them)
  std::vector<int> candidates{prev, next};
  // the sites of the partition in the closed triangle (prev, site, next),
  // counter-clockwise like the hull
  const Eigen::Vector2d pa = points_[prev].head<2>(), pb = points_[site].head<2>(), pc = points_[next].head<2>();
  const Eigen::Vector2d lo = pa.cwiseMin(pb).cwiseMin(pc), hi = pa.cwiseMax(pb).cwiseMax(pc);
  auto cell = [&](double v, double origin, int count) {
    return std::clamp(static_cast<int>(std::floor((v - origin) / cell_size_)), 0, count - 1);
  };
  const int x0 = cell(lo.x(), cell_origin_.x(), cells_x_), x1 = cell(hi.x(), cell_origin_.x(), cells_x_);
  const int y0 = cell(lo.y(), cell_origin_.y(), cells_y_), y1 = cell(hi.y(), cell_origin_.y(), cells_y_);
  const long long cells = static_cast<long long>(x1 - x0 + 1) * (y1 - y0 + 1);
  auto consider = [&](int s) {
    if (s == site || s == prev || s == next || !member[static_cast<std::size_t>(s)]) return;
    const Grid& p = grid_[s];
    if (Cross(a, b, p) >= 0 && Cross(b, c, p) >= 0 && Cross(c, a, p) >= 0) candidates.push_back(s);
  };
  if (cells > static_cast<long long>(sites.size())) {
    for (int s : sites) consider(s);  // a large triangle: the partition's own list is shorter
  } else {
    // row by row, only the cells the triangle's slice of the row can touch
    // (one cell of slack each side: rounding can only add cells)
    const std::array<Eigen::Vector2d, 3> corners{pa, pb, pc};
    for (int y = y0; y <= y1; ++y) {
      const double band_lo = cell_origin_.y() + y * cell_size_, band_hi = band_lo + cell_size_;
      double slice_lo = kInf, slice_hi = -kInf;
      for (std::size_t e = 0; e < 3; ++e) {
        const Eigen::Vector2d& p = corners[e];
        const Eigen::Vector2d& q = corners[(e + 1) % 3];
        if (std::max(p.y(), q.y()) < band_lo || std::min(p.y(), q.y()) > band_hi) continue;
        double t0 = 0.0, t1 = 1.0;
        if (p.y() != q.y()) {
          t0 = std::clamp((band_lo - p.y()) / (q.y() - p.y()), 0.0, 1.0);
          t1 = std::clamp((band_hi - p.y()) / (q.y() - p.y()), 0.0, 1.0);
        }
        for (const double t : {t0, t1}) {
          const double x = p.x() + t * (q.x() - p.x());
          slice_lo = std::min(slice_lo, x);
          slice_hi = std::max(slice_hi, x);
        }
      }
      if (slice_lo > slice_hi) continue;
      const int from = std::max(x0, cell(slice_lo, cell_origin_.x(), cells_x_) - 1);
      const int to = std::min(x1, cell(slice_hi, cell_origin_.x(), cells_x_) + 1);
      for (int x = from; x <= to; ++x) {
        const std::size_t c0 = static_cast<std::size_t>(y) * static_cast<std::size_t>(cells_x_) + static_cast<std::size_t>(x);
        for (int t = cell_start_[c0]; t < cell_start_[c0 + 1]; ++t) consider(cell_sites_[static_cast<std::size_t>(t)]);
      }
    }
  }
  if (n == 3) return Hull(candidates);
  // The hull of prev, next and the triangle's sites is counter-clockwise
  // with the edge next -> prev (all of it lies beyond that chord, on the
  // removed site's side): its chain from prev to next replaces the site. The
  // turns at prev and next stay strictly convex, since the triangle lies
  // strictly inside the old hull's angles there.
  const std::vector<int> cap = Hull(candidates);
  std::vector<int> out;
  out.reserve(n + cap.size());
  for (std::size_t i = 0; i < k; ++i) out.push_back(hull[i]);
  if (cap.size() >= 3) {
    const std::size_t from = static_cast<std::size_t>(std::find(cap.begin(), cap.end(), prev) - cap.begin());
    for (std::size_t i = (from + 1) % cap.size(); cap[i] != next; i = (i + 1) % cap.size()) out.push_back(cap[i]);
  }
  for (std::size_t i = k + 1; i < n; ++i) out.push_back(hull[i]);
  StartAtLowestLeftmost(grid_, out);
  return out;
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
  // 3-D. A point listed twice, or two at the same place, count once (the lowest
  // index), as in the plane: else each would lie on the hull of the others
  std::sort(pts.begin(), pts.end(), [&](int a, int b) {
    const Eigen::Vector3d& p = points_[a];
    const Eigen::Vector3d& q = points_[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  });
  pts.erase(std::unique(pts.begin(), pts.end(), [&](int a, int b) { return points_[a] == points_[b]; }), pts.end());
  std::sort(pts.begin(), pts.end());
  if (pts.size() <= 2) return pts;
  // A site is a vertex when it lies outside the hull of the others
  // (farther than kTouch3d). One that stands out of all the others by more
  // than that along its direction from their centroid is (it is extreme
  // there): GJK only for the rest
  std::vector<int> out;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int p : pts) centroid += points_[p];
  centroid /= static_cast<double>(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3d& p = points_[pts[i]];
    const Eigen::Vector3d out_of = p - centroid;
    if (out_of.squaredNorm() > 0.0) {
      const Eigen::Vector3d d = out_of.normalized();
      const double reach = p.dot(d) - kTouch3d;
      bool extreme = true;
      for (std::size_t j = 0; j < pts.size() && extreme; ++j) extreme = j == i || points_[pts[j]].dot(d) < reach;
      if (extreme) {
        out.push_back(pts[i]);
        continue;
      }
    }
    const Points3 self{.single = &points_[pts[i]]};
    const Points3 others{.points = &points_, .index = pts, .skip = static_cast<int>(i)};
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
  EdgeFlags visible(n);
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    visible[i] = Cross(grid_[hull[i]], grid_[hull[(i + 1) % n]], p) <= 0;  // collinear counts: drop the middle point
    any = any || visible[i];
  }
  if (!any) return hull;  // inside
  bool all = true;
  for (std::size_t i = 0; i < n; ++i) all = all && visible[i];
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
  StartAtLowestLeftmost(grid_, out);
  return out;
}

std::vector<int> PartitionGeometry::GrownHullPoints(const std::vector<int>& hull, int site) const {
  if (planar_) return HullWith(hull, site);
  std::vector<int> points;
  points.reserve(hull.size() + 1);
  const auto at = std::lower_bound(hull.begin(), hull.end(), site);
  points.insert(points.end(), hull.begin(), at);
  if (at == hull.end() || *at != site) points.push_back(site);
  points.insert(points.end(), at, hull.end());
  return points;
}

std::vector<int> PartitionGeometry::HullCap(const std::vector<int>& hull, int site) const {
  const std::size_t n = hull.size();
  if (!planar_) return GrownHullPoints(hull, site);
  if (n < 3) return HullWith(hull, site);
  const Grid& p = grid_[site];
  EdgeFlags visible(n);
  std::size_t seen = 0;
  for (std::size_t i = 0; i < n; ++i) {
    visible[i] = Cross(grid_[hull[i]], grid_[hull[(i + 1) % n]], p) <= 0;  // as HullWith
    seen += visible[i] ? 1 : 0;
  }
  if (seen == 0) return {};  // inside: nothing is added
  if (seen == n) return HullWith(hull, site);
  // the visible chain bulges toward the site, inside the triangle of the
  // site and the chain's two ends: that triangle is the cap's hull
  std::size_t start = 0;
  while (!(visible[start] && !visible[(start + n - 1) % n])) ++start;
  const int end = hull[(start + seen) % n];
  // the site lies to the right of the chain's chord, so the triangle runs
  // counter-clockwise from the chain's start through the site (a flat one,
  // the site in line with an edge, is left to Hull)
  if (Cross(grid_[hull[start]], p, grid_[end]) > 0) return {hull[start], site, end};
  const std::array<int, 3> cap{hull[start], site, end};
  return Hull(cap);
}

bool PartitionGeometry::Intersect(std::span<const int> a, std::span<const int> b) const {
  if (a.empty() || b.empty()) return false;
  if (planar_) {
    return Intersect2(grid_, a, b, false, narrow_);
  }
  return Distance(a, b) <= kTouch3d;
}

bool PartitionGeometry::HullsMeet(std::span<const int> a, std::span<const int> b, Eigen::Vector3d* apart) const {
  if (a.empty() || b.empty()) return false;
  if (planar_) return Intersect2(grid_, a, b, true, narrow_);
  if (apart == nullptr) return Distance(a, b) <= kTouch3d;
  // the direction along which they were apart last: projections on it apart
  // by more than the touching distance put the hulls farther apart than
  // that, and GJK's answer (a point of their difference's hull) no nearer;
  // a thousandth of the touching distance more (1e-12 m, far above GJK's
  // rounding) and a relative 1e-12 of the dot products for theirs
  const double length = apart->norm();
  if (length > 0.0) {
    double top_a = -kInf, bottom_b = kInf;
    for (int s : a) top_a = std::max(top_a, points_[s].dot(*apart));
    for (int s : b) bottom_b = std::min(bottom_b, points_[s].dot(*apart));
    const double rounding = 1e-12 * (std::abs(top_a) + std::abs(bottom_b));
    if (bottom_b - top_a > kTouch3d * (1.0 + 1e-3) * length + rounding) return false;
  }
  Eigen::Vector3d x;
  const bool meet = Distance3({.points = &points_, .index = a}, {.points = &points_, .index = b}, &x) <= kTouch3d;
  if (!meet) *apart = -x;  // from a's nearest point to b's
  return meet;
}

bool PartitionGeometry::TrianglesSurelyMeet(std::array<int, 3> a, std::array<int, 3> b) const {
  if (!planar_) return false;
  // counter-clockwise, as HullsMeet wants them; a flat one is left undecided
  for (std::array<int, 3>* t : {&a, &b}) {
    const auto turn = Cross(grid_[(*t)[0]], grid_[(*t)[1]], grid_[(*t)[2]]);
    if (turn == 0) return false;
    if (turn < 0) std::swap((*t)[1], (*t)[2]);
  }
  return Intersect2(grid_, a, b, true, narrow_);
}

bool PartitionGeometry::BoxesApart(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) const {
  if (a.isEmpty() || b.isEmpty()) return true;
  // 10 µm: more than the 1 µm grid's rounding (2-D) or the touching distance (3-D)
  constexpr double kMargin = 1e-5;
  const int dims = planar_ ? 2 : 3;
  for (int d = 0; d < dims; ++d) {
    if (a.min()[d] > b.max()[d] + kMargin || b.min()[d] > a.max()[d] + kMargin) return true;
  }
  return false;
}

double PartitionGeometry::Distance(std::span<const int> a, std::span<const int> b) const {
  if (a.empty() || b.empty()) return kInf;
  if (!planar_) {
    return Distance3({.points = &points_, .index = a}, {.points = &points_, .index = b});
  }
  if (Intersect(a, b)) return 0.0;
  double best = kInf;
  for (int s : a) best = std::min(best, PointDistance(points_[s], b));
  for (int s : b) best = std::min(best, PointDistance(points_[s], a));
  return best;
}

bool PartitionGeometry::WithinDistance(std::span<const int> a, std::span<const int> b, double range,
                                       std::array<int, 2>* witness) const {
  if (a.empty() || b.empty()) return false;
  if (!planar_) return Distance(a, b) <= range;
  Eigen::AlignedBox2d ba, bb;
  for (int s : a) ba.extend(points_[s].head<2>());
  for (int s : b) bb.extend(points_[s].head<2>());
  if (models::BoxGap(ba, bb).norm() > range) return false;
  // the distance of two convex polygons is that of a vertex of one to the
  // other: only vertices within range of the other's box can attain it
  auto near_box = [&](std::span<const int> from, const Eigen::AlignedBox2d& box) {
    std::vector<int> out;
    for (int s : from) {
      if (box.exteriorDistance(points_[s].head<2>()) <= range) out.push_back(s);
    }
    return out;
  };
  const std::vector<int> na = near_box(a, bb), nbv = near_box(b, ba);
  const double range2 = range * range;
  for (int s : na) {
    for (int t : nbv) {
      if ((points_[s].head<2>() - points_[t].head<2>()).squaredNorm() <= range2) {
        if (witness) *witness = {s, t};
        return true;
      }
    }
  }
  if (Intersect(a, b)) return true;
  for (int s : na) {
    if (PointDistance(points_[s], b) <= range) return true;
  }
  for (int t : nbv) {
    if (PointDistance(points_[t], a) <= range) return true;
  }
  return false;
}

double PartitionGeometry::BoxDistanceBound(const Eigen::Vector3d& p, const Eigen::AlignedBox3d& box) const {
  if (box.isEmpty()) return kInf;
  const int dims = planar_ ? 2 : 3;
  double d2 = 0.0;
  for (int d = 0; d < dims; ++d) {
    const double gap = std::max({box.min()[d] - p[d], p[d] - box.max()[d], 0.0});
    d2 += gap * gap;
  }
  // a relative hair below: PointDistance rounds differently, and ties among
  // robots must be broken by the exact distances
  return std::max(0.0, std::sqrt(d2) * (1.0 - 1e-9) - 1e-12);
}

double PartitionGeometry::PointDistance(const Eigen::Vector3d& p, std::span<const int> hull) const {
  if (hull.empty()) return kInf;
  if (!planar_) {
    return Distance3({.single = &p}, {.points = &points_, .index = hull});
  }
  const Eigen::Vector2d q = p.head<2>();
  const std::size_t n = hull.size();
  if (n == 1) return (q - points_[hull[0]].head<2>()).norm();
  bool inside = n >= 3;
  double best2 = kInf;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = points_[hull[i]].head<2>(), b = points_[hull[i + 1 < n ? i + 1 : 0]].head<2>();
    best2 = std::min(best2, SegmentSquaredDistance(q, a, b));
    const Eigen::Vector2d e = b - a, w = q - a;
    if (e.x() * w.y() - e.y() * w.x() < 0) inside = false;  // hull is counter-clockwise
  }
  return inside ? 0.0 : std::sqrt(best2);
}

}  // namespace cobuild::controller
