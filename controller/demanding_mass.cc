#include "controller/demanding_mass.h"

#include <algorithm>
#include <cmath>
#include <queue>

#include "controller/mass_function.h"
#include "models/error.h"

namespace cobuild::controller {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

}  // namespace

// ---------------------------------------------------------------------------
// Histogram

void DemandingMass::Histogram::Add(int value) {
  if (value >= static_cast<int>(count_.size())) count_.resize(static_cast<std::size_t>(value) + 1, 0);
  ++count_[value];
  max_ = std::max(max_, value);
}

void DemandingMass::Histogram::Remove(int value) {
  COBUILD_DEMAND(value < static_cast<int>(count_.size()) && count_[value] > 0);
  --count_[value];
  while (max_ > 0 && count_[max_] == 0) --max_;
}

// ---------------------------------------------------------------------------
// construction and full recomputation

DemandingMass::DemandingMass(const models::Blueprint& blueprint, OrderingOptions options)
    : bp_(&blueprint), options_(options) {
  COBUILD_DEMAND(options.gamma >= -1 && options.gamma <= 1);
  std::vector<PartStatus> all(static_cast<std::size_t>(blueprint.size()), PartStatus::kUnplaced);
  InitFrom(all);
}

DemandingMass DemandingMass::FromStatuses(const models::Blueprint& blueprint, OrderingOptions options,
                                          std::span<const PartStatus> statuses) {
  DemandingMass state(blueprint, options);
  state.InitFrom(statuses);
  return state;
}

