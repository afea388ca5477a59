#pragma once
// Hull vertex swap (paper section III, Algorithm 2; SPEC §5): a distributed,
// equal-mass, convex partitioning of point masses among robots. Each robot is
// an agent that sees only its own partition and the messages of robots within
// comm_radius; a step is one synchronous round of messages.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "controller/partition_geometry.h"

namespace cobuild::controller {

/// Settings of hull vertex swap.
struct PartitionSettings {
  bool planar{true};        ///< floor projection (2-D) or 3-D cones
  double comm_radius{3.0};  ///< m: robots whose hulls are this close exchange messages
  /// The improvement of issue #4: when no single steal helps, two neighbours
  /// may exchange one hull site each if that evens their masses and keeps
  /// every hull disjoint. Off: the paper's plain algorithm.
  bool pair_swaps{false};
  int max_steps{1'000'000};  ///< RunToConvergence stops here
};

/// A location of the partition space and the sum of the masses there
/// (parts sharing a location move between partitions together).
struct Site {
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};  ///< m
  double mass{0.0};                                   ///< >= 0
  std::vector<int> members;                           ///< indices of the merged points
};

/// Merges points whose positions (x, y when planar) are within 1 mm into sites,
/// in order of first appearance; masses add up.
std::vector<Site> MergeSites(std::span<const Eigen::Vector3d> points, std::span<const double> masses,
                             bool planar);

/// eq. 4-5, scaled: what moving a site of mass φ from donor j to receiver i
/// adds to H = Π M, divided by the product of the neighbourhood's masses:
/// φ (M_j − M_i − φ) / M_j. Positive iff the transfer increases H; the same
/// argmax as eq. 4 for one receiver (eq. 6). Never divides by zero: 0 when
/// M_j <= 0. Imbalances smaller than 1e-12 · M_j count as none, so rounding
/// cannot make two robots pass a site back and forth.
double TransferGain(double phi, double m_receiver, double m_donor);

/// What one step did.
struct StepReport {
  int requests{0};   ///< steal requests sent
  int transfers{0};  ///< sites that changed hands
  int aborted{0};    ///< granted transfers withdrawn because of a conflict
};

class PartitionAgent;
struct Request;

/// The team of assembly robots running hull vertex swap over a set of sites.
class HullVertexSwap {
 public:
  /// Deploys one robot per pose and gives each the sites of positive mass
  /// nearest it (Algorithm 2 lines 1-2, a Voronoi partition; ties to the
  /// lower index); zero-mass sites start dormant (SetSiteMass).
  HullVertexSwap(std::vector<Site> sites, std::span<const Eigen::Vector3d> robot_poses,
                 PartitionSettings settings);
  ~HullVertexSwap();
  HullVertexSwap(HullVertexSwap&&) noexcept;

  /// One synchronous round (Algorithm 2 lines 4-11 for every robot).
  StepReport Step();
  /// Steps until a round has no request (converged) or max_steps; the number
  /// of steps taken, the converging round included.
  int RunToConvergence();
  /// The last step made no request.
  bool converged() const { return converged_; }

  /// Changes a site's mass (construction proceeds); the partition keeps
  /// rebalancing from its current state. A site of zero mass is dormant: it
  /// belongs to no robot and is in no hull, so that sites nobody wants yet
  /// (no part placeable, or all placed) do not pin the hulls; when it gains
  /// mass, the nearest robot that can take it in claims it at the next step.
  void SetSiteMass(int site, double mass);

  /// Robot r leaves the team for good (it is lost): its sites are dormant
  /// for a moment and the others take them in as they take in a site that
  /// gains mass (the nearest that can, at the next step). It sends and hears
  /// nothing from now on.
  void Leave(int robot);
  bool gone(int robot) const { return gone_[robot] != 0; }

  int robots() const { return static_cast<int>(agents_.size()); }
  /// The robot that owns a site; -1 for a dormant one (zero mass).
  int owner(int site) const { return owner_[site]; }
  /// The sites robot r owns, ascending.
  const std::vector<int>& sites_of(int robot) const;
  /// M_P of robot r (eq. 1).
  double mass_of(int robot) const;
  std::int64_t messages_sent(int robot) const;
  const std::vector<Site>& sites() const { return sites_; }
  const PartitionGeometry& geometry() const { return geometry_; }

  /// The invariant: the closed hulls of all partitions (as the robots hold
  /// and broadcast them) are pairwise disjoint. Exact in 2-D.
  bool HullsPairwiseDisjoint() const;
  /// Every robot's hull, kept up incrementally, equals the hull of its
  /// partition recomputed from scratch (so the invariant above is about the
  /// true partitions).
  bool HullsMatchPartitions() const;
  /// σ of the partition masses (of the robots that did not leave).
  double MassStddev() const;

 private:
  void ClaimWokenSites();

  std::vector<Site> sites_;
  PartitionGeometry geometry_;
  PartitionSettings settings_;
  std::vector<int> owner_;
  std::vector<char> gone_;  // robots that left (Leave)
  std::vector<int> woken_;  // sites that gained mass, to be claimed
  std::vector<std::pair<double, int>> claim_bounds_;  // ClaimWokenSites' buffer
  std::vector<std::unique_ptr<PartitionAgent>> agents_;
  // who heard whom, per pair i < j, and at which shape versions, losses and
  // gains of the two robots (whether both had hulls then); for a pair in
  // range, a site of each within range of each other, if known
  struct InRange {
    bool known{false};
    std::uint64_t version_a{0}, version_b{0};
    std::uint64_t losses_a{0}, losses_b{0};
    std::uint64_t gains_a{0}, gains_b{0};
    bool hulls{false};
    bool near{false};
    std::array<int, 2> witness{-1, -1};
  };
  std::vector<InRange> range_cache_;
  std::vector<std::vector<int>> in_range_;  // per robot, the robots it hears this step
  // Step's per-robot buffers, kept between steps so that a quiet step allocates nothing
  std::vector<Eigen::AlignedBox3d> boxes_;
  std::vector<std::vector<Request>> inbox_;
  std::vector<char> requesting_;
  bool converged_{false};
};

}  // namespace cobuild::controller
