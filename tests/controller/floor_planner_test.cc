#include "controller/floor_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>

#include "models/geometry.h"
#include "models/load.h"
#include "test_worlds.h"
#include "worlds/generators/shipped.h"

namespace cobuild::controller {
namespace {

using testing_worlds::Room;

// A generated hollow box (size 6, one layer) in a hallway 1.2 m wide: its
// walls close the floor inside as they go down.
models::World ClosingBox() {
  const std::optional<worlds::GeneratedWorld> generated =
      worlds::GenerateWorld("empty-box", {.size = 6, .layers = 1, .hallway_width = 1.2});
  if (!generated) throw std::runtime_error("empty-box 6 x 1 not generated");
  return models::LoadWorldText(generated->yaml, "box.yaml", ".");
}

// The planner's grid as CellsWhere lists it: cell centres in index order, rows of nx.
struct Grid {
  std::vector<Eigen::Vector2d> centres;
  int nx{0}, ny{0};
  double cell{0.0};
  int size() const { return static_cast<int>(centres.size()); }
  // the cell p lies in, clamped to the grid
  int IndexOf(const Eigen::Vector2d& p) const {
    const int x = std::clamp(static_cast<int>(std::floor((p.x() - centres[0].x()) / cell + 0.5)), 0, nx - 1);
    const int y = std::clamp(static_cast<int>(std::floor((p.y() - centres[0].y()) / cell + 0.5)), 0, ny - 1);
    return y * nx + x;
  }
};

Grid GridOf(const FloorPlanner& planner) {
  Grid g;
  planner.CellsWhere([&](const Eigen::Vector2d& c) {
    g.centres.push_back(c);
    return false;
  });
  if (g.centres.size() < 2) throw std::runtime_error("a grid of fewer than 2 cells");
  g.nx = static_cast<int>(std::count_if(g.centres.begin(), g.centres.end(),
                                        [&](const Eigen::Vector2d& c) { return c.y() == g.centres.front().y(); }));
  g.ny = g.size() / g.nx;
  g.cell = g.centres[1].x() - g.centres[0].x();
  return g;
}

// The cells a 4-connected flood from cell `start` reaches through the cells
// `open` accepts (a search's diagonal step needs both its sides open, so its
// 8 steps reach no other cell).
std::vector<char> Flood(const Grid& g, int start, const std::function<bool(int)>& open) {
  std::vector<char> reached(g.size(), 0);
  std::vector<int> stack{start};
  while (!stack.empty()) {
    const int at = stack.back();
    stack.pop_back();
    if (!open(at) || reached[at]) continue;
    reached[at] = 1;
    const int x = at % g.nx, y = at / g.nx;
    if (x > 0) stack.push_back(at - 1);
    if (x + 1 < g.nx) stack.push_back(at + 1);
    if (y > 0) stack.push_back(at - g.nx);
    if (y + 1 < g.ny) stack.push_back(at + g.nx);
  }
  return reached;
}

TEST(FloorPlanner, StraightPathInAnEmptyRoom) {
  const models::World w = Room("");
  FloorPlanner planner(w);
  const auto path = planner.Plan(w.depot, {5.5, 0}, w.robots.reach);
  ASSERT_TRUE(path.has_value());
  EXPECT_LE(path->points.size(), 3u);
  EXPECT_NEAR(path->length, 4.7, 0.1);  // 5.2 m to the goal, less the 0.5 m reach
  const std::vector<char> placed(w.blueprint->size(), 0);
}

TEST(FloorPlanner, WallBetweenDepotAndSiteIsGoneAround) {
  // a wall across the room with a gap at the top
  const models::World w = Room("  - {box: [0.1, 1.4, 1], at: [3, -0.3, 0.5]}\n");
  FloorPlanner planner(w);
  const auto path = planner.Plan(w.depot, {5.5, 0}, w.robots.reach);
  ASSERT_TRUE(path.has_value());
  EXPECT_GT(path->length, 4.75);  // longer than the straight 4.7 m
  bool through_gap = false;
  for (const auto& p : path->points) through_gap |= p.y() > 0.45;
  EXPECT_TRUE(through_gap);
  const std::vector<char> placed(w.blueprint->size(), 0);
}

TEST(FloorPlanner, NoPartIsPlacedAcrossAWall) {
  // a thin wall 0.5 m in front of the goal, open above y = 0.5: a robot with
  // a 0.8 m reach could reach the goal across it from x = 4.79, but an arm
  // does not pass through a wall; it must go round to the goal's side
  const models::World w = Room("  - {box: [0.04, 1.5, 1], at: [5.0, -0.25, 0.5]}\n");
  FloorPlanner planner(w);
  const Eigen::Vector2d goal(5.5, 0);
  const auto path = planner.Plan(w.depot, goal, 0.8);
  ASSERT_TRUE(path.has_value());
  const Eigen::Vector2d spot = path->points.back();
  EXPECT_LE((spot - goal).norm(), 0.8);
  // the line from the spot to the goal passes the wall's plane x = 5 above its end
  const double a = (5.0 - spot.x()) / (goal.x() - spot.x());
  EXPECT_TRUE(spot.x() > 5.02 || (a >= 0.0 && a <= 1.0 && spot.y() + a * (goal.y() - spot.y()) > 0.5))
      << spot.transpose();
  // with the wall's gap closed, no spot is left at all
  const models::World closed = Room("  - {box: [0.04, 2.1, 1], at: [5.0, 0, 0.5]}\n");
  EXPECT_FALSE(FloorPlanner(closed).Plan(closed.depot, goal, 0.8).has_value());
}

TEST(FloorPlanner, BlockedCorridorHasNoPath) {
  const models::World w = Room("  - {box: [0.1, 2.2, 1], at: [3, 0, 0.5]}\n");
  FloorPlanner planner(w);
  EXPECT_FALSE(planner.Plan(w.depot, {5.5, 0}, w.robots.reach).has_value());
  EXPECT_FALSE(planner.Reachable(w.depot, {5.5, 0}, w.robots.reach));
  // a gap narrower than a robot (0.2 m for a 0.3 m wide robot) does not help
  const models::World narrow = Room("  - {box: [0.1, 0.9, 1], at: [3, -0.55, 0.5]}\n  - {box: [0.1, 0.9, 1], at: [3, 0.65, 0.5]}\n");
  EXPECT_FALSE(FloorPlanner(narrow).Reachable(narrow.depot, {5.5, 0}, narrow.robots.reach));
}

TEST(FloorPlanner, PlacedPartsAndParkedRobotsAreObstacles) {
  const models::World w = Room("", "    - {id: crate, type: crate, at: [3, 0, 0.2]}\n");
  FloorPlanner planner(w);
  std::vector<char> placed(w.blueprint->size(), 0);
  placed[1] = 1;  // the crate stands in the middle
  planner.SetPlaced(placed);
  EXPECT_FALSE(planner.Free({3, 0}));
  const auto path = planner.Plan(w.depot, {5.5, 0}, w.robots.reach);
  ASSERT_TRUE(path.has_value());
  EXPECT_GT(path->length, 4.75);
  // robots parked across the room close it
  planner.SetParked({{3, 0.55}, {3, -0.55}, {3, 0.85}, {3, -0.85}});
  EXPECT_FALSE(planner.Reachable(w.depot, {5.5, 0}, w.robots.reach));
}

// Whether a robot can reach the depot, as the cells connected to the depot
// (kept while the floor stays) tell it, is what a search to it finds, while
// the floor closes: the empty box's bottom layer goes down block by block
// (its door last) with robots parked inside, in the doorway and outside,
// asked from spots all over the floor before and after each block.
TEST(FloorPlanner, ReachableAnswersAsTheSearchWhileTheFloorCloses) {
  const models::World w = ClosingBox();
  FloorPlanner planner(w);
  std::vector<char> placed(w.blueprint->size(), 0);
  std::vector<Eigen::Vector2d> spots;
  for (double x = -3.3; x < 1.2; x += 0.13) {
    for (double y = 0.05; y < 1.2; y += 0.11) spots.emplace_back(x, y);
  }
  int reachable = 0, not_reachable = 0;
  auto ask = [&](const char* when) {
    for (const Eigen::Vector2d& p : spots) {
      const bool search = planner.Plan(p, w.depot, 1.0).has_value();
      EXPECT_EQ(planner.Reachable(p, w.depot, 1.0), search) << when << " from " << p.transpose();
      (search ? reachable : not_reachable) += 1;
    }
  };
  const std::vector<std::vector<Eigen::Vector2d>> parked{{}, {{0.6, 0.6}}, {{-0.2, 0.3}, {0.6, 0.6}}, {{-1.5, 0.6}}};
  for (models::PartIndex v = w.blueprint->size() - 1; v >= 0; --v) {  // the door (the first parts) last
    placed[v] = 1;
    planner.SetPlaced(placed);
    planner.SetParked(parked[v % parked.size()]);
    ask(w.blueprint->part(v).id.c_str());
  }
  // both answers came up, and the closed box's inside is cut off
  EXPECT_GT(reachable, 1000);
  EXPECT_GT(not_reachable, 100);
  EXPECT_FALSE(planner.Reachable({0.6, 0.6}, w.depot, 1.0));
}

// ConnectedCells answers as a flood of the whole floor does, whether the
// part about to go down leaves the floor in one piece (its cells taken out
// of the floor reached now) or cuts it, as a box's walls close.
TEST(FloorPlanner, ConnectedCellsAnswersAsAFloodOfTheWholeFloor) {
  const models::World w = ClosingBox();
  FloorPlanner planner(w);
  const Grid grid = GridOf(planner);
  const std::vector<Eigen::Vector2d>& centres = grid.centres;
  const int n = grid.size();
  const double grow = planner.radius() + PlannerSettings{}.clearance;
  auto reference = [&](const Eigen::Vector2d& from, const models::FloorShadow& extra) {
    std::vector<char> open(n);
    for (int i = 0; i < n; ++i) open[i] = planner.Free(centres[i]) && extra.Distance(centres[i]) > grow;
    return Flood(grid, grid.IndexOf(from), [&](int i) { return open[i] != 0; });
  };
  std::vector<char> placed(w.blueprint->size(), 0);
  const std::vector<Eigen::Vector2d> froms{w.depot, {0.6, 0.6}, {-1.5, 0.6}};
  int asked = 0, cut = 0, split = 0;
  for (models::PartIndex v = w.blueprint->size() - 1; v >= 0; --v) {  // the door (the first parts) last
    for (const Eigen::Vector2d& from : froms) {
      // the next parts to go down (v's footprint among them), a far box, a
      // wide one and a board turned by 30 degrees across the floor
      std::vector<models::FloorShadow> extras{
          kNoExtraObstacle, models::FloorShadow(Eigen::AlignedBox2d(Eigen::Vector2d(-3.0, -0.2), Eigen::Vector2d(1.5, 0.2))),
          models::FloorShadow(Eigen::AlignedBox3d(Eigen::Vector3d(-1.2, -0.1, 0), Eigen::Vector3d(1.2, 0.1, 0.1)),
                              Eigen::Vector3d(-0.5, 0.3, 0), Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ())))};
      for (models::PartIndex u = v; u >= 0 && u > v - 4; --u) extras.push_back(models::PartShadow(*w.blueprint, u));
      for (const models::FloorShadow& extra : extras) {
        const std::vector<char> got = planner.ConnectedCells(from, extra);
        ASSERT_EQ(got, reference(from, extra)) << "before " << w.blueprint->part(v).id << " from " << from.transpose();
        // cells lost: under the part (B), or beyond it (the floor cut in two)
        const std::vector<char>& now = planner.ConnectedCellsNow(from);
        bool under = false, beyond = false;
        for (int i = 0; i < n; ++i) {
          if (!now[i] || got[i]) continue;
          (extra.Distance(centres[i]) <= grow ? under : beyond) = true;
        }
        cut += under && !beyond;
        split += beyond;
        ++asked;
      }
    }
    placed[v] = 1;
    planner.SetPlaced(placed);
  }
  EXPECT_GT(asked, 300);
  EXPECT_GT(cut, 100) << cut;     // parts that take cells out of the reached floor
  EXPECT_GT(split, 10) << split;  // parts that cut it in two
}

