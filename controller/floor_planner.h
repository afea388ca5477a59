#pragma once
// Driving on the floor (SPEC §7): a ground robot's map of the floor (walls,
// placed parts, other robots) and its grid planner. Robots plan with it; the
// engine checks every path it is asked to drive with its own sweeps
// (engine/drive_checker.h) and validate uses it for physical reachability.

#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "models/geometry.h"
#include "models/world.h"

namespace cobuild::controller {

using models::PartIndex;

/// A path on the floor: waypoints (x, y) in m, its length, and the robot's
/// heading at each waypoint (rad; empty: it keeps the heading it has). Between two
/// waypoints the robot moves straight and turns evenly; a waypoint repeated
/// with another heading is a turn in place.
struct FloorPath {
  std::vector<Eigen::Vector2d> points;
  double length{0.0};
  std::vector<double> headings;
};

/// The floor extent of a part as a robot carries it: its type's bounding box
/// (x, y) in the part's own frame, the part's x axis along the robot's
/// heading, centred on the robot.
Eigen::Vector2d LoadExtent(const models::PartType& type);
/// The radius of the disc around a robot of radius `body` that holds a load
/// of this extent at any heading.
inline double EnclosingRadius(double body, const Eigen::Vector2d& load) { return std::max(body, 0.5 * load.norm()); }
/// The smallest turn from heading a to heading b for a load (whose footprint
/// is the same turned by pi), rad in (-pi/2, pi/2].
double LoadTurn(double a, double b);

/// The distance from p to the polyline of a path's points, and how far
/// along it (m from its start) the nearest point lies.
struct AlongWay {
  double distance{0.0}, arc{0.0};
};
AlongWay DistanceToWay(const Eigen::Vector2d& p, const FloorPath& way);

/// A robot's floor footprint as it drives a path: its body (a disc of
/// `body` m) and the load it carries (LoadExtent; zero: none), turned with
/// it from `heading` at the path's start (FloorPath's headings; a path
/// without them keeps it).
struct WayFootprint {
  double body{0.0};
  Eigen::Vector2d load{Eigen::Vector2d::Zero()};
  double heading{0.0};
  /// The disc that holds it at any heading.
  double radius() const { return EnclosingRadius(body, load); }
};
/// Whether a disc of radius `other` at p meets the footprint as it drives
/// `way`: the body's disc swept along it, and the load's rectangle at the
/// way's poses (each leg straight, the load turning evenly on it by
/// LoadTurn, as the engine sweeps it), sampled every cell and every 5
/// degrees with the most a sample can miss to spare. A load counts where it
/// is, not as the disc that holds it at any heading: beside a long part
/// carried lengthwise down a corridor, there is room.
bool FootprintMeets(const FloorPath& way, const WayFootprint& footprint, const Eigen::Vector2d& p, double other);

/// Parts whose bottom is below this height stand in the way of a robot
/// carrying a part (its body, 0.3 m, and a load of up to 0.3 m); higher ones
/// pass over it.
constexpr double kLowPartHeight = 0.6;  // m
/// Whether a part with this bounding box stands in the robots' way on the floor.
inline bool InTheWayOfRobots(const Eigen::AlignedBox3d& part) { return part.min().z() < kLowPartHeight; }

/// ConnectedCells' `extra` when no part is about to be placed: a box far off
/// every floor.
inline const models::FloorShadow kNoExtraObstacle(Eigen::AlignedBox2d(Eigen::Vector2d(1e9, 1e9), Eigen::Vector2d(1e9, 1e9)));

/// Settings of the floor planner.
struct PlannerSettings {
  double cell{0.05};          ///< m, grid resolution
  double clearance{0.04};     ///< m kept between a robot and an obstacle (> half a cell diagonal)
  double radius{0.0};         ///< m, the footprint to keep clear; 0: the world's robot radius
};

/// The radius of the floor footprint of a robot carrying the largest part
/// type of the blueprint at any heading (at least the robot's own radius):
/// where a robot with any load fits.
double LoadedRadius(const models::World& world);

/// An occupancy grid of the floor for robots of the world's radius: walls,
/// the footprints of placed parts (low enough to be in the way), and parked
/// robots are obstacles, grown by the robot radius.
class FloorPlanner {
 public:
  FloorPlanner(const models::World& world, PlannerSettings settings = {});

