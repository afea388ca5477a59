#pragma once
// Geometry of hull vertex swap (paper section III): convex hulls of site sets
// and closed-hull intersection tests, in the floor plane (2-D, exact integer
// arithmetic on a 1 µm grid) or in 3-D (GJK on point sets, for the cone space).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <span>
#include <vector>

namespace cobuild::controller {

/// Sites of one partition space with the predicates the algorithm needs.
/// Sites are referred to by index.
class PartitionGeometry {
 public:
  /// `points` in metres; `planar` uses x and y only (the floor projection).
  PartitionGeometry(std::vector<Eigen::Vector3d> points, bool planar);

  bool planar() const { return planar_; }
  std::size_t size() const { return points_.size(); }
  const Eigen::Vector3d& point(int site) const { return points_[site]; }

  /// The vertices of the convex hull of `sites` (extreme points only: collinear
  /// and interior sites are left out), in a canonical order (2-D:
  /// counter-clockwise from the lowest-leftmost). 0, 1 or 2 sites are their own hull.
  std::vector<int> Hull(std::span<const int> sites) const;

  /// Hull(hull ∪ {site}) for a hull returned by Hull(): in the plane an
  /// O(|hull|) insertion, with the same result as Hull().
  std::vector<int> HullWith(const std::vector<int>& hull, int site) const;

  /// A vertex list whose convex hull is that of HullWith(hull, site), for the
  /// tests that take one (HullsMeet, Intersect, Distance): in the plane
  /// HullWith itself (HullsMeet wants the polygon); in 3-D the hull's
  /// vertices and the site, ascending, without finding which of them stay
  /// vertices (GJK takes any point set and meets the same hull).
  std::vector<int> GrownHullPoints(const std::vector<int>& hull, int site) const;

  /// What HullWith(hull, site) adds to the hull, within its hull: the
  /// triangle of the site and the two ends of the chain of edges it sees,
  /// counter-clockwise (empty when the site is inside). A
  /// hull disjoint from another stays so after the growth iff this cap does:
  /// a small polygon to test instead of the whole grown hull. Outside the
  /// plane the whole grown hull (GrownHullPoints), for hulls of fewer than 3
  /// vertices HullWith.
  std::vector<int> HullCap(const std::vector<int>& hull, int site) const;

  /// Hull(sites \ {site}) for `hull` = Hull(sites), where `sites` is ascending
  /// and `member` tells membership of it: the same result as Hull(). In the
  /// plane only the sites in the triangle that the removed vertex spans with
  /// its two neighbours can become vertices, and a grid over all sites finds
  /// them, so a large partition is not sorted again. In 3-D only the sites
  /// outside the hull of the other vertices can (one point test each), and
  /// the hull is found among those and the other vertices.
  std::vector<int> HullWithout(const std::vector<int>& hull, int site, std::span<const int> sites,
                               const std::vector<char>& member) const;

  /// Whether the closed convex hulls of two vertex lists meet (touching
  /// counts). In the plane the lists must be hulls in order (as Hull()
  /// returns them, or reversed): their edges are the axes tested. Empty
  /// lists meet nothing. Exact in 2-D.
  bool Intersect(std::span<const int> a, std::span<const int> b) const;

  /// Intersect() for vertex lists that Hull(), HullWith() or HullWithout()
  /// returned (or subsequences of them): counter-clockwise convex polygons in
  /// the plane, tested in O(|a| + |b|) without checking that they are.
  bool HullsMeet(std::span<const int> a, std::span<const int> b) const { return HullsMeet(a, b, nullptr); }

  /// HullsMeet that in 3-D first tries `apart`, a direction along which two
  /// such sets were apart before (a test's grown hull and a neighbour's hull
  /// change by a site at a time): they are apart while their projections
  /// on it are, by more than touching. When GJK finds them apart, `apart`
  /// becomes the direction it found. A hint only (zero: none; ignored in the
  /// plane): the answer is the same without it.
  bool HullsMeet(std::span<const int> a, std::span<const int> b, Eigen::Vector3d* apart) const;

  /// A sure but partial test of whether two closed triangles meet, for
  /// ruling out growths cheaply: true only in the plane, when neither
  /// triangle is flat and they meet (exactly, as HullsMeet); false when
  /// they are apart or it cannot tell (3-D, a flat triangle).
  bool TrianglesSurelyMeet(std::array<int, 3> a, std::array<int, 3> b) const;

  /// Whether hulls with vertices in these two boxes are certainly apart for
  /// HullsMeet (the boxes are apart by more than its rounding and touching
  /// tolerance): a cheap test before it.
  bool BoxesApart(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) const;

  /// Euclidean distance between the convex hulls of two vertex sets (0 when
  /// they meet; +inf when either is empty), m.
  double Distance(std::span<const int> a, std::span<const int> b) const;

  /// Distance(a, b) <= range, deciding early where it can (bounding boxes,
  /// then a pair of vertices in range) instead of computing the distance.
  /// When a pair of vertices (one of a, one of b) in range decided it, they
  /// go to `witness` (else it is left as it was).
  bool WithinDistance(std::span<const int> a, std::span<const int> b, double range,
                      std::array<int, 2>* witness = nullptr) const;

  /// A lower bound of PointDistance(p, hull) for a hull whose vertices lie
  /// in `box` (the distance to the box, in the plane when planar, less a
  /// hair for rounding); +inf for an empty box.
  double BoxDistanceBound(const Eigen::Vector3d& p, const Eigen::AlignedBox3d& box) const;

  /// Distance from a point to the hull of a vertex set, m (+inf when empty).
  double PointDistance(const Eigen::Vector3d& p, std::span<const int> hull) const;

 private:
  std::vector<Eigen::Vector3d> points_;
  std::vector<std::array<long long, 2>> grid_;  // 2-D: x, y in µm
  bool planar_;
  bool narrow_{true};  // 2-D: every coordinate small enough for 64-bit predicates
  // 2-D: a bucket grid over all sites (about two per cell), for HullWithout
  double cell_size_{1.0};
  Eigen::Vector2d cell_origin_{Eigen::Vector2d::Zero()};
  int cells_x_{0}, cells_y_{0};
  std::vector<int> cell_start_;  // sites of cell c: cell_sites_[cell_start_[c] .. cell_start_[c + 1])
  std::vector<int> cell_sites_;
};

}  // namespace cobuild::controller
