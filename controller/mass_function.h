#pragma once
// The pieces of the demanding mass φ (paper section IV, SPEC §4), each in one
// place with its equation number. DemandingMass evaluates them on its state.

#include "controller/log_mass.h"

namespace cobuild::controller {

/// eq. 11: score(f, X) = Σ_{x∈X} 2^(−c·f(x)), with c the largest candidate-set
/// size of the blueprint. For integer f and |X| <= c it orders sets by how
/// many members have the lowest f, then the next lowest, ... (eq. 12-14).
/// Accumulated in log space, so high-degree blueprints do not underflow.
class Score {
 public:
  /// `c` >= 1.
  explicit Score(int c) : c_(static_cast<double>(c)) {}
  /// Adds one member x of X with value f(x).
  void Add(double f) { sum_.Add(-c_ * f); }
  /// The score so far (zero for the empty set).
  LogMass value() const { return LogMass::FromLog2(sum_.log2()); }

 private:
  double c_;
  Log2SumAccumulator sum_;
};

/// eq. 18 with the 1/2 offset of SPEC §4: kdist(v) = 1/2 + (dist(v) − 1) /
/// (2·(max(max_dist, 2) − 1)), in [1/2, 1] for 1 <= dist <= max(max_dist, 2).
double KDist(int dist, int max_dist);

/// eq. 20: β = max_v deg⁻_Gp(v) / max_v deg⁺_G'r(v), and 1 if either is 0.
double Beta(int max_deg_in_gp, int max_deg_out_gr);

/// eq. 16 and 22: g(u) = max_w deg⁺_G'r(w) − deg⁺_G'r(u); g'(u) = β·(g(u) + γ).
double GPrime(double beta, int max_deg_out_gr, int deg_out_gr, int gamma);

/// log2 of ε in eq. 23, below every score term of a blueprint whose parts have
/// at most `max_needs` Gp parents and `max_access_from` Gr neighbours: a term
/// is at least kdist·2^(−c·f) >= 2^(−c·f_max − 1) with f <= max(2·max_needs,
/// max_access_from + 1) for any γ; ε = 2^(−c·(f_max + 1) − 2).
double Log2Epsilon(int c, int max_needs, int max_access_from);

}  // namespace cobuild::controller
