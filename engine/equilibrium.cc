#include "engine/equilibrium.h"

#include <glpk.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

namespace cobuild::engine {
namespace {

constexpr double kGravity = 9.81;  // m/s^2, as in the Bullet scene
// how many times a failing region grows by the parts touching it before the
// whole structure is solved
constexpr int kGrowth = 3;

// A contact face: the force on the upper (or outer) block b pushes along
// `normal`; the face's corners.
struct Face {
  Eigen::Vector3d normal;
  Eigen::Vector3d t1, t2;  // in the face
  std::array<Eigen::Vector3d, 4> corners;
};

// The face where box `a` touches box `b` (they overlap over an area in two
// axes, the third is the contact axis), the normal pointing from a to b.
Face FaceBetween(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  const Eigen::Vector3d lo = a.min().cwiseMax(b.min()), hi = a.max().cwiseMin(b.max());
  int k = 0;
  (hi - lo).minCoeff(&k);
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  Face f;
  const bool up = b.center()[k] > a.center()[k];
  f.normal = Eigen::Vector3d::Unit(k) * (up ? 1.0 : -1.0);
  f.t1 = Eigen::Vector3d::Unit(i);
  f.t2 = Eigen::Vector3d::Unit(j);
  const double plane = up ? 0.5 * (a.max()[k] + b.min()[k]) : 0.5 * (a.min()[k] + b.max()[k]);
  for (int c = 0; c < 4; ++c) {
    Eigen::Vector3d p;
    p[k] = plane;
    p[i] = (c & 1) ? hi[i] : lo[i];
    p[j] = (c & 2) ? hi[j] : lo[j];
    f.corners[c] = p;
  }
  return f;
}

// The bottom face of a box standing on the ground.
Face GroundFace(const Eigen::AlignedBox3d& b) {
  Face f;
  f.normal = Eigen::Vector3d::UnitZ();
  f.t1 = Eigen::Vector3d::UnitX();
  f.t2 = Eigen::Vector3d::UnitY();
  for (int c = 0; c < 4; ++c) {
    f.corners[c] = {(c & 1) ? b.max().x() : b.min().x(), (c & 2) ? b.max().y() : b.min().y(), 0.0};
  }
  return f;
}

}  // namespace

EquilibriumScreen::EquilibriumScreen(const models::Blueprint& blueprint, std::span<const Eigen::AlignedBox3d> bounds,
                                     Settings settings)
    : bp_(&blueprint), bounds_(bounds), settings_(settings) {
  glp_term_out(GLP_OFF);
  Clear();
}

EquilibriumScreen::~EquilibriumScreen() = default;

void EquilibriumScreen::Clear() {
  columns_.clear();
  force_.clear();
  columns_of_.assign(bp_->size(), {});
  supports_.assign(bp_->size(), {});
  added_.assign(bp_->size(), 0);
  pending_.clear();
  unfastened_ = false;
  joint_columns_.clear();
  balanced_ = true;
  blocks_ = 0;
  carried_down_ = 0;
}

void EquilibriumScreen::Add(models::PartIndex v, std::span<const models::PartIndex> neighbours, bool fastened) {
  if (added_[v]) return;
  added_[v] = 1;
  ++blocks_;
  pending_.push_back(v);
  auto column = [&](const Eigen::Vector3d& d, const Eigen::Vector3d& p, models::PartIndex on, models::PartIndex from,
                    double upper) {
    const int c = static_cast<int>(columns_.size());
    columns_.push_back({d, p, on, from, upper});
    force_.push_back(0.0);
    columns_of_[on].push_back(c);
    if (from >= 0) columns_of_[from].push_back(c);
    return c;
  };
  // a contact face: at each corner the four edges of the friction pyramid;
  // a joint also pulls and shears, up to its strength shared by the corners
  auto face = [&](const Face& f, models::PartIndex on, models::PartIndex from, double mu, bool joint) {
    std::vector<int> joint_cols;
    Support support;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d& p = f.corners[k];
      support.corner[k] = p.head<2>();
      support.column[k] = static_cast<int>(columns_.size());
      for (const Eigen::Vector3d& t : {f.t1, Eigen::Vector3d(-f.t1), f.t2, Eigen::Vector3d(-f.t2)}) {
        column(f.normal + mu * t, p, on, from, 0.0);
      }
      if (!joint) continue;
      const double share = settings_.fasten_strength / 4.0;
      for (const Eigen::Vector3d& d : {Eigen::Vector3d(-f.normal), f.t1, Eigen::Vector3d(-f.t1), f.t2, Eigen::Vector3d(-f.t2)}) {
        joint_cols.push_back(column(d, p, on, from, share));
      }
    }
    if (joint) joint_columns_[std::minmax(on, from)] = std::move(joint_cols);
    if (std::abs(f.normal.z()) > 0.5) {  // a horizontal face: the upper part rests on the lower
      const bool on_is_upper = f.normal.z() > 0.0;
      support.lower = on_is_upper ? from : on;
      supports_[on_is_upper ? on : from].push_back(support);
    }
  };

