// The partition's geometry (paper III): hulls, the stealable test of Fig. 1,
// and the incremental hull updates against recomputation.
#include "controller/partition_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "controller/hull_vertex_swap.h"

namespace cobuild::controller {
namespace {

PartitionGeometry Plane(std::vector<Eigen::Vector3d> points) { return PartitionGeometry(std::move(points), true); }

// Random points in [0, 10]² and the hulls of random clusters of them: hulls
// near each other, some meeting and some apart.
struct RandomHulls {
  RandomHulls(unsigned seed, int n) : rng(seed), g(Points(rng, n), true) {}
  static std::vector<Eigen::Vector3d> Points(std::mt19937& rng, int n) {
    std::uniform_real_distribution<double> u(0, 10);
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i < n; ++i) pts.push_back({u(rng), u(rng), 0});
    return pts;
  }
  // about half of the points within `radius` of a random centre
  std::vector<int> Cluster(double radius) {
    std::uniform_real_distribution<double> u(0, 10);
    const Eigen::Vector3d c(u(rng), u(rng), 0);
    std::vector<int> set;
    for (int s = 0; s < static_cast<int>(g.size()); ++s) {
      if ((g.point(s) - c).norm() < radius && rng() % 2) set.push_back(s);
    }
    return g.Hull(set);
  }
  std::mt19937 rng;
  PartitionGeometry g;
};

TEST(PartitionGeometry, FigureOneLeftAddingTheSiteWouldCollide) {
  // P: a triangle; R: a partition between P and the candidate site v
  const PartitionGeometry g = Plane({{0, 0, 0}, {1, 0, 0}, {0, 1, 0},   // P: 0 1 2
                                     {2, 0.4, 0}, {2, 0.6, 0},          // R: 3 4
                                     {3, 0.5, 0}});                      // v: 5
  const std::vector<int> p = g.Hull(std::vector<int>{0, 1, 2});
  const std::vector<int> r = g.Hull(std::vector<int>{3, 4});
  EXPECT_FALSE(g.Intersect(p, r));
  const std::vector<int> grown = g.HullWith(p, 5);
  EXPECT_TRUE(g.Intersect(grown, r));  // the triangle (v, tangents) crosses R
}

TEST(PartitionGeometry, FigureOneRightTheSiteIsACandidate) {
  const PartitionGeometry g = Plane({{0, 0, 0}, {1, 0, 0}, {0, 1, 0},   // P
                                     {2, 3, 0}, {2, 4, 0},              // R, out of the way
                                     {1.5, 0.5, 0}});                    // v
  const std::vector<int> p = g.Hull(std::vector<int>{0, 1, 2});
  const std::vector<int> grown = g.HullWith(p, 5);
  EXPECT_FALSE(g.Intersect(grown, g.Hull(std::vector<int>{3, 4})));
  EXPECT_EQ(grown.size(), 4u);
}

TEST(PartitionGeometry, TouchingHullsIntersect) {
  // two unit squares sharing the edge x = 1
  const PartitionGeometry g = Plane({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                     {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0},
                                     {1.000001, 0, 0}, {2, 0.5, 0}, {1.000001, 1, 0}});
  const auto a = g.Hull(std::vector<int>{0, 1, 2, 3});
  EXPECT_TRUE(g.Intersect(a, g.Hull(std::vector<int>{4, 5, 6, 7})));
  // 1 µm apart: disjoint
  EXPECT_FALSE(g.Intersect(a, g.Hull(std::vector<int>{8, 9, 10})));
  // a corner touching a corner
  const PartitionGeometry h = Plane({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 0}, {2, 2, 0}, {1, 2, 0}});
  EXPECT_TRUE(h.Intersect(h.Hull(std::vector<int>{0, 1, 2}), h.Hull(std::vector<int>{2, 3, 4, 5})));
}

TEST(PartitionGeometry, CollinearAndTinyHulls) {
  const PartitionGeometry g = Plane({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {1.5, 0, 0}, {5, 0, 0}, {1.5, 1, 0}});
  // collinear sites: the hull is the two end points
  EXPECT_EQ(g.Hull(std::vector<int>{0, 1, 2, 3}), (std::vector<int>{0, 3}));
  // overlapping collinear segments meet; collinear disjoint ones do not
  EXPECT_TRUE(g.Intersect(std::vector<int>{0, 2}, std::vector<int>{1, 3}));
  EXPECT_FALSE(g.Intersect(std::vector<int>{0, 1}, std::vector<int>{2, 3}));
  // a point on a segment meets it; a point off its line does not
  EXPECT_TRUE(g.Intersect(std::vector<int>{4}, std::vector<int>{0, 3}));
  EXPECT_FALSE(g.Intersect(std::vector<int>{6}, std::vector<int>{0, 3}));
  EXPECT_FALSE(g.Intersect(std::vector<int>{5}, std::vector<int>{0, 3}));
  // one and two sites are their own hull; nothing meets the empty hull
  EXPECT_EQ(g.Hull(std::vector<int>{6}), (std::vector<int>{6}));
  EXPECT_FALSE(g.Intersect(std::vector<int>{}, std::vector<int>{0, 3}));
  EXPECT_TRUE(g.Intersect(std::vector<int>{5}, std::vector<int>{5}));
  EXPECT_NEAR(g.Distance(std::vector<int>{6}, std::vector<int>{0, 3}), 1.0, 1e-12);
}

