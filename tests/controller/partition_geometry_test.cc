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

// The 3-D partition's invariant broke on a false alarm (issue #22): GJK's
// nearest point of a nearly flat tetrahedron, from the Gram matrix, put the
// origin inside it, so two hulls 2.8 cm apart "met" in some vertex orders
// and not in others (set 3 of `cobuild partition --random 500 --robots 12
// --space cones3d --variant swap`, robots 4 and 8 before step 99). Their
// distance, from any vertex order, is what Frank-Wolfe's upper bound gives.
TEST(PartitionGeometry, DistanceIn3dDoesNotDependOnTheVertexOrder) {
  const std::vector<Eigen::Vector3d> points{
      {2.4141691183869574, 2.9186184171784686, 1.3669502099044151},
      {1.0238432894247493, 0.16714411430312703, 0.54775241948914921},
      {2.1630005815862803, 1.6448301180532943, 1.445481111640972},
      {0.043012205120071291, 2.2077095249208005, 1.4636436113748357},
      {2.5873680211294543, 2.4238840690185044, 1.8912739915273167},
      {1.2356559839036638, 0.91832049137826655, 1.6487079221431531},
      {1.1450723355239165, 4.0805092437543031, 2.8320414833044785},
      {0.11605840186097929, 2.3260982990649737, 0.430290733419326},
      {2.5172022427681746, 2.230202760340851, 1.871833119127098},
      {2.3963565118958061, 2.0717809006141974, 0.49976284143404115},
      {0.37222720331563719, 1.5276300649053545, 2.4225653325462764},
      {1.8029102871031635, 3.2075343204051681, 0.72185056665323344},
      {0.84925047944322529, 1.817120311278033, 0.33318339450584028},
      {0.12257910233253912, 3.7574635207618461, 1.8349206120302983},
      {1.8982264090894987, 4.0455786607896709, 1.416032505619385},
      {0.021658067435737401, 1.359022679139092, 0.94137861413840951},
      {0.73351811855482207, 0.09274579245876477, 0.69987962840224782},
      {2.1156840511724839, 3.7235141183515235, 1.9378395300631159},
      {0.13298066035478751, 3.6572689040067727, 0.26641906285894912},
      {1.746682024427384, 3.5485140773907098, 2.3850397295288812},
      {0.039208136071930313, 3.2761555737237291, 1.673596795129066},
      {1.4981900567359467, 1.5230634544624599, 0.43019938541155056},
      {1.9792640575214813, 1.921353974363897, 0.44850236995763954},
      {0.9574443403902535, 1.4369784000617447, 2.1756331780566605},
      {1.1497094273023043, 0.054081856382975045, 1.2907259833768037},
      {5.818035572768089, 0.26626903509162392, 1.056895069641971},
      {3.7570809356691424, 1.8529340964951577, 1.2352241889377855},
      {0.24548845599673957, 0.68652974428543434, 2.8071666038905914},
      {0.55094051827283197, 0.17786883504344164, 2.9543108606943527},
      {3.3896253559768885, 0.1686760982686365, 0.14677866050752306},
      {3.1900588573080735, 0.29859524919198666, 2.668658807716632},
      {3.8019453014452402, 0.14750225378469722, 2.2354858454641069},
      {2.4676894089529151, 2.1648401779248156, 2.715598829967472},
      {2.7950758385165813, 1.8287203245532935, 1.7607880421210886},
      {2.7674941629457206, 0.12673554723530631, 0.38522078551623917},
      {2.6034385845844148, 2.1325828958844055, 2.7972938184686593},
      {3.3022142443511067, 0.60290472393837546, 2.9686506266405588},
      {3.0315816993847609, 0.54494675216213007, 0.48012567239941084},
      {3.9298501746034868, 0.72552921007633908, 0.23615804597625181},
      {0.56670241501713636, 0.23359211729206741, 2.4769683313689526},
      {5.7722176713270361, 1.6883697660653878, 1.0215023503594969},
      {6.9743583406678979, 1.4153035130959819, 0.50790995669782302},
      {5.6302141972851691, 0.20794137212484071, 1.0953888954011433},
      {0.061901806534765652, 1.5204580205546681, 2.7393854520970429},
      {3.0093050322247903, 0.61845977577884637, 2.9856743340862115},
  };
  const PartitionGeometry g(points, false);
  std::vector<int> a(24), b(21);
  for (int i = 0; i < 24; ++i) a[i] = i;
  for (int i = 0; i < 21; ++i) b[i] = 24 + i;
  std::mt19937 rng(1);
  for (int order = 0; order < 50; ++order) {
    EXPECT_NEAR(g.Distance(a, b), 0.02816, 5e-5) << "order " << order;
    EXPECT_FALSE(g.Intersect(a, b)) << "order " << order;
    EXPECT_FALSE(g.HullsMeet(b, a)) << "order " << order;
    std::shuffle(a.begin(), a.end(), rng);
    std::shuffle(b.begin(), b.end(), rng);
  }
}