// A search finds a way exactly when a flood of the floor from its start
// reaches a free cell within reach of the goal: in a room split lengthwise
// by a wall open at its left end, with robots parked across the upper lane
// or not. Ways from one lane to the other go the long way round (the search
// pops many cells first), and where the robots shut the goal in, the search
// stops once a flood back from the goal's cells runs out.
TEST(FloorPlanner, ASearchFindsAWayExactlyWhenAFloodOfTheFloorDoes) {
  const models::World w = models::LoadWorldText(R"(blueprint:
  types:
    b: {box: [0.2, 0.2, 0.2], mass: 1.0}
  parts:
    - {id: goal, type: b, at: [11.5, 0.5, 0.1]}
site: {min: [0, -1], max: [12, 1]}
depot: [0.3, 0]
robots: {radius: 0.15, reach: 0.5}
walls:
  - {box: [12, 0.1, 1], at: [6, -1.05, 0.5]}
  - {box: [12, 0.1, 1], at: [6, 1.05, 0.5]}
  - {box: [0.1, 2.2, 1], at: [-0.05, 0, 0.5]}
  - {box: [0.1, 2.2, 1], at: [12.05, 0, 0.5]}
  - {box: [11.2, 0.1, 1], at: [6.4, 0, 0.5]}
)",
                                                "split_room.yaml", ".");
  FloorPlanner planner(w);
  const Grid grid = GridOf(planner);
  // the reference: the flood from the start's cell (the robot sets off from
  // it even where its centre is not free)
  auto reference = [&](const Eigen::Vector2d& from, const Eigen::Vector2d& target, double reach) {
    const int start = grid.IndexOf(from);
    const std::vector<char> reached =
        Flood(grid, start, [&](int i) { return i == start || planner.Free(grid.centres[i]); });
    for (int i = 0; i < grid.size(); ++i) {
      if (reached[i] && (grid.centres[i] - target).norm() <= reach) return true;
    }
    return false;
  };
  // robots across the upper lane at x = 9 (it is shut), one of them at the
  // wall (there is room above it), or none
  const std::vector<std::vector<Eigen::Vector2d>> parked{{{9.0, 0.2}, {9.0, 0.5}, {9.0, 0.8}}, {{9.0, 0.2}}, {}};
  const std::vector<Eigen::Vector2d> targets{{11.5, 0.5}, {11.5, -0.5}, {0.3, 0.0}, {6.0, 0.5}};
  int ways = 0, none = 0;
  for (const std::vector<Eigen::Vector2d>& robots : parked) {
    planner.SetParked(robots);
    for (double x = 0.3; x < 12.0; x += 0.53) {
      for (double y = -0.75; y < 0.8; y += 0.3) {
        const Eigen::Vector2d from(x, y);
        if (!planner.Free(from)) continue;
        for (const Eigen::Vector2d& target : targets) {
          const bool way = planner.Plan(from, target, w.robots.reach).has_value();
          EXPECT_EQ(way, reference(from, target, w.robots.reach))
              << "from " << from.transpose() << " to " << target.transpose() << " past " << robots.size() << " robots";
          (way ? ways : none) += 1;
        }
      }
    }
  }
  EXPECT_GT(ways, 200);
  EXPECT_GT(none, 100);
}