TEST(PartitionGeometry, HullWithEqualsHull) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 10);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 400; ++i) pts.push_back({std::round(u(rng)), std::round(u(rng)), 0});  // many collinear
  const PartitionGeometry g = Plane(pts);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<int> set;
    for (int k = 0; k < 3 + trial % 20; ++k) set.push_back(static_cast<int>(rng() % 400));
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
    const std::vector<int> hull = g.Hull(set);
    const int extra = static_cast<int>(rng() % 400);
    std::vector<int> all = hull;
    all.push_back(extra);
    std::vector<int> expected = g.Hull(all);
    std::vector<int> got = g.HullWith(hull, extra);
    // same point set (duplicates of a grid point may keep either index)
    auto coords = [&](const std::vector<int>& h) {
      std::vector<std::pair<double, double>> c;
      for (int s : h) c.push_back({g.point(s).x(), g.point(s).y()});
      std::sort(c.begin(), c.end());
      return c;
    };
    ASSERT_EQ(coords(got), coords(expected)) << trial;
  }
}

TEST(PartitionGeometry, ConesIn3d) {
  const PartitionGeometry g({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},   // a tetrahedron
                             {0.2, 0.2, 0.2},                               // inside it
                             {1, 1, 1}, {2, 2, 2}, {1, 1, 0.5}},            // outside
                            false);
  EXPECT_EQ(g.Hull(std::vector<int>{0, 1, 2, 3, 4}), (std::vector<int>{0, 1, 2, 3}));
  const std::vector<int> tet{0, 1, 2, 3};
  EXPECT_TRUE(g.Intersect(tet, std::vector<int>{4}));
  EXPECT_FALSE(g.Intersect(tet, std::vector<int>{5, 6}));
  // the cone from a tetrahedron to (1, 1, 1) swallows nothing of {(2,2,2)} but meets (1,1,0.5)? no: outside
  EXPECT_FALSE(g.Intersect(std::vector<int>{0, 1, 2, 3, 5}, std::vector<int>{6}));
  EXPECT_NEAR(g.Distance(tet, std::vector<int>{5}), std::sqrt(3.0) - 1.0 / std::sqrt(3.0), 1e-9);
  // touching at a vertex counts
  EXPECT_TRUE(g.Intersect(tet, std::vector<int>{3, 5}));
}

TEST(PartitionGeometry, HullWithoutEqualsHull) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 10);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 600; ++i) {
    // half on a coarse grid (collinear and coincident runs), half anywhere
    pts.push_back(i % 2 ? Eigen::Vector3d(std::round(u(rng)), std::round(u(rng)), 0) : Eigen::Vector3d(u(rng), u(rng), 0));
  }
  const PartitionGeometry g = Plane(pts);
  auto coords = [&](const std::vector<int>& h) {
    std::vector<std::pair<double, double>> c;
    for (int s : h) c.push_back({g.point(s).x(), g.point(s).y()});
    std::sort(c.begin(), c.end());
    return c;
  };
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<int> set;
    for (int k = 0; k < 1 + trial % 60; ++k) set.push_back(static_cast<int>(rng() % pts.size()));
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
    std::vector<char> member(pts.size(), 0);
    for (int s : set) member[static_cast<std::size_t>(s)] = 1;
    const std::vector<int> hull = g.Hull(set);
    // remove a hull vertex (the usual case) or any member
    const int gone = trial % 3 == 0 ? set[rng() % set.size()] : hull[rng() % hull.size()];
    std::vector<int> rest;
    for (int s : set) {
      if (s != gone) rest.push_back(s);
    }
    ASSERT_EQ(coords(g.HullWithout(hull, gone, set, member)), coords(g.Hull(rest))) << trial;
  }
}