  /// Which parts stand on the floor now (one flag per part).
  void SetPlaced(std::span<const char> placed);
  /// Robots standing still, as circles of the robot radius (besides the
  /// fixed ones).
  void SetParked(std::vector<Eigen::Vector2d> robots);
  /// Robots that never move again (lost), parked in every plan from now on.
  void SetFixed(std::vector<Eigen::Vector2d> robots);
  /// A load another robot holds where it stands (or where its drive ends).
  struct HeldLoad {
    Eigen::Vector2d at{Eigen::Vector2d::Zero()};
    double heading{0.0};
    Eigen::Vector2d extent{Eigen::Vector2d::Zero()};
    // SetParkedLoads fills these: (cos, sin) of the heading, and the gaps a
    // carried load and the disc round it keep from this one
    Eigen::Vector2d u{Eigen::Vector2d::UnitX()};
    double gap{0.0}, disc_gap{0.0};
  };
  /// The loads the parked robots hold, for plans of a robot at `from`
  /// holding `load` at `heading`: a carried load keeps the clearance from
  /// them (loads ride at one height, above the robots' bodies, so a body
  /// passes under them), or from one it stands closer to already what it
  /// keeps now (it may part from it, not come closer).
  /// `parting` false: the load is to be taken up there, so it keeps the
  /// clearance from every one.
  void SetParkedLoads(std::vector<HeldLoad> loads, const Eigen::Vector2d& from, double heading,
                      const Eigen::Vector2d& load, bool parting = true);
  /// The held loads in force (after SetParkedLoads' choice), and back to them.
  const std::vector<HeldLoad>& parked_loads() const { return parked_loads_; }
  void RestoreParkedLoads(std::vector<HeldLoad> in_force) { parked_loads_ = std::move(in_force); }