// Where a carried load fits follows the placed parts, both ways: a robot
// carrying a crate (0.4 m, larger than its body) beside the spot of another
// fits there until that crate is placed, and again once it is taken away.
TEST(FloorPlanner, WhereALoadFitsFollowsThePlacedParts) {
  const models::World w = Room("", "    - {id: crate, type: crate, at: [3, 0, 0.2]}\n");
  FloorPlanner planner(w);
  // 0.23 m from the crate's side: the body (0.15 m and 0.04 m clearance) fits, the load does not
  const Eigen::Vector2d load = LoadExtent(w.blueprint->type_of(1)), beside(3.0, 0.43), far(1.5, 0.0);
  std::vector<char> placed(w.blueprint->size(), 0);
  EXPECT_TRUE(planner.FreeCarrying(beside, 0.0, load));
  EXPECT_TRUE(planner.FreeCarrying(beside, M_PI / 4, load));
  placed[1] = 1;
  planner.SetPlaced(placed);
  EXPECT_TRUE(planner.Free(beside));  // the robot's body still fits there
  EXPECT_FALSE(planner.FreeCarrying(beside, 0.0, load));
  EXPECT_FALSE(planner.FreeCarrying(beside, M_PI / 4, load));
  EXPECT_TRUE(planner.FreeCarrying(far, 0.0, load));
  placed[1] = 0;
  planner.SetPlaced(placed);
  EXPECT_TRUE(planner.FreeCarrying(beside, 0.0, load));
  EXPECT_TRUE(planner.FreeCarrying(beside, M_PI / 4, load));
}

