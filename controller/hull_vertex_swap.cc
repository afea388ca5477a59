#include "controller/hull_vertex_swap.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <queue>
#include <unordered_map>

#include "models/error.h"
#include "models/geometry.h"

namespace cobuild::controller {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMergeDistance = 1e-3;  // m: points this close share a site (SPEC §1)
constexpr double kRelativeTolerance = 1e-12;

// How much a transfer is worth to the whole team: ΔH_Q / H_Q =
// φ (M_j − M_i − φ) / (M_i M_j), with receivers of zero mass first (H_Q is 0
// then, and filling them is what makes it positive). Ties: the larger
// absolute gain, then the lower receiver.
struct Priority {
  bool fills_empty{false};
  double value{0.0};
  int receiver{std::numeric_limits<int>::max()};

  bool operator>(const Priority& o) const {
    if (fills_empty != o.fills_empty) return fills_empty;
    if (value != o.value) return value > o.value;
    return receiver < o.receiver;
  }
};

Priority TeamPriority(double phi, double m_receiver, double m_donor, int receiver) {
  Priority p;
  p.receiver = receiver;
  const double imbalance = phi * (m_donor - m_receiver - phi);
  if (m_receiver <= 0.0) {
    p.fills_empty = true;
    p.value = imbalance;
  } else {
    p.value = imbalance / (m_receiver * m_donor);
  }
  return p;
}

// What TransferGain tests before it multiplies: the transfer leaves the donor
// heavier than the receiver by more than the tolerance. Never true for a
// larger φ when false for a smaller one (rounding is monotone).
bool Imbalanced(double phi, double m_receiver, double m_donor) {
  return m_donor > 0.0 && m_donor - m_receiver - phi > kRelativeTolerance * m_donor;
}

}  // namespace

double TransferGain(double phi, double m_receiver, double m_donor) {
  if (!(phi > 0.0) || !Imbalanced(phi, m_receiver, m_donor)) return 0.0;
  return phi * (m_donor - m_receiver - phi) / m_donor;  // eq. 4 over Π_{k∈N} M_k (eq. 5)
}