void DemandingMass::InitFrom(std::span<const PartStatus> statuses) {
  const models::Blueprint& bp = *bp_;
  const PartIndex n = bp.size();
  COBUILD_DEMAND(static_cast<PartIndex>(statuses.size()) == n);
  c_ = bp.candidate_bound();
  std::size_t max_needs = 0, max_access_from = 0;
  for (PartIndex v = 0; v < n; ++v) {
    max_needs = std::max(max_needs, bp.GpParents(v).size());
    max_access_from = std::max(max_access_from, bp.AccessFrom(v).size());
  }
  log2_epsilon_ = Log2Epsilon(c_, static_cast<int>(max_needs), static_cast<int>(max_access_from));

  status_.assign(statuses.begin(), statuses.end());
  closed_.assign(n, 0);
  set_aside_.assign(n, 0);
  deg_in_.assign(n, 0);
  dist_.assign(n, kUnreachable);
  deg_out_.assign(n, 0);
  deg_in_hist_ = {};
  deg_out_hist_ = {};
  dist_hist_ = {};
  unplaced_ = claimed_ = 0;
  for (PartIndex v = 0; v < n; ++v) {
    if (status_[v] == PartStatus::kUnplaced) ++unplaced_;
    if (status_[v] == PartStatus::kClaimed) ++claimed_;
    if (status_[v] == PartStatus::kPlaced) continue;
    for (PartIndex u : bp.GpParents(v)) deg_in_[v] += status_[u] != PartStatus::kPlaced;
    deg_in_hist_.Add(deg_in_[v]);
  }

  // Algorithm 4 as a breadth-first search from the entries; claimed parts get
  // a distance but relay none (nobody stands where a claimed part goes)
  std::vector<PartIndex> queue;
  for (PartIndex v = 0; v < n; ++v) {
    if (status_[v] != PartStatus::kPlaced && bp.part(v).entry) {
      dist_[v] = 1;
      queue.push_back(v);
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const PartIndex w = queue[head];
    if (!Relays(w)) continue;
    for (PartIndex z : bp.Accessors(w)) {
      if (status_[z] != PartStatus::kPlaced && dist_[z] == kUnreachable) {
        dist_[z] = dist_[w] + 1;
        queue.push_back(z);
      }
    }
  }
  for (PartIndex v = 0; v < n; ++v) {
    if (status_[v] == PartStatus::kPlaced) continue;
    deg_out_[v] = CountDegOut(v);
    if (InReachHistograms(v)) {
      deg_out_hist_.Add(deg_out_[v]);
      if (dist_[v] != kUnreachable) dist_hist_.Add(dist_[v]);
    }
  }

  cache_log2_.assign(n, kNegInf);
  cache_epoch_.assign(n, 0);
  epoch_ = 1;
  cached_max_in_ = deg_in_hist_.max();
  cached_max_out_ = deg_out_hist_.max();
  cached_max_dist_ = dist_hist_.max();
  mark_.assign(n, 0);
  in_journal_.assign(n, 0);
  journal_.clear();
  journal_all_ = true;
}

std::vector<int> AccessDistance(const models::Blueprint& blueprint) {
  const DemandingMass state(blueprint, {});
  std::vector<int> dist(static_cast<std::size_t>(blueprint.size()));
  for (PartIndex v = 0; v < blueprint.size(); ++v) dist[v] = state.dist(v);
  return dist;
}

// ---------------------------------------------------------------------------
// local quantities

// dist of v from its relaying neighbours (Algorithm 4 lines 4-8), ignoring
// neighbours whose mark is 2 (their distance is being recomputed).
int DemandingMass::SinkDist(PartIndex v, const std::vector<std::uint8_t>* excluded) const {
  if (bp_->part(v).entry) return 1;
  int best = kUnreachable;
  for (PartIndex w : bp_->AccessFrom(v)) {
    if (!Relays(w) || dist_[w] == kUnreachable) continue;
    if (excluded != nullptr && (*excluded)[w] == 2) continue;
    best = std::min(best, dist_[w] + 1);
  }
  return best;
}

// deg⁺_G'r(u): the unplaced w in AccessFrom(u) that are nearer the exit (eq. 7)
int DemandingMass::CountDegOut(PartIndex u) const {
  int count = 0;
  for (PartIndex w : bp_->AccessFrom(u)) count += Relays(w) && dist_[w] < dist_[u];
  return count;
}

void DemandingMass::SetDist(PartIndex v, int d) {
  if (InReachHistograms(v)) {
    if (dist_[v] != kUnreachable) dist_hist_.Remove(dist_[v]);
    if (d != kUnreachable) dist_hist_.Add(d);
  }
  dist_[v] = d;
}

void DemandingMass::SetDegOut(PartIndex u, int d) {
  if (InReachHistograms(u)) {
    deg_out_hist_.Remove(deg_out_[u]);
    deg_out_hist_.Add(d);
  }
  deg_out_[u] = d;
}

void DemandingMass::TouchReach(PartIndex z) { touched_reach_.push_back(z); }
void DemandingMass::TouchPhysics(PartIndex x) { touched_physics_.push_back(x); }

// v stopped relaying (claimed or placed): the parts whose every shortest
// access chain went through v get their distance recomputed, and no others.
// Whether a part that had access has none now.
bool DemandingMass::RemoveRelay(PartIndex v) {
  const models::Blueprint& bp = *bp_;
  if (dist_[v] == kUnreachable) return false;  // nothing reached anyone through v
  std::vector<PartIndex> queue, invalid;
  auto depends_on = [&](PartIndex y, PartIndex z) {
    return mark_[z] == 0 && status_[z] != PartStatus::kPlaced && !bp.part(z).entry &&
           dist_[y] != kUnreachable && dist_[z] == dist_[y] + 1;
  };
  for (PartIndex z : bp.Accessors(v)) {
    if (depends_on(v, z)) {
      mark_[z] = 1;
      queue.push_back(z);
    }
  }
  // breadth-first by level: a part keeps its distance if another relay one
  // level nearer the exit still supports it
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const PartIndex y = queue[head];
    bool supported = false;
    for (PartIndex w : bp.AccessFrom(y)) {
      if (Relays(w) && mark_[w] != 2 && dist_[w] != kUnreachable && dist_[w] + 1 == dist_[y]) {
        supported = true;
        break;
      }
    }
    if (supported) continue;
    mark_[y] = 2;
    invalid.push_back(y);
    if (!Relays(y)) continue;
    for (PartIndex z : bp.Accessors(y)) {
      if (depends_on(y, z)) {
        mark_[z] = 1;
        queue.push_back(z);
      }
    }
  }
  // the invalidated parts: distances from their still-valid neighbours, then
  // shortest paths among themselves (Dijkstra with unit steps)
  std::vector<int> old(invalid.size());
  using Item = std::pair<int, PartIndex>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  std::vector<int> fresh(invalid.size());
  for (std::size_t k = 0; k < invalid.size(); ++k) fresh[k] = SinkDist(invalid[k], &mark_);
  for (std::size_t k = 0; k < invalid.size(); ++k) {
    const PartIndex y = invalid[k];
    old[k] = dist_[y];
    SetDist(y, fresh[k]);
    if (fresh[k] != kUnreachable) heap.push({fresh[k], y});
  }
  while (!heap.empty()) {
    const auto [d, y] = heap.top();
    heap.pop();
    if (d != dist_[y] || mark_[y] != 2) continue;
    mark_[y] = 3;  // final
    if (!Relays(y)) continue;
    for (PartIndex z : bp.Accessors(y)) {
      if (mark_[z] == 2 && d + 1 < dist_[z]) {
        SetDist(z, d + 1);
        heap.push({d + 1, z});
      }
    }
  }
  bool shut_in = false;
  for (std::size_t k = 0; k < invalid.size(); ++k) {
    if (dist_[invalid[k]] != old[k]) TouchReach(invalid[k]);
    shut_in = shut_in || (old[k] != kUnreachable && dist_[invalid[k]] == kUnreachable);
  }
  for (PartIndex y : queue) mark_[y] = 0;
  return shut_in;
}

