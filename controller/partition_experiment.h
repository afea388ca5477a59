#pragma once
// The paper's partitioning experiment (section III-C, SPEC §9): hull vertex
// swap on random point sets, with the figures `cobuild partition` prints.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "controller/hull_vertex_swap.h"

namespace cobuild::controller {

/// How the random points are placed in Q = [0, 10 m]².
enum class PointDistribution { kUniform, kGauss };

/// A point set: positions (m) and masses (uniform in (0.1, 1] for random sets).
struct PointSet {
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> masses;
};

/// N points in Q = [0, 10]² (z uniform in [0, 3] for the 3-D space):
/// uniform, or a 2-D Gaussian around the centre with σ = 1.5 m clipped to Q.
PointSet RandomPointSet(std::uint64_t seed, int n, PointDistribution distribution);
/// A points file's text (`cobuild partition --points`): CSV with the header
/// `x,y,mass` or `x,y,z,mass`, one point a row. Throws models::InputError
/// at `file`'s line and column for anything else.
PointSet ParsePointsCsv(std::string_view text, const std::string& file);

/// The seed of a run's k-th random set (and of its robots' poses).
std::uint64_t SetSeed(std::uint64_t seed, int k);
/// The robots' deployment poses for a set: uniform in the bounding box of
/// its points, from the set's seed.
std::vector<Eigen::Vector3d> DeploymentPoses(const PointSet& set, int robots, std::uint64_t seed);

/// One configuration of the experiment.
struct ExperimentConfig {
  int robots{5};
  int sets{1};
  std::uint64_t seed{1};
  PartitionSettings settings;
  bool check_invariant_every_step{true};
  /// Recompute the hulls from scratch (HullsMatchPartitions) after every
  /// step up to this many points, else every 1000 steps and at the end.
  int rebuild_hulls_every_step_up_to{20000};
};

/// Figures over the sets of one configuration.
struct ExperimentResult {
  int sets{0};
  double steps_mean{0}, steps_max{0};
  double messages_per_robot_mean{0};
  double wall_ms_mean{0}, wall_ms_max{0}, wall_ms_median{0};
  double sigma_ratio_mean{0}, sigma_ratio_worst{0};    ///< σ(M)/mean point mass, converged
  double voronoi_ratio_mean{0}, voronoi_ratio_worst{0};  ///< the same, initial Voronoi partition
  bool invariant_held{true};   ///< closed hulls pairwise disjoint after every step
  bool hulls_matched{true};    ///< the robots' hulls equal hulls recomputed from scratch
  bool rebuilt_every_step{true};  ///< ... checked after every step (else every 1000)
  bool all_converged{true};
};

/// Runs hull vertex swap on each point set (robots deployed at random poses
/// in Q from the set's seed) to convergence. `sets` empty: random sets of
/// `points` points drawn with `distribution`.
ExperimentResult RunExperiment(const ExperimentConfig& config, int points, PointDistribution distribution,
                               const std::vector<PointSet>& given = {});

}  // namespace cobuild::controller