std::vector<Site> MergeSites(std::span<const Eigen::Vector3d> points, std::span<const double> masses,
                             bool planar) {
  COBUILD_DEMAND(points.size() == masses.size());
  std::vector<Site> sites;
  // hash grid of 1 mm cells: a point merges with a site within 1 mm in a neighbouring cell
  std::unordered_map<long long, std::vector<int>> cells;
  auto key = [](long long x, long long y, long long z) { return (x * 73856093LL) ^ (y * 19349663LL) ^ (z * 83492791LL); };
  for (std::size_t i = 0; i < points.size(); ++i) {
    Eigen::Vector3d p = points[i];
    if (planar) p.z() = 0.0;
    const long long cx = std::llround(std::floor(p.x() / kMergeDistance));
    const long long cy = std::llround(std::floor(p.y() / kMergeDistance));
    const long long cz = std::llround(std::floor(p.z() / kMergeDistance));
    int found = -1;
    for (long long dx = -1; dx <= 1 && found < 0; ++dx) {
      for (long long dy = -1; dy <= 1 && found < 0; ++dy) {
        for (long long dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = cells.find(key(cx + dx, cy + dy, cz + dz));
          if (it == cells.end()) continue;
          for (int s : it->second) {
            if ((sites[s].position - p).norm() <= kMergeDistance) {
              found = s;
              break;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = static_cast<int>(sites.size());
      sites.push_back({p, 0.0, {}});
      cells[key(cx, cy, cz)].push_back(found);
    }
    sites[found].mass += masses[i];
    sites[found].members.push_back(static_cast<int>(i));
  }
  return sites;
}

// ---------------------------------------------------------------------------
// messages

namespace {

// The bounding box of a hull: closed hulls whose boxes are apart are apart.
struct Box {
  Eigen::AlignedBox3d box;
  bool Meets(const Box& o) const { return !box.isEmpty() && !o.box.isEmpty() && box.intersects(o.box); }
  double Distance(const Box& o) const {
    if (box.isEmpty() || o.box.isEmpty()) return kInf;
    return models::BoxGap(box, o.box).norm();
  }
};

}  // namespace

struct Hello {  // broadcast every round: who I am, my mass, my hull
  int from;
  double mass;
  // the sender's copy of its hull as broadcast, one for all who hear it;
  // it stands until the sender's next greeting (the next step)
  const std::vector<int>* broadcast_hull;
  std::uint64_t version;  // changes whenever the sender's partition or masses change
  std::uint64_t losses;   // changes whenever the sender gives up a site (its hull may shrink)
  Box box;                // of the hull
  double lightest;        // the smallest mass of a hull site (+inf for an empty hull)
  const std::vector<int>& hull() const { return *broadcast_hull; }
};

struct Request {  // "give me site v": Algorithm 2 line 9 asks the donor
  int from, to, site;
  double receiver_mass;
  std::vector<int> new_hull;  // hull(P_from ∪ {v}), or hull(P_from \ {w} ∪ {v}) for a swap
  int give{-1};               // pair swap: the site w the receiver gives back, else -1
  double moved() const { return moved_mass; }
  double moved_mass{0.0};     // φ(v), or φ(v) − φ(w) for a swap
};

struct Claim {  // a granted receiver's new hull, so that neighbours can resolve conflicts
  int from;
  Priority priority;
  std::vector<int> new_hull;
};

// ---------------------------------------------------------------------------
// a robot's memo of refused steals: an open-addressing hash table keyed by
// site (or site pair), cleared in O(1) by moving to a new generation

template <typename Value>
class SiteMemo {
 public:
  /// The entry of `key` in the current generation, or null.
  const Value* Find(std::uint64_t key) const {
    if (slots_.empty()) return nullptr;
    for (std::size_t i = Home(key);; i = (i + 1) & (slots_.size() - 1)) {
      const Slot& s = slots_[i];
      if (s.generation != generation_) return nullptr;
      if (s.key == key) return &s.value;
    }
  }
  /// Starts loading the entry of `key` (a robot's memo is cold each round:
  /// the other robots ran in between), so that Find() does not wait for it.
  void Prefetch(std::uint64_t key) const {
    if (!slots_.empty()) __builtin_prefetch(&slots_[Home(key)]);
  }
  void Put(std::uint64_t key, const Value& value) {
    if (2 * (size_ + 1) > slots_.size()) Grow();
    for (std::size_t i = Home(key);; i = (i + 1) & (slots_.size() - 1)) {
      Slot& s = slots_[i];
      if (s.generation != generation_) {
        s = {key, generation_, value};
        ++size_;
        return;
      }
      if (s.key == key) {
        s.value = value;
        return;
      }
    }
  }
  void Clear() {
    // a table much larger than what it held is mostly stale entries: start
    // smaller, so that lookups stay in the cache
    if (slots_.size() > 64 && 8 * size_ < slots_.size()) {
      slots_.assign(std::max<std::size_t>(64, std::bit_ceil(4 * size_)), Slot{});
      shift_ = 64 - std::countr_zero(slots_.size());
      generation_ = 0;
    }
    ++generation_;
    size_ = 0;
  }

 private:
  struct Slot {
    std::uint64_t key{0};
    std::uint64_t generation{0};  // the slot is empty unless this is the memo's
    Value value{};
  };
  std::size_t Home(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> shift_);
  }
  void Grow() {
    std::vector<Slot> old = std::move(slots_);
    const std::uint64_t old_generation = generation_;
    slots_.assign(old.empty() ? 64 : 2 * old.size(), Slot{});
    shift_ = 64 - std::countr_zero(slots_.size());
    generation_ = 1;
    size_ = 0;
    for (const Slot& s : old) {
      if (s.generation == old_generation) Put(s.key, s.value);
    }
  }
  std::vector<Slot> slots_;
  std::uint64_t generation_{1};
  std::size_t size_{0};
  int shift_{64};
};

// ---------------------------------------------------------------------------
// one robot: its own partition and what its neighbours told it, nothing else

class PartitionAgent {
 public:
  PartitionAgent(int id, Eigen::Vector3d pose, const PartitionGeometry& geometry, const std::vector<Site>& sites,
                 double comm_radius)
      : id_(id),
        position_(std::move(pose)),
        geometry_(geometry),
        sites_(sites),
        comm_radius_(comm_radius),
        member_(sites.size(), 0) {}

  int id() const { return id_; }
  const std::vector<int>& owned() const { return owned_; }
  const std::vector<int>& hull() const { return hull_; }
  const Eigen::Vector3d& position() const { return position_; }
  /// Changes whenever the partition, its masses or the robot's position do.
  std::uint64_t version() const { return version_; }
  /// Changes whenever the hull or the robot's position do (not the masses).
  std::uint64_t shape_version() const { return shape_version_; }
  /// The bounding box of the hull (empty when the hull is).
  const Eigen::AlignedBox3d& hull_box() const { return box_.box; }
  /// Changes whenever the robot gives up a site: while it stays, the hull only grows.
  std::uint64_t losses() const { return losses_; }
  /// Changes whenever the robot takes a site: while it stays, the hull only shrinks.
  std::uint64_t gains() const { return gains_; }
  std::int64_t messages() const { return messages_; }
  void CountMessages(std::int64_t n) { messages_ += n; }

  // what the robot senses of its own partition: the masses of its sites
  // (eq. 1), summed again after every kResum changes so that rounding in
  // the running sum stays far below the transfer tolerance
  double Mass() const {
    if (mass_changes_ < 0) {
      mass_ = 0.0;
      for (int s : owned_) mass_ += sites_[s].mass;
      mass_changes_ = 0;
    }
    return mass_;
  }

  void Add(int site) { Add(site, geometry_.HullWith(hull_, site)); }
  /// Add() with the grown hull known: `grown` is HullWith(hull(), site).
  void Add(int site, std::vector<int> grown) {
    ++gains_;
    owned_.insert(std::lower_bound(owned_.begin(), owned_.end(), site), site);
    member_[static_cast<std::size_t>(site)] = 1;
    Counted(+sites_[site].mass);
    hull_ = std::move(grown);
    Refresh();
  }
  void Remove(int site) {
    ++losses_;
    // the hull without the site that Decide computed, while nothing changed since
    if (rest_site_ == site && rest_version_ == version_) hull_ = std::move(rest_hull_);
    else hull_ = geometry_.HullWithout(hull_, site, owned_, member_);
    rest_site_ = -1;
    owned_.erase(std::lower_bound(owned_.begin(), owned_.end(), site));
    member_[static_cast<std::size_t>(site)] = 0;
    Counted(-sites_[site].mass);
    Refresh();
    if (owned_.empty()) GoWhereTheWorkIs();
  }

  // A robot that found nothing to do and has heard nothing new since has
  // nothing to do now either: it skips the search (same answer, less work).
  bool NothingNew() const {
    if (!idle_ || idle_version_ != version_ || idle_neighbours_.size() != neighbours_.size()) return false;
    for (std::size_t k = 0; k < neighbours_.size(); ++k) {
      if (idle_neighbours_[k] != std::pair{neighbours_[k].from, neighbours_[k].version}) return false;
    }
    return true;
  }
  void RememberIdle(bool idle) {
    idle_ = idle;
    idle_version_ = version_;
    idle_neighbours_.clear();
    for (const Hello& nb : neighbours_) idle_neighbours_.push_back({nb.from, nb.version});
  }

  Hello Greeting() {
    ++messages_;
    // the hull as broadcast: copied once per change, shared by every receiver
    if (broadcast_version_ != shape_version_) {
      broadcast_ = hull_;
      broadcast_version_ = shape_version_;
    }
    if (lightest_version_ != version_) {
      lightest_ = kInf;
      for (int s : hull_) lightest_ = std::min(lightest_, sites_[s].mass);
      lightest_version_ = version_;
    }
    return {id_, Mass(), &broadcast_, version_, losses_, box_, lightest_};
  }
  // The masses of my sites changed (construction went on).
  void Touch() {
    ++version_;
    mass_changes_ = -1;
  }
  void Hear(const Hello& hello) {
    if (static_cast<std::size_t>(hello.from) >= heard_at_.size()) heard_at_.resize(hello.from + 1, -1);
    heard_at_[hello.from] = static_cast<int>(neighbours_.size());
    neighbours_.push_back(hello);
  }
  void ForgetNeighbours() {
    for (const Hello& nb : neighbours_) heard_at_[nb.from] = -1;
    neighbours_.clear();
  }
  /// What robot `robot` said this round, or null when it was not heard.
  const Hello* Heard(int robot) const {
    if (robot < 0 || static_cast<std::size_t>(robot) >= heard_at_.size() || heard_at_[robot] < 0) return nullptr;
    return &neighbours_[static_cast<std::size_t>(heard_at_[robot])];
  }

  // Algorithm 2 lines 4-8: the stealable neighbour hull site with the largest
  // positive ΔH, if any. Candidates are tried in order of ΔH, so the
  // geometric test runs only until the first stealable one.
  std::optional<Request> Propose(bool pair_swaps) {
    if (NothingNew()) return std::nullopt;
    searched_swaps_ = false;
    std::optional<Request> request = Search(pair_swaps);
    // the memo holds only a complete search: with swaps on, one that tried them
    RememberIdle(!request.has_value() && (!pair_swaps || searched_swaps_));
    if (request) ++messages_;
    return request;
  }

  /// Nothing more to try: with swaps on, single steals have been dry for
  /// kSwapPatience rounds, so swaps were searched too.
  bool Settled(bool pair_swaps) const { return !pair_swaps || rounds_without_steal_ >= kSwapPatience; }

  std::optional<Request> Search(bool pair_swaps) {
    const double m_self = Mass();
    std::vector<Candidate>& candidates = candidates_;  // kept between rounds: no allocations
    candidates.clear();
    // a partition grows locally: a site further than `reach` from the hull is
    // not a candidate (its box is nearer than the hull: a cheap first test);
    // an empty robot (its sites all done) takes its first site anywhere in
    // the hulls it hears
    const Box& own = box_;
    const double reach = 0.5 * comm_radius_;
    for (std::size_t k = 0; k < neighbours_.size(); ++k) {
      if (!(neighbours_[k].mass > m_self)) continue;  // no site of a lighter robot helps (eq. 4)
      // nor any when its lightest hull site leaves no imbalance: it only
      // shrinks as φ grows
      if (!Imbalanced(neighbours_[k].lightest, m_self, neighbours_[k].mass)) continue;
      if (!hull_.empty() && own.Distance(neighbours_[k].box) > reach) continue;
      for (int v : neighbours_[k].hull()) {
        if (!hull_.empty() && own.box.squaredExteriorDistance(geometry_.point(v)) > reach * reach) continue;
        const double gain = TransferGain(sites_[v].mass, m_self, neighbours_[k].mass);
        if (gain > 0.0) {
          candidates.push_back({gain, static_cast<int>(k), v});
          refusals_.Prefetch(static_cast<std::uint64_t>(v));
        }
      }
    }
    if (refusals_losses_ != losses_) {
      refusals_.Clear();  // none of them stands any more
      refusals_losses_ = losses_;
    }
    // the refusals that still stand go first (each site is one candidate,
    // so the order they are dropped in changes nothing)
    std::erase_if(candidates, [&](const Candidate& c) {
      const Refusal* r = refusals_.Find(static_cast<std::uint64_t>(c.site));
      return r && StillRefused(*r, neighbours_[c.donor].from);
    });
    // best first (a heap: most rounds stop at one of the first few)
    const auto worse = [](const Candidate& a, const Candidate& b) {
      return a.gain != b.gain ? a.gain < b.gain : a.site > b.site;
    };
    std::make_heap(candidates.begin(), candidates.end(), worse);
    while (!candidates.empty()) {
      std::pop_heap(candidates.begin(), candidates.end(), worse);
      const Candidate c = candidates.back();
      candidates.pop_back();
      const Hello& nb = neighbours_[c.donor];
      if (!hull_.empty() && !WithinReach(c.site, hull_, reach)) {
        refusals_.Put(static_cast<std::uint64_t>(c.site), {-1, 0, 0, false, version_});
        continue;
      }
      // my hull meets no one's, so the grown one meets a hull iff what it
      // adds (the cap) does
      if (const int k = Blocker(geometry_.HullCap(hull_, c.site), nb.from, c.site, -1); k >= 0) {
        const Hello& blocker = neighbours_[static_cast<std::size_t>(k)];
        refusals_.Put(static_cast<std::uint64_t>(c.site),
                      {blocker.from, blocker.version, blocker.losses, blocker.from == nb.from, losses_});
        continue;
      }
      rounds_without_steal_ = 0;
      return Request{id_, nb.from, c.site, m_self, geometry_.HullWith(hull_, c.site), -1, sites_[c.site].mass};
    }
    // swaps are the fallback of a robot whose single steals have run dry for a
    // few rounds: early on, single steals do the work more cheaply
    if (!pair_swaps || ++rounds_without_steal_ < kSwapPatience) return std::nullopt;
    searched_swaps_ = true;
    return ProposeSwap(m_self);
  }

  // The improvement: no single steal helps, so offer a neighbour one of my
  // hull sites w for one of its hull sites v, when that evens our masses
  // (0 < φ(v) − φ(w) < M_j − M_i) and keeps every known hull disjoint.
  std::optional<Request> ProposeSwap(double m_self) {
    std::vector<SwapCandidate>& candidates = swap_candidates_;
    candidates.clear();
    // only sites facing each other can change hands without crossing a hull:
    // the few of each hull nearest the other
    constexpr std::size_t kFacing = 10;
    auto facing = [&](const std::vector<int>& from, const std::vector<int>& toward) {
      if (from.size() <= kFacing) return from;  // all of them: no need to rank them
      std::vector<std::pair<double, int>> by_distance;
      for (int s : from) by_distance.push_back({geometry_.PointDistance(geometry_.point(s), toward), s});
      const std::size_t keep = std::min(kFacing, by_distance.size());
      std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<std::ptrdiff_t>(keep), by_distance.end());
      std::vector<int> out;
      for (std::size_t t = 0; t < keep; ++t) out.push_back(by_distance[t].second);
      return out;
    };
    for (std::size_t k = 0; k < neighbours_.size(); ++k) {
      const Hello& nb = neighbours_[k];
      if (!(nb.mass > m_self) || hull_.empty()) continue;
      // the facing sites depend on the two hulls only: kept while both stay
      Facing& f = facing_[nb.from];
      if (!f.known || f.their_version != nb.version || f.own_version != version_) {
        f = {true, nb.version, version_, facing(nb.hull(), hull_), facing(hull_, nb.hull())};
      }
      for (int v : f.theirs) {
        for (int w : f.mine) {
          const double delta = sites_[v].mass - sites_[w].mass;
          const double gain = TransferGain(delta, m_self, nb.mass);
          if (gain > 0.0) candidates.push_back({gain, static_cast<int>(k), v, w});
        }
      }
    }
    std::sort(candidates.begin(), candidates.end(), [](const SwapCandidate& a, const SwapCandidate& b) {
      if (a.gain != b.gain) return a.gain > b.gain;
      return a.site != b.site ? a.site < b.site : a.give < b.give;
    });
    constexpr std::size_t kMaxTried = 64;  // bounded work per round
    // hull(P \ {w}) for each w offered, computed once
    std::vector<std::pair<int, std::vector<int>>> my_rests;
    auto my_rest_without = [&](int w) -> const std::vector<int>& {
      for (const auto& [give, rest] : my_rests) {
        if (give == w) return rest;
      }
      return my_rests.emplace_back(w, geometry_.HullWithout(hull_, w, owned_, member_)).second;
    };
    if (swap_refusals_version_ != version_) {
      swap_refusals_.Clear();  // my partition changed: none of them stands any more
      swap_refusals_version_ = version_;
    }
    std::vector<int> their_rest;
    std::size_t tried = 0;
    for (std::size_t t = 0; t < candidates.size() && tried < kMaxTried; ++t) {
      const SwapCandidate& c = candidates[t];
      const Hello& nb = neighbours_[c.donor];
      if (SwapRefused(c.site, c.give, nb)) continue;
      ++tried;
      if (SwapSurelyMeets(c.site, c.give, nb.hull())) {
        RefuseSwap(c.site, c.give, nb, nullptr);
        continue;
      }
      const std::vector<int>& my_rest = my_rest_without(c.give);
      // their hull's vertices without v are still a convex polygon in order
      // (the donor knows its interior sites too, and checks again)
      Without(nb.hull(), c.site, their_rest);
      if (!WithinReach(c.site, my_rest, 0.5 * comm_radius_) || !WithinReach(c.give, their_rest, 0.5 * comm_radius_)) {
        RefuseSwap(c.site, c.give, nb, nullptr);
        continue;
      }
      // the two grown hulls (theirs from their hull: the donor re-checks), as
      // point sets: my new hull's vertices are found only for the request
      if (geometry_.HullsMeet(geometry_.GrownHullPoints(my_rest, c.site), geometry_.GrownHullPoints(their_rest, c.give))) {
        RefuseSwap(c.site, c.give, nb, nullptr);
        continue;
      }
      // mine against everyone's (the donor's without v); theirs against
      // everyone's but mine and the donor's own (tested just above); the
      // rests meet no one's, so the caps the sites add are what to test
      int k = Blocker(geometry_.HullCap(my_rest, c.site), nb.from, c.site, -1);
      if (k < 0) k = Blocker(geometry_.HullCap(their_rest, c.give), -1, -1, id_, nb.from);
      if (k >= 0) {
        RefuseSwap(c.site, c.give, nb, &neighbours_[static_cast<std::size_t>(k)]);
        continue;
      }
      return Request{id_, nb.from, c.site, m_self, geometry_.HullWith(my_rest, c.site), c.give,
                     sites_[c.site].mass - sites_[c.give].mass};
    }
    return std::nullopt;
  }

  // The donor's side of line 9: grant the best valid request (if this robot
  // is not itself asking for a site this round), deny the rest.
  std::optional<Request> Decide(const std::vector<Request>& requests, bool busy) {
    messages_ += static_cast<std::int64_t>(requests.size());  // one answer to each
    if (busy) return std::nullopt;
    const double m_self = Mass();
    // the requests that help, best first (receivers differ, so priorities do)
    std::vector<std::pair<Priority, const Request*>> helpful;
    for (const Request& r : requests) {
      if (!std::binary_search(owned_.begin(), owned_.end(), r.site)) continue;
      if (TransferGain(r.moved(), r.receiver_mass, m_self) <= 0.0) continue;
      helpful.push_back({TeamPriority(r.moved(), r.receiver_mass, m_self, r.from), &r});
    }
    std::sort(helpful.begin(), helpful.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& [priority, r] : helpful) {
      // the donor knows its whole partition: hull(P \ {v}) (plus w for a
      // swap) must stay clear of the receiver's new hull and, for a swap, of
      // every other hull the donor knows
      std::vector<int> rest = geometry_.HullWithout(hull_, r->site, owned_, member_);
      std::vector<int> after = r->give >= 0 ? geometry_.HullWith(rest, r->give) : rest;
      if (geometry_.HullsMeet(after, r->new_hull)) continue;
      if (r->give >= 0 && Blocker(after, -1, -1, r->from) >= 0) continue;
      rest_site_ = r->site;
      rest_version_ = version_;
      rest_hull_ = std::move(rest);
      if (r->give >= 0) swap_hull_ = std::move(after);
      return *r;
    }
    return std::nullopt;
  }

  /// The donor weighed my request and said no. A swap it refused is not
  /// offered again while neither partition changes (else every robot may
  /// keep asking for a refused swap, and a robot asking gives nothing).
  void Denied(const Request& r) {
    if (r.give < 0) return;  // single steals: the paper's algorithm, unchanged
    if (const Hello* donor = Heard(r.to)) RefuseSwap(r.site, r.give, *donor, nullptr);
  }

  /// After granting a swap: the donor's own new hull (it grows by w).
  const std::vector<int>& swap_hull() const { return swap_hull_; }

 private:
  Box BoxOf(const std::vector<int>& hull) const {
    Box b;
    for (int s : hull) b.box.extend(geometry_.point(s));
    return b;
  }

  // The sites of a neighbour's hull facing mine and of mine facing its,
  // for the two hulls at these versions.
  struct Facing {
    bool known{false};
    std::uint64_t their_version{0}, own_version{0};
    std::vector<int> theirs, mine;
  };

  // A swap (take v, give w) that failed, and why: the donor refused it, or
  // it does not fit (too far, the two grown hulls meet) while my partition
  // and the donor's stay the same, or it meets `blocker`'s hull while that
  // one stays the same too. Like Refusal, the robot's own memo.
  struct SwapRefusal {
    int donor;
    std::uint64_t donor_version;
    int blocker;
    std::uint64_t blocker_version;
  };
  static std::uint64_t SwapKey(int site, int give) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(site)) << 32) | static_cast<std::uint32_t>(give);
  }
  void RefuseSwap(int site, int give, const Hello& donor, const Hello* blocker) {
    swap_refusals_.Put(SwapKey(site, give), {donor.from, donor.version, blocker ? blocker->from : -1,
                                             blocker ? blocker->version : 0});
  }
  bool SwapRefused(int site, int give, const Hello& donor) const {
    const SwapRefusal* found = swap_refusals_.Find(SwapKey(site, give));
    if (!found) return false;
    const SwapRefusal& r = *found;
    if (r.donor != donor.from || r.donor_version != donor.version) return false;
    if (r.blocker < 0) return true;
    const Hello* blocker = Heard(r.blocker);
    return blocker && blocker->version == r.blocker_version;
  }

  // A quick sure refusal of the swap (take v, give w), before hull(P \ {w})
  // is found: what the two grown hulls surely hold meets, so they meet. In
  // the plane, the triangle of v and w's two hull neighbours (in my grown
  // hull) and that of w and v's two neighbours (in theirs): exact. In 3-D, my
  // hull's other vertices with v (in my grown hull) and their grown hull as
  // the donor's side is tested (GJK on a subset of my side's points, so
  // within its 1 nm touching distance).
  bool SwapSurelyMeets(int v, int w, const std::vector<int>& their_hull) {
    if (geometry_.planar()) {
      const auto mine = Around(hull_, w), theirs = Around(their_hull, v);
      return mine && theirs && geometry_.TrianglesSurelyMeet({v, (*mine)[0], (*mine)[1]}, {w, (*theirs)[0], (*theirs)[1]});
    }
    Without(hull_, w, swap_mine_);
    Without(their_hull, v, swap_theirs_);
    return !swap_mine_.empty() &&
           geometry_.HullsMeet(geometry_.GrownHullPoints(swap_mine_, v), geometry_.GrownHullPoints(swap_theirs_, w));
  }

  // `out` = `hull` without `site`, in the same order.
  static void Without(const std::vector<int>& hull, int site, std::vector<int>& out) {
    out.clear();
    for (int s : hull) {
      if (s != site) out.push_back(s);
    }
  }

  // The two neighbours of vertex `site` in a hull of three or more vertices.
  static std::optional<std::array<int, 2>> Around(const std::vector<int>& hull, int site) {
    const std::size_t n = hull.size();
    if (n < 3) return std::nullopt;
    const std::size_t at = static_cast<std::size_t>(std::find(hull.begin(), hull.end(), site) - hull.begin());
    if (at == n) return std::nullopt;
    return std::array<int, 2>{hull[(at + n - 1) % n], hull[(at + 1) % n]};
  }

  // Whether a site is within `reach` of a hull (of the robot, when the hull
  // is empty). A hull vertex within reach (less a hair for rounding) puts
  // the hull within it; only when none is does the distance decide.
  bool WithinReach(int site, const std::vector<int>& hull, double reach) const {
    const Eigen::Vector3d& p = geometry_.point(site);
    if (hull.empty()) return (p - position_).norm() <= reach;
    const double sure = reach * reach * (1.0 - 1e-9);
    for (int s : hull) {
      if ((geometry_.point(s) - p).squaredNorm() <= sure) return true;
    }
    return geometry_.PointDistance(p, hull) <= reach;
  }

  // Paper Fig. 1: a grown hull must not meet any other known hull; the
  // donor's hull is counted without v (its hull vertices without v here: the
  // donor checks its full partition when it decides). `skip` and `skip_too`
  // are robots whose hulls are not to be tested (the partners of a swap,
  // tested on their own). Returns the neighbour (index into neighbours_)
  // whose hull the grown hull meets, or -1 when it is clear. The neighbour
  // that blocked the last test is tried first: the next candidates tend to
  // lie behind the same hull (the answer is the same in any order).
  int Blocker(const std::vector<int>& grown, int donor, int v, int skip, int skip_too = -1) const {
    std::vector<int>& rest = blocker_rest_;
    const Box box = BoxOf(grown);
    const std::size_t n = neighbours_.size();
    const std::size_t first = last_blocker_ < n ? last_blocker_ : 0;
    for (std::size_t t = 0; t < n; ++t) {
      const std::size_t k = (first + t) % n;
      const Hello& nb = neighbours_[k];
      if (nb.from == skip || nb.from == skip_too || !box.Meets(nb.box)) continue;
      // in 3-D the direction the last test against this neighbour found them apart along is tried first
      if (apart_.size() <= static_cast<std::size_t>(nb.from)) apart_.resize(nb.from + 1, Eigen::Vector3d::Zero());
      Eigen::Vector3d* hint = &apart_[nb.from];
      bool meets;
      if (nb.from == donor) {
        Without(nb.hull(), v, rest);
        meets = geometry_.HullsMeet(grown, rest, hint);
      } else {
        meets = geometry_.HullsMeet(grown, nb.hull(), hint);
      }
      if (meets) {
        last_blocker_ = k;
        return static_cast<int>(k);
      }
    }
    return -1;
  }

  // A site the robot could not take, and why: too far from its hull (robot
  // -1, while its partition is the same: `own` is its version) or its grown
  // hull met robot `robot`'s hull as broadcast at `version` with `losses`.
  // That stands while the robot's own partition has only grown since (`own`
  // counts its losses): a larger grown hull meets that hull all the more. If
  // the blocker was not the site's donor, also while the blocker has only
  // grown and is not the donor now; if it was (its hull was tested without
  // the site), while its partition is the same. The test is not repeated
  // while the answer stands; the memo is the robot's own.
  struct Refusal {
    int robot;
    std::uint64_t version;
    std::uint64_t losses;
    bool donor;
    std::uint64_t own;
  };
  bool StillRefused(const Refusal& r, int donor) const {
    if (r.robot < 0) return r.own == version_;
    if (r.own != losses_) return false;
    if (!r.donor && donor == r.robot) return false;  // the site went to the blocker: test it without the site
    const Hello* blocker = Heard(r.robot);
    return blocker && (r.donor ? blocker->version == r.version : blocker->losses == r.losses);
  }

  // A robot left with nothing (its sites done) drives to the nearest hull
  // vertex it last heard of, so that it stays in range of work to take.
  void GoWhereTheWorkIs() {
    double best = kInf;
    for (const Hello& nb : neighbours_) {
      for (int s : nb.hull()) {
        const double d = (geometry_.point(s) - position_).squaredNorm();
        if (d < best) {
          best = d;
          position_ = geometry_.point(s);
          ++shape_version_;
        }
      }
    }
  }

  void Counted(double delta) {
    if (mass_changes_ >= 0 && ++mass_changes_ < kResum) mass_ += delta;
    else mass_changes_ = -1;
  }

  void Refresh() {
    ++version_;
    ++shape_version_;
    box_ = BoxOf(hull_);
    if (!owned_.empty()) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (int s : hull_) c += geometry_.point(s);
      position_ = c / static_cast<double>(hull_.size());  // the robot works from its hull's middle
    }
  }

  int id_;
  Eigen::Vector3d position_;
  const PartitionGeometry& geometry_;
  const std::vector<Site>& sites_;
  double comm_radius_;
  std::vector<int> owned_;
  std::vector<char> member_;  // per site: 1 when owned (what HullWithout asks)
  std::vector<int> hull_;
  std::vector<int> broadcast_;  // hull_ at shape version broadcast_version_ (what hellos point to)
  std::uint64_t broadcast_version_{~std::uint64_t{0}};
  double lightest_{kInf};  // the smallest mass of a hull site, at version lightest_version_
  std::uint64_t lightest_version_{~std::uint64_t{0}};
  static constexpr int kResum = 64;
  mutable double mass_{0.0};
  mutable int mass_changes_{0};  // changes since the last full sum; -1: sum again
  std::vector<Hello> neighbours_;
  // the searches' buffers, kept between rounds
  struct Candidate {  // a single steal
    double gain;
    int donor;  // index into neighbours_
    int site;
  };
  struct SwapCandidate {
    double gain;
    int donor, site, give;
  };
  std::vector<Candidate> candidates_;
  std::vector<SwapCandidate> swap_candidates_;
  mutable std::vector<int> blocker_rest_;
  std::vector<int> swap_mine_, swap_theirs_;  // SwapSurelyMeets' buffers (3-D)
  std::vector<int> heard_at_;  // by robot: its index in neighbours_, -1 when not heard
  SiteMemo<Refusal> refusals_;  // by site
  std::uint64_t refusals_losses_{0};
  std::uint64_t losses_{0};  // sites this robot has given up (its hull may have shrunk)
  std::uint64_t gains_{0};   // sites this robot has taken (its hull may have grown)
  mutable std::size_t last_blocker_{0};  // index into neighbours_
  mutable std::vector<Eigen::Vector3d> apart_;  // by robot: where Blocker's last 3-D test found its hull apart (HullsMeet)
  std::vector<int> swap_hull_;
  // hull(P \ {rest_site_}) as Decide computed it at version rest_version_, for Remove
  int rest_site_{-1};
  std::uint64_t rest_version_{0};
  std::vector<int> rest_hull_;
  std::unordered_map<int, Facing> facing_;  // by neighbour: the sites of each hull facing the other
  SiteMemo<SwapRefusal> swap_refusals_;  // for partition version swap_refusals_version_
  std::uint64_t swap_refusals_version_{0};
  std::int64_t messages_{0};
  std::uint64_t version_{0};
  std::uint64_t shape_version_{0};
  Box box_;  // of hull_
  static constexpr int kSwapPatience = 3;
  int rounds_without_steal_{0};
  bool searched_swaps_{false};
  bool idle_{false};
  std::uint64_t idle_version_{0};
  std::vector<std::pair<int, std::uint64_t>> idle_neighbours_;
};