  /// A shortest path (8-connected grid, then shortcut) from `from` to a free
  /// point within `reach` of `target`, which also keeps the footprint clear of
  /// `keep_clear` when given (the part about to be placed there); none when
  /// there is no such path.
  std::optional<FloorPath> Plan(const Eigen::Vector2d& from, const Eigen::Vector2d& target, double reach,
                                const models::FloorShadow* keep_clear = nullptr,
                                const std::vector<char>* goal_cells = nullptr) const;
  /// The cells a robot at `from` can drive to when `extra` (a part about to
  /// be placed) is an obstacle too; for Plan's `goal_cells`, so that a robot
  /// never places a part from where the part then shuts it in.
  std::vector<char> ConnectedCells(const Eigen::Vector2d& from, const models::FloorShadow& extra) const;
  /// ConnectedCells(from, kNoExtraObstacle), kept until another `from` is
  /// asked on another floor (SetPlaced, SetParked and SetFixed change it).
  const std::vector<char>& ConnectedCellsNow(const Eigen::Vector2d& from) const;
  /// Whether some free grid point among `cells` (from ConnectedCells) is
  /// within `reach` of `target` and keeps the footprint clear of `keep_clear`
  /// when given: whether a robot that can get to `cells` can place a part at
  /// `target` (Plan's goal test, without the path).
  bool AnyStandingSpot(const std::vector<char>& cells, const Eigen::Vector2d& target, double reach,
                       const models::FloorShadow* keep_clear) const;
  /// The free cells that are not among `cells` (from ConnectedCells), in
  /// their 4-connected regions, each as its cells' centres: the floor cut off
  /// from `cells`.
  std::vector<std::vector<Eigen::Vector2d>> RegionsOutside(const std::vector<char>& cells) const;
  /// The smallest box round the centres of `cells` (empty when there are none).
  Eigen::AlignedBox2d CellBounds(const std::vector<char>& cells) const;
  /// The cells whose centre `keep` accepts (for Plan's `goal_cells`).
  std::vector<char> CellsWhere(const std::function<bool(const Eigen::Vector2d&)>& keep) const;
  /// Whether p lies in one of `cells` (from ConnectedCells).
  bool InCells(const std::vector<char>& cells, const Eigen::Vector2d& p) const;
  /// Whether any robot at `from` can drive to within `reach` of `target`.
  bool Reachable(const Eigen::Vector2d& from, const Eigen::Vector2d& target, double reach) const;
  /// Plan for a robot of this planner's radius carrying a load of `load`
  /// extent (LoadExtent), starting at `heading`: a path in SE(2) that keeps
  /// the robot and its load clear of every obstacle. First as a disc that
  /// holds the load at any heading (the heading is kept); when no such way
  /// exists, on a lattice of positions and headings (kHeadings over pi),
  /// turning in place where there is room, so that a long part goes through
  /// a corridor lengthwise; every move of such a path is tested whole, not
  /// only at its samples (a load hemmed in within the grid's clearance at
  /// its start excepted: README). The goal test is Plan's (`keep_clear` with the
  /// robot's own radius: the load is the part it puts down there).
  std::optional<FloorPath> PlanCarrying(const Eigen::Vector2d& from, double heading, const Eigen::Vector2d& load,
                                        const Eigen::Vector2d& target, double reach,
                                        const models::FloorShadow* keep_clear = nullptr,
                                        const std::vector<char>* goal_cells = nullptr) const;
  /// Whether a robot at p with this heading and load is clear of every
  /// obstacle (the lattice's test). Exact to the grid's clearance: an
  /// obstacle within the load's rectangle is found. With `grow`, also one
  /// within `grow` of it: a load that moves at most `grow` from this pose
  /// (a sample of a motion) still meets nothing.
  /// Without `load_among_robots`, the load is not tested against the parked robots.
  bool FreeCarrying(const Eigen::Vector2d& p, double heading, const Eigen::Vector2d& load, double grow = 0.0,
                    bool load_among_robots = true) const;
  /// Whether a load of this extent at `heading`, moved straight from a to b
  /// by its robot, stays clear of the walls and placed parts: no obstacle
  /// cell whose centre comes within FreeCarrying's reach of the load on the
  /// way (the load's rectangle grown by that reach, swept from a to b). When
  /// it holds, FreeCarrying at every point between asks only the robot's own
  /// cell and the parked robots (FreeCarryingAmongRobots).
  bool SweepClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double heading,
                  const Eigen::Vector2d& load) const;
  /// FreeCarrying for a load known to be clear of the walls and placed parts
  /// (SweepClear): the same answer, from the robot's cell and the parked robots.
  bool FreeCarryingAmongRobots(const Eigen::Vector2d& p, double heading, const Eigen::Vector2d& load,
                               bool load_among_robots = true) const;
  /// Whether FreeCarrying holds at p at some heading of the lattice.
  bool FreeCarryingAtSomeHeading(const Eigen::Vector2d& p, const Eigen::Vector2d& load) const;
  /// Headings of the lattice over pi (a load's footprint repeats after pi).
  static constexpr int kHeadings = 8;
  /// The free grid point nearest p within `search` metres (p itself when
  /// free), among `cells` when given, with no wall between it and `from`
  /// when given (a robot at `from` steps there: never through a wall), and
  /// that `accept` accepts when given.
  std::optional<Eigen::Vector2d> NearestFree(const Eigen::Vector2d& p, double search,
                                             const std::vector<char>* cells = nullptr,
                                             const Eigen::Vector2d* from = nullptr,
                                             const std::function<bool(const Eigen::Vector2d&)>& accept = {}) const;
  /// The footprint radius it keeps clear, m.
  double radius() const { return settings_.radius; }
  /// Whether a robot centred at p is clear of every obstacle (grid test).
  bool Free(const Eigen::Vector2d& p) const;
  /// Whether a robot at `spot` can place a part at `target`: within `reach`,
  /// and no wall between them (an arm does not reach across a wall).
  bool CanReach(const Eigen::Vector2d& spot, const Eigen::Vector2d& target, double reach) const;