// A straight move's sweep is clear of the walls only where FreeCarrying's
// test of them holds at every point of the move: lengthwise through the
// corridor it is, crosswise it is not. Over random moves in the corridor and
// its room, each point of a clear move gets the same answer from the parked
// robots and the robot's cell alone as from FreeCarrying, and a move whose
// every point fits is seldom refused (the sweep is the points' union, a
// little more between two samples).
TEST(FloorPlanner, ASweptLoadIsClearOnlyWhereEachPointOfItsMoveIs) {
  const models::World w = testing_worlds::Corridor(0.6);
  const Eigen::Vector2d plank = LoadExtent(w.blueprint->type_of(0));
  FloorPlanner planner(w);
  EXPECT_TRUE(planner.SweepClear({-0.8, 0.0}, {0.8, 0.0}, 0.0, plank));
  EXPECT_FALSE(planner.SweepClear({-0.8, 0.0}, {0.8, 0.0}, M_PI / 2, plank));
  EXPECT_FALSE(planner.SweepClear({-0.8, 0.0}, {0.8, 0.4}, 0.0, plank));  // into the wall
  planner.SetParked({{2.0, 0.6}, {2.8, -0.5}});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-1.5, 3.9), y(-1.5, 1.5), offset(-1.0, 1.0), turn(0.0, M_PI);
  int clear = 0, fitting = 0, refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Eigen::Vector2d a(x(rng), y(rng)), b = a + Eigen::Vector2d(offset(rng), offset(rng));
    const double heading = turn(rng);
    const int n = static_cast<int>(std::ceil((b - a).norm() / 0.0125)) + 1;
    bool fits = true;  // FreeCarrying at each sample, a quarter cell apart
    for (int k = 0; k <= n; ++k) fits = fits && planner.FreeCarrying(a + (b - a) * k / n, heading, plank);
    const bool swept = planner.SweepClear(a, b, heading, plank);
    fitting += fits;
    refused += fits && !swept;
    if (!swept) continue;
    ++clear;
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = a + (b - a) * k / n;
      ASSERT_EQ(planner.FreeCarrying(p, heading, plank), planner.FreeCarryingAmongRobots(p, heading, plank))
          << a.transpose() << " -> " << b.transpose() << " at " << heading << ", point " << k;
    }
  }
  EXPECT_GT(clear, 300) << clear;
  EXPECT_GT(fitting, 300) << fitting;
  EXPECT_LE(refused, fitting / 20) << refused << " of " << fitting;
}