// ---------------------------------------------------------------------------
// the team and the radio between its robots

namespace {

std::vector<Eigen::Vector3d> Positions(const std::vector<Site>& sites) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(sites.size());
  for (const Site& s : sites) out.push_back(s.position);
  return out;
}

}  // namespace

HullVertexSwap::HullVertexSwap(std::vector<Site> sites, std::span<const Eigen::Vector3d> robot_poses,
                               PartitionSettings settings)
    : sites_(std::move(sites)), geometry_(Positions(sites_), settings.planar), settings_(settings) {
  COBUILD_DEMAND(!robot_poses.empty());
  for (std::size_t r = 0; r < robot_poses.size(); ++r) {
    Eigen::Vector3d pose = robot_poses[r];
    if (settings.planar) pose.z() = 0.0;
    agents_.push_back(std::make_unique<PartitionAgent>(static_cast<int>(r), pose, geometry_, sites_,
                                                       settings.comm_radius));
  }
  // Algorithm 2 line 2: each site to the nearest deployment pose; a site of
  // zero mass is dormant (no one's, in no hull) until it has mass
  owner_.assign(sites_.size(), -1);
  std::vector<std::vector<int>> initial(agents_.size());
  for (std::size_t s = 0; s < sites_.size(); ++s) {
    if (!(sites_[s].mass > 0.0)) continue;
    int best = 0;
    double best_d = kInf;
    for (std::size_t r = 0; r < agents_.size(); ++r) {
      const double d = (geometry_.point(static_cast<int>(s)) - agents_[r]->position()).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(r);
      }
    }
    owner_[s] = best;
    initial[best].push_back(static_cast<int>(s));
  }
  for (std::size_t r = 0; r < agents_.size(); ++r) {
    for (int s : initial[r]) agents_[r]->Add(s);
  }
  gone_.assign(agents_.size(), 0);
}