 private:
  // The obstacles grown by one radius: per cell how many cover it (walls and
  // placed parts; SetPlaced adds and takes away the parts that changed), and
  // whether any does.
  struct StaticLayer {
    double radius{0.0};
    std::vector<std::uint16_t> count;
    std::vector<char> grid;
    // the obstacle cells' summed-area table ((nx + 1) x (ny + 1)), worked
    // out again when first asked for after the grid changed
    mutable std::vector<std::int32_t> sums;
    mutable bool sums_stale{true};
  };
  void Rebuild();
  // The cell a robot at `from` starts a search from: its own, or when that
  // is blocked the nearest free one a short shuffle away; none when none is.
  std::optional<int> StartCell(const Eigen::Vector2d& from) const;
  int Index(int x, int y) const { return y * nx_ + x; }
  Eigen::Vector2d Centre(int x, int y) const;
  /// Whether no wall stands between a and b.
  bool InSight(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  // The obstacles grown by `radius` (walls and placed parts, no robots),
  // built when first asked for after a change of the placed parts.
  const std::vector<char>& StaticGrid(double radius) const { return Layer(radius).grid; }
  const StaticLayer& Layer(double radius) const;
  // Whether any cell of x0..x1 by y0..y1 (inside the grid) is an obstacle of `layer`.
  bool AnyObstacle(const StaticLayer& layer, int x0, int x1, int y0, int y1) const;
  // Counts a footprint in (delta 1) or out (-1) of a layer's cells within its radius.
  void MarkFootprint(StaticLayer& layer, const models::FloorShadow& shadow, int delta) const;
  // Drops what the lattice found about the states whose load a part with
  // this footprint, come or gone, may meet.
  void ForgetLatticeNear(const Eigen::AlignedBox2d& box) const;
  bool ParkedClear(const Eigen::Vector2d& p, double radius) const;
  // Whether a robot moved straight from a to b holding its load at
  // `heading` stays more than `margin` from every wall and placed part,
  // exactly: its body's disc and its load's rectangle swept along a-b
  // against each shadow (separating axes), for the short moves where the
  // grid's clearance cannot tell.
  bool MoveClearExactly(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double heading, const Eigen::Vector2d& load,
                        double margin) const;
  // Whether a disc of `radius` at p (a load held at any heading) is clear of the held loads.
  bool HeldLoadsClear(const Eigen::Vector2d& p, double radius) const;
  // Whether the grid cell whose centre is `offset` from a robot meets its
  // load at this heading (cos, sin), grown by `grow`; whether the load is
  // clear of the parked robots.
  bool LoadCellTouched(const Eigen::Vector2d& offset, const Eigen::Vector2d& heading, const Eigen::Vector2d& load,
                       double grow = 0.0) const;
  bool LoadParkedClear(const Eigen::Vector2d& p, double heading, const Eigen::Vector2d& load) const;
  bool LoadParkedClear(const Eigen::Vector2d& p, const Eigen::Vector2d& heading, const Eigen::Vector2d& load) const;
  int CellOf(double v, int axis) const;
  // The grid cells (inclusive index ranges, clamped to the grid) whose
  // centres may lie within `grow` of `box`; empty ranges when none does.
  struct CellSpan {
    int x0, x1, y0, y1;
  };
  CellSpan CellsNear(const Eigen::AlignedBox2d& box, double grow) const;
  // Plan's grid cells, from the start cell (the nearest free one when the
  // robot stands on a blocked cell) to a goal cell; none when there is no way.
  std::vector<int> PlanCells(const Eigen::Vector2d& from, const Eigen::Vector2d& target, double reach,
                             const models::FloorShadow* keep_clear, const std::vector<char>* goal_cells) const;
  // The shortest 8-connected way over free cells (no corner cutting) from
  // `start` to a goal cell, as cell indices, start first; empty when none.
  // blocked(cell) and is_goal(cell) say which cells are free and which end it;
  // a goal is within `reach` of `target` (is_goal is asked only there). Both
  // must answer the same throughout a search: a long one floods back from
  // the goals too, and ends when that flood runs out.
  template <class BlockedFn, class GoalFn>
  std::vector<int> Search(int start, const BlockedFn& blocked, const GoalFn& is_goal, const Eigen::Vector2d& target,
                          double reach) const;
  // The waypoints of `cells` (from `from`) after shortcuts along which
  // `free` holds at every sample.
  template <class FreeFn>
  FloorPath Shortcut(const Eigen::Vector2d& from, const std::vector<int>& cells, const FreeFn& free) const;
  // The searches' heuristic: how much farther than `reach` cell `at`'s centre is from `target` (at least 0).
  double DistanceBeyond(int at, const Eigen::Vector2d& target, double reach) const;
  bool IsGoal(int at, const Eigen::Vector2d& target, double reach, const models::FloorShadow* keep_clear,
              const std::vector<char>* goal_cells) const;
  // PlanCarrying's search, for a load wider than the robot (no memo);
  // `lattice` says whether it searched the lattice (the costly answers).
  std::optional<FloorPath> PlanCarryingOnce(const Eigen::Vector2d& from, double heading, const Eigen::Vector2d& load,
                                            const Eigen::Vector2d& target, double reach,
                                            const models::FloorShadow* keep_clear, const std::vector<char>* goal_cells,
                                            bool* lattice) const;
  // Whether some cell IsGoal holds at has a lattice heading free_state(cell, k) holds at.
  template <class FreeFn>
  bool AnyFreeGoalState(const Eigen::Vector2d& target, double reach, const models::FloorShadow* keep_clear,
                        const std::vector<char>* goal_cells, const FreeFn& free_state) const;
  std::optional<FloorPath> PlanLattice(const Eigen::Vector2d& from, double heading, const Eigen::Vector2d& load,
                                       const Eigen::Vector2d& target, double reach,
                                       const models::FloorShadow* keep_clear, const std::vector<char>* goal_cells) const;

  const models::World* world_;
  PlannerSettings settings_;
  Eigen::Vector2d origin_;
  int nx_{0}, ny_{0};
  std::vector<Eigen::AlignedBox3d> bounds_;  // of every part at its target pose
  std::vector<models::FloorShadow> walls_;   // the walls' shadows
  std::vector<char> placed_;
  std::vector<Eigen::Vector2d> parked_;  // SetParked's, then the fixed ones
  std::vector<Eigen::Vector2d> fixed_;
  std::vector<HeldLoad> parked_loads_;
  std::vector<char> blocked_;
  // ConnectedCellsNow's answer for `from` on the grid `blocked` (the same
  // floor: placements tried and taken back leave the grid as it was)
  struct Connected {
    Eigen::Vector2d from{Eigen::Vector2d::Zero()};
    std::vector<char> cells;
    std::vector<char> blocked;
    bool Holds(const Eigen::Vector2d& p, const std::vector<char>& grid) const { return from == p && blocked == grid; }
  };
  mutable Connected connected_;
  // the same for ConnectedCells' own use (so that it never changes what
  // ConnectedCellsNow returned to a caller)
  mutable Connected connected_base_;
  // ConnectedCells by a flood of the whole floor
  std::vector<char> Flood(const Eigen::Vector2d& from, const models::FloorShadow& extra) const;
  mutable std::deque<StaticLayer> static_grids_;  // by radius (references stay valid)
  // The lattice's states (cell * kHeadings + heading), reused between plans:
  // a state belongs to the current plan when its stamp is the plan's.
  struct LatticeState {
    std::uint32_t stamp{0};
    float cost{0.0f};
    std::int32_t parent{-1};
    std::uint8_t free{0};  // 0 not tested in this plan, 1 free, 2 not
    std::uint8_t turn{0};  // the same for its load turning on to the next heading past the parked robots
  };
  mutable std::vector<LatticeState> lattice_;
  mutable std::vector<std::pair<std::uint32_t, double>> lattice_h_;  // by cell: the plan's stamp, its heuristic
  mutable std::uint32_t lattice_stamp_{0};
  // Search's cells (cost and parent), reused between searches: a cell is
  // the current search's when its stamp is.
  struct SearchCell {
    std::uint32_t stamp{0};
    double cost{0.0};
    double h{0.0};  // the heuristic: the distance to the target less the reach, at least 0
    std::int32_t parent{-1};
  };
  mutable std::vector<SearchCell> search_;
  mutable std::vector<std::pair<double, int>> open_;  // Search's heap, its storage reused
  // Search's flood back from the goals: per cell the search's stamp once flooded, and its queue
  mutable std::vector<std::uint32_t> flood_;
  mutable std::vector<int> flood_queue_;
  mutable std::vector<std::pair<double, std::int64_t>> lattice_open_;  // PlanLattice's
  mutable std::uint32_t search_stamp_{0};
  // PlanCarryingOnce's: per cell, the plan's stamp (shifted left by one) and
  // whether the robots block it there
  mutable std::vector<std::uint32_t> disc_memo_;
  mutable std::uint32_t disc_stamp_{0};
  // Per load extent (LoadExtent): the cells (offsets from the robot's) its
  // load meets at each fine heading, at rest and grown for a turn (they
  // depend on the load alone), and per state whether the load fits there
  // and turns on to the next heading among the walls and placed parts
  // (kTested/kFree/kTurnTested/kTurnFree bits), kept while the placed
  // parts stay (SetPlaced drops them near the parts that changed); for the
  // 8 loads planned with last, the most recent last.
  struct LoadStamps {
    std::vector<std::vector<std::pair<int, int>>> cells;  // per fine heading
    std::vector<CellSpan> bounds;                         // their offsets' box (empty: none)
  };
  struct LatticeLoad {
    Eigen::Vector2d load;
    LoadStamps at_rest, turning;
    std::vector<std::uint8_t> flags;
  };
  mutable std::vector<LatticeLoad> lattice_static_;
  // The last costly plans asked (none found, or found on the lattice), each
  // with its answer and everything that answer depends on: the query, the
  // parked robots, the placed parts and the goal cells. The same plan asked
  // again gets the same answer with no search: a robot that waits (for a
  // way, for a part that may go down) asks the same plans every few seconds,
  // and a search that finds no way has visited every state it reaches. A way
  // found on the grid or as a disc is searched again (it is quickly found,
  // and asked again exactly seldom).
  struct KnownPlan {
    std::uint64_t hash{0};        // of `numbers` and whether goal cells were given
    std::vector<double> numbers;  // which plan, from, target, reach, load, heading, keep_clear, the parked robots
    std::shared_ptr<const std::vector<char>> placed;
    std::shared_ptr<const std::vector<char>> goals;  // null when none were given
    std::optional<FloorPath> path;
  };
  KnownPlan Query(int kind, const Eigen::Vector2d& from, const Eigen::Vector2d& target, double reach,
                  const Eigen::Vector2d& load, double heading, const models::FloorShadow* keep_clear,
                  const std::vector<char>* goal_cells) const;
  // The remembered plan that matches `query` (asked with `goal_cells`), if any.
  const KnownPlan* Known(const KnownPlan& query, const std::vector<char>* goal_cells) const;
  // Remembers `query`'s answer.
  const std::optional<FloorPath>& Remember(KnownPlan query, const std::vector<char>* goal_cells,
                                           std::optional<FloorPath> path) const;
  static constexpr std::size_t kKnownPlans = 32;
  mutable std::vector<KnownPlan> known_;  // at most kKnownPlans, the oldest replaced first
  mutable std::size_t known_next_{0};
};

}  // namespace cobuild::controller
