#include "controller/hull_vertex_swap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "controller/partition_experiment.h"

namespace cobuild::controller {
namespace {

// ---- the stealable test, paper Fig. 1 ----

// ---- ΔH (eq. 4-5) ----

TEST(TransferGain, ExhaustiveTinyCasesIncreaseH) {
  // every transfer the gain allows increases H = M_i M_j (log space); none that it refuses would
  int checked = 0;
  for (int mi = 0; mi <= 12; ++mi) {
    for (int mj = 0; mj <= 12; ++mj) {
      for (int phi = 0; phi <= mj; ++phi) {
        const double gain = TransferGain(phi, mi, mj);
        const double before = std::log(static_cast<double>(mi)) + std::log(static_cast<double>(mj));
        const double after = std::log(static_cast<double>(mi + phi)) + std::log(static_cast<double>(mj - phi));
        if (gain > 0.0) {
          EXPECT_TRUE(after > before || (mi == 0 && std::isfinite(after))) << mi << " " << mj << " " << phi;
          // hand-worked eq. 4 / Π M_k: φ (M_j − M_i − φ) / M_j
          EXPECT_DOUBLE_EQ(gain, phi * (mj - mi - phi) / static_cast<double>(mj));
        } else {
          EXPECT_FALSE(after > before && mi > 0) << mi << " " << mj << " " << phi;
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_EQ(TransferGain(1.0, 0.0, 0.0), 0.0);  // never divides by zero
  EXPECT_EQ(TransferGain(0.0, 0.0, 5.0), 0.0);  // a zero-mass site helps no one
}

TEST(HullVertexSwap, EveryStepIncreasesH) {
  std::mt19937_64 rng(9);
  int transfers = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const PointSet set = RandomPointSet(trial, 6 + trial % 10, PointDistribution::kUniform);
    std::vector<Eigen::Vector3d> poses;
    std::uniform_real_distribution<double> u(0.0, 10.0);
    for (int r = 0; r < 2 + trial % 3; ++r) poses.push_back({u(rng), u(rng), 0});
    HullVertexSwap hvs(MergeSites(set.positions, set.masses, true), poses, {});
    auto log_h = [&] {
      double h = 0.0;
      for (int r = 0; r < hvs.robots(); ++r) h += std::log(hvs.mass_of(r));
      return h;
    };
    for (int step = 0; step < 200 && !hvs.converged(); ++step) {
      const double before = log_h();
      const StepReport report = hvs.Step();
      if (report.transfers > 0) {
        transfers += report.transfers;
        // H may start at 0 (an empty partition); then it may only grow
        if (std::isfinite(before)) {
          ASSERT_GT(log_h(), before);
        }
      } else {
        ASSERT_EQ(log_h(), before);
      }
    }
    ASSERT_TRUE(hvs.converged());
  }
  EXPECT_GT(transfers, 30);
}

// ---- the invariant and convergence on many random runs ----


TEST(HullVertexSwap, HullsStayDisjointWithLimitedRange2d) {
  for (const auto distribution : {PointDistribution::kUniform, PointDistribution::kGauss}) {
    for (const bool swaps : {false, true}) {
      ExperimentConfig config;
      config.robots = 8;
      config.sets = 25;
      config.seed = swaps ? 11 : 12;
      config.settings.comm_radius = 2.5;  // in a 10 m square: many robots out of range
      config.settings.pair_swaps = swaps;
      const ExperimentResult r = RunExperiment(config, 150, distribution);
      EXPECT_TRUE(r.invariant_held);
      EXPECT_TRUE(r.hulls_matched);  // the robots' incremental hulls, after every step
      EXPECT_TRUE(r.rebuilt_every_step);
      EXPECT_TRUE(r.all_converged);
      EXPECT_LT(r.sigma_ratio_mean, r.voronoi_ratio_mean);
    }
  }
}

// The search is kept fast by shortcuts that must change no decision (a
// refusal memo, sure refusals of swaps by triangles, a site within reach of a
// vertex): steps, messages and σ on fixed sets, pinned to what the search
// without those shortcuts found (the binary of b8604f5, `cobuild partition
// --random 300 --robots 8 --sets 6 --seed 5 --comm-radius 4 --variant V` and
// `--random 120 --robots 4 --sets 2 --seed 5 --space cones3d --variant swap`).
TEST(HullVertexSwap, DecisionsArePinnedOnFixedSets) {
  struct Pinned {
    bool planar, swaps;
    int points, robots, sets;
    double comm_radius;
    int steps;          // over all sets
    double messages;    // per robot, mean over sets
    double sigma_mean;  // σ(M) / mean point mass
  };
  for (const Pinned& pin : {Pinned{true, false, 300, 8, 6, 4.0, 587, 227.77083333333334, 0.35348386112224145},
                            Pinned{true, true, 300, 8, 6, 4.0, 632, 248.60416666666666, 0.2470514618570275},
                            Pinned{false, true, 120, 4, 2, 1e9, 59, 68.875, 0.10750097703842834}}) {
    ExperimentConfig config;
    config.robots = pin.robots;
    config.sets = pin.sets;
    config.seed = 5;
    config.settings.planar = pin.planar;
    config.settings.pair_swaps = pin.swaps;
    config.settings.comm_radius = pin.comm_radius;
    const ExperimentResult r = RunExperiment(config, pin.points, PointDistribution::kUniform);
    EXPECT_EQ(std::lround(r.steps_mean * pin.sets), pin.steps) << pin.planar << pin.swaps;
    EXPECT_DOUBLE_EQ(r.messages_per_robot_mean, pin.messages) << pin.planar << pin.swaps;
    EXPECT_NEAR(r.sigma_ratio_mean, pin.sigma_mean, 1e-12) << pin.planar << pin.swaps;
    EXPECT_TRUE(r.invariant_held && r.all_converged);
  }
}

TEST(HullVertexSwap, HullsStayDisjointWithLimitedRange3d) {
  ExperimentConfig config;
  config.robots = 4;
  config.sets = 4;
  config.settings.planar = false;
  config.settings.comm_radius = 4.0;
  const ExperimentResult r = RunExperiment(config, 60, PointDistribution::kUniform);
  EXPECT_TRUE(r.invariant_held);
  EXPECT_TRUE(r.hulls_matched);
  EXPECT_TRUE(r.all_converged);
  EXPECT_LT(r.sigma_ratio_mean, r.voronoi_ratio_mean);
}

TEST(HullVertexSwap, ConvergesWithEqualAndZeroMasses) {
  std::vector<Eigen::Vector3d> points;
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 12; ++x) points.push_back({0.5 * x, 0.5 * y, 0});
  }
  const std::vector<Eigen::Vector3d> poses{{0, 0, 0}, {0.2, 0, 0}, {5, 5, 0}, {0.1, 0.1, 0}};
  // all equal: terminates (no ping-pong), and evens out to within one site's mass
  HullVertexSwap equal(MergeSites(points, std::vector<double>(points.size(), 1.0), true), poses, {});
  const int steps = equal.RunToConvergence();
  EXPECT_TRUE(equal.converged());
  EXPECT_LT(steps, 1000);
  EXPECT_TRUE(equal.HullsPairwiseDisjoint());
  for (int r = 0; r < equal.robots(); ++r) EXPECT_GT(equal.mass_of(r), 0.0);
  // all zero: nothing to do, at once
  HullVertexSwap zero(MergeSites(points, std::vector<double>(points.size(), 0.0), true), poses, {});
  EXPECT_EQ(zero.RunToConvergence(), 1);
  // a robot deployed far away starts empty and is filled
  const std::vector<Eigen::Vector3d> far{{0, 0, 0}, {50, 50, 0}};
  PartitionSettings in_range;
  in_range.comm_radius = 200.0;  // it may steal up to 100 m away
  HullVertexSwap empty(MergeSites(points, std::vector<double>(points.size(), 1.0), true), far, in_range);
  EXPECT_TRUE(empty.sites_of(1).empty());
  empty.RunToConvergence();
  EXPECT_GT(empty.mass_of(1), 0.0);
  EXPECT_TRUE(empty.HullsPairwiseDisjoint());
}

TEST(HullVertexSwap, RebalancesFromItsCurrentStateWhenMassesChange) {
  const PointSet set = RandomPointSet(3, 200, PointDistribution::kUniform);
  const std::vector<Eigen::Vector3d> poses{{2, 2, 0}, {8, 2, 0}, {5, 8, 0}};
  // robot 0's sites go dormant below and it starts again from the edge of
  // the others' hulls, a point: it grows by sites within comm_radius / 2 of
  // it, so it needs a range of a few metres to take its share (with 1.5 m it
  // takes one site, at a corner of a neighbour's hull, and is stuck: README)
  PartitionSettings settings;
  settings.comm_radius = 10.0;
  HullVertexSwap hvs(MergeSites(set.positions, set.masses, true), poses, settings);
  hvs.RunToConvergence();
  const std::vector<int> owner_before = [&] {
    std::vector<int> o;
    for (std::size_t s = 0; s < hvs.sites().size(); ++s) o.push_back(hvs.owner(static_cast<int>(s)));
    return o;
  }();
  // construction placed robot 0's parts: their masses drop to zero, and the
  // sites go dormant (no one's)
  const std::vector<int> done = hvs.sites_of(0);
  for (int s : done) hvs.SetSiteMass(s, 0.0);
  EXPECT_TRUE(hvs.sites_of(0).empty());
  for (int s : done) EXPECT_EQ(hvs.owner(s), -1);
  const double sigma_changed = hvs.MassStddev();
  EXPECT_FALSE(hvs.converged());
  hvs.RunToConvergence();
  EXPECT_TRUE(hvs.HullsPairwiseDisjoint());
  EXPECT_LT(hvs.MassStddev(), 0.5 * sigma_changed);
  EXPECT_GT(hvs.mass_of(0), 0.0);  // the emptied robot took work from the others
  // it moved sites from where they were rather than starting over
  int kept = 0;
  for (std::size_t s = 0; s < owner_before.size(); ++s) kept += hvs.owner(static_cast<int>(s)) == owner_before[s];
  EXPECT_GT(kept, 0);
  // masses going up and down (and to zero) as construction goes on: each
  // robot's M_P (eq. 1, kept as a running sum) stays the sum of its sites
  std::mt19937 rng(4);
  for (int round = 0; round < 50; ++round) {
    for (int k = 0; k < 20; ++k) {
      const int s = static_cast<int>(rng() % hvs.sites().size());
      hvs.SetSiteMass(s, rng() % 4 == 0 ? 0.0 : 0.1 + 0.01 * static_cast<double>(rng() % 90));
    }
    hvs.Step();
    for (int r = 0; r < hvs.robots(); ++r) {
      double sum = 0.0;
      for (int s : hvs.sites_of(r)) sum += hvs.sites()[s].mass;
      ASSERT_NEAR(hvs.mass_of(r), sum, 1e-9 * std::max(1.0, sum)) << round << " robot " << r;
    }
  }
}

TEST(HullVertexSwap, DormantSitesWakeToTheRobotThatCanTakeThemIn) {
  // two rows of sites, y = 0 for robot 0 and y = 4 for robot 1, and a
  // zero-mass site between them at (2, 1), nearer to robot 0's row
  std::vector<Eigen::Vector3d> points;
  std::vector<double> masses;
  for (int x = 0; x < 5; ++x) {
    points.push_back({static_cast<double>(x), 0, 0});
    masses.push_back(1.0);
    points.push_back({static_cast<double>(x), 4, 0});
    masses.push_back(1.0);
  }
  points.push_back({2, 1, 0});
  masses.push_back(0.0);
  const std::vector<Eigen::Vector3d> poses{{2, -1, 0}, {2, 5, 0}};
  HullVertexSwap hvs(MergeSites(points, masses, true), poses, {});
  const int dormant = static_cast<int>(hvs.sites().size()) - 1;
  ASSERT_EQ(hvs.sites()[dormant].position.y(), 1.0);
  EXPECT_EQ(hvs.owner(dormant), -1);  // zero mass: no one's, in no hull
  EXPECT_EQ(hvs.sites_of(0).size(), 5u);
  EXPECT_EQ(hvs.sites_of(1).size(), 5u);
  hvs.SetSiteMass(dormant, 1.0);  // it becomes placeable
  EXPECT_FALSE(hvs.converged());
  hvs.Step();
  EXPECT_EQ(hvs.owner(dormant), 0);  // the nearer hull takes it in
  EXPECT_TRUE(hvs.HullsPairwiseDisjoint());
  hvs.SetSiteMass(dormant, 0.0);  // placed: dormant again
  EXPECT_EQ(hvs.owner(dormant), -1);
  EXPECT_EQ(hvs.sites_of(0).size(), 5u);
}

TEST(HullVertexSwap, ALostRobotsSitesGoToTheOthers) {
  // the two rows again: robot 1 (y = 4) leaves; robot 0, the only one
  // left, takes in all five of its sites at the next step
  std::vector<Eigen::Vector3d> points;
  for (int x = 0; x < 5; ++x) {
    points.push_back({static_cast<double>(x), 0, 0});
    points.push_back({static_cast<double>(x), 4, 0});
  }
  const std::vector<Eigen::Vector3d> poses{{2, -1, 0}, {2, 5, 0}};
  HullVertexSwap hvs(MergeSites(points, std::vector<double>(points.size(), 1.0), true), poses, {});
  hvs.Leave(1);
  EXPECT_TRUE(hvs.gone(1));
  EXPECT_TRUE(hvs.sites_of(1).empty());
  EXPECT_EQ(hvs.mass_of(1), 0.0);
  EXPECT_FALSE(hvs.converged());
  hvs.Step();
  EXPECT_EQ(hvs.sites_of(0).size(), 10u);
  EXPECT_EQ(hvs.MassStddev(), 0.0);  // of the robots still there: one
  hvs.RunToConvergence();
  EXPECT_TRUE(hvs.sites_of(1).empty());  // it never takes a site again

  // 150 random sites among 8 robots: after one leaves, the other seven own
  // every site again, with disjoint hulls, and balance them
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 10.0), m(0.5, 1.5);
  std::vector<Eigen::Vector3d> random_points;
  std::vector<double> masses;
  for (int k = 0; k < 150; ++k) {
    random_points.push_back({u(rng), u(rng), 0});
    masses.push_back(m(rng));
  }
  std::vector<Eigen::Vector3d> robots;
  for (int r = 0; r < 8; ++r) robots.push_back({u(rng), u(rng), 0});
  PartitionSettings settings;
  settings.comm_radius = 4.0;
  HullVertexSwap team(MergeSites(random_points, masses, true), robots, settings);
  team.RunToConvergence();
  team.Leave(3);
  team.RunToConvergence();
  EXPECT_TRUE(team.converged());
  EXPECT_TRUE(team.HullsPairwiseDisjoint());
  EXPECT_TRUE(team.HullsMatchPartitions());
  for (std::size_t site = 0; site < team.sites().size(); ++site) {
    EXPECT_GE(team.owner(static_cast<int>(site)), 0) << "site " << site << " has no owner";
    EXPECT_NE(team.owner(static_cast<int>(site)), 3);
  }
  EXPECT_LT(team.MassStddev(), 2.0);  // balanced again (paper III-C: σ < 2 × the mean point mass, 1 here)
}

TEST(MergeSites, PointsWithinAMillimetreShareASite) {
  const std::vector<Eigen::Vector3d> pts{{0, 0, 0}, {0, 0, 0.1}, {0.0005, 0, 0.2}, {0.01, 0, 0}, {1, 1, 0}};
  const std::vector<double> masses{1, 2, 3, 4, 5};
  const auto planar = MergeSites(pts, masses, true);  // a stack: one site
  ASSERT_EQ(planar.size(), 3u);
  EXPECT_DOUBLE_EQ(planar[0].mass, 6.0);
  EXPECT_EQ(planar[0].members, (std::vector<int>{0, 1, 2}));
  const auto spatial = MergeSites(pts, masses, false);  // in 3-D the stack's levels differ
  EXPECT_EQ(spatial.size(), 5u);
}

}  // namespace
}  // namespace cobuild::controller