void HullVertexSwap::Leave(int robot) {
  if (gone_[robot]) return;
  gone_[robot] = 1;
  PartitionAgent& a = *agents_[robot];
  const std::vector<int> owned = a.owned();
  for (int site : owned) {
    a.Remove(site);
    owner_[site] = -1;
    if (sites_[site].mass > 0.0) woken_.push_back(site);  // its neighbours take it in
  }
  converged_ = false;
}

HullVertexSwap::~HullVertexSwap() = default;
HullVertexSwap::HullVertexSwap(HullVertexSwap&&) noexcept = default;

void HullVertexSwap::ClaimWokenSites() {
  // a site that gained mass goes to the robot whose hull holds it, else to
  // the nearest robot whose hull can take it in without meeting another hull
  // (with two robots one always can; among three or more a site between
  // hulls may wait for them to move); the claimer tells its neighbours. The
  // check runs against every hull here, not through messages within
  // comm_radius (README: dormant sites)
  std::vector<int> waiting;
  for (int site : woken_) {
    if (owner_[site] >= 0 || !(sites_[site].mass > 0.0)) continue;
    const Eigen::Vector3d& p = geometry_.point(site);
    // the robots nearest first (ties to the lower index), by the distance
    // from the site to their hulls, computed only for robots whose hull
    // boxes (never farther than their hulls) could come before the next
    std::vector<std::pair<double, int>>& bound = claim_bounds_;  // (lower bound, robot), ascending
    bound.clear();
    for (int r = 0; r < robots(); ++r) {
      if (gone_[r]) continue;
      const PartitionAgent& a = *agents_[r];
      bound.push_back({a.hull().empty() ? (p - a.position()).norm() : geometry_.BoxDistanceBound(p, a.hull_box()), r});
    }
    std::sort(bound.begin(), bound.end());
    std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> exact;
    std::size_t next_bound = 0;
    auto next_nearest = [&]() -> int {
      while (next_bound < bound.size() && (exact.empty() || bound[next_bound] < exact.top())) {
        const int r = bound[next_bound++].second;
        const PartitionAgent& a = *agents_[r];
        exact.push({a.hull().empty() ? (p - a.position()).norm() : geometry_.PointDistance(p, a.hull()), r});
      }
      if (exact.empty()) return -1;
      const int r = exact.top().second;
      exact.pop();
      return r;
    };
    int taker = -1;
    std::vector<int> grown;
    for (int r = next_nearest(); r >= 0; r = next_nearest()) {
      grown = geometry_.HullWith(agents_[r]->hull(), site);
      Eigen::AlignedBox3d box = agents_[r]->hull_box();  // holds the grown hull
      box.extend(p);
      bool clear = true;
      for (int q = 0; q < robots() && clear; ++q) {
        const PartitionAgent& other = *agents_[q];
        if (q == r || other.hull().empty() || geometry_.BoxesApart(box, other.hull_box())) continue;
        if (geometry_.HullsMeet(grown, other.hull())) clear = false;
      }
      if (clear) {
        taker = r;
        break;
      }
    }
    if (taker < 0) {
      waiting.push_back(site);
      continue;
    }
    agents_[taker]->Add(site, std::move(grown));
    agents_[taker]->CountMessages(1);
    owner_[site] = taker;
  }
  woken_ = std::move(waiting);
}

