// The construction run end to end, with the real Bullet world.
#include "engine/run.h"

#include <gtest/gtest.h>

#include <map>
#include <regex>

#include "controller/paper/agents.h"
#include "controller/demanding_mass.h"
#include "models/load.h"

namespace cobuild::engine {
namespace {

const std::string kSource = COBUILD_SOURCE_DIR;

// Every placement after its Gp parents, and no placement leaves a part
// without an access chain (replayed on a fresh ordering state).
void ExpectOrderObeysTheRules(const models::World& world, const RunReport& r) {
  const models::Blueprint& bp = *world.blueprint;
  controller::DemandingMass mass(bp, {});
  std::map<std::string, double> placed_at;
  for (const auto& p : r.placements) {
    const auto v = bp.Find(p.part);
    ASSERT_TRUE(v.has_value());
    ASSERT_EQ(placed_at.count(p.part), 0u) << p.part << " placed twice";
    for (models::PartIndex u : bp.GpParents(*v)) {
      ASSERT_TRUE(placed_at.count(bp.part(u).id)) << p.part << " before its parent " << bp.part(u).id;
    }
    placed_at[p.part] = p.t;
    mass.Place(*v);
    for (models::PartIndex u = 0; u < bp.size(); ++u) {
      if (mass.status(u) == controller::PartStatus::kUnplaced) {
        ASSERT_NE(mass.dist(u), controller::kUnreachable) << "placing " << p.part << " shut in " << bp.part(u).id;
      }
    }
  }
}

struct MatrixCase {
  std::string world;
  int max_delivery;
};

void PrintTo(const MatrixCase& c, std::ostream* os) { *os << c.world << " x " << c.max_delivery << " delivery"; }

class RunMatrix : public testing::TestWithParam<MatrixCase> {};

TEST_P(RunMatrix, CompletesWithoutViolationsForOneToFiveRobots) {
  const models::World world = models::LoadWorldOrBlueprintFile(kSource + "/" + GetParam().world);
  int runs = 0;
  for (int a = 1; a <= 5; ++a) {
    for (int d = 1; d <= GetParam().max_delivery; ++d) {
      for (std::uint64_t seed : {1u, 2u}) {
        RunOptions options;
        options.assembly = a;
        options.delivery = d;
        options.seed = seed;
        const RunReport r = RunConstruction(world, options);
        ASSERT_TRUE(r.complete) << RunSummary(r);
        ASSERT_TRUE(r.violations.empty()) << RunSummary(r) << ": " << r.violations[0].kind << " " << r.violations[0].detail;
        ASSERT_FALSE(r.deadlock);
        ExpectOrderObeysTheRules(world, r);
        int total = 0;
        for (int n : r.placed_by) total += n;
        ASSERT_EQ(total, world.blueprint->size());
        ++runs;
      }
    }
  }
  EXPECT_EQ(runs, 10 * GetParam().max_delivery);
}

INSTANTIATE_TEST_SUITE_P(Worlds, RunMatrix,
                         testing::Values(MatrixCase{"worlds/examples/tower3.yaml", 5},
                                         MatrixCase{"worlds/examples/hallway_world.yaml", 5},
                                         MatrixCase{"tests/data/worlds/two_rooms.yaml", 5}),
                         [](const testing::TestParamInfo<MatrixCase>& param_info) {
                           const std::string& w = param_info.param.world;
                           std::string name = w.substr(w.find_last_of('/') + 1);
                           name = name.substr(0, name.find('.'));
                           return name;
                         });

TEST(Run, TwoRoomsClosesTheDoorLast) {
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/two_rooms.yaml");
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    RunOptions options;
    options.seed = seed;
    const RunReport r = RunConstruction(world, options);
    ASSERT_TRUE(r.ok()) << RunSummary(r);
    std::map<std::string, int> order;
    for (std::size_t k = 0; k < r.placements.size(); ++k) order[r.placements[k].part] = static_cast<int>(k);
    EXPECT_GT(order["door"], order["r2a"]);
    EXPECT_GT(order["door"], order["r2b"]);
  }
}

std::string WithoutWallTimes(std::string json) {
  json = std::regex_replace(json, std::regex("\"wall_s\":[^,}]*"), "");
  return std::regex_replace(json, std::regex("\"wall_shares_s\":\\{[^}]*\\}"), "");
}

TEST(Run, SameWorldAndSeedSameReport) {
  const models::World world = models::LoadWorldFile(kSource + "/worlds/examples/hallway_world.yaml");
  RunOptions options;
  options.assembly = 3;
  options.delivery = 3;
  const std::string a = WithoutWallTimes(RunReportJson(RunConstruction(world, options)));
  const std::string b = WithoutWallTimes(RunReportJson(RunConstruction(world, options)));
  EXPECT_EQ(a, b);
  options.seed = 5;
  EXPECT_NE(WithoutWallTimes(RunReportJson(RunConstruction(world, options))), a);  // the seed matters
}

TEST(Run, UnbuildableWorldIsADeadlock) {
  // q is reachable only from p's location, and q needs p
  const models::World world = models::LoadWorldText(R"(blueprint:
  types: {t: {box: [0.3, 0.3, 0.05], mass: 1}}
  parts:
    - {id: p, type: t, at: [0, 0, 0.025], entry: true, access_from: [q]}
    - {id: q, type: t, at: [0.6, 0, 0.025], needs: [p], access_from: [p]}
)",
                                                    "w.yaml", ".");
  const RunReport r = RunConstruction(world, {});
  EXPECT_TRUE(r.deadlock);
  EXPECT_FALSE(r.complete);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.deadlock_blockers.size(), 2u);
  EXPECT_EQ(r.deadlock_blockers[0], "placing p would shut in q");
  EXPECT_LT(r.events, 1000);  // found at once, not looped on
}