// v relays again (unclaimed): distances shrink outward from it.
void DemandingMass::AddRelay(PartIndex v) {
  const models::Blueprint& bp = *bp_;
  std::vector<PartIndex> queue{v};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const PartIndex w = queue[head];
    if (!Relays(w) || dist_[w] == kUnreachable) continue;
    for (PartIndex z : bp.Accessors(w)) {
      if (status_[z] != PartStatus::kPlaced && dist_[w] + 1 < dist_[z]) {
        SetDist(z, dist_[w] + 1);
        TouchReach(z);
        queue.push_back(z);
      }
    }
  }
}

// ---------------------------------------------------------------------------
// the three state changes

void DemandingMass::Place(PartIndex v) {
  COBUILD_DEMAND(status_[v] != PartStatus::kPlaced);
  const models::Blueprint& bp = *bp_;
  const PartStatus was = status_[v];
  const bool relayed = Relays(v);
  deg_in_hist_.Remove(deg_in_[v]);
  if (was == PartStatus::kUnplaced) {
    deg_out_hist_.Remove(deg_out_[v]);
    if (dist_[v] != kUnreachable) dist_hist_.Remove(dist_[v]);
    --unplaced_;
  } else {
    --claimed_;
  }
  status_[v] = PartStatus::kPlaced;
  // placing removes v and its edges from Gp
  for (PartIndex x : bp.GpChildren(v)) {
    if (status_[x] == PartStatus::kPlaced) continue;
    deg_in_hist_.Remove(deg_in_[x]);
    --deg_in_[x];
    deg_in_hist_.Add(deg_in_[x]);
    TouchPhysics(x);
  }
  TouchPhysics(v);
  // ... and from Gr (a claimed part already left it as a relay, unless set aside)
  if (relayed) RemoveRelay(v);
  set_aside_[v] = 0;
  TouchReach(v);
  dist_[v] = kUnreachable;
  deg_out_[v] = 0;
  Journal(v);
  FinishUpdate();
}

void DemandingMass::Claim(PartIndex v) {
  COBUILD_DEMAND(status_[v] == PartStatus::kUnplaced);
  deg_out_hist_.Remove(deg_out_[v]);
  if (dist_[v] != kUnreachable) dist_hist_.Remove(dist_[v]);
  status_[v] = PartStatus::kClaimed;
  --unplaced_;
  ++claimed_;
  RemoveRelay(v);
  TouchReach(v);
  Journal(v);
  FinishUpdate();
}