// A long load goes through a corridor narrower than its length lengthwise;
// a disc round it (the old model of a loaded robot) does not fit at all.
TEST(FloorPlanner, ALongLoadGoesThroughACorridorLengthwise) {
  const models::World w = testing_worlds::Corridor(0.6);
  const Eigen::Vector2d plank = LoadExtent(w.blueprint->type_of(0));
  FloorPlanner planner(w);
  const auto path = planner.PlanCarrying(w.depot, M_PI / 2, plank, {2.5, 0.0}, w.robots.reach);
  ASSERT_TRUE(path.has_value());
  ASSERT_EQ(path->headings.size(), path->points.size());
  // in the corridor (|x| < 0.9) it carries the plank along it
  for (std::size_t k = 0; k < path->points.size(); ++k) {
    if (std::abs(path->points[k].x()) < 0.9) {
      EXPECT_NEAR(std::abs(LoadTurn(0.0, path->headings[k])), 0.0, 1e-9) << k;
    }
    EXPECT_TRUE(planner.FreeCarrying(path->points[k], path->headings[k], plank) || k == 0) << k;
  }
  EXPECT_GT(path->points.back().x(), 1.1);  // in the room
  const FloorPlanner disc(w, {.radius = LoadedRadius(w)});
  EXPECT_FALSE(disc.Plan(w.depot, {2.5, 0.0}, w.robots.reach).has_value());
}

// A load another robot holds stands in the way of a carried one (loads ride
// at one height, above the bodies): a board held across the room at x = 3
// (y from -0.8 to 0.8) leaves 0.2 m by each wall, too little for a crate of
// 0.4 m; the body alone passes under it. A robot already closer to it than
// the clearance parts from it, and comes no closer.
TEST(FloorPlanner, ACarriedLoadKeepsClearOfTheLoadsOthersHold) {
  const models::World w = Room("");
  FloorPlanner planner(w);
  const Eigen::Vector2d crate(0.4, 0.4);
  const std::vector<FloorPlanner::HeldLoad> board{{{3.0, 0.0}, M_PI / 2, {1.6, 0.1}}};
  ASSERT_TRUE(planner.PlanCarrying({1.0, 0.0}, 0.0, crate, {5.0, 0.0}, 0.1).has_value());
  planner.SetParkedLoads(board, {1.0, 0.0}, 0.0, crate);
  EXPECT_FALSE(planner.PlanCarrying({1.0, 0.0}, 0.0, crate, {5.0, 0.0}, 0.1).has_value());
  EXPECT_TRUE(planner.Plan({1.0, 0.0}, {5.0, 0.0}, 0.1).has_value());
  planner.SetParkedLoads(board, {2.73, 0.0}, 0.0, crate);  // 2 cm off, within the clearance
  EXPECT_TRUE(planner.PlanCarrying({2.73, 0.0}, 0.0, crate, {1.0, 0.0}, 0.1).has_value());
  EXPECT_FALSE(planner.PlanCarrying({2.73, 0.0}, 0.0, crate, {5.0, 0.0}, 0.1).has_value());
}

// Narrower than the plank's width: an empty robot passes, a loaded one
// cannot at any heading.
TEST(FloorPlanner, ACorridorNarrowerThanTheLoadIsClosedToIt) {
  const models::World w = testing_worlds::Corridor(0.34);
  FloorPlanner planner(w);
  EXPECT_TRUE(planner.Plan(w.depot, {2.5, 0.0}, w.robots.reach).has_value());
  EXPECT_FALSE(planner.PlanCarrying(w.depot, 0.0, LoadExtent(w.blueprint->type_of(0)), {2.5, 0.0}, w.robots.reach));
}

