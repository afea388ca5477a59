#pragma once
// Physical checks of a structure under construction (SPEC §7): is every
// placed part still where the blueprint wants it after `settle` seconds?

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "engine/bullet_scene.h"
#include "engine/equilibrium.h"
#include "engine/report.h"
#include "models/world.h"

namespace cobuild::engine {

using models::PartIndex;

/// Settings of the stability checks; `FromWorld` takes the world's physics block.
struct StabilitySettings {
  double settle{0.5};          ///< s simulated after a placement (at most)
  double tol_position{0.002};  ///< m a placed part may move
  double tol_angle_deg{1.0};   ///< degrees a placed part may turn
  int local_hops{2};           ///< contact hops around a new part that move freely
  double min_settle{0.025};    ///< s before a local check may stop early
  double rest_linear{0.005};   ///< m/s: slower counts as at rest
  double rest_angular{0.05};   ///< rad/s
  int rest_steps{6};           ///< consecutive steps at rest and slowing down before an early stop
  double fasten_strength{2000.0};  ///< N a fastened joint carries before it breaks
  double contact_gap{0.002};   ///< m: parts whose bounding boxes are this close touch
  bool early_stop{true};       ///< stop when motion dies out (full checks: only where statics balances)
  int record_every{0};         ///< steps between recorded poses of the moving parts (0: none)
  bool screen{true};           ///< the static screen decides when a placement needs the full check
  double drift_factor{3.0};    ///< a full check's motion under this many tolerances, at rest, in equilibrium: drift
  SceneSettings scene;         ///< the full check's solver
  SceneSettings local_scene;   ///< the local checks' solver (small sets: fewer iterations)
  /// A local check with the early stop runs first with this many solver iterations (0: never);
  /// only a stable verdict whose motion died out before `settle`, with no
  /// joint broken, stands. Fewer iterations hold contacts more softly, so
  /// they move parts more, not less: anything else is checked again with
  /// local_scene's iterations, whose verdict stands.
  int quick_iterations{30};

  static StabilitySettings FromWorld(const models::PhysicsConfig& physics);
};

/// A part that left its target pose during a check.
struct PartMotion {
  PartIndex part{-1};
  double moved_m{0.0};     ///< largest distance from its target, m
  double turned_deg{0.0};  ///< largest rotation from its target, degrees
  double t_s{0.0};         ///< simulated time when it first left the tolerance, s
};

/// What the static screen said before a placement's check.
enum class ScreenVerdict {
  kOff,            ///< no screen (settings.screen false, or not a placement)
  kEquilibrium,    ///< contact forces balance every block: the local check decides
  kNoEquilibrium,  ///< no balance found and the local check approved: the full check decided
  kSuspended,      ///< no balance found; the local check decided: it saw the collapse itself, or a
                   ///< full check had judged this structure already
};

/// The poses of a check's moving parts at one moment (a recorded check).
struct CheckFrame {
  double t_s{0.0};
  std::vector<std::pair<PartIndex, Pose>> poses;
};

/// The verdict of one check.
struct CheckResult {
  bool stable{true};
  bool still_moving{false};          ///< motion had not died out at the end
  std::vector<PartMotion> moved;     ///< parts out of tolerance, by part index
  /// full checks: parts that crept out of tolerance by less than
  /// drift_factor tolerances while the structure came to rest and the screen
  /// found equilibrium (solver drift, not a fall; they do not make it unstable)
  std::vector<PartMotion> drifted;
  ScreenVerdict screen{ScreenVerdict::kOff};
  /// the lowest part that moved (its support gave way first) and the placed
  /// parts it rests on that held; -1 when none moved
  PartIndex gave_way{-1};
  std::vector<PartIndex> gave_way_on;
  /// when it rests on no placed part: what is under it ("the ground", "a
  /// wall", or "nothing: no part or wall is under it")
  std::string gave_way_rest;
  std::vector<std::pair<PartIndex, PartIndex>> broken_joints;
  double simulated_s{0.0};
  int dynamic_parts{0};
  int fixed_parts{0};
  std::uint64_t pose_hash{0};        ///< of the dynamic parts' final poses (determinism)
  std::vector<CheckFrame> frames;    ///< every record_every steps, from the start (when recording)
  /// full checks: where each part ended up, by part index
  std::vector<std::pair<PartIndex, Eigen::Vector3d>> final_positions;

