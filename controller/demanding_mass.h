#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "controller/log_mass.h"
#include "models/blueprint.h"
#include "models/world.h"

namespace cobuild::controller {

using models::PartIndex;

/// Where a part is in its life. A claimed part is on its way (a delivery robot
/// carries it): for reachability it already counts as placed, for physics it
/// does not (SPEC §6).
enum class PartStatus : std::uint8_t { kUnplaced, kClaimed, kPlaced };

/// dist of a part that no access chain connects to an entry.
inline constexpr int kUnreachable = std::numeric_limits<int>::max();

/// Settings of the mass function.
struct OrderingOptions {
  models::Ordering ordering{models::Ordering::kMass};  ///< eq. 23, or the uniform eq. 10
  int gamma{0};  ///< γ of eq. 21, in {-1, 0, 1}
};

/// Every piece of φ(v) for one part, for `cobuild inspect` and tests.
struct MassTerms {
  int dist{kUnreachable};  ///< access distance (Algorithm 4); kUnreachable for ∞
  bool xi_p{false};        ///< eq. 8: a Gp parent is not placed
  bool xi_r{false};        ///< eq. 9: placing v would shut a deeper part in
  int phi_c{0};            ///< eq. 10
  double kdist{0.0};       ///< eq. 18 (with the 1/2 offset)
  LogMass phi_p;           ///< eq. 15
  LogMass phi_r;           ///< eq. 22 (φ'r)
  LogMass phi;             ///< eq. 23 (or φc for uniform ordering)
  bool placeable{false};   ///< may be placed now
};

/// Why an unplaced part cannot be placed (for deadlock reports).
struct Blocker {
  enum class Rule { kNeedsParent, kWouldShutIn, kNoAccess };
  PartIndex part{-1};
  Rule rule{Rule::kNoAccess};
  PartIndex other{-1};  ///< the unplaced parent, or the part that would be shut in; -1 if none
};

/// The incremental state of the demanding mass (paper section IV, SPEC §4)
/// over one blueprint: which parts are placed or claimed, the access distance
/// dist, the degrees of Gp and G'r, and φ for every part. After Place, Claim
/// or Unclaim only the quantities that change are recomputed: degrees within
/// two hops (paper IV-A) and dist as far as its change propagates.
class DemandingMass {
 public:
  /// The state with nothing placed. `blueprint` must outlive this object.
  DemandingMass(const models::Blueprint& blueprint, OrderingOptions options);

  /// A state recomputed from scratch for the given statuses (one per part);
  /// the reference against which the incremental updates are tested.
  static DemandingMass FromStatuses(const models::Blueprint& blueprint, OrderingOptions options,
                                    std::span<const PartStatus> statuses);

  /// Marks v placed. Precondition: v is not placed. Placing a part that is not
  /// placeable is allowed (it is how tests build arbitrary states).
  void Place(PartIndex v);
  /// Marks an unplaced part claimed. Precondition: status(v) == kUnplaced.
  void Claim(PartIndex v);
  /// Returns a claimed part to unplaced. Precondition: status(v) == kClaimed.
  void Unclaim(PartIndex v);
  /// No robot fits where w goes any more (the parts placed round it leave
  /// no room to stand anywhere on its footprint): SPEC §1's "a robot
  /// standing at the location of w" cannot happen, so w relays no access from
  /// now on, as if claimed for the reachability rule, while it still waits to
  /// be placed; for good, as the floor only closes. Unless w is the last
  /// access left to some part: then the graph's word stands (the part may be
  /// reached from floor between the parts' places), and w may be closed
  /// again later; and unless w is claimed (it relays nothing now, and may
  /// again when unclaimed). Whether w is closed. Precondition: w is not placed.
  bool CloseStanding(PartIndex w);
  bool standing_closed(PartIndex w) const { return closed_[w] != 0; }
  /// A claimed part its robot holds but may not put down now (putting it
  /// down would cut the floor off from another part): it is not about to
  /// go down, so its place relays access in G'r again, as an unplaced
  /// part's does, until TakeUp. It stays claimed (no one else is offered
  /// it). Precondition: status(v) == kClaimed.
  void SetAside(PartIndex v);
  /// Its robot goes to put a set-aside part down: it leaves G'r again, as
  /// when it was claimed. Nothing happens if v is not set aside.
  void TakeUp(PartIndex v);
  bool set_aside(PartIndex v) const { return set_aside_[v] != 0; }

  PartStatus status(PartIndex v) const { return status_[v]; }
  /// Access distance of v; kUnreachable for ∞ and for placed parts.
  int dist(PartIndex v) const { return dist_[v]; }
  /// The demanding mass φ(v); zero for claimed and placed parts.
  LogMass Mass(PartIndex v) const;
  /// All the terms of φ(v) (computed afresh, not from the cache).
  MassTerms Terms(PartIndex v) const;
  /// An unplaced part: φc(v) = 1. A claimed part (checked on arrival): its Gp
  /// parents are placed and it is still reachable, so it may be placed now;
  /// if set aside, also no part's only way out (eq. 9).
  bool Placeable(PartIndex v) const;
  /// The unplaced part of `parts` with the highest positive mass, ties to the
  /// lowest index; none if no part there has positive mass.
  std::optional<PartIndex> HighestMassUnclaimed(std::span<const PartIndex> parts) const;