TEST(Run, ManyDeliveryRobotsFewPartsNoDoubleClaims) {
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/two_rooms.yaml");
  RunOptions options;
  options.assembly = 2;
  options.delivery = 8;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    options.seed = seed;
    const RunReport r = RunConstruction(world, options);
    ASSERT_TRUE(r.ok()) << RunSummary(r);
    ExpectOrderObeysTheRules(world, r);  // also: no part placed twice
  }
}

TEST(Run, NoPhysicsStillObeysTheRules) {
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/two_rooms.yaml");
  RunOptions options;
  options.physics = false;
  options.timeline = true;
  const RunReport r = RunConstruction(world, options);
  EXPECT_TRUE(r.ok());
  EXPECT_FALSE(r.physics);
  ExpectOrderObeysTheRules(world, r);
  ASSERT_EQ(r.timeline.size(), 6u);  // t = 0 and after each placement
  EXPECT_EQ(r.timeline.back().placed, 5);
  EXPECT_EQ(r.timeline.back().availability, 0);
  EXPECT_NE(RunReportJson(r).find("\"physics\":false"), std::string::npos);
}

// ---- the agents, driven with fakes of their perception ----

TEST(Agents, DeliveryRobotChoosesOnlyAmongRobotsItHeardOf) {
  controller::DeliveryAgent agent(0, 42);
  EXPECT_FALSE(agent.ChooseAssembler().has_value());  // heard of nobody: no global roster to peek at
  controller::Message hello;
  hello.kind = controller::Message::Kind::kHello;
  hello.from = 7;
  hello.position = {1, 2};
  agent.Hear(hello);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(agent.ChooseAssembler(), 7);
  hello.from = 3;
  agent.Hear(hello);
  std::map<int, int> picks;
  for (int k = 0; k < 200; ++k) ++picks[*agent.ChooseAssembler()];
  EXPECT_EQ(picks.size(), 2u);
  EXPECT_GT(picks[3], 50);
  EXPECT_GT(picks[7], 50);
  EXPECT_EQ(*agent.LastKnownPosition(7), Eigen::Vector2d(1, 2));
}

TEST(Agents, AssemblyRobotOffersItsHighestMassPartAndWaitsForPlaceable) {
  controller::AssemblyAgent agent(2);
  controller::Message request;
  request.kind = controller::Message::Kind::kRequestPart;
  request.from = 5;
  controller::PartitionView view{{10, 11, 12},
                                 {controller::LogMass::FromValue(0.25), controller::LogMass::FromValue(0.75),
                                  controller::LogMass()}};
  const controller::Message offer = agent.Answer(request, view);
  EXPECT_EQ(offer.kind, controller::Message::Kind::kOffer);
  EXPECT_EQ(offer.part, 11);
  EXPECT_EQ(offer.to, 5);
  const controller::Message none = agent.Answer(request, {{12}, {controller::LogMass()}});
  EXPECT_EQ(none.kind, controller::Message::Kind::kNothing);
  agent.Receive(11);
  agent.Receive(10);
  EXPECT_EQ(agent.NextToPlace([](models::PartIndex v) { return v == 10; }), 10);  // 11 waits
  EXPECT_EQ(agent.held(), 1u);
  EXPECT_FALSE(agent.NextToPlace([](models::PartIndex) { return false; }).has_value());
}

}  // namespace
}  // namespace cobuild::engine