  const Eigen::AlignedBox3d& box = bounds_[v];
  const double mu_v = bp_->type_of(v).friction;
  if (box.min().z() <= settings_.contact_gap) face(GroundFace(box), v, -1, mu_v * settings_.ground_friction, false);
  for (const models::PartIndex u : neighbours) {
    if (!added_[u]) continue;
    const Face f = FaceBetween(bounds_[u], box);
    face(f, v, u, mu_v * bp_->type_of(u).friction, fastened);
  }
}

void EquilibriumScreen::Unfasten(models::PartIndex a, models::PartIndex b) {
  const auto it = joint_columns_.find(std::minmax(a, b));
  if (it == joint_columns_.end()) return;
  for (int c : it->second) {
    columns_[c].upper = -1.0;  // fixed at zero
    force_[c] = 0.0;
  }
  joint_columns_.erase(it);
  // the two parts carry what the joint did some other way
  pending_.push_back(a);
  pending_.push_back(b);
  unfastened_ = true;
}

bool EquilibriumScreen::Spread(const std::vector<Support>& supports, const Eigen::Vector2d& q,
                               std::vector<std::pair<const Support*, int>>& corners, std::vector<double>& weights) {
  constexpr double kEps = 1e-12;
  corners.clear();
  weights.clear();
  for (const Support& s : supports) {  // corners 0..3: x low/high by bit 0, y by bit 1
    const Eigen::Vector2d lo = s.corner[0], hi = s.corner[3];
    if (((hi - lo).array() <= kEps).any()) continue;  // no area: not a face to spread over
    if ((q.array() < lo.array() - kEps).any() || (q.array() > hi.array() + kEps).any()) continue;
    const Eigen::Vector2d a = ((q - lo).array() / (hi - lo).array()).cwiseMax(0.0).cwiseMin(1.0);
    for (int k = 0; k < 4; ++k) {
      corners.push_back({&s, k});
      weights.push_back(((k & 1) ? a.x() : 1.0 - a.x()) * ((k & 2) ? a.y() : 1.0 - a.y()));
    }
    return true;
  }
  std::vector<std::pair<const Support*, int>> all;
  for (const Support& s : supports) {
    for (int k = 0; k < 4; ++k) all.push_back({&s, k});
  }
  if (all.size() > 48) return false;  // a search too wide to be worth it: the programmes decide
  auto at = [&all](std::size_t i) { return all[i].first->corner[all[i].second]; };
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  double best = -kEps;
  std::array<std::size_t, 3> chosen{};
  std::array<double, 3> chosen_w{};
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      for (std::size_t l = j + 1; l < all.size(); ++l) {
        const Eigen::Vector2d pi = at(i), pj = at(j), pl = at(l);
        const double d = cross(pj - pi, pl - pi);
        if (std::abs(d) < kEps) continue;
        const double wj = cross(q - pi, pl - pi) / d, wl = cross(pj - pi, q - pi) / d, wi = 1.0 - wj - wl;
        const double least = std::min({wi, wj, wl});
        if (least > best) {
          best = least;
          chosen = {i, j, l};
          chosen_w = {wi, wj, wl};
        }
      }
    }
  }
  if (best == -kEps) return false;
  for (int k = 0; k < 3; ++k) {
    corners.push_back(all[chosen[k]]);
    weights.push_back(std::max(0.0, chosen_w[k]));
  }
  return true;
}

