// Faults (issue #21, README "Faults"): robots that stop for good and a
// radio that loses and delays messages, on the real Bullet world. The
// controller must cope, and the engine must say honestly when it cannot.
#include <gtest/gtest.h>

#include <regex>

#include "engine/run.h"
#include "engine/run_checks.h"
#include "models/error.h"
#include "models/load.h"

namespace cobuild::engine {
namespace {

const std::string kSource = COBUILD_SOURCE_DIR;

models::FaultsConfig::LostRobot Lose(const char* name, double t) {
  auto robot = *models::ParseRobotName(name);
  robot.t = t;
  return robot;
}

// No placement by `robot` after it was lost.
void ExpectNothingPlacedAfterLoss(const RunReport& r, int robot, double lost_at) {
  for (const Placement& p : r.placements) {
    if (p.robot == robot) {
      EXPECT_LE(p.t, lost_at) << p.part << " placed by a lost robot";
    }
  }
}

std::string WithoutCost(const std::string& json) {
  return std::regex_replace(json, std::regex(",\"cost\":\\{[^}]*\\}"), "");
}

// The issue's first fault run: the solid box with 5 + 4 robots, 10% of the
// messages lost, an assembly robot lost at 150 s and a delivery robot at 200 s.
TEST(FaultRuns, SolidBoxWithLossAndTwoRobotsLostIsBuilt) {
  const models::World world = models::LoadWorldFile(kSource + "/worlds/solid_box.yaml");
  RunOptions options;
  options.assembly = 5;
  options.delivery = 4;
  options.message_loss = 0.1;
  options.lose_robot = {Lose("a1", 150.0), Lose("d1", 200.0)};
  const RunReport r = RunConstruction(world, options);
  ASSERT_TRUE(r.ok()) << RunSummary(r);
  ExpectOrderObeysTheRules(world, r);
  ExpectNothingPlacedAfterLoss(r, 1, 150.0);
  ASSERT_TRUE(r.faults.has_value());
  const FaultReport& f = *r.faults;
  ASSERT_EQ(f.lost.size(), 2u);
  EXPECT_EQ(f.lost[0].robot, "a1");
  EXPECT_EQ(f.lost[1].robot, "d1");
  EXPECT_GT(f.messages_lost, 0);
  EXPECT_EQ(f.messages_delayed, 0);
  // what it cost, against the same run without faults
  ASSERT_TRUE(f.fault_free.measured);
  EXPECT_TRUE(f.fault_free.complete);
  EXPECT_GT(r.makespan_s, f.fault_free.makespan_s);
  const std::string json = RunReportJson(r);
  EXPECT_NE(json.find("\"extra_makespan_s\":"), std::string::npos);
  // deterministic for a seed: losses, losses' consequences and all
  options.fault_cost = false;
  EXPECT_EQ(WithoutWallTimes(WithoutCost(json)), WithoutWallTimes(RunReportJson(RunConstruction(world, options))));
}

// The issue's second: the airplane (3 + 2) with an assembly robot lost; its
// sites go to the other two through the partitioning.
TEST(FaultRuns, AirplaneWithAnAssemblyRobotLostIsBuilt) {
  const models::World world = models::LoadWorldFile(kSource + "/worlds/airplane.yaml");
  RunOptions options;
  options.lose_robot = {Lose("a1", 300.0)};
  options.fault_cost = false;
  options.log = false;
  const RunReport r = RunConstruction(world, options);
  ASSERT_TRUE(r.ok()) << RunSummary(r);
  ExpectNothingPlacedAfterLoss(r, 1, 300.0);
  EXPECT_GT(r.placed_by[0] + r.placed_by[2], 600);
}

TEST(FaultRuns, DelayedMessagesStillBuild) {
  const models::World world = models::LoadWorldFile(kSource + "/worlds/examples/hallway_world.yaml");
  RunOptions options;
  options.assembly = 3;
  options.delivery = 3;
  options.message_delay = 2.0;
  const RunReport r = RunConstruction(world, options);
  ASSERT_TRUE(r.ok()) << RunSummary(r);
  EXPECT_GT(r.faults->messages_delayed, 0);
  EXPECT_EQ(r.faults->messages_lost, 0);
  // a request and its answer each take 2 s: no faster than without
  EXPECT_GE(r.makespan_s, r.faults->fault_free.makespan_s);
}

// A delivery robot lost with a part on board: the depot has another, which
// the others bring; a robot lost mid-drive stops on its path, and its log
// says where.
TEST(FaultRuns, APartLostWithItsRobotComesAgainFromTheDepot) {
  const models::World world = models::LoadWorldFile(kSource + "/worlds/examples/hallway_world.yaml");
  RunOptions options;
  options.assembly = 2;
  options.delivery = 2;
  options.fault_cost = false;
  // find when d0 first carries a part, and lose it half a second after
  const RunReport plain = RunConstruction(world, options);
  double loaded = -1.0;
  std::string part;
  for (const LogEvent& e : plain.log) {
    if (e.kind == LogKind::kLoad && e.delivery && e.robot == 0) {
      loaded = e.t + world.robots.load_time + 0.5;
      part = world.blueprint->part(e.part).id;
      break;
    }
  }
  ASSERT_GT(loaded, 0.0);
  options.lose_robot = {Lose("d0", loaded)};
  const RunReport r = RunConstruction(world, options);
  ASSERT_TRUE(r.ok()) << RunSummary(r);
  ASSERT_EQ(r.faults->lost.size(), 1u);
  EXPECT_EQ(r.faults->lost[0].carrying, part);
  EXPECT_GE(r.faults->released_claims, 1);  // its claim, released when the others took it for lost
  const LogEvent* lost = nullptr;
  for (const LogEvent& e : r.log) {
    if (e.kind == LogKind::kLost) lost = &e;
  }
  ASSERT_NE(lost, nullptr);
  EXPECT_DOUBLE_EQ(lost->t, loaded);
  EXPECT_TRUE(lost->position.isApprox(r.faults->lost[0].at));
  EXPECT_GT((lost->position - world.depot).norm(), 0.3);  // on its way, not back at the depot
}

// The centralized scheduler shares the team's coping (GroundTeam): its
// claims are released with a lost robot, its parts go to another.
TEST(FaultRuns, TheCentralizedSchedulerCopesToo) {
  const models::World world = models::LoadWorldFile(kSource + "/worlds/empty_box.yaml");
  RunOptions options;
  options.controller = "centralized";
  options.assembly = 3;
  options.delivery = 3;
  options.lose_robot = {Lose("d2", 50.0), Lose("a0", 100.0)};
  options.fault_cost = false;
  const RunReport r = RunConstruction(world, options);
  ASSERT_TRUE(r.ok()) << RunSummary(r);
  ExpectNothingPlacedAfterLoss(r, 0, 100.0);
  ASSERT_EQ(r.faults->lost.size(), 2u);
}

// With its only assembly robot lost, nothing can move forward: the run says
// so (stuck, who is lost), and never claims the structure was built. The
// centralized scheduler's delivery robots say they have no one to deliver
// to (it used to hand them parts for the lost robot and take them back, at
// the same instant, for ever: the run never ended).
TEST(FaultRuns, NobodyLeftToPlaceIsStuckAndSaysWhy) {
  const models::World world = models::LoadWorldFile(kSource + "/worlds/examples/hallway_world.yaml");
  for (const char* controller : {"paper", "centralized"}) {
    RunOptions options;
    options.controller = controller;
    options.assembly = 1;
    options.delivery = 2;
    options.lose_robot = {Lose("a0", 30.0)};
    options.fault_cost = false;
    const RunReport r = RunConstruction(world, options);
    EXPECT_FALSE(r.complete) << controller;
    EXPECT_TRUE(r.stuck) << controller;
    EXPECT_FALSE(r.ok()) << controller;
    bool named = false, nobody = false;
    for (const StuckRobot& s : r.stuck_detail) {
      named = named || (s.robot == "a0" && s.blocked_by == "lost at t = 30.0 s");
      nobody = nobody || s.blocked_by == "every assembly robot is lost: no one to deliver a part to";
    }
    EXPECT_TRUE(named) << controller;
    if (std::string(controller) == "centralized") {
      EXPECT_TRUE(nobody) << RunSummary(r);
    }
    ExpectNothingPlacedAfterLoss(r, 0, 30.0);
  }
}

TEST(FaultRuns, FaultsTheRunCannotHaveAreNamed) {
  const models::World world = models::LoadWorldText(R"(blueprint:
  types: {t: {box: [0.3, 0.3, 0.05], mass: 1}}
  parts:
    - {id: p, type: t, at: [0, 0, 0.025]}
faults:
  lose_robot:
    - {robot: a4, t: 10}
)",
                                                    "w.yaml", ".");
  try {
    RunConstruction(world, {});
    FAIL() << "a4 of 3 assembly robots was accepted";
  } catch (const models::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "w.yaml:7:15: error: cannot lose a4: the run has 3 assembly robots (a0..a2)");
  }
  models::World fault_free = world;
  fault_free.faults = {};
  RunOptions twice;
  twice.lose_robot = {Lose("d0", 1.0), Lose("d0", 2.0)};
  try {
    RunConstruction(fault_free, twice);
    FAIL() << "d0 lost twice was accepted";
  } catch (const models::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "cobuild: error: --lose-robot: d0 is lost twice");
  }
}

}  // namespace
}  // namespace cobuild::engine