StepReport HullVertexSwap::Step() {
  ClaimWokenSites();
  StepReport report;
  const int n = robots();
  // who hears whom: robots whose hulls (or positions, when empty) are within comm_radius
  std::vector<std::vector<int>>& in_range = in_range_;  // kept between steps: no allocations
  in_range.resize(static_cast<std::size_t>(n));
  for (auto& heard : in_range) heard.clear();
  // bounding boxes first: apart by more than comm_radius, or within it corner to corner
  std::vector<Eigen::AlignedBox3d>& boxes = boxes_;
  boxes.assign(static_cast<std::size_t>(n), Eigen::AlignedBox3d());
  for (int i = 0; i < n; ++i) {
    const PartitionAgent& a = *agents_[i];
    if (a.hull().empty()) boxes[i].extend(a.position());
    else boxes[i] = a.hull_box();
  }
  range_cache_.resize(static_cast<std::size_t>(n) * n);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (gone_[i] || gone_[j]) continue;  // a robot that left hears and says nothing
      const PartitionAgent& a = *agents_[i];
      const PartitionAgent& b = *agents_[j];
      // the radio's answer stands while neither robot's hull or position
      // moved, "in range" also while two hulls only grew or the two sites
      // that were in range of each other are still the robots', and "out
      // of range" while two hulls only shrank (and are still there)
      InRange& cached = range_cache_[static_cast<std::size_t>(i) * n + j];
      const bool same =
          cached.known && cached.version_a == a.shape_version() && cached.version_b == b.shape_version();
      const bool grew = cached.known && cached.near && cached.hulls && cached.losses_a == a.losses() &&
                        cached.losses_b == b.losses();
      const bool shrank = cached.known && !cached.near && cached.hulls && !a.hull().empty() && !b.hull().empty() &&
                          cached.gains_a == a.gains() && cached.gains_b == b.gains();
      const bool kept = cached.known && cached.near && cached.witness[0] >= 0 && owner_[cached.witness[0]] == i &&
                        owner_[cached.witness[1]] == j;
      if (same || grew || shrank || kept) {
        if (cached.near) {
          in_range[i].push_back(j);
          in_range[j].push_back(i);
        }
        continue;
      }
      cached = {true,        a.shape_version(), b.shape_version(), a.losses(), b.losses(), a.gains(), b.gains(),
                !a.hull().empty() && !b.hull().empty(), false};
      if (models::BoxGap(boxes[i], boxes[j]).norm() > settings_.comm_radius) continue;
      const Eigen::Vector3d span = boxes[i].max().cwiseMax(boxes[j].max()) - boxes[i].min().cwiseMin(boxes[j].min());
      bool near;
      if (span.norm() <= settings_.comm_radius) {  // every point of one is within range of every point of the other
        near = true;
        if (cached.hulls) cached.witness = {a.hull()[0], b.hull()[0]};
      }
      else if (a.hull().empty() && b.hull().empty()) near = (a.position() - b.position()).norm() <= settings_.comm_radius;
      else if (a.hull().empty()) near = geometry_.PointDistance(a.position(), b.hull()) <= settings_.comm_radius;
      else if (b.hull().empty()) near = geometry_.PointDistance(b.position(), a.hull()) <= settings_.comm_radius;
      else near = geometry_.WithinDistance(a.hull(), b.hull(), settings_.comm_radius, &cached.witness);
      cached.near = near;
      if (near) {
        in_range[i].push_back(j);
        in_range[j].push_back(i);
      }
    }
  }
  // round 1: everyone broadcasts its mass and hull
  for (auto& agent : agents_) agent->ForgetNeighbours();
  for (int i = 0; i < n; ++i) {
    if (gone_[i]) continue;
    const Hello hello = agents_[i]->Greeting();
    for (int j : in_range[i]) agents_[j]->Hear(hello);
  }
  // round 2: requests to donors
  std::vector<std::vector<Request>>& inbox = inbox_;
  inbox.resize(static_cast<std::size_t>(n));
  for (auto& requests : inbox) requests.clear();
  std::vector<char>& requesting = requesting_;
  requesting.assign(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    if (gone_[i]) continue;
    if (auto request = agents_[i]->Propose(settings_.pair_swaps)) {
      requesting[i] = 1;
      ++report.requests;
      inbox[request->to].push_back(std::move(*request));
    }
  }
  // round 3: donors grant at most one request each; a robot asking for a
  // site does not give one, so every robot is in at most one transfer
  std::vector<Request> granted;
  for (int j = 0; j < n; ++j) {
    if (inbox[j].empty()) continue;
    auto grant = agents_[j]->Decide(inbox[j], requesting[j]);
    if (!requesting[j]) {  // the donor weighed them: the others hear "no"
      for (const Request& r : inbox[j]) {
        if (!grant || r.from != grant->from) agents_[r.from]->Denied(r);
      }
    }
    if (grant) granted.push_back(std::move(*grant));
  }
  // round 4: granted receivers tell their neighbours their new hulls; of two
  // that would meet, the lower priority withdraws (and tells its donor)
  std::vector<Claim> claims;
  std::vector<int> claim_transfer;  // which granted transfer a claim belongs to
  for (std::size_t k = 0; k < granted.size(); ++k) {
    const Request& g = granted[k];
    const Priority priority = TeamPriority(g.moved(), g.receiver_mass, agents_[g.to]->Mass(), g.from);
    claims.push_back({g.from, priority, g.new_hull});
    claim_transfer.push_back(static_cast<int>(k));
    agents_[g.from]->CountMessages(1);
    if (g.give >= 0) {  // a swap: the donor's hull grows too
      claims.push_back({g.to, priority, agents_[g.to]->swap_hull()});
      claim_transfer.push_back(static_cast<int>(k));
      agents_[g.to]->CountMessages(1);
    }
  }
  std::vector<bool> withdrawn(granted.size(), false);
  for (std::size_t a = 0; a < claims.size(); ++a) {
    const auto& hears = in_range[claims[a].from];
    for (std::size_t b = 0; b < claims.size(); ++b) {
      if (claim_transfer[a] == claim_transfer[b] || withdrawn[claim_transfer[a]]) continue;
      if (std::find(hears.begin(), hears.end(), claims[b].from) == hears.end()) continue;
      if (claims[b].priority > claims[a].priority && geometry_.HullsMeet(claims[a].new_hull, claims[b].new_hull)) {
        withdrawn[claim_transfer[a]] = true;  // and the partner is told
        agents_[claims[a].from]->CountMessages(1);
      }
    }
  }
  for (std::size_t k = 0; k < granted.size(); ++k) {
    if (withdrawn[k]) {
      ++report.aborted;
      continue;
    }
    Request& g = granted[k];
    agents_[g.to]->Remove(g.site);
    if (g.give < 0) agents_[g.from]->Add(g.site, std::move(g.new_hull));  // the hull it asked with
    else agents_[g.from]->Add(g.site);
    owner_[g.site] = g.from;
    ++report.transfers;
    if (g.give >= 0) {
      agents_[g.from]->Remove(g.give);
      agents_[g.to]->Add(g.give);
      owner_[g.give] = g.to;
      ++report.transfers;
    }
  }
  converged_ = report.requests == 0 && woken_.empty();
  for (int i = 0; i < n && converged_; ++i) converged_ = gone_[i] || agents_[i]->Settled(settings_.pair_swaps);
  return report;
}