// `size` random sites (ascending, without repeats), their membership flags
// and hull, a site to remove (a hull vertex, the usual case, or any member
// every third trial) and the sites without it: for HullWithout against Hull.
struct Removal {
  std::vector<int> set, hull, rest;
  std::vector<char> member;
  int gone{-1};
};
Removal RandomRemoval(const PartitionGeometry& g, std::mt19937& rng, int size, int trial) {
  Removal r;
  for (int k = 0; k < size; ++k) r.set.push_back(static_cast<int>(rng() % g.size()));
  std::sort(r.set.begin(), r.set.end());
  r.set.erase(std::unique(r.set.begin(), r.set.end()), r.set.end());
  r.member.assign(g.size(), 0);
  for (int s : r.set) r.member[static_cast<std::size_t>(s)] = 1;
  r.hull = g.Hull(r.set);
  r.gone = trial % 3 == 0 ? r.set[rng() % r.set.size()] : r.hull[rng() % r.hull.size()];
  for (int s : r.set) {
    if (s != r.gone) r.rest.push_back(s);
  }
  return r;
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
    const Removal r = RandomRemoval(g, rng, 1 + trial % 60, trial);
    ASSERT_EQ(coords(g.HullWithout(r.hull, r.gone, r.set, r.member)), coords(g.Hull(r.rest))) << trial;
  }
}

// 3-D (the cone space): half the points on a coarse grid (coplanar and
// collinear runs, where the touching tolerance decides), half anywhere.
std::vector<Eigen::Vector3d> Points3d(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(0, 4);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    pts.push_back(i % 2 ? Eigen::Vector3d(p.array().round()) : p);
  }
  return pts;
}

TEST(PartitionGeometry, HullWithoutEqualsHullIn3d) {
  std::mt19937 rng(21);
  const PartitionGeometry g(Points3d(rng, 300), false);
  for (int trial = 0; trial < 200; ++trial) {
    const Removal r = RandomRemoval(g, rng, 2 + trial % 40, trial);
    ASSERT_EQ(g.HullWithout(r.hull, r.gone, r.set, r.member), g.Hull(r.rest)) << trial;
  }
}

// The direction a 3-D HullsMeet found two sets apart along is a hint: kept
// across tests of sets that change a site at a time, stale or wrong, the
// answer is the one without it.
TEST(PartitionGeometry, AnApartHintNeverChangesHullsMeet) {
  // by hand: two unit cubes' corners 1 m apart along x, then touching
  std::vector<Eigen::Vector3d> pts;
  for (double x0 : {0.0, 2.0, 1.0}) {
    for (int k = 0; k < 8; ++k) pts.push_back({x0 + (k & 1), static_cast<double>((k >> 1) & 1), static_cast<double>(k >> 2)});
  }
  const PartitionGeometry cubes(pts, false);
  const std::vector<int> a{0, 1, 2, 3, 4, 5, 6, 7}, b{8, 9, 10, 11, 12, 13, 14, 15}, touching{16, 17, 18, 19, 20, 21, 22, 23};
  Eigen::Vector3d apart = Eigen::Vector3d::Zero();
  EXPECT_FALSE(cubes.HullsMeet(a, b, &apart));
  EXPECT_NEAR(apart.normalized().x(), 1.0, 1e-9) << apart.transpose();  // from a towards b
  EXPECT_FALSE(cubes.HullsMeet(a, b, &apart));  // decided by the hint
  EXPECT_TRUE(cubes.HullsMeet(a, touching, &apart));  // the hint's gap is closed: GJK decides
  Eigen::Vector3d wrong(-1.0, 0.0, 0.0);  // pointing back: no gap along it
  EXPECT_FALSE(cubes.HullsMeet(a, b, &wrong));
  EXPECT_NEAR(wrong.normalized().x(), 1.0, 1e-9);

  // random clusters, one of them grown a site at a time, the hint kept throughout
  std::mt19937 rng(31);
  const PartitionGeometry g(Points3d(rng, 300), false);
  int meets = 0, apart_count = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Vector3d c = g.point(static_cast<int>(rng() % g.size()));
    std::vector<int> mine, theirs;
    for (int s = 0; s < static_cast<int>(g.size()); ++s) {
      const double d = (g.point(s) - c).norm();
      if (d < 0.8) mine.push_back(s);
      else if (d > 1.6 && d < 2.4 && g.point(s).x() > c.x()) theirs.push_back(s);
    }
    std::vector<int> hull = g.Hull(mine);
    const std::vector<int> other = g.Hull(theirs);
    Eigen::Vector3d hint = Eigen::Vector3d::Zero();
    for (int step = 0; step < 30; ++step) {
      const int site = static_cast<int>(rng() % g.size());
      const std::vector<int> grown = g.GrownHullPoints(hull, site);
      const bool expected = g.HullsMeet(grown, other);
      ASSERT_EQ(g.HullsMeet(grown, other, &hint), expected) << trial << " " << step;
      (expected ? meets : apart_count) += 1;
      if (step % 3 == 0) hull = g.HullWith(hull, site);  // the set changes a site at a time
    }
  }
  EXPECT_GT(meets, 100);
  EXPECT_GT(apart_count, 100);
}