  /// "b2 moved 0.31 m / 12.0 deg at t = 0.12 s; ..." for reports.
  std::string Describe(const models::Blueprint& blueprint) const;
};

/// The structure being built: which parts are placed and which joints hold.
/// A verified structure is the reference: every check starts from the target
/// poses, in a fresh Bullet world with bodies added in id order, so drift
/// never accumulates and the same checks give the same results.
class Structure {
 public:
  /// `world` must outlive this object.
  Structure(const models::World& world, StabilitySettings settings);

  /// Places v (joining it to the placed parts it touches when fasten: true)
  /// and checks it locally: v and the placed parts within local_hops contact
  /// hops move (a hop: boxes in face contact, overlapping over an area; an
  /// edge or a corner carries next to nothing), the placed parts in face
  /// contact with those or joined to them are held fixed, the rest are left
  /// out. The static screen
  /// (engine/equilibrium.h) looks at the whole placed structure: when it
  /// finds equilibrium, a collapse can only start near v and the local
  /// verdict stands. When it finds none and the local check approved, the
  /// full check decides (every placed part moves); until the screen finds
  /// equilibrium again, later placements are checked locally (that
  /// structure has been judged).
  CheckResult Place(PartIndex v);
  /// Marks v placed without a check (to set up a state).
  void Add(PartIndex v);
  /// Back to nothing placed and no joints; the contact graph is kept.
  void Clear();
  /// The local check of Place for an already placed part.
  CheckResult CheckLocal(PartIndex v);
  /// Every placed part dynamic: the full check (end of a build, on request).
  /// It runs the whole settle time unless the static screen finds the
  /// structure balanced; then it stops once the motion has died out.
  CheckResult CheckAll();
  /// Every part of `dynamic` moves, the placed parts in face contact with
  /// them or joined to them are fixed;
  /// `full` selects the full check's solver; a local check, or a full one of a
  /// structure the static screen found `balanced`, stops once motion dies out.
  CheckResult CheckParts(std::span<const PartIndex> dynamic, bool full, bool balanced);
  /// Local checks decided by the quick solver, and those checked again.
  int quick_verdicts() const { return quick_verdicts_; }
  int rechecked() const { return rechecked_; }

  bool placed(PartIndex v) const { return placed_[v]; }
  /// Parts whose bounding boxes touch v's (all parts, placed or not).
  std::span<const PartIndex> Touching(PartIndex v) const { return touching_[v]; }
  const models::World& world() const { return *world_; }
  /// What part v stands on when no placed part holds it up (CheckResult::gave_way_rest).
  std::string WhatIsUnder(PartIndex v) const;

 private:
  struct Joint {
    PartIndex a, b;
    bool broken{false};
  };
  // One simulation of CheckParts with this solver; it changes nothing of the
  // structure: the joints that broke (indices into joints_) are for Commit.
  CheckResult Simulate(std::span<const PartIndex> dynamic, bool full, bool balanced, const SceneSettings& solver,
                       std::vector<std::size_t>& broken) const;
  // Marks those joints broken (in the screen too) and names them in `result`.
  void Commit(const std::vector<std::size_t>& broken, CheckResult& result);
  const models::World* world_;
  StabilitySettings settings_;
  std::vector<bool> placed_;
  std::vector<std::vector<PartIndex>> touching_;
  std::vector<std::vector<PartIndex>> bearing_;  // the face contacts among touching_: the hops of a local check
  std::vector<int> id_rank_;  // canonical insertion order: by id
  std::vector<Joint> joints_;
  std::vector<Eigen::AlignedBox3d> bounds_;  // the parts' bounding boxes at their targets
  std::unique_ptr<EquilibriumScreen> screen_;
  bool screen_suspended_{false};
  std::unique_ptr<ScenePools> pools_;  // the checks' contacts, one check after another
  int quick_verdicts_{0}, rechecked_{0};
};

/// Runs `check` again with every step's poses recorded (checks are
/// deterministic: the same verdict, now with its motion).
CheckResult RecordCheck(const models::World& world, const UnstableCheck& check);

}  // namespace cobuild::engine