bool EquilibriumScreen::CarryDown() {
  // the vertical load each block bears, with its first moments; highest
  // block first (a block rests only on lower ones, so its load is complete
  // when its turn comes)
  struct Load {
    double force{0.0}, x{0.0}, y{0.0};
  };
  std::map<std::pair<double, models::PartIndex>, Load> bearing;
  auto bear = [&](models::PartIndex b, double f, const Eigen::Vector2d& at) {
    Load& load = bearing[{-bounds_[b].center().z(), b}];
    load.force += f;
    load.x += f * at.x();
    load.y += f * at.y();
  };
  for (models::PartIndex v : pending_) {
    bear(v, bp_->type_of(v).mass * kGravity, bp_->part(v).position.head<2>());
  }
  std::vector<std::pair<int, double>> pushes;  // column, force added
  std::vector<std::pair<const Support*, int>> corners;
  std::vector<double> weights;
  while (!bearing.empty()) {
    const auto [key, load] = *bearing.begin();
    bearing.erase(bearing.begin());
    const models::PartIndex b = key.second;
    if (load.force <= 0.0) continue;
    if (!Spread(supports_[b], Eigen::Vector2d(load.x, load.y) / load.force, corners, weights)) return false;
    for (std::size_t k = 0; k < corners.size(); ++k) {
      const double f = load.force * weights[k];
      if (f <= 0.0) continue;
      const auto& [support, corner] = corners[k];
      // the two columns along t1 and -t1, half each: the sum pushes along the normal
      pushes.push_back({support->column[corner], 0.5 * f});
      pushes.push_back({support->column[corner] + 1, 0.5 * f});
      if (support->lower < 0) continue;  // the ground
      if (bounds_[support->lower].center().z() >= -key.first) return false;  // not below: no order to carry it in
      bear(support->lower, f, support->corner[corner]);
    }
  }
  for (const auto& [c, f] : pushes) force_[c] += f;
  return true;
}