void DemandingMass::Unclaim(PartIndex v) {
  COBUILD_DEMAND(status_[v] == PartStatus::kClaimed);
  const bool relayed = Relays(v);
  status_[v] = PartStatus::kUnplaced;
  set_aside_[v] = 0;
  --claimed_;
  ++unplaced_;
  deg_out_hist_.Add(deg_out_[v]);
  if (dist_[v] != kUnreachable) dist_hist_.Add(dist_[v]);
  if (!relayed) AddRelay(v);
  TouchReach(v);
  Journal(v);
  FinishUpdate();
}

void DemandingMass::SetAside(PartIndex v) {
  COBUILD_DEMAND(status_[v] == PartStatus::kClaimed);
  if (set_aside_[v]) return;
  set_aside_[v] = 1;
  if (Relays(v)) AddRelay(v);  // a closed place relays nothing, set aside or not
  TouchReach(v);
  Journal(v);
  FinishUpdate();
}

void DemandingMass::TakeUp(PartIndex v) {
  if (!set_aside_[v]) return;
  const bool relayed = Relays(v);
  set_aside_[v] = 0;
  if (relayed) RemoveRelay(v);
  TouchReach(v);
  Journal(v);
  FinishUpdate();
}

bool DemandingMass::CloseStanding(PartIndex w) {
  COBUILD_DEMAND(status_[w] != PartStatus::kPlaced);
  if (closed_[w]) return true;
  if (!Relays(w)) return false;  // claimed: it left G'r already (and may come back when unclaimed)
  closed_[w] = 1;
  if (RemoveRelay(w)) {
    // some part's last access: the graph's access stands (distances back as they were)
    closed_[w] = 0;
    AddRelay(w);
  }
  TouchReach(w);
  Journal(w);
  FinishUpdate();
  return closed_[w] != 0;
}

// Recomputes deg⁺_G'r where a distance or status changed, then φ where any of
// its inputs changed: a part's φ reads its own dist and deg⁻, the dist, status
// and deg⁺ of its Accessors and the deg⁻ of its Gp children (paper IV-A).
void DemandingMass::FinishUpdate() {
  const models::Blueprint& bp = *bp_;
  std::vector<PartIndex>& changed = scratch_changed_;  // parts whose reach quantities changed
  changed.clear();
  auto add_changed = [&](PartIndex q) {
    if (mark_[q] & 1) return;
    mark_[q] |= 1;
    changed.push_back(q);
  };
  for (PartIndex z : touched_reach_) {
    add_changed(z);
    if (status_[z] != PartStatus::kPlaced) SetDegOut(z, CountDegOut(z));
    for (PartIndex u : bp.Accessors(z)) {
      if (status_[u] == PartStatus::kPlaced) continue;
      const int d = CountDegOut(u);
      if (d != deg_out_[u]) {
        SetDegOut(u, d);
        add_changed(u);
      }
    }
  }
  std::vector<PartIndex>& dirty = scratch_dirty_;  // parts whose φ may have changed
  dirty.clear();
  auto add_dirty = [&](PartIndex q) {
    if (mark_[q] & 2) return;
    mark_[q] |= 2;
    dirty.push_back(q);
  };
  for (PartIndex q : changed) {
    add_dirty(q);
    for (PartIndex y : bp.AccessFrom(q)) add_dirty(y);
  }
  for (PartIndex x : touched_physics_) {
    add_dirty(x);
    for (PartIndex y : bp.GpParents(x)) add_dirty(y);
  }
  for (PartIndex q : changed) mark_[q] = 0;
  for (PartIndex q : dirty) mark_[q] = 0;
  touched_reach_.clear();
  touched_physics_.clear();

  // a changed maximum changes every φ (β, g and kdist are global): let the
  // cache go stale at once and recompute on demand; else update locally
  const int max_in = deg_in_hist_.max(), max_out = deg_out_hist_.max(), max_dist = dist_hist_.max();
  if (max_in != cached_max_in_ || max_out != cached_max_out_ || max_dist != cached_max_dist_) {
    cached_max_in_ = max_in;
    cached_max_out_ = max_out;
    cached_max_dist_ = max_dist;
    // a zero φ stays zero under new maxima (φc, eq. 10, is local), unless
    // the part's own neighbourhood changed
    for (PartIndex q : dirty) cache_epoch_[q] = 0;
    ++epoch_;
    journal_all_ = true;
    return;
  }
  for (PartIndex q : dirty) {
    Journal(q);
    if (status_[q] != PartStatus::kUnplaced) {
      cache_epoch_[q] = 0;  // computed again if it becomes unplaced
      continue;
    }
    cache_log2_[q] = ComputeLog2Mass(q, nullptr);
    cache_epoch_[q] = epoch_;
    ++evaluations_;
  }
}