int HullVertexSwap::RunToConvergence() {
  int steps = 0;
  while (steps < settings_.max_steps) {
    Step();
    ++steps;
    if (converged_) break;
  }
  return steps;
}

void HullVertexSwap::SetSiteMass(int site, double mass) {
  COBUILD_DEMAND(mass >= 0.0);
  const double before = sites_[site].mass;
  sites_[site].mass = mass;
  converged_ = false;
  if (owner_[site] >= 0) agents_[owner_[site]]->Touch();  // its sum is stale: the robot sums again
  if (owner_[site] >= 0 && !(mass > 0.0)) {
    agents_[owner_[site]]->Remove(site);  // dormant: it leaves its robot's hull
    owner_[site] = -1;
  } else if (owner_[site] < 0 && mass > 0.0 && !(before > 0.0)) {
    woken_.push_back(site);  // claimed at the next step
  }
}

const std::vector<int>& HullVertexSwap::sites_of(int robot) const { return agents_[robot]->owned(); }
double HullVertexSwap::mass_of(int robot) const { return agents_[robot]->Mass(); }
std::int64_t HullVertexSwap::messages_sent(int robot) const { return agents_[robot]->messages(); }

bool HullVertexSwap::HullsPairwiseDisjoint() const {
  for (std::size_t a = 0; a < agents_.size(); ++a) {
    for (std::size_t b = a + 1; b < agents_.size(); ++b) {
      if (geometry_.Intersect(agents_[a]->hull(), agents_[b]->hull())) return false;
    }
  }
  return true;
}

bool HullVertexSwap::HullsMatchPartitions() const {
  return std::all_of(agents_.begin(), agents_.end(),
                     [&](const auto& agent) { return agent->hull() == geometry_.Hull(agent->owned()); });
}

double HullVertexSwap::MassStddev() const {
  int n = 0;
  double mean = 0.0;
  for (int r = 0; r < robots(); ++r) {
    if (gone_[r]) continue;
    mean += mass_of(r);
    ++n;
  }
  if (n == 0) return 0.0;
  mean /= n;
  double var = 0.0;
  for (int r = 0; r < robots(); ++r) {
    if (!gone_[r]) var += (mass_of(r) - mean) * (mass_of(r) - mean);
  }
  return std::sqrt(var / n);
}

}  // namespace cobuild::controller