bool EquilibriumScreen::Solve(const std::vector<models::PartIndex>& blocks, bool whole) {
  std::vector<int> row_of(bp_->size(), 0);
  glp_prob* lp = glp_create_prob();
  int rows = 0;
  for (models::PartIndex b : blocks) row_of[b] = 1 + 6 * rows++;
  if (rows > 0) glp_add_rows(lp, 6 * rows);
  // each block's rows: its weight less what the forces not solved for carry
  std::vector<double> rhs(6 * rows + 1, 0.0);
  std::vector<int> solved;
  auto effect = [&](const Column& c, models::PartIndex b, double* out) {
    const double sign = b == c.on ? 1.0 : -1.0;
    const Eigen::Vector3d moment = (c.p - bp_->part(b).position).cross(c.d);
    for (int r = 0; r < 3; ++r) {
      out[r] = sign * c.d[r];
      out[3 + r] = sign * moment[r];
    }
  };
  std::vector<char> seen(columns_.size(), 0);
  for (models::PartIndex b : blocks) {
    rhs[row_of[b] + 2] = bp_->type_of(b).mass * kGravity;
    for (int c : columns_of_[b]) {
      const Column& col = columns_[c];
      const bool inside = row_of[col.on] != 0 && (col.from < 0 || row_of[col.from] != 0);
      if (inside) {
        if (!seen[c]) solved.push_back(c);
        seen[c] = 1;
        continue;
      }
      double e[6];
      effect(col, b, e);
      for (int r = 0; r < 6; ++r) rhs[row_of[b] + r] -= force_[c] * e[r];
    }
  }
  for (int r = 1; r <= 6 * rows; ++r) glp_set_row_bnds(lp, r, GLP_FX, rhs[r], rhs[r]);
  if (!solved.empty()) glp_add_cols(lp, static_cast<int>(solved.size()));
  for (std::size_t k = 0; k < solved.size(); ++k) {
    const Column& col = columns_[solved[k]];
    const int j = static_cast<int>(k) + 1;
    if (col.upper < 0.0) {
      glp_set_col_bnds(lp, j, GLP_FX, 0.0, 0.0);
    } else if (col.upper > 0.0) {
      glp_set_col_bnds(lp, j, GLP_DB, 0.0, col.upper);
    } else {
      glp_set_col_bnds(lp, j, GLP_LO, 0.0, 0.0);
    }
    int index[13];
    double value[13];
    int n = 0;
    for (const models::PartIndex b : {col.on, col.from}) {
      if (b < 0) continue;
      double e[6];
      effect(col, b, e);
      for (int r = 0; r < 6; ++r) {
        ++n;
        index[n] = row_of[b] + r;
        value[n] = e[r];
      }
    }
    glp_set_mat_col(lp, j, n, index, value);
  }
  bool feasible = rows == 0;
  bool interior = false;
  if (rows > 0 && !solved.empty() && !whole) {
    // a region: small, the simplex method, from Bixby's crash basis, dual
    // first (primal where the dual fails), no presolve: on the airplane's
    // 689 regions (100 rows x 309 columns on average) 1.34 s where the
    // primal method after presolve took 2.52 s
    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    parm.meth = GLP_DUALP;
    glp_adv_basis(lp, 0);
    feasible = glp_simplex(lp, &parm) == 0 && (glp_get_status(lp) == GLP_OPT || glp_get_status(lp) == GLP_FEAS);
  } else if (rows > 0 && !solved.empty()) {
    // the whole structure: the interior-point method (on the airplane's
    // 600 parts 0.17 s where the simplex method took 3.7 s, and growing
    // with the size far slower); one that does not converge counts as no
    // equilibrium, and the full Bullet check decides
    glp_iptcp parm;
    glp_init_iptcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    feasible = glp_interior(lp, &parm) == 0 && glp_ipt_status(lp) == GLP_OPT;
    interior = true;
  }
  // the new forces, inside their bounds (the interior-point method leaves
  // them within its tolerance of them)
  for (std::size_t k = 0; feasible && k < solved.size(); ++k) {
    const Column& col = columns_[solved[k]];
    const int j = static_cast<int>(k) + 1;
    double x = std::max(0.0, interior ? glp_ipt_col_prim(lp, j) : glp_get_col_prim(lp, j));
    if (col.upper < 0.0) x = 0.0;
    if (col.upper > 0.0) x = std::min(x, col.upper);
    force_[solved[k]] = x;
  }
  glp_delete_prob(lp);
  return feasible;
}

bool EquilibriumScreen::Feasible() {
  if (pending_.empty()) return balanced_;
  if (balanced_ && settings_.load_path && !unfastened_ && CarryDown()) {
    pending_.clear();
    ++carried_down_;
    return true;
  }
  if (balanced_) {
    // the new parts and what they rest on, down to the ground; when those
    // cannot carry them, also the parts touching those (the load may go
    // sideways), and what they rest on, a few times over
    std::vector<models::PartIndex> set;
    std::vector<char> in(bp_->size(), 0);
    auto take = [&](models::PartIndex v) {
      if (!in[v]) set.push_back(v);
      in[v] = 1;
    };
    auto down_to_the_ground = [&](std::size_t from) {
      for (std::size_t k = from; k < set.size(); ++k) {
        for (const Support& s : supports_[set[k]]) {
          if (s.lower >= 0) take(s.lower);
        }
      }
    };
    for (models::PartIndex v : pending_) take(v);
    down_to_the_ground(0);
    for (int round = 0; round <= kGrowth; ++round) {
      if (round > 0) {
        const std::size_t before = set.size();
        for (std::size_t k = 0; k < before; ++k) {
          for (int c : columns_of_[set[k]]) {
            for (const models::PartIndex b : {columns_[c].on, columns_[c].from}) {
              if (b >= 0) take(b);
            }
          }
        }
        if (set.size() == before) break;  // nothing more touches it
        down_to_the_ground(before);
      }
      if (Solve(set, false)) {
        pending_.clear();
        unfastened_ = false;
        return true;
      }
    }
  }
  std::vector<models::PartIndex> all;
  for (models::PartIndex v = 0; v < bp_->size(); ++v) {
    if (added_[v]) all.push_back(v);
  }
  balanced_ = Solve(all, true);
  pending_.clear();
  unfastened_ = false;
  return balanced_;
}

}  // namespace cobuild::engine
