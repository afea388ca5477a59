#pragma once
// The static screen of the stability checks: does the placed structure admit
// rigid-block equilibrium? Each placed part is a rigid block; the blocks and
// the ground push on each other at the corners of their contact faces, each
// force inside a linearised friction cone (four edges of the pyramid
// n + mu t, mu the product of the two frictions, as Bullet combines them),
// fastened contacts also pull and shear up to the joint's strength. The
// structure passes when contact forces exist that balance every block's
// weight, forces and moments (six equations a block): a feasibility linear
// programme, as in compas_cra's rigid-block equilibrium, solved with GLPK.
//
// Incrementally, by superposition: the screen keeps the contact forces of
// the last equilibrium it found. A new part's weight is carried by changes
// to the forces of the faces among it and the parts under it (the parts it
// rests on, what those rest on, down to the ground): a small programme. The
// old forces plus those changes balance every block, so when it is feasible
// the whole structure is in equilibrium (a certificate). When it is not,
// the region grows by the parts touching it (three times), then the whole
// programme is solved: exact either way, and large only when the load must
// travel sideways or the structure has no equilibrium.
//
// Before any programme, a cheaper certificate: the new weight carried
// straight down (CarryDown). Each block passes the vertical load it bears to
// the corners of the faces it rests on, as a convex combination whose
// centroid is the load's (so forces and moments balance), down to the
// ground; every contact force only grows, along its face's normal. When
// that works the old forces plus those increments balance every block, the
// same certificate a feasible programme gives; when it does not (the load's
// line misses a block's supports, a joint broke), the programmes decide.
// Either way the verdict is the programmes': only the forces kept differ.
//
// Contact faces are read from the parts' axis-aligned bounding boxes at
// their target poses (the face contacts of Structure: boxes overlapping over
// an area), and a block's centre of mass is its part's origin (as in the
// Bullet scene). So the screen is exact for axis-aligned boxes and an
// approximation for meshes and rotated parts; the Bullet checks stay the
// judge of motion, the screen tells them when to look at the whole.

#include <Eigen/Geometry>
#include <array>
#include <map>
#include <span>
#include <vector>

#include "models/blueprint.h"

namespace cobuild::engine {

class EquilibriumScreen {
 public:
  struct Settings {
    double contact_gap{0.002};       ///< m: a part this close to the ground rests on it
    double ground_friction{0.8};     ///< the ground's Coulomb coefficient
    double fasten_strength{2000.0};  ///< N a fastened contact carries in pull and shear
    bool load_path{true};            ///< try the vertical load path before the programmes
  };
  /// `blueprint` and `bounds` (the parts' bounding boxes) must outlive it.
  EquilibriumScreen(const models::Blueprint& blueprint, std::span<const Eigen::AlignedBox3d> bounds, Settings settings);
  ~EquilibriumScreen();
  EquilibriumScreen(const EquilibriumScreen&) = delete;
  EquilibriumScreen& operator=(const EquilibriumScreen&) = delete;

  /// Adds part v, in face contact with the placed parts `neighbours`,
  /// joined to each of them when `fastened`.
  void Add(models::PartIndex v, std::span<const models::PartIndex> neighbours, bool fastened);
  /// A joint broke: the contact between a and b only pushes from now on.
  void Unfasten(models::PartIndex a, models::PartIndex b);
  /// Back to no part.
  void Clear();
  /// Whether contact forces balancing every added block exist.
  bool Feasible();
  int blocks() const { return blocks_; }
  /// How many Feasible() calls the vertical load path answered.
  int carried_down() const { return carried_down_; }

 private:
  // a generator of a contact force: a force along d at p on block `on`,
  // reversed on block `from` (-1: the ground), of size in [0, upper]
  // (upper 0: unbounded)
  struct Column {
    Eigen::Vector3d d, p;
    models::PartIndex on, from;
    double upper;
  };
  // Solves for the forces of the columns among `blocks` (and the ground)
  // so that each block's weight is balanced, the other columns keeping
  // theirs; `whole`: every block, by the interior-point method. Sets the
  // forces and says whether it could.
  bool Solve(const std::vector<models::PartIndex>& blocks, bool whole);
  // Carries the pending parts' weights straight down to the ground (the
  // vertical load path); adds the forces and says whether it could.
  bool CarryDown();

  // a face a part rests on (lower -1: the ground): its corners in the
  // horizontal plane and, at each corner, the first of the friction
  // pyramid's two columns along t1 (their sum pushes along the normal)
  struct Support {
    models::PartIndex lower;
    std::array<Eigen::Vector2d, 4> corner;
    std::array<int, 4> column;
  };
  // Convex weights of the corners of `supports` whose centroid is q: the
  // corners of one face holding q (bilinear), else the triangle of corners
  // holding q whose smallest weight is largest. Says whether there is one.
  static bool Spread(const std::vector<Support>& supports, const Eigen::Vector2d& q,
                     std::vector<std::pair<const Support*, int>>& corners, std::vector<double>& weights);

  const models::Blueprint* bp_;
  std::span<const Eigen::AlignedBox3d> bounds_;
  Settings settings_;
  std::vector<Column> columns_;
  std::vector<double> force_;                    // by column: the last equilibrium's
  std::vector<std::vector<int>> columns_of_;     // by part
  std::vector<std::vector<Support>> supports_;   // by part: the faces it rests on (on the ground or on added parts)
  bool unfastened_{false};                       // a joint broke since the last equilibrium
  std::vector<char> added_;
  std::vector<models::PartIndex> pending_;       // added since the last equilibrium
  std::map<std::pair<models::PartIndex, models::PartIndex>, std::vector<int>> joint_columns_;  // pull and shear
  bool balanced_{true};  // force_ balances every block but the pending ones
  int blocks_{0};
  int carried_down_{0};
};

}  // namespace cobuild::engine