  /// Number of parts that are not placed (unplaced or claimed).
  PartIndex remaining() const { return unplaced_ + claimed_; }
  PartIndex claimed_count() const { return claimed_; }
  /// Number of unplaced parts with positive mass (availability, paper Fig. 5).
  PartIndex PositiveMassCount() const;

  /// When unplaced parts remain, none has positive mass and nothing is claimed,
  /// the reasons every unplaced part is blocked; otherwise empty.
  std::vector<Blocker> FindDeadlock() const;

  /// The largest candidate-set size c (SPEC §4), fixed per blueprint.
  int c() const { return c_; }
  /// log2 of ε, the floor of eq. 23 (smaller than any score term).
  double log2_epsilon() const { return log2_epsilon_; }
  /// The parts whose φ may have changed since the last call, each once; none
  /// with `all` set when a global maximum moved (every φ changed then), and
  /// on the first call. For callers that keep sums of φ up to date.
  /// The list stands until the next call.
  const std::vector<PartIndex>& TakeChanges(bool* all);
  /// Number of φ evaluations so far (cache misses), for benchmarks.
  std::uint64_t mass_evaluations() const { return evaluations_; }
  const models::Blueprint& blueprint() const { return *bp_; }

 private:
  // A count of parts per integer value, with its maximum kept up to date.
  class Histogram {
   public:
    void Add(int value);
    void Remove(int value);
    int max() const { return max_; }  // 0 when empty

   private:
    std::vector<PartIndex> count_;
    int max_{0};
  };

  void InitFrom(std::span<const PartStatus> statuses);
  bool Relays(PartIndex w) const {
    return (status_[w] == PartStatus::kUnplaced || (status_[w] == PartStatus::kClaimed && set_aside_[w])) && !closed_[w];
  }
  bool SomePartsOnlyWayOut(PartIndex v) const;
  int SinkDist(PartIndex v, const std::vector<std::uint8_t>* excluded) const;
  int CountDegOut(PartIndex u) const;
  bool RemoveRelay(PartIndex v);
  void AddRelay(PartIndex v);
  void SetDist(PartIndex v, int d);
  void SetDegOut(PartIndex u, int d);
  void TouchReach(PartIndex z);
  void TouchPhysics(PartIndex x);
  void FinishUpdate();
  double ComputeLog2Mass(PartIndex v, MassTerms* terms) const;
  bool InReachHistograms(PartIndex v) const { return status_[v] == PartStatus::kUnplaced; }

  const models::Blueprint* bp_;
  OrderingOptions options_;
  int c_{1};
  double log2_epsilon_{0.0};
  PartIndex unplaced_{0};
  PartIndex claimed_{0};

  std::vector<PartStatus> status_;
  std::vector<std::uint8_t> closed_;  // CloseStanding: no robot fits where the part goes
  std::vector<std::uint8_t> set_aside_;  // SetAside: claimed, and relaying
  std::vector<int> deg_in_;   // deg⁻_Gp: Gp parents not placed
  std::vector<int> dist_;     // Algorithm 4; kUnreachable when ∞ or placed
  std::vector<int> deg_out_;  // deg⁺_G'r: unplaced w in AccessFrom(u) with dist(w) < dist(u)
  Histogram deg_in_hist_;     // over parts not placed
  Histogram deg_out_hist_;    // over unplaced parts
  Histogram dist_hist_;       // over unplaced parts with finite dist

  // φ cache: valid when cache_epoch_[v] == epoch_; the epoch moves when a
  // global quantity (max deg, max dist) changes, which changes every
  // positive φ. A zero φ of an earlier epoch stays valid; 0: never valid.
  mutable std::vector<double> cache_log2_;
  mutable std::vector<std::uint32_t> cache_epoch_;
  mutable std::uint64_t evaluations_{0};
  std::uint32_t epoch_{1};
  int cached_max_in_{-1}, cached_max_out_{-1}, cached_max_dist_{-1};  // globals of the cache

  // the changes not yet taken (TakeChanges)
  void Journal(PartIndex v);
  std::vector<PartIndex> journal_;
  std::vector<PartIndex> taken_;  // what TakeChanges returned last
  std::vector<std::uint8_t> in_journal_;
  bool journal_all_{true};

  // scratch for one update
  std::vector<PartIndex> touched_reach_, touched_physics_;
  std::vector<std::uint8_t> mark_;
  std::vector<PartIndex> scratch_changed_, scratch_dirty_;  // FinishUpdate's buffers
};

/// Access distance of every part with nothing placed (Algorithm 4): 1 for
/// entries, else 1 + min over AccessFrom; kUnreachable for ∞.
std::vector<int> AccessDistance(const models::Blueprint& blueprint);

/// A human-readable reason for a blocker ("needs b3", "would shut in h7", ...).
std::string DescribeBlocker(const models::Blueprint& blueprint, const Blocker& blocker);

}  // namespace cobuild::controller
