#include "engine/equilibrium.h"

#include <glpk.h>

#include <algorithm>
#include <array>
#include <map>
#include <utility>

namespace cobuild::engine {
namespace {

constexpr double kGravity = 9.81;  // m/s^2, as in the Bullet scene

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

struct EquilibriumScreen::Lp {
  glp_prob* prob{glp_create_prob()};
  std::map<std::pair<models::PartIndex, models::PartIndex>, std::vector<int>> joint_columns;  // pull and shear
  ~Lp() { glp_delete_prob(prob); }
};

EquilibriumScreen::EquilibriumScreen(const models::Blueprint& blueprint, std::span<const Eigen::AlignedBox3d> bounds,
                                     Settings settings)
    : bp_(&blueprint), bounds_(bounds), settings_(settings), lp_(std::make_unique<Lp>()) {
  glp_term_out(GLP_OFF);
  first_row_.assign(bp_->size(), 0);
}

EquilibriumScreen::~EquilibriumScreen() = default;

void EquilibriumScreen::Clear() {
  lp_ = std::make_unique<Lp>();
  std::fill(first_row_.begin(), first_row_.end(), 0);
  blocks_ = 0;
}

void EquilibriumScreen::Add(models::PartIndex v, std::span<const models::PartIndex> neighbours,
                            std::span<const char> fastened) {
  if (first_row_[v] != 0) return;
  glp_prob* lp = lp_->prob;
  // the block's six equations: contact forces and their moments about its
  // centre of mass balance its weight
  const int row = glp_add_rows(lp, 6);
  first_row_[v] = row;
  ++blocks_;
  const double weight = bp_->type_of(v).mass * kGravity;
  for (int r = 0; r < 6; ++r) glp_set_row_bnds(lp, row + r, GLP_FX, r == 2 ? weight : 0.0, r == 2 ? weight : 0.0);

  // one column: a force along d at p, on block `on` and (reversed) on block `from`
  auto column = [&](const Eigen::Vector3d& d, const Eigen::Vector3d& p, models::PartIndex on, models::PartIndex from,
                    double upper) {
    const int col = glp_add_cols(lp, 1);
    if (upper > 0.0) {
      glp_set_col_bnds(lp, col, GLP_DB, 0.0, upper);
    } else {
      glp_set_col_bnds(lp, col, GLP_LO, 0.0, 0.0);
    }
    std::array<int, 13> index{};
    std::array<double, 13> value{};
    int n = 0;
    auto put = [&](models::PartIndex block, double sign) {
      const Eigen::Vector3d arm = p - bp_->part(block).position;
      const Eigen::Vector3d moment = arm.cross(d);
      for (int r = 0; r < 3; ++r) {
        ++n;
        index[n] = first_row_[block] + r;
        value[n] = sign * d[r];
      }
      for (int r = 0; r < 3; ++r) {
        ++n;
        index[n] = first_row_[block] + 3 + r;
        value[n] = sign * moment[r];
      }
    };
    put(on, 1.0);
    if (from >= 0) put(from, -1.0);
    glp_set_mat_col(lp, col, n, index.data(), value.data());
    return col;
  };
  // a contact face: at each corner the four edges of the friction pyramid;
  // a joint also pulls and shears, up to its strength shared by the corners
  auto face = [&](const Face& f, models::PartIndex on, models::PartIndex from, double mu, bool joint) {
    std::vector<int> joint_cols;
    for (const Eigen::Vector3d& p : f.corners) {
      for (const Eigen::Vector3d& t : {f.t1, Eigen::Vector3d(-f.t1), f.t2, Eigen::Vector3d(-f.t2)}) {
        column(f.normal + mu * t, p, on, from, 0.0);
      }
      if (!joint) continue;
      const double share = settings_.fasten_strength / 4.0;
      for (const Eigen::Vector3d& d : {Eigen::Vector3d(-f.normal), f.t1, Eigen::Vector3d(-f.t1), f.t2, Eigen::Vector3d(-f.t2)}) {
        joint_cols.push_back(column(d, p, on, from, share));
      }
    }
    if (joint) lp_->joint_columns[std::minmax(on, from)] = std::move(joint_cols);
  };

  const Eigen::AlignedBox3d& box = bounds_[v];
  const double mu_v = bp_->type_of(v).friction;
  if (box.min().z() <= settings_.contact_gap) face(GroundFace(box), v, -1, mu_v * settings_.ground_friction, false);
  for (std::size_t k = 0; k < neighbours.size(); ++k) {
    const models::PartIndex u = neighbours[k];
    if (first_row_[u] == 0) continue;
    const double mu = mu_v * bp_->type_of(u).friction;
    face(FaceBetween(bounds_[u], box), v, u, mu, k < fastened.size() && fastened[k]);
  }
}

void EquilibriumScreen::Unfasten(models::PartIndex a, models::PartIndex b) {
  const auto it = lp_->joint_columns.find(std::minmax(a, b));
  if (it == lp_->joint_columns.end()) return;
  for (int col : it->second) glp_set_col_bnds(lp_->prob, col, GLP_FX, 0.0, 0.0);
  lp_->joint_columns.erase(it);
}

bool EquilibriumScreen::Feasible() {
  if (blocks_ == 0) return true;
  glp_prob* lp = lp_->prob;
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_OFF;  // keep the last basis: new rows start basic, new columns at zero
  int ret = glp_simplex(lp, &parm);
  if (ret == GLP_EBADB || ret == GLP_ESING || ret == GLP_ECOND) {
    glp_adv_basis(lp, 0);
    ret = glp_simplex(lp, &parm);
  }
  if (ret != 0) {
    glp_std_basis(lp);
    ret = glp_simplex(lp, &parm);
  }
  return ret == 0 && (glp_get_status(lp) == GLP_OPT || glp_get_status(lp) == GLP_FEAS);
}

}  // namespace cobuild::engine