// A corridor (0.6 m between its walls) into a room; a crate (part 1) in
// the corridor, against one wall, leaves room for a robot but not for the
// plank (part 0, 0.4 m wide) it carries.
models::World CrateCorridor() {
  return models::LoadWorldText(R"(name: corridor
blueprint:
  types:
    plank: {box: [1.0, 0.4, 0.05], mass: 2.0}
    crate: {box: [0.1, 0.1, 0.1], mass: 1.0}
  parts:
    - {id: plank, type: plank, at: [2.5, 0, 0.025], rot: [0, 0, 90]}
    - {id: crate, type: crate, at: [0, 0.21, 0.05]}
site: {min: [1.3, -1.3], max: [3.7, 1.3]}
depot: [-3, 0]
robots: {assembly: 1, delivery: 1, radius: 0.1, reach: 0.6}
walls:
  - {box: [2.0, 0.1, 0.6], at: [0, 0.35, 0.3]}
  - {box: [2.0, 0.1, 0.6], at: [0, -0.35, 0.3]}
  - {box: [0.1, 1.2, 0.6], at: [1.05, 0.9, 0.3]}
  - {box: [0.1, 1.2, 0.6], at: [1.05, -0.9, 0.3]}
  - {box: [3.0, 0.1, 0.6], at: [2.5, 1.55, 0.3]}
  - {box: [3.0, 0.1, 0.6], at: [2.5, -1.55, 0.3]}
  - {box: [0.1, 3.2, 0.6], at: [4.05, 0, 0.3]}
)", "corridor.yaml", ".");
}

// The lattice keeps which of its states leave the load clear of the placed
// parts; a part placed since is in the way of the next plan. A crate in the
// corridor, against one wall, leaves room for a robot but not for
// a plank 0.4 m wide. (The lattice once kept those states across
// placements: the plank went on through the corridor the crate had closed.)
TEST(FloorPlanner, ALatticePlanSeesThePartsPlacedSinceTheLastOne) {
  const models::World w = CrateCorridor();
  const Eigen::Vector2d plank = LoadExtent(w.blueprint->type_of(0));
  FloorPlanner planner(w);
  ASSERT_TRUE(planner.PlanCarrying(w.depot, M_PI / 2, plank, {2.5, 0.0}, w.robots.reach).has_value());
  std::vector<char> placed(w.blueprint->size(), 0);
  placed[1] = 1;  // the crate in the corridor
  planner.SetPlaced(placed);
  EXPECT_TRUE(planner.Plan(w.depot, {2.5, 0.0}, w.robots.reach).has_value());
  EXPECT_FALSE(planner.PlanCarrying(w.depot, M_PI / 2, plank, {2.5, 0.0}, w.robots.reach).has_value());
  placed[1] = 0;  // and taken away again: open
  planner.SetPlaced(placed);
  EXPECT_TRUE(planner.PlanCarrying(w.depot, M_PI / 2, plank, {2.5, 0.0}, w.robots.reach).has_value());
}