TEST(PartitionGeometry, HullsMeetAgreesWithTheSeparatingAxisTest) {
  // HullsMeet walks both hulls at once (rotating calipers); Intersect on the
  // same polygon listed clockwise cannot, and projects on every edge's axis
  RandomHulls random(13, 500);
  const PartitionGeometry& g = random.g;
  int meet = 0, apart = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const std::vector<int> a = random.Cluster(1.5), b = random.Cluster(1.5);
    if (a.size() < 3 || b.size() < 3) continue;
    const std::vector<int> clockwise(b.rbegin(), b.rend());
    const bool expected = g.Intersect(a, clockwise);
    ASSERT_EQ(g.HullsMeet(a, b), expected) << trial;
    ASSERT_EQ(g.Intersect(a, b), expected) << trial;
    (expected ? meet : apart) += 1;
  }
  EXPECT_GT(meet, 100);
  EXPECT_GT(apart, 100);
  // touching: two squares sharing an edge, and sharing one corner only
  const PartitionGeometry t = Plane({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}, {2, 2, 0}, {1, 2, 0}});
  EXPECT_TRUE(t.HullsMeet(t.Hull(std::vector<int>{0, 1, 2, 3}), t.Hull(std::vector<int>{1, 4, 5, 2})));
  EXPECT_TRUE(t.HullsMeet(t.Hull(std::vector<int>{0, 1, 2, 3}), t.Hull(std::vector<int>{2, 5, 6, 7})));
  EXPECT_FALSE(t.HullsMeet(t.Hull(std::vector<int>{0, 1, 3}), t.Hull(std::vector<int>{5, 6, 7})));
  // a pentagram lists convex-position points with every turn to the left;
  // Intersect must not take it for a convex polygon
  std::vector<Eigen::Vector3d> star;
  for (int k = 0; k < 5; ++k) star.push_back({std::cos(2 * M_PI * k / 5), std::sin(2 * M_PI * k / 5), 0});
  star.push_back({0, 0, 0});
  const PartitionGeometry sg = Plane(star);
  EXPECT_TRUE(sg.Intersect(std::vector<int>{0, 2, 4, 1, 3}, std::vector<int>{5}));
}

TEST(PartitionGeometry, TheCapMeetsWhatTheGrownHullMeets) {
  // for a hull X apart from H: HullWith(H, s) meets X iff HullCap(H, s) does
  RandomHulls random(17, 400);
  const PartitionGeometry& g = random.g;
  int tested = 0, meets = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const std::vector<int> h = random.Cluster(2.0), x = random.Cluster(2.0);
    if (h.size() < 3 || x.empty() || g.HullsMeet(h, x)) continue;
    const int site = static_cast<int>(random.rng() % g.size());
    const bool grown_meets = g.HullsMeet(g.HullWith(h, site), x);
    ASSERT_EQ(g.HullsMeet(g.HullCap(h, site), x), grown_meets) << trial;
    ++tested;
    meets += grown_meets;
  }
  EXPECT_GT(tested, 500);
  EXPECT_GT(meets, 50);
  EXPECT_LT(meets, tested - 50);
}

TEST(PartitionGeometry, BoxTestsNeverContradictTheExactOnes) {
  // a hand-worked case: the unit square, a point 2 m right of it and 0.5 m
  // above its top: 2.0616 m from both the square and its box
  const PartitionGeometry sq = Plane({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {3, 1.5, 0}});
  const std::vector<int> square = sq.Hull(std::vector<int>{0, 1, 2, 3});
  const Eigen::AlignedBox3d unit(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 0));
  EXPECT_NEAR(sq.PointDistance(sq.point(4), square), std::sqrt(4.25), 1e-12);
  EXPECT_NEAR(sq.BoxDistanceBound(sq.point(4), unit), std::sqrt(4.25), 1e-8);
  EXPECT_LE(sq.BoxDistanceBound(sq.point(4), unit), sq.PointDistance(sq.point(4), square));
  EXPECT_EQ(sq.BoxDistanceBound(Eigen::Vector3d(0.5, 0.5, 7.0), unit), 0.0);  // in the plane: z does not count
  // random hulls: the box bound never exceeds the distance, and boxes apart
  // mean hulls apart (ClaimWokenSites relies on both)
  RandomHulls random(19, 400);
  const PartitionGeometry& g = random.g;
  auto box_of = [&](const std::vector<int>& hull) {
    Eigen::AlignedBox3d box;
    for (int s : hull) box.extend(g.point(s));
    return box;
  };
  int apart = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const std::vector<int> a = random.Cluster(1.5), b = random.Cluster(1.5);
    if (a.empty() || b.empty()) continue;
    const int site = static_cast<int>(random.rng() % g.size());
    ASSERT_LE(g.BoxDistanceBound(g.point(site), box_of(a)), g.PointDistance(g.point(site), a)) << trial;
    if (g.BoxesApart(box_of(a), box_of(b))) {
      ASSERT_FALSE(g.HullsMeet(a, b)) << trial;
      ++apart;
    }
  }
  EXPECT_GT(apart, 500);
}

}  // namespace
}  // namespace cobuild::controller
