#pragma once
// The static screen of the stability checks: does the placed structure admit
// rigid-block equilibrium? Each placed part is a rigid block; the blocks and
// the ground push on each other at the corners of their contact faces, each
// force inside a linearised friction cone (four edges of the pyramid
// n + mu t, mu the product of the two frictions, as Bullet combines them),
// fastened contacts also pull and shear up to the joint's strength. The
// structure passes when contact forces exist that balance every block's
// weight, forces and moments (six equations a block): a feasibility linear
// programme, as in compas_cra's rigid-block equilibrium, solved with GLPK and
// warm-started from the last basis as parts are added.
//
// Contact faces are read from the parts' axis-aligned bounding boxes at
// their target poses (the face contacts of Structure: boxes overlapping over
// an area), and a block's centre of mass is its part's origin (as in the
// Bullet scene). So the screen is exact for axis-aligned boxes and an
// approximation for meshes and rotated parts; the Bullet checks stay the
// judge of motion, the screen tells them when to look at the whole.

#include <Eigen/Geometry>
#include <memory>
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
  };
  /// `blueprint` and `bounds` (the parts' bounding boxes) must outlive it.
  EquilibriumScreen(const models::Blueprint& blueprint, std::span<const Eigen::AlignedBox3d> bounds, Settings settings);
  ~EquilibriumScreen();
  EquilibriumScreen(const EquilibriumScreen&) = delete;
  EquilibriumScreen& operator=(const EquilibriumScreen&) = delete;

  /// Adds part v, in face contact with the placed parts `neighbours`;
  /// `fastened[k]` says whether the contact with neighbours[k] is a joint.
  void Add(models::PartIndex v, std::span<const models::PartIndex> neighbours, std::span<const char> fastened);
  /// A joint broke: the contact between a and b only pushes from now on.
  void Unfasten(models::PartIndex a, models::PartIndex b);
  /// Back to no part.
  void Clear();
  /// Whether contact forces balancing every added block exist.
  bool Feasible();
  int blocks() const { return blocks_; }

 private:
  struct Lp;
  const models::Blueprint* bp_;
  std::span<const Eigen::AlignedBox3d> bounds_;
  Settings settings_;
  std::unique_ptr<Lp> lp_;
  std::vector<int> first_row_;  // by part: its six rows (1-based), 0 when not added
  int blocks_{0};
};

}  // namespace cobuild::engine