// The planner remembers its last plans and their answers (a robot that
// waits asks the same plan every few seconds). Every answer, remembered or
// not, is the one a planner that never planned before gives on the same
// floor: the same plans asked again with the crate come and gone, robots
// parked or not, goal cells given or not, a footprint kept clear or not,
// carrying the plank or not.
TEST(FloorPlanner, ARememberedPlanIsThePlanAFreshPlannerMakes) {
  const models::World w = CrateCorridor();
  const Eigen::Vector2d plank = LoadExtent(w.blueprint->type_of(0));
  const models::FloorShadow crate = models::PartShadow(*w.blueprint, 1);
  const std::vector<Eigen::Vector2d> froms = {w.depot, {-1.5, 0.0}, {2.0, 0.8}};
  const std::vector<Eigen::Vector2d> targets = {{2.5, 0.0}, {3.2, -1.0}, {-2.0, 0.1}};
  const std::vector<std::vector<Eigen::Vector2d>> parkings = {{}, {{0.5, 0.0}}, {{2.6, 0.7}, {2.0, -0.6}}};
  FloorPlanner planner(w);
  std::mt19937 rng(5);
  int found = 0, none = 0;
  for (int k = 0; k < 25; ++k) {
    const Eigen::Vector2d from = froms[rng() % 3], target = targets[rng() % 3];
    const std::vector<Eigen::Vector2d>& parked = parkings[rng() % 3];
    const bool loaded = rng() % 2 == 0, keep = rng() % 4 == 0;
    // the same plan on floors that differ only in the crate and the goal cells
    for (int variant = 0; variant < 8; ++variant) {
      std::vector<char> placed(w.blueprint->size(), 0);
      placed[1] = static_cast<char>(variant % 2);
      FloorPlanner fresh(w);
      for (FloorPlanner* p : {&planner, &fresh}) {
        p->SetPlaced(placed);
        p->SetParked(parked);
      }
      const double split = variant / 2 % 2 == 0 ? 0.3 : -0.3;
      const std::vector<char> goals = fresh.CellsWhere([&](const Eigen::Vector2d& c) { return c.y() < split; });
      const std::vector<char>* g = variant / 4 == 0 ? nullptr : &goals;
      const models::FloorShadow* clear = keep ? &crate : nullptr;
      auto ask = [&](const FloorPlanner& p) {
        return loaded ? p.PlanCarrying(from, M_PI / 2, plank, target, w.robots.reach, clear, g)
                      : p.Plan(from, target, w.robots.reach, clear, g);
      };
      const std::optional<FloorPath> want = ask(fresh);
      for (int again = 0; again < 2; ++again) {
        const std::optional<FloorPath> got = ask(planner);
        ASSERT_EQ(got.has_value(), want.has_value()) << k << " " << variant;
        if (!want) continue;
        EXPECT_EQ(got->points, want->points) << k << " " << variant;
        EXPECT_EQ(got->headings, want->headings) << k << " " << variant;
        EXPECT_EQ(got->length, want->length) << k << " " << variant;
      }
      ++(want ? found : none);
    }
  }
  EXPECT_GT(found, 30);  // both answers were asked for, many times
  EXPECT_GT(none, 30);
}

// A robot starts with a 1 m rail along x between four posts that its rail
// meets at 45 degrees: it cannot turn the rail where it stands. To carry it
// lengthwise down a corridor along y it first drives out from between the
// posts (once, a lattice plan began at any heading free at its start, and
// the turn there went through the posts). Every move of the plan is free.
TEST(FloorPlanner, ALoadTurnsOnlyWhereItHasRoom) {
  const models::World w = models::LoadWorldText(R"(name: posts
blueprint:
  types: {rail: {box: [1.0, 0.1, 0.05], mass: 1.0}}
  parts: [{id: rail, type: rail, at: [1.2, -1.2, 0.025]}]
site: {min: [-1.5, -1.5], max: [1.5, 3.5]}
depot: [0, 0]
robots: {assembly: 1, delivery: 1, radius: 0.1, reach: 0.3}
walls:
  - {box: [0.1, 0.1, 0.6], at: [0.4, 0.4, 0.3]}
  - {box: [0.1, 0.1, 0.6], at: [-0.4, 0.4, 0.3]}
  - {box: [0.1, 0.1, 0.6], at: [0.4, -0.4, 0.3]}
  - {box: [0.1, 0.1, 0.6], at: [-0.4, -0.4, 0.3]}
  - {box: [0.1, 1.8, 0.6], at: [0.3, 2.1, 0.3]}
  - {box: [0.1, 1.8, 0.6], at: [-0.3, 2.1, 0.3]}
)",
                                                "posts.yaml", ".");
  const Eigen::Vector2d rail = LoadExtent(w.blueprint->type_of(0));
  FloorPlanner planner(w);
  ASSERT_TRUE(planner.FreeCarrying({0, 0}, 0.0, rail));
  EXPECT_FALSE(planner.FreeCarrying({0, 0}, M_PI / 4, rail));
  const auto path = planner.PlanCarrying({0, 0}, 0.0, rail, {0, 2.5}, w.robots.reach);
  ASSERT_TRUE(path.has_value());
  ASSERT_EQ(path->headings.size(), path->points.size());
  EXPECT_NEAR(path->headings.front(), 0.0, 1e-12);
  for (std::size_t k = 1; k < path->points.size(); ++k) {
    const Eigen::Vector2d a = path->points[k - 1], b = path->points[k];
    const double turn = LoadTurn(path->headings[k - 1], path->headings[k]);
    for (int m = 0; m <= 200; ++m) {
      const double t = m / 200.0;
      ASSERT_TRUE(planner.FreeCarrying(a + t * (b - a), path->headings[k - 1] + t * turn, rail))
          << "move " << k << " at " << t;
    }
  }
  EXPECT_GT(path->points.back().y(), 2.1);  // in the corridor
}