// GrownHullPoints is the grown hull's point set: its hull is HullWith's,
// and it meets what HullWith meets (in the plane it is HullWith).
TEST(PartitionGeometry, GrownHullPointsSpanTheGrownHull) {
  std::mt19937 rng(23);
  const PartitionGeometry g(Points3d(rng, 300), false);
  // the points within 1.2 of a random one: hulls near each other
  auto cluster = [&] {
    const Eigen::Vector3d c = g.point(static_cast<int>(rng() % g.size()));
    std::vector<int> set;
    for (int s = 0; s < static_cast<int>(g.size()); ++s) {
      if ((g.point(s) - c).norm() < 1.2) set.push_back(s);
    }
    return g.Hull(set);
  };
  int meets = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::vector<int> h = cluster(), x = cluster();
    const int site = static_cast<int>(rng() % g.size());
    const std::vector<int> points = g.GrownHullPoints(h, site);
    ASSERT_TRUE(std::is_sorted(points.begin(), points.end()));
    ASSERT_EQ(g.Hull(points), g.HullWith(h, site)) << trial;
    const bool grown_meets = g.HullsMeet(g.HullWith(h, site), x);
    ASSERT_EQ(g.HullsMeet(points, x), grown_meets) << trial;
    meets += grown_meets;
  }
  EXPECT_GT(meets, 30);
  EXPECT_LT(meets, 270);
  RandomHulls plane(29, 200);
  const std::vector<int> h = plane.Cluster(2.0);
  EXPECT_EQ(plane.g.GrownHullPoints(h, 7), plane.g.HullWith(h, 7));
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

TEST(PartitionGeometry, TrianglesSurelyMeetOnlyWhenTheyMeet) {
  // hand-made: two triangles sharing a corner meet (touching counts); apart by
  // a hair they do not; a flat one is left undecided even when it meets
  const PartitionGeometry t = Plane({{0, 0, 0}, {1, 0, 0}, {0, 1, 0},          // 0 1 2
                                     {1, 0, 0}, {2, 0, 0}, {2, 1, 0},          // 3 4 5: corner 3 on 1
                                     {1.000001, 0, 0}, {2, -1, 0}, {2, 1, 0},  // 6 7 8: 1 µm off
                                     {-1, 0.5, 0}, {0.5, 0.5, 0}, {2, 0.5, 0}});  // 9 10 11: in line
  EXPECT_TRUE(t.TrianglesSurelyMeet({0, 1, 2}, {3, 4, 5}));
  EXPECT_TRUE(t.TrianglesSurelyMeet({0, 2, 1}, {5, 4, 3}));  // either orientation
  EXPECT_FALSE(t.TrianglesSurelyMeet({0, 1, 2}, {6, 7, 8}));
  EXPECT_FALSE(t.TrianglesSurelyMeet({0, 1, 2}, {9, 10, 11}));
  EXPECT_FALSE(PartitionGeometry({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, false).TrianglesSurelyMeet({0, 1, 2}, {0, 1, 3}));
  // random ones: true exactly when the hulls of the two meet
  RandomHulls random(5, 60);
  const PartitionGeometry& g = random.g;
  int meets = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::array<int, 3> a, b;
    for (int& s : a) s = static_cast<int>(random.rng() % g.size());
    for (int& s : b) s = static_cast<int>(random.rng() % g.size());
    const std::vector<int> ha = g.Hull(a), hb = g.Hull(b);
    if (ha.size() < 3 || hb.size() < 3) continue;
    const bool meet = g.HullsMeet(ha, hb);
    ASSERT_EQ(g.TrianglesSurelyMeet(a, b), meet) << trial;
    meets += meet;
  }
  EXPECT_GT(meets, 100);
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
    std::vector<int> cap = g.HullCap(h, site);
    ASSERT_EQ(g.HullsMeet(cap, x), grown_meets) << trial;
    // a counter-clockwise polygon, as HullsMeet wants: Hull's own order, from any vertex
    const std::vector<int> canonical = g.Hull(cap);
    if (!cap.empty()) std::rotate(cap.begin(), std::find(cap.begin(), cap.end(), canonical[0]), cap.end());
    ASSERT_EQ(cap, canonical) << trial;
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
