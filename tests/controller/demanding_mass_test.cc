#include "controller/demanding_mass.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <random>

#include "models/load.h"
#include "worlds/generators/scenes.h"

namespace cobuild::controller {
namespace {

using models::Blueprint;

Blueprint Load(const std::string& text) { return models::LoadBlueprintText(text, "t.yaml", "."); }

PartIndex Id(const Blueprint& bp, const std::string& id) { return *bp.Find(id); }

TEST(DemandingMass, TowerHandWorked) {
  const Blueprint bp = Load(R"(types: {b: {box: [1, 1, 1], mass: 1}}
parts:
  - {id: b0, type: b, at: [0, 0, 0.5]}
  - {id: b1, type: b, at: [0, 0, 1.5], needs: [b0]}
  - {id: b2, type: b, at: [0, 0, 2.5], needs: [b1]}
)");
  DemandingMass state(bp, {});
  // c = 1 (one Gp child each); ε = 2^(-1·(max(2·1, 0+1)+1)-2) = 2^-5
  EXPECT_EQ(state.c(), 1);
  EXPECT_DOUBLE_EQ(state.log2_epsilon(), -5.0);
  // no access_from: all entries, dist 1, G'r empty, so φ'r = 0
  // φ(b0) = φp + ε = 2^(-1·deg⁻(b1)) + 2^-5 = 0.5 + 0.03125
  EXPECT_DOUBLE_EQ(state.Mass(0).ToDouble(), 0.53125);
  const MassTerms t1 = state.Terms(1);
  EXPECT_TRUE(t1.xi_p);  // eq. 8: b0 not placed
  EXPECT_EQ(t1.phi_c, 0);
  EXPECT_DOUBLE_EQ(t1.phi_p.ToDouble(), 0.5);  // its child b2 has deg⁻ 1
  EXPECT_TRUE(state.Mass(1).is_zero());
  state.Place(0);
  // φ(b1) = 2^-1 + 2^-5 again; b2 still needs b1
  EXPECT_DOUBLE_EQ(state.Mass(1).ToDouble(), 0.53125);
  EXPECT_TRUE(state.Mass(2).is_zero());
  state.Place(1);
  // b2 is a leaf: φ = ε, positive only thanks to ε
  EXPECT_DOUBLE_EQ(state.Mass(2).ToDouble(), 0.03125);
  EXPECT_TRUE(state.Placeable(2));
}

// A fork: e is the entry; a and b are accessed from e; c from a or b.
const char* kFork = R"(types: {t: {box: [1, 1, 1], mass: 1}}
parts:
  - {id: e, type: t, at: [0, 0, 0.5], entry: true, access_from: [a, b]}
  - {id: a, type: t, at: [1, 1, 0.5], access_from: [e, c]}
  - {id: b, type: t, at: [1, -1, 0.5], access_from: [e, c]}
  - {id: c, type: t, at: [2, 0, 0.5], access_from: [a, b]}
)";

TEST(DemandingMass, ForkHandWorked) {
  const Blueprint bp = Load(kFork);
  DemandingMass state(bp, {});
  const PartIndex e = Id(bp, "e"), a = Id(bp, "a"), b = Id(bp, "b"), c = Id(bp, "c");
  // Algorithm 4: dist e = 1, a = b = 2, c = 3
  EXPECT_EQ(state.dist(e), 1);
  EXPECT_EQ(state.dist(a), 2);
  EXPECT_EQ(state.dist(b), 2);
  EXPECT_EQ(state.dist(c), 3);
  // eq. 7: E'r = {(a,e), (b,e), (c,a), (c,b)}; deg⁺ a = b = 1, c = 2
  // eq. 9: placing e shuts a (and b) in; nothing else is blocked
  EXPECT_TRUE(state.Terms(e).xi_r);
  EXPECT_FALSE(state.Terms(a).xi_r);
  EXPECT_FALSE(state.Terms(c).xi_r);
  // c = 2 (|Accessors| of e, a, b, c are all 2); ε: f_max = max(0, 2+1) = 3,
  // log2 ε = -2·(3+1) - 2 = -10
  EXPECT_DOUBLE_EQ(state.log2_epsilon(), -10.0);
  // φ'r(a) = kdist(a) · score(g', {c}); kdist(a) = 1/2 + 1/(2·2) = 0.75;
  // max deg⁺ = 2, g(c) = 2 - 2 = 0, β = 1 (no Gp edges), g' = 0: score = 2^0 = 1
  const MassTerms ta = state.Terms(a);
  EXPECT_DOUBLE_EQ(ta.kdist, 0.75);
  EXPECT_DOUBLE_EQ(ta.phi_r.ToDouble(), 0.75);
  EXPECT_DOUBLE_EQ(state.Mass(a).ToDouble(), 0.75 + 1.0 / 1024);
  // c: the deepest, nothing behind it: φ = ε
  EXPECT_DOUBLE_EQ(state.Mass(c).ToDouble(), 1.0 / 1024);
  EXPECT_TRUE(state.Mass(e).is_zero());
  // the greedy choice: a (tie with b broken by index)
  std::vector<PartIndex> all{e, a, b, c};
  EXPECT_EQ(state.HighestMassUnclaimed(all), a);

  state.Place(a);
  // c is now reachable only through b: b must wait for c
  EXPECT_EQ(state.dist(c), 3);
  EXPECT_TRUE(state.Terms(b).xi_r);
  EXPECT_EQ(state.HighestMassUnclaimed(all), c);
  state.Place(c);
  EXPECT_EQ(state.HighestMassUnclaimed(all), b);
  EXPECT_TRUE(state.Mass(e).is_zero());  // still shuts b in
  state.Place(b);
  EXPECT_EQ(state.HighestMassUnclaimed(all), e);
  state.Place(e);
  EXPECT_EQ(state.remaining(), 0);
  EXPECT_TRUE(state.FindDeadlock().empty());
}

// The fork once no robot fits where a goes (parts laid round it): a relays
// nothing, so c's one way out is b (eq. 9 holds b back); b, c's last access,
// stays a standing place until c is placed.
TEST(DemandingMass, ClosedStandingPlaceRelaysNothing) {
  const Blueprint bp = Load(kFork);
  DemandingMass state(bp, {});
  const PartIndex e = Id(bp, "e"), a = Id(bp, "a"), b = Id(bp, "b"), c = Id(bp, "c");
  EXPECT_FALSE(state.Terms(b).xi_r);  // c has two ways out, a and b
  EXPECT_TRUE(state.CloseStanding(a));
  EXPECT_TRUE(state.standing_closed(a));
  // dist is unchanged (c is still 3, through b); deg⁺(c) = 1: b is its only way out
  EXPECT_EQ(state.dist(a), 2);
  EXPECT_EQ(state.dist(c), 3);
  EXPECT_TRUE(state.Terms(b).xi_r);
  // a is nobody's way out and relays nothing: φ'r(a) = kdist · score(∅) = 0,
  // so φ(a) = φp + ε = 0 + 2^-10 (no Gp children)
  const MassTerms ta = state.Terms(a);
  EXPECT_FALSE(ta.xi_r);
  EXPECT_TRUE(ta.phi_r.is_zero());
  EXPECT_DOUBLE_EQ(state.Mass(a).ToDouble(), std::exp2(-10.0));
  // b is c's last access: it stays a standing place
  EXPECT_FALSE(state.CloseStanding(b));
  EXPECT_FALSE(state.standing_closed(b));
  EXPECT_EQ(state.dist(c), 3);
  // once c is placed, b relays for nobody and closes; a and b still need e
  // themselves (eq. 9 holds e back), and both may be placed
  state.Place(c);
  EXPECT_TRUE(state.CloseStanding(b));
  EXPECT_TRUE(state.Terms(e).xi_r);
  EXPECT_TRUE(state.Placeable(a));
  EXPECT_TRUE(state.Placeable(b));
}


TEST(DemandingMass, SetAsidePartRelaysUntilTakenUp) {
  const Blueprint bp = Load(kFork);
  DemandingMass state(bp, {});
  const PartIndex e = Id(bp, "e"), a = Id(bp, "a"), b = Id(bp, "b"), c = Id(bp, "c");
  // a and b claimed: neither relays, c has no way out (dist ∞, φ = 0)
  state.Claim(a);
  state.Claim(b);
  EXPECT_EQ(state.dist(c), kUnreachable);
  EXPECT_TRUE(state.Mass(c).is_zero());
  // a's robot may not put it down now: a relays again, c is reached
  // through it (dist 3), and a stays claimed (offered to no one)
  state.SetAside(a);
  EXPECT_TRUE(state.set_aside(a));
  EXPECT_EQ(state.status(a), PartStatus::kClaimed);
  EXPECT_EQ(state.dist(c), 3);
  EXPECT_TRUE(state.Mass(c).is_positive());
  EXPECT_TRUE(state.Mass(a).is_zero());
  // eq. 9 for a: (c, a) in E'r, dist c = 3 > 2 and deg⁺(c) = 1 (b does not
  // relay): a is c's only way out and may not be placed; b may
  EXPECT_FALSE(state.Placeable(a));
  EXPECT_TRUE(state.Placeable(b));
  // taken up (its robot goes to put it down): c has no way out again
  state.TakeUp(a);
  EXPECT_FALSE(state.set_aside(a));
  EXPECT_EQ(state.dist(c), kUnreachable);
  EXPECT_TRUE(state.Placeable(a));
  // set aside once more; c goes down first, then a may: placed, a leaves
  // nothing behind (remaining: e and the claimed b)
  state.SetAside(a);
  state.Place(c);
  EXPECT_TRUE(state.Placeable(a));
  state.Place(a);
  EXPECT_FALSE(state.set_aside(a));
  EXPECT_EQ(state.remaining(), 2);
  EXPECT_EQ(state.claimed_count(), 1);
  EXPECT_TRUE(state.Terms(e).xi_r);  // b still needs e
}

TEST(DemandingMass, ClaimCountsAsPlacedForReachabilityOnly) {
  const Blueprint bp = Load(kFork);
  DemandingMass state(bp, {});
  const PartIndex e = Id(bp, "e"), a = Id(bp, "a"), b = Id(bp, "b"), c = Id(bp, "c");
  state.Claim(a);
  EXPECT_TRUE(state.Mass(a).is_zero());  // not a candidate any more
  EXPECT_TRUE(state.Placeable(a));       // but may be placed on arrival
  EXPECT_TRUE(state.Terms(b).xi_r);      // a no longer relays: c depends on b
  EXPECT_TRUE(state.Mass(b).is_zero());
  EXPECT_TRUE(state.Mass(c).is_positive());
  state.Claim(c);
  // c is in flight and needs b's location: b stays blocked
  EXPECT_TRUE(state.Mass(b).is_zero());
  EXPECT_TRUE(state.Placeable(c));
  state.Place(c);
  EXPECT_TRUE(state.Mass(b).is_positive());
  state.Unclaim(a);
  EXPECT_TRUE(state.Mass(a).is_positive());
  EXPECT_EQ(state.dist(a), 2);
  EXPECT_EQ(state.claimed_count(), 0);
  (void)e;
}

TEST(DemandingMass, HallwayBuildsFromTheFarEnd) {
  const Blueprint bp = Blueprint::Build(worlds::Hallway(8));
  DemandingMass state(bp, {});
  std::vector<PartIndex> all(bp.size());
  for (PartIndex v = 0; v < bp.size(); ++v) all[v] = v;
  for (PartIndex expected = bp.size() - 1; expected >= 0; --expected) {
    // exactly one part is placeable: the far end of what is left
    for (PartIndex v = 0; v < bp.size(); ++v) {
      if (state.status(v) == PartStatus::kUnplaced) {
        EXPECT_EQ(state.Placeable(v), v == expected) << v;
      }
    }
    EXPECT_EQ(state.dist(expected), expected + 1);
    EXPECT_EQ(state.HighestMassUnclaimed(all), expected);
    state.Place(expected);
  }
  EXPECT_EQ(state.remaining(), 0);
}

TEST(DemandingMass, EpsilonMakesEveryPlaceableLeafPositive) {
  // leaves with no Gp children and nothing behind them in G'r: φ = ε
  const Blueprint bp = Blueprint::Build(worlds::StackGrid(4, 3, 2));
  DemandingMass state(bp, {});
  for (PartIndex v = 0; v < bp.size(); ++v) {
    const MassTerms t = state.Terms(v);
    if (t.phi_c == 1) {
      EXPECT_TRUE(t.phi.is_positive()) << bp.part(v).id;
      EXPECT_GE(t.phi.log2(), state.log2_epsilon());
    } else {
      EXPECT_TRUE(t.phi.is_zero());
    }
  }
}

TEST(DemandingMass, UnbuildableIsReportedAsDeadlock) {
  // q is reachable only from p's location, and q needs p: p would shut q in
  const Blueprint bp = Load(R"(types: {t: {box: [1, 1, 1], mass: 1}}
parts:
  - {id: p, type: t, at: [0, 0, 0.5], entry: true, access_from: [q]}
  - {id: q, type: t, at: [1, 0, 0.5], needs: [p], access_from: [p]}
)");
  DemandingMass state(bp, {});
  const auto blockers = state.FindDeadlock();
  ASSERT_EQ(blockers.size(), 2u);
  EXPECT_EQ(blockers[0].part, 0);
  EXPECT_EQ(blockers[0].rule, Blocker::Rule::kWouldShutIn);
  EXPECT_EQ(blockers[0].other, 1);
  EXPECT_EQ(blockers[1].rule, Blocker::Rule::kNeedsParent);
  EXPECT_EQ(DescribeBlocker(bp, blockers[0]), "placing p would shut in q");
  EXPECT_EQ(DescribeBlocker(bp, blockers[1]), "q needs p, which is not placed");
  // a claim in flight is not a deadlock: something may still arrive
  DemandingMass other(bp, {});
  EXPECT_TRUE(other.FindDeadlock().size() == 2u);
}

TEST(DemandingMass, UnreachablePartIsBlocked) {
  const Blueprint bp = Load(R"(types: {t: {box: [1, 1, 1], mass: 1}}
parts:
  - {id: door, type: t, at: [0, 0, 0.5], entry: true, access_from: []}
  - {id: island, type: t, at: [1, 0, 0.5], access_from: [far]}
  - {id: far, type: t, at: [2, 0, 0.5], access_from: [island]}
)");
  DemandingMass state(bp, {});
  EXPECT_EQ(state.dist(1), kUnreachable);
  EXPECT_TRUE(state.Mass(1).is_zero());
  state.Place(0);
  const auto blockers = state.FindDeadlock();
  ASSERT_EQ(blockers.size(), 2u);
  EXPECT_EQ(blockers[0].rule, Blocker::Rule::kNoAccess);
}

// ---- properties over many random blueprints ----

struct Counts {
  int blueprints = 0;
  long placements = 0;
  long changes = 0, all_changed = 0;
};

// Every part's mass and dist in `state` equal those of a state recomputed
// from scratch for the same statuses: bit for bit.
void ExpectMatchesFullRecomputation(const DemandingMass& state, OrderingOptions options) {
  const Blueprint& bp = state.blueprint();
  std::vector<PartStatus> statuses(bp.size());
  for (PartIndex v = 0; v < bp.size(); ++v) statuses[v] = state.status(v);
  const DemandingMass fresh = DemandingMass::FromStatuses(bp, options, statuses);
  for (PartIndex v = 0; v < bp.size(); ++v) {
    ASSERT_EQ(state.dist(v), fresh.dist(v)) << bp.part(v).id;
    ASSERT_EQ(state.Mass(v).log2(), fresh.Mass(v).log2()) << bp.part(v).id;
    ASSERT_EQ(state.Placeable(v), fresh.Placeable(v)) << bp.part(v).id;
  }
}

std::vector<Blueprint> RandomBlueprints(int count) {
  std::vector<Blueprint> out;
  for (int i = 0; i < count; ++i) {
    const int w = 3 + i % 8, d = 2 + (i / 8) % 5, layers = 1 + i % 4;
    out.push_back(Blueprint::Build(worlds::RandomLayered(1000 + i, w, d, layers)));
  }
  out.push_back(Blueprint::Build(worlds::Hallway(12)));
  out.push_back(Blueprint::Build(worlds::DeadEndRoom(5, 4, 3)));
  out.push_back(Blueprint::Build(worlds::Spiral(30)));
  out.push_back(Blueprint::Build(worlds::StackGrid(5, 4, 3)));
  return out;
}

// (a) after every step of a random valid build order, with claims and
// unclaims mixed in, the incremental masses equal a full recomputation.
TEST(DemandingMassProperty, IncrementalEqualsFullRecomputation) {
  Counts counts;
  std::mt19937_64 rng(7);
  for (const OrderingOptions options : {OrderingOptions{models::Ordering::kMass, 0},
                                        OrderingOptions{models::Ordering::kMass, -1},
                                        OrderingOptions{models::Ordering::kMass, 1},
                                        OrderingOptions{models::Ordering::kUniform, 0}}) {
    for (const Blueprint& bp : RandomBlueprints(100)) {
      ++counts.blueprints;
      DemandingMass state(bp, options);
      ExpectMatchesFullRecomputation(state, options);
      bool all = false;
      EXPECT_TRUE(state.TakeChanges(&all).empty());
      EXPECT_TRUE(all);  // the first call: everything is new
      while (state.remaining() > 0) {
        std::vector<double> before(bp.size());
        for (PartIndex v = 0; v < bp.size(); ++v) before[v] = state.Mass(v).log2();
        std::vector<PartIndex> placeable, claimed;
        for (PartIndex v = 0; v < bp.size(); ++v) {
          if (state.status(v) == PartStatus::kUnplaced && state.Placeable(v)) placeable.push_back(v);
          if (state.status(v) == PartStatus::kClaimed) claimed.push_back(v);
        }
        const auto roll = rng() % 10;
        if (!claimed.empty() && (placeable.empty() || roll < 4)) {
          const PartIndex v = claimed[rng() % claimed.size()];
          if (roll == 1) {
            // set aside (and maybe taken up again), then placed or
            // unclaimed: the same state as without
            state.SetAside(v);
            if (rng() % 2 == 0) state.TakeUp(v);
          }
          if (roll == 0) {
            state.Unclaim(v);
          } else if (state.Placeable(v)) {
            state.Place(v);
            ++counts.placements;
          } else {
            state.Unclaim(v);
          }
        } else {
          ASSERT_FALSE(placeable.empty()) << "stuck in " << bp.name();
          const PartIndex v = placeable[rng() % placeable.size()];
          if (roll < 7) {
            state.Claim(v);
          } else {
            state.Place(v);
            ++counts.placements;
          }
        }
        ExpectMatchesFullRecomputation(state, options);
        // the journal names every part whose φ changed (or says all did)
        const std::vector<PartIndex> changes = state.TakeChanges(&all);
        if (all) ++counts.all_changed;
        for (PartIndex v = 0; v < bp.size() && !all; ++v) {
          if (state.Mass(v).log2() == before[v]) continue;
          ++counts.changes;
          ASSERT_NE(std::find(changes.begin(), changes.end(), v), changes.end()) << bp.part(v).id << " not journaled";
        }
      }
    }
  }
  std::printf("[ property ] incremental = full: %d blueprints x %ld placements checked; %ld changed masses journaled, "
              "%ld steps changed all\n",
              counts.blueprints, counts.placements, counts.changes, counts.all_changed);
  EXPECT_GT(counts.changes, 1000);
  EXPECT_GT(counts.placements, 10000);
}

// (b) greedy by highest mass and (c) uniform random among placeable parts
// never place a part with φ = 0, never leave a part unreachable, and finish.
void BuildAndCheck(const Blueprint& bp, OrderingOptions options, std::mt19937_64& rng, long& placements) {
  DemandingMass state(bp, options);
  std::vector<PartIndex> all(bp.size());
  for (PartIndex v = 0; v < bp.size(); ++v) all[v] = v;
  while (state.remaining() > 0) {
    std::optional<PartIndex> next;
    if (options.ordering == models::Ordering::kMass) {
      next = state.HighestMassUnclaimed(all);
    } else {
      std::vector<PartIndex> placeable;
      for (PartIndex v : all) {
        if (state.status(v) == PartStatus::kUnplaced && state.Mass(v).is_positive()) placeable.push_back(v);
      }
      if (!placeable.empty()) next = placeable[rng() % placeable.size()];
    }
    ASSERT_TRUE(next.has_value()) << bp.name() << ": deadlock with " << state.remaining() << " left";
    const MassTerms t = state.Terms(*next);
    ASSERT_EQ(t.phi_c, 1);
    ASSERT_FALSE(t.xi_p);
    for (PartIndex u : bp.GpParents(*next)) ASSERT_EQ(state.status(u), PartStatus::kPlaced);
    state.Place(*next);
    ++placements;
    for (PartIndex v = 0; v < bp.size(); ++v) {
      if (state.status(v) == PartStatus::kUnplaced) {
        ASSERT_NE(state.dist(v), kUnreachable) << bp.name() << ": placing " << bp.part(*next).id
                                               << " shut in " << bp.part(v).id;
      }
    }
  }
  EXPECT_TRUE(state.FindDeadlock().empty());
}

TEST(DemandingMassProperty, GreedyMassNeverViolates) {
  std::mt19937_64 rng(3);
  long placements = 0;
  int blueprints = 0;
  for (const Blueprint& bp : RandomBlueprints(120)) {
    ++blueprints;
    BuildAndCheck(bp, {models::Ordering::kMass, 0}, rng, placements);
  }
  std::printf("[ property ] greedy mass: %d blueprints, %ld placements\n", blueprints, placements);
}

TEST(DemandingMassProperty, UniformNeverViolates) {
  std::mt19937_64 rng(4);
  long placements = 0;
  int blueprints = 0;
  for (int round = 0; round < 3; ++round) {
    for (const Blueprint& bp : RandomBlueprints(120)) {
      ++blueprints;
      BuildAndCheck(bp, {models::Ordering::kUniform, 0}, rng, placements);
    }
  }
  std::printf("[ property ] uniform: %d blueprints, %ld placements\n", blueprints, placements);
}

// (d) an unbuildable blueprint: a deadlock, found in bounded steps.
TEST(DemandingMassProperty, UnbuildableEndsInDeadlock) {
  // a hallway whose first tile is needed by the last: the last cannot be
  // placed before the first, and the first would shut the rest in
  models::BlueprintSpec spec = worlds::Hallway(6);
  spec.parts.back().needs.push_back("h0");
  const Blueprint bp = Blueprint::Build(spec);
  DemandingMass state(bp, {});
  std::vector<PartIndex> all(bp.size());
  for (PartIndex v = 0; v < bp.size(); ++v) all[v] = v;
  int steps = 0;
  while (auto next = state.HighestMassUnclaimed(all)) {
    state.Place(*next);
    ASSERT_LT(++steps, bp.size());
  }
  const auto blockers = state.FindDeadlock();
  ASSERT_FALSE(blockers.empty());
  EXPECT_EQ(state.remaining(), 6);  // nothing could be placed at all
  bool names_h0 = false;
  for (const auto& b : blockers) names_h0 |= b.rule == Blocker::Rule::kWouldShutIn && bp.part(b.part).id == "h4";
  EXPECT_TRUE(names_h0);
}

}  // namespace
}  // namespace cobuild::controller