// A robot (body 0.15 m) carries a beam 0.9 x 0.15 m lengthwise along x
// from (0, 0) to (2, 0), then turns it a quarter in place. A robot of radius
// 0.15 beside the straight leg, 0.3 m off it, is 0.225 m from the beam's
// side and just touches the body's sweep: clear of it, though well inside
// the disc that holds the beam at any heading (0.456 m). Where the beam
// turns it is met; so is a robot 0.05 m past the beam's end.
TEST(FloorPlanner, ALoadCarriedLengthwiseLeavesRoomBesideIt) {
  const FloorPath way{{{0, 0}, {2, 0}, {2, 0}}, 2.0, {0.0, 0.0, M_PI / 2}};
  const WayFootprint beam{0.15, {0.9, 0.15}, 0.0};
  EXPECT_NEAR(beam.radius(), 0.4562, 1e-4);
  EXPECT_FALSE(FootprintMeets(way, beam, {1.0, 0.3}, 0.15));
  EXPECT_FALSE(FootprintMeets(way, beam, {1.0, -0.3}, 0.15));
  EXPECT_TRUE(FootprintMeets(way, beam, {1.0, 0.29}, 0.15));  // the body's sweep
  EXPECT_TRUE(FootprintMeets(way, beam, {2.0, 0.5}, 0.15));  // the beam turned across
  EXPECT_TRUE(FootprintMeets(way, beam, {2.5, 0.0}, 0.15));  // past its end at the start of the turn
  EXPECT_FALSE(FootprintMeets(way, beam, {-0.75, 0.0}, 0.15));  // 0.3 m behind its end
  // carried across instead (heading pi/2 throughout), it is met there
  const WayFootprint across{0.15, {0.9, 0.15}, M_PI / 2};
  const FloorPath straight{{{0, 0}, {2, 0}}, 2.0, {}};
  EXPECT_TRUE(FootprintMeets(straight, across, {1.0, 0.3}, 0.15));
  // without a load it is the body's sweep alone
  EXPECT_FALSE(FootprintMeets(straight, {0.15}, {1.0, 0.3}, 0.15));
  EXPECT_TRUE(FootprintMeets(straight, {0.15}, {2.2, 0.0}, 0.15));
}

// FootprintMeets never misses: every point that a dense sampling of the
// way (1000 poses a leg, the load turning by LoadTurn as the engine sweeps
// it) finds within `other` of the body or the load, it says meets; and it
// says so of nothing farther than the disc round the load.
TEST(FloorPlanner, AFootprintOnAWayIsMetWhereverItsSweepIs) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int met = 0;
  for (int trial = 0; trial < 200; ++trial) {
    FloorPath way;
    const int legs = 1 + trial % 3;
    Eigen::Vector2d at(u(rng), u(rng));
    for (int k = 0; k <= legs; ++k) {
      way.points.push_back(at);
      way.headings.push_back(M_PI * u(rng));
      if (k % 2 == 0) at += Eigen::Vector2d(u(rng), u(rng));  // a move, or a turn in place
    }
    const WayFootprint fp{0.1 + 0.1 * std::abs(u(rng)), {0.3 + std::abs(u(rng)), 0.1 + 0.2 * std::abs(u(rng))}, 0.0};
    const double other = 0.15;
    for (int q = 0; q < 50; ++q) {
      const Eigen::Vector2d p = way.points.front() + 1.5 * Eigen::Vector2d(u(rng), u(rng));
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t k = 1; k < way.points.size(); ++k) {
        const double from = way.headings[k - 1], turn = LoadTurn(from, way.headings[k]);
        for (int i = 0; i <= 1000; ++i) {
          const double t = i / 1000.0, h = from + t * turn;
          const Eigen::Vector2d c = way.points[k - 1] + t * (way.points[k] - way.points[k - 1]);
          const Eigen::Vector2d local(std::cos(h) * (p - c).x() + std::sin(h) * (p - c).y(),
                                      -std::sin(h) * (p - c).x() + std::cos(h) * (p - c).y());
          const Eigen::AlignedBox2d rect(-0.5 * fp.load, 0.5 * fp.load);
          nearest = std::min({nearest, (p - c).norm() - fp.body, models::BoxDistance(rect, local)});
        }
      }
      const bool meets = FootprintMeets(way, fp, p, other);
      if (nearest < other) {
        EXPECT_TRUE(meets) << trial << " " << q << " " << nearest;
        ++met;
      }
      if (DistanceToWay(p, way).distance >= fp.radius() + other) {
        EXPECT_FALSE(meets) << trial << " " << q;
      }
    }
  }
  EXPECT_GT(met, 1000);
}

}  // namespace
}  // namespace cobuild::controller
