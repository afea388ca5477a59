#pragma once
// A Bullet rigid-body scene: the only place where Bullet types live. Public
// types are Eigen and the project's own; everything Bullet is in the .cc.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "models/blueprint.h"
#include "models/world.h"

namespace cobuild::engine {

/// A rigid pose in the world frame.
struct Pose {
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};                 ///< m
  Eigen::Quaterniond rotation{Eigen::Quaterniond::Identity()};
};

/// Solver settings of a scene.
struct SceneSettings {
  double dt{1.0 / 240.0};        ///< fixed step, s
  int solver_iterations{60};     ///< per substep
  /// Solver substeps per fixed step: stacks of 20 boxes hold to 2 mm with 2
  /// (taller stacks need a smaller physics.dt).
  int substeps{2};
  double margin{0.001};          ///< m, explicit collision margin of convex shapes
  /// m a box collides larger than it is on each side. Bullet's box-box test
  /// finds no contact between boxes that only touch when rounding leaves them
  /// 1e-17 m apart: parts placed at their target poses would fall one step
  /// (0.17 mm) onto each other and bounce for four more.
  double box_skin{1e-6};
  double ground_friction{0.8};
  /// Bullet's sleeping (deactivation). Off in every check: it hides
  /// instabilities (a tipping tower is put to sleep mid-fall). On only to
  /// demonstrate that trap in a test.
  bool allow_sleeping{false};
};

/// Bullet's pools of contact manifolds and collision algorithms, for one
/// scene after another (never two at once): a fresh scene that uses them
/// allocates and touches no memory for its contacts. Memory only: the
/// scenes' results do not depend on it.
class ScenePools {
 public:
  explicit ScenePools(int capacity = 2048);
  ~ScenePools();
  ScenePools(const ScenePools&) = delete;
  ScenePools& operator=(const ScenePools&) = delete;

 private:
  friend class BulletScene;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One fresh Bullet world: ground plane z = 0, the world's walls, and bodies
/// added one by one (add them in a canonical order for determinism).
class BulletScene {
 public:
  /// Without `pools` the scene has small pools of its own.
  BulletScene(const models::World& world, const SceneSettings& settings, ScenePools* pools = nullptr);
  ~BulletScene();
  BulletScene(const BulletScene&) = delete;
  BulletScene& operator=(const BulletScene&) = delete;

  /// Adds a body of the part type's shape, mass and friction at `pose`;
  /// `dynamic` false makes it fixed (mass 0). Returns its handle (0, 1, ...).
  int AddPart(const models::PartType& type, int type_index, const Pose& pose, bool dynamic);
  /// Moves a fixed body (mass 0) to `pose`.
  void MoveFixed(int body, const Pose& pose);
  /// Takes a body out of the world (it collides with nothing) or puts it back.
  void SetPresent(int body, bool present);

  /// A fixed joint between two bodies at their current poses that breaks when
  /// it has to carry more than `strength_n` newtons (an impulse of strength·dt
  /// in one step; Bullet compares thresholds with per-step impulses).
  void Fasten(int a, int b, double strength_n);
  /// Whether the joint made by the k-th Fasten call still holds.
  bool JointIntact(int k) const;

  /// Advances the world by one fixed step.
  void Step();
  /// Simulated time so far, s.
  double time() const;

  Pose PoseOf(int body) const;
  Eigen::Vector3d LinearVelocity(int body) const;
  Eigen::Vector3d AngularVelocity(int body) const;

  /// A body or wall that a body's shape overlaps.
  struct Overlap {
    int other;     ///< a body (AddPart's handle), or a wall (its index in the world's walls)
    bool wall;     ///< whether `other` is a wall
    double depth;  ///< m, the deepest penetration of their contact points
  };
  /// What body `body` overlaps now by more than `depth` (Bullet's contact
  /// test against every body and wall; the ground does not count), each
  /// once, in handle order, then walls.
  std::vector<Overlap> OverlapsOf(int body, double depth) const;

  /// Sweeps a vertical cylinder (radius, height) carrying an optional box load
  /// (full extents, on top of it, its x axis along the heading) along the
  /// floor from `from` to `to` (x, y), turning evenly from `from_heading` to
  /// `to_heading` (rad), against every body and wall of the scene with zero
  /// allowed penetration; a turn in place is checked at samples no more than
  /// 5 mm of the load's corner apart, a load standing still (from = to, no
  /// turn) where it stands. Returns the fraction of the way it
  /// gets before the first hit (1 = clear) and, when `hit_point` is given and
  /// something is hit, where.
  double SweepFootprint(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double from_heading, double to_heading,
                        double radius, double height, const Eigen::Vector3d& load_extents,
                        Eigen::Vector3d* hit_point = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Throws models::InputError, at the later part of the pair that comes
/// first in the file, when two parts, or a part and a wall, overlap at their
/// targets by more than BlueprintLimits::kMaxOverlap as the physics checks
/// simulate them: meshes as their convex pieces, cylinders as cylinders.
/// Only pairs with a mesh or a cylinder are tested: the loader has tested
/// boxes exactly already (and cylinders by their inscribed prisms only).
void CheckSolidsApart(const models::World& world);

/// What a run or a validate with physics asks of a world first: every mesh
/// a solid (CheckMeshesForPhysics), then no parts overlapping as simulated
/// (CheckSolidsApart, which needs the meshes solid to build their pieces).
void CheckSolidsForPhysics(const models::World& world);

}  // namespace cobuild::engine