// ---------------------------------------------------------------------------
// the mass function

// ξr(v), eq. 9: some part u not placed has (u, v) in E'r and v is its only
// way out. Where no robot fits any more, v is nobody's way out and relays
// nothing (CloseStanding).
bool DemandingMass::SomePartsOnlyWayOut(PartIndex v) const {
  if (closed_[v]) return false;
  const int d = dist_[v];
  for (PartIndex u : bp_->Accessors(v)) {
    if (status_[u] != PartStatus::kPlaced && dist_[u] > d && deg_out_[u] == 1) return true;
  }
  return false;
}

// φ(v) of eq. 23 (or φc for uniform ordering), as log2; fills `terms` if given.
double DemandingMass::ComputeLog2Mass(PartIndex v, MassTerms* terms) const {
  const models::Blueprint& bp = *bp_;
  MassTerms t;
  t.dist = dist_[v];
  if (status_[v] != PartStatus::kUnplaced) {
    if (terms != nullptr) *terms = t;
    return kNegInf;
  }
  const int d = dist_[v];
  t.xi_p = deg_in_[v] != 0;  // eq. 8
  t.xi_r = SomePartsOnlyWayOut(v);  // eq. 9
  t.phi_c = (d != kUnreachable && !t.xi_p && !t.xi_r) ? 1 : 0;  // eq. 10
  t.placeable = t.phi_c == 1;
  double log2_phi = t.phi_c ? 0.0 : kNegInf;
  if (options_.ordering == models::Ordering::kMass) {
    // eq. 15: φp(v) = score(deg⁻_Gp, children of v in Gp)
    Score phi_p(c_);
    for (PartIndex x : bp.GpChildren(v)) {
      if (status_[x] != PartStatus::kPlaced) phi_p.Add(deg_in_[x]);
    }
    t.phi_p = phi_p.value();
    if (d != kUnreachable) {
      const int max_out = deg_out_hist_.max();
      const double beta = Beta(deg_in_hist_.max(), max_out);  // eq. 20
      t.kdist = KDist(d, dist_hist_.max());                    // eq. 18
      // eq. 22: φ'r(v) = kdist(v) · score(g', {u : (u, v) in E'r}); a closed
      // place relays nothing (CloseStanding)
      const std::span<const PartIndex> accessors = closed_[v] ? std::span<const PartIndex>{} : bp.Accessors(v);
      Score score_r(c_);
      for (PartIndex u : accessors) {
        if (status_[u] != PartStatus::kUnplaced || dist_[u] <= d) continue;  // eq. 7
        score_r.Add(GPrime(beta, max_out, deg_out_[u], options_.gamma));
      }
      t.phi_r = LogMass::FromValue(t.kdist) * score_r.value();
    }
    if (t.phi_c) {
      // eq. 23: φ = φc (φ'r + φp + ε)
      log2_phi = (t.phi_r + t.phi_p + LogMass::FromLog2(log2_epsilon_)).log2();
    }
  }
  t.phi = LogMass::FromLog2(log2_phi);
  if (terms != nullptr) *terms = t;
  return log2_phi;
}

void DemandingMass::Journal(PartIndex v) {
  if (journal_all_ || in_journal_[v]) return;
  in_journal_[v] = 1;
  journal_.push_back(v);
}

const std::vector<PartIndex>& DemandingMass::TakeChanges(bool* all) {
  *all = journal_all_;
  journal_all_ = false;
  std::vector<PartIndex>& out = taken_;
  out.swap(journal_);  // the journal keeps the old list's room
  journal_.clear();
  for (PartIndex v : out) in_journal_[v] = 0;
  if (*all) out.clear();
  return out;
}

LogMass DemandingMass::Mass(PartIndex v) const {
  if (status_[v] != PartStatus::kUnplaced) return {};
  if (cache_epoch_[v] != epoch_) {
    // a zero from an earlier epoch stands: the maxima do not enter φc (eq. 10)
    if (cache_epoch_[v] == 0 || cache_log2_[v] != kNegInf) {
      cache_log2_[v] = ComputeLog2Mass(v, nullptr);
      ++evaluations_;
    }
    cache_epoch_[v] = epoch_;
  }
  return LogMass::FromLog2(cache_log2_[v]);
}

MassTerms DemandingMass::Terms(PartIndex v) const {
  MassTerms t;
  ComputeLog2Mass(v, &t);
  return t;
}

bool DemandingMass::Placeable(PartIndex v) const {
  switch (status_[v]) {
    case PartStatus::kUnplaced: return Mass(v).is_positive();
    case PartStatus::kClaimed:
      return deg_in_[v] == 0 && SinkDist(v, nullptr) != kUnreachable && !(set_aside_[v] && SomePartsOnlyWayOut(v));
    case PartStatus::kPlaced: return false;
  }
  return false;
}

std::optional<PartIndex> DemandingMass::HighestMassUnclaimed(std::span<const PartIndex> parts) const {
  std::optional<PartIndex> best;
  LogMass best_mass;
  for (PartIndex v : parts) {
    if (status_[v] != PartStatus::kUnplaced) continue;
    const LogMass m = Mass(v);
    if (m.is_zero()) continue;
    if (!best || m > best_mass || (m == best_mass && v < *best)) {
      best = v;
      best_mass = m;
    }
  }
  return best;
}

PartIndex DemandingMass::PositiveMassCount() const {
  PartIndex count = 0;
  for (PartIndex v = 0; v < bp_->size(); ++v) count += Mass(v).is_positive();
  return count;
}

std::vector<Blocker> DemandingMass::FindDeadlock() const {
  if (unplaced_ == 0 || claimed_ > 0) return {};
  const models::Blueprint& bp = *bp_;
  for (PartIndex v = 0; v < bp.size(); ++v) {
    if (Mass(v).is_positive()) return {};
  }
  std::vector<Blocker> blockers;
  for (PartIndex v = 0; v < bp.size(); ++v) {
    if (status_[v] != PartStatus::kUnplaced) continue;
    Blocker b;
    b.part = v;
    if (dist_[v] == kUnreachable) {
      b.rule = Blocker::Rule::kNoAccess;
    } else if (deg_in_[v] != 0) {
      b.rule = Blocker::Rule::kNeedsParent;
      for (PartIndex u : bp.GpParents(v)) {
        if (status_[u] != PartStatus::kPlaced) {
          b.other = u;
          break;
        }
      }
    } else {
      b.rule = Blocker::Rule::kWouldShutIn;
      for (PartIndex u : bp.Accessors(v)) {
        if (status_[u] != PartStatus::kPlaced && dist_[u] > dist_[v] && deg_out_[u] == 1) {
          b.other = u;
          break;
        }
      }
    }
    blockers.push_back(b);
  }
  return blockers;
}

std::string DescribeBlocker(const models::Blueprint& blueprint, const Blocker& blocker) {
  const std::string& id = blueprint.part(blocker.part).id;
  const std::string other = blocker.other >= 0 ? blueprint.part(blocker.other).id : "?";
  switch (blocker.rule) {
    case Blocker::Rule::kNeedsParent: return id + " needs " + other + ", which is not placed";
    case Blocker::Rule::kWouldShutIn: return "placing " + id + " would shut in " + other;
    case Blocker::Rule::kNoAccess: return id + " is unreachable: no access chain to an entry";
  }
  return id;
}

}  // namespace cobuild::controller
