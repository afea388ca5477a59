// The construction run end to end, with the real Bullet world: the engine,
// its referee, and the controllers on it.
#include "engine/run.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <stdexcept>

#include "controller/controller.h"
#include "controller/floor_planner.h"
#include "engine/validation.h"
#include "models/load.h"
#include "engine/run_checks.h"
#include "test_worlds.h"
#include "worlds/generators/shipped.h"

namespace cobuild::engine {
namespace {

const std::string kSource = COBUILD_SOURCE_DIR;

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

// A generated box `size` blocks wide filling the end of a hallway as wide
// as itself.
models::World BoxInItsOwnHallway(int size, int layers, const std::string& kind = "solid-box") {
  const std::optional<worlds::GeneratedWorld> generated =
      worlds::GenerateWorld(kind, {.size = size, .layers = layers, .hallway_width = 0.2 * size});
  if (!generated || !generated->refused.empty()) {
    throw std::runtime_error(kind + " " + std::to_string(size) + "x" + std::to_string(layers) + " not generated: " +
                             (generated ? generated->refused : "unknown generator"));
  }
  return models::LoadWorldText(generated->yaml, "box.yaml", kSource);
}

// A solid box `size` blocks wide filling the end of a hallway as wide as
// itself, built by 5 + 4 robots: complete, no violation, the rules obeyed.
void ExpectTheFilledHallwayBuilt(int size, int layers, int assembly = 5, int delivery = 4, std::uint64_t seed = 1,
                                 const std::string& kind = "solid-box") {
  const models::World world = BoxInItsOwnHallway(size, layers, kind);
  RunOptions options;
  options.assembly = assembly;
  options.delivery = delivery;
  options.seed = seed;
  const RunReport r = RunConstruction(world, options);
  EXPECT_TRUE(r.ok()) << kind << " " << size << "x" << layers << " " << assembly << "+" << delivery << " seed " << seed << ": "
                      << RunSummary(r);
  ExpectOrderObeysTheRules(world, r);
}

// A placer's own spot is checked at the put-down like every other robot's:
// chosen when it set off, it may have been cut off since by parts put down
// on the way. In this run (the full matrix's one stuck solid box) a3 put
// b2_3_0 down from the box's far corner, whose only way out was by then that
// part's place: it shut itself in, on the place of b4_3_0, and the build
// stalled at 68 of 100 parts.
TEST(Run, APlacerDoesNotShutItselfIn) { ExpectTheFilledHallwayBuilt(5, 4, 5, 5, 108507491); }

// The full matrix's two stuck empty boxes (stalled at 64 and 61 of 80):
// idle assembly robots stood inside the box when its door was to go down,
// two of them 0.14 m apart (bodies 0.24 m wide: a drive went through idle
// robots then), and none could get out past the others. Built now that no
// drive passes through a robot and idle robots step off a drive's way.
TEST(Run, RobotsShutInBehindAClosingDoorAllGetOut) {
  ExpectTheFilledHallwayBuilt(6, 4, 4, 4, 1407593497, "empty-box");
  ExpectTheFilledHallwayBuilt(6, 4, 1, 3, 928656245, "empty-box");
}

// A box three blocks wide in a hallway 0.6 m wide (one robot wide, nobody
// passes anybody): a robot that placed a part at the back gets out past the
// queue waiting at the box's mouth, which backs out of the lane, each one a
// planned step.
TEST(Run, AQueueBacksOutOfALaneOneRobotWide) {
  ExpectTheFilledHallwayBuilt(3, 1);
  ExpectTheFilledHallwayBuilt(3, 3);
}

// Robots do not get past each other in a lane one robot wide (README, "Known
// gaps"): in the box two blocks wide that fills its hallway, a0 is done and
// stands between the delivery robot and a1, which holds the last part, and
// has no spot off the way that it can reach. The run stops stuck, and says
// whom the delivery robot could not get to, and who stood in its way.
TEST(Run, AStuckDeliveryRobotSaysWhomItCouldNotGetTo) {
  const models::World world = BoxInItsOwnHallway(2, 1);
  RunOptions options;
  options.assembly = 2;
  options.delivery = 1;
  options.seed = 4;
  const RunReport r = RunConstruction(world, options);
  EXPECT_FALSE(r.complete);
  EXPECT_TRUE(r.stuck);
  EXPECT_TRUE(r.violations.empty()) << RunSummary(r);
  bool said = false;
  for (const auto& s : r.stuck_detail) {
    said = said || (s.robot == "d0" && s.blocked_by.find("it could not get to a1: other robots stand in the way (a0)") !=
                                           std::string::npos);
  }
  EXPECT_TRUE(said) << RunReportJson(r);
}

// A box ten blocks wide filling the end of its hallway (the paper's Fig. 4):
// the holes left between laid blocks, too narrow for a robot, are no
// standing place of Gr any more (DemandingMass::CloseStanding), so the
// ordering no longer holds them back as a deeper part's way out while the
// floor rules wait for them to be placed.
TEST(Run, AHoleNoRobotFitsInIsNobodysWayOut) { ExpectTheFilledHallwayBuilt(10, 3); }

// The same box one layer high, two assembly robots: the front is laid
// first, leaving a lane along a side wall and one along the back wall,
// reached only through the first. One robot holds the side lane's parts,
// which may not go down while the back lane is behind them. Set aside
// (DemandingMass::SetAside), their places relay access again, so a hole
// between laid blocks that seemed the back lane's last access is no longer
// held back and goes down, and the back lane is built before the side one.
TEST(Run, APartThatMayNotGoDownYetRelaysAccess) {
  ExpectTheFilledHallwayBuilt(10, 1, 2, 2, 1);
  ExpectTheFilledHallwayBuilt(10, 1, 2, 2, 2);
}

// A hollow box twelve blocks wide that fills its hallway: its back is built
// from inside, reached through the front (derive's closing floor). A front
// block may not go down while the floor it cuts off is some unplaced part's
// last standing place, however far that part is from the block (the far
// corner, 2.2 m away, once the mouth is two blocks wide).
TEST(Run, AHollowBoxThatFillsItsHallwayKeepsItsMouthOpen) {
  ExpectTheFilledHallwayBuilt(12, 1, 2, 2, 1, "empty-box");
  ExpectTheFilledHallwayBuilt(8, 3, 2, 2, 1, "empty-box");
}

// Nine robots for a box two blocks wide that fills a hallway one robot wide:
// every robot starts clear of the walls and of the others (a random pose in
// the site, or the row at the depot, moved to the nearest free spot open to
// the depot when it is not free), and the box is built.
TEST(Run, RobotsStartClearOfTheWallsAndOfEachOther) {
  const models::World world = BoxInItsOwnHallway(2, 1);
  RunOptions options;
  options.assembly = 4;
  options.delivery = 5;
  options.seed = 4;
  options.log = true;
  const RunReport r = RunConstruction(world, options);
  EXPECT_TRUE(r.ok()) << RunSummary(r);
  std::vector<Eigen::Vector2d> starts;
  for (const LogEvent& e : r.log) {
    if (e.kind == LogKind::kDeploy) starts.push_back(e.position);
  }
  ASSERT_EQ(starts.size(), 9u);
  const controller::FloorPlanner floor(world);  // walls, nothing placed
  for (std::size_t a = 0; a < starts.size(); ++a) {
    EXPECT_TRUE(floor.Free(starts[a])) << a << " at " << starts[a].transpose();
    for (std::size_t b = 0; b < a; ++b) EXPECT_GE((starts[a] - starts[b]).norm(), 2 * world.robots.radius) << a << " " << b;
  }
}

// Robots that do not fit on the floor open to the depot are an error of the
// world, named, not robots inside a wall.
TEST(Run, RobotsThatDoNotFitOnTheFloorAreAnError) {
  const models::World world = models::LoadWorldText(R"(site: {min: [-0.3, -0.3], max: [0.3, 0.3]}
depot: [0, 0]
walls:
  - {box: [0.8, 0.1, 0.5], at: [0, -0.35, 0.25]}
  - {box: [0.8, 0.1, 0.5], at: [0, 0.35, 0.25]}
  - {box: [0.1, 0.6, 0.5], at: [-0.35, 0, 0.25]}
  - {box: [0.1, 0.6, 0.5], at: [0.35, 0, 0.25]}
robots: {assembly: 1, delivery: 9, radius: 0.12}
blueprint:
  types: {t: {box: [0.1, 0.1, 0.1], mass: 0.1}}
  parts:
    - {id: a, type: t, at: [0.2, 0.2, 0.05], entry: true}
)",
                                                    "closet.yaml", ".");
  try {
    RunConstruction(world, {});
    ADD_FAILURE() << "ten robots deployed in a 0.6 m closet";
  } catch (const models::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("there is no room for d"), std::string::npos) << e.what();
  }
}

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

// A robot carrying a 3 m plank meets an assembly robot 1.75 m away, past a
// 1 m radio range: the handover's message is said face to face. It once went
// by radio, was never heard, and the assembly robot never knew it held the
// plank (stuck at 0/1; a 10 m slab on a large floor likewise).
TEST(Run, AHandoverIsHeardWhateverTheLoadsLength) {
  const models::World world = models::LoadWorldText(R"(site: {min: [0, 0], max: [6, 6]}
depot: [7, 3]
robots: {comm_radius: 1.0}
blueprint:
  types: {plank: {box: [3, 0.3, 0.05], mass: 2}}
  parts:
    - {id: p, type: plank, at: [3, 3, 0.025]}
)",
                                                    "plank.yaml", ".");
  const RunReport r = RunConstruction(world, {});
  EXPECT_TRUE(r.ok()) << RunSummary(r);
}

TEST(Run, SameWorldAndSeedSameReport) {
  const models::World world = models::LoadWorldFile(kSource + "/worlds/examples/hallway_world.yaml");
  for (const char* controller : {"paper", "centralized"}) {
    RunOptions options;
    options.assembly = 3;
    options.delivery = 3;
    options.controller = controller;
    const std::string a = WithoutWallTimes(RunReportJson(RunConstruction(world, options)));
    const std::string b = WithoutWallTimes(RunReportJson(RunConstruction(world, options)));
    EXPECT_EQ(a, b) << controller;
    options.seed = 5;
    EXPECT_NE(WithoutWallTimes(RunReportJson(RunConstruction(world, options))), a) << controller;  // the seed matters
  }
}

TEST(Run, TheWallTimeSharesNest) {
  // with physics: the final check is a share of physics, the engine's sweeps of paths
  const models::World world = models::LoadWorldFile(kSource + "/worlds/examples/hallway_world.yaml");
  RunOptions options;
  options.assembly = 2;
  options.delivery = 2;
  const RunReport r = RunConstruction(world, options);
  ASSERT_TRUE(r.ok()) << RunSummary(r);
  EXPECT_GT(r.final_check_s, 0.0);
  EXPECT_LE(r.final_check_s, r.physics_s);
  EXPECT_GT(r.path_checks_s, 0.0);
  EXPECT_LE(r.path_checks_s, r.paths_s);
  const std::string json = RunReportJson(r);
  EXPECT_NE(json.find("\"final_check\":"), std::string::npos) << json;
  EXPECT_NE(json.find("\"path_checks\":"), std::string::npos) << json;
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

// ---- the engine refuses what is impossible, and says who is stuck ----

TEST(Run, AWalledInPartIsNeverPlaced) {
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/walled_in.yaml");
  for (const char* controller : {"paper", "centralized"}) {
    RunOptions options;
    options.controller = controller;
    const RunReport r = RunConstruction(world, options);
    EXPECT_FALSE(r.complete) << controller;
    EXPECT_TRUE(r.stuck) << controller;
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.placed, 2) << RunSummary(r);
    EXPECT_EQ(r.unplaced, std::vector<std::string>{"boxed"});
    for (const auto& p : r.placements) EXPECT_NE(p.part, "boxed");
    EXPECT_TRUE(r.violations.empty());
    // the report says who is stuck, where, wanting what, blocked by what
    bool named = false;
    for (const auto& s : r.stuck_detail) named = named || (s.wants.find("boxed") != std::string::npos && !s.blocked_by.empty());
    EXPECT_TRUE(named) << RunReportJson(r);
  }
}

TEST(Run, ValidateAndRunAgreeOnAHallwayTooNarrowForALoadedRobot) {
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/narrow_hallway.yaml");
  const ValidationReport v = ValidateWorld(world, {});
  EXPECT_FALSE(v.ok);
  EXPECT_FALSE(v.unreachable.empty());
  RunOptions options;
  options.assembly = 1;
  options.delivery = 1;
  const RunReport r = RunConstruction(world, options);
  EXPECT_FALSE(r.complete);
  EXPECT_TRUE(r.stuck);
  EXPECT_TRUE(r.violations.empty()) << RunReportJson(r);  // nothing impossible was done
}

// A scripted test controller: robot a0 acts when woken at the start; it
// hears nothing, has no ticks and reports nothing of its own.
class ScriptedController : public controller::Controller {
 public:
  void Start(controller::RobotWorld& io) override { io.WakeAt(controller::Assembler(0), 0.0); }
  void Hear(controller::RobotId, const controller::Message&, controller::RobotWorld&) override {}
  void Tick(controller::RobotWorld&) override {}
  std::vector<controller::RobotStatus> Stuck(const controller::RobotWorld&) const override { return {}; }
  controller::TeamFigures Figures(const controller::RobotWorld&) const override { return {}; }
  controller::TeamTimes times() const override { return {}; }
};

// A controller that asks for the impossible: a drive straight through the
// walls, a placement of a part it does not hold.
class Teleporter final : public ScriptedController {
 public:
  void Woken(controller::RobotId robot, controller::Wake, controller::RobotWorld& io) override {
    const Eigen::Vector2d from = io.robot(robot).position;
    const Eigen::Vector2d boxed = io.map().blueprint->part(2).position.head<2>();
    const controller::FloorPath straight{{from, boxed}, (boxed - from).norm(), {}};
    drive = io.Drive(robot, straight);
    place = io.Place(robot, 2, straight);
    position_after = io.robot(robot).position;
    start = from;
  }
  std::vector<controller::RobotStatus> Stuck(const controller::RobotWorld&) const override {
    return {{controller::Assembler(0), "place boxed", "its drives are refused"}};
  }

  static inline controller::Outcome drive, place;
  static inline Eigen::Vector2d start, position_after;
};

TEST(Run, TheEngineRefusesAnImpossibleDrive) {
  controller::RegisterController("test-teleporter", [](const models::World&) { return std::make_unique<Teleporter>(); });
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/walled_in.yaml");
  RunOptions options;
  options.controller = "test-teleporter";
  const RunReport r = RunConstruction(world, options);
  EXPECT_FALSE(Teleporter::drive.done);
  EXPECT_NE(Teleporter::drive.why.find("path_collision"), std::string::npos) << Teleporter::drive.why;
  EXPECT_FALSE(Teleporter::place.done);
  EXPECT_EQ(Teleporter::place.why, "it does not hold the part");
  EXPECT_EQ(Teleporter::position_after, Teleporter::start);  // refused: never moved
  EXPECT_EQ(r.refusals, 2);
  ASSERT_EQ(r.refused.size(), 2u);
  EXPECT_EQ(r.refused[0].robot, "a0");
  EXPECT_EQ(r.refused[0].action, "drive");
  EXPECT_EQ(r.refused[1].action, "place boxed");
  EXPECT_EQ(r.placed, 0);
  EXPECT_TRUE(r.stuck);
  ASSERT_EQ(r.stuck_detail.size(), 1u);
  EXPECT_EQ(r.stuck_detail[0].robot, "a0");
  EXPECT_EQ(r.stuck_detail[0].at, Teleporter::start);
  for (const auto& e : r.log) EXPECT_NE(e.kind, LogKind::kMove);  // a refusal is never a move
}

// A controller whose one robot steps aside twice: half a metre towards the
// room's middle, then through the wall.
class Stepper final : public ScriptedController {
 public:
  void Woken(controller::RobotId robot, controller::Wake, controller::RobotWorld& io) override {
    if (woken++ > 0) return;
    from = io.robot(robot).position;
    to = from + 0.5 * (Eigen::Vector2d(3.0, 0.0) - from).normalized();
    first = io.Step(robot, {{from, to}, 0.5, {}});
    const Eigen::Vector2d beyond(to.x(), 1.5);  // the wall is at y = 1.05
    second = io.Step(robot, {{to, beyond}, (beyond - to).norm(), {}});
  }

  static inline int woken = 0;
  static inline controller::Outcome first, second;
  static inline Eigen::Vector2d from, to;
};

// Every move is a drive: a step aside is in the run log with the time it
// starts and the time it ends (its length at the robots' speed), and a step
// into a wall is swept and refused like any drive.
TEST(Run, StepsAsideAreTimedAndSwept) {
  controller::RegisterController("test-stepper", [](const models::World&) { return std::make_unique<Stepper>(); });
  const models::World world = testing_worlds::Room("");
  RunOptions options;
  options.controller = "test-stepper";
  options.log = true;
  options.stall_limit_s = 10.0;
  const RunReport r = RunConstruction(world, options);
  EXPECT_TRUE(Stepper::first.done) << Stepper::first.why;
  EXPECT_FALSE(Stepper::second.done);
  EXPECT_NE(Stepper::second.why.find("path_collision"), std::string::npos) << Stepper::second.why;
  ASSERT_EQ(r.refused.size(), 1u);
  EXPECT_EQ(r.refused[0].action, "step");
  const LogEvent* step = nullptr;
  const LogEvent* arrived = nullptr;
  for (const auto& e : r.log) {
    if (e.delivery || e.robot != 0) continue;
    if (e.kind == LogKind::kStep) step = &e;
    if (e.kind == LogKind::kMove && step != nullptr && arrived == nullptr) arrived = &e;
  }
  ASSERT_NE(step, nullptr);
  ASSERT_NE(arrived, nullptr);
  EXPECT_EQ(step->t, 0.0);
  EXPECT_EQ(step->position, Stepper::from);
  EXPECT_NEAR(arrived->t, 0.5 / world.robots.speed, 1e-9);  // 0.5 m at 0.5 m/s
  EXPECT_EQ(arrived->position, Stepper::to);
}

// A controller whose robot a0 steps straight through where a1 stands idle,
// then past a1 with room to spare.
class Crowder final : public ScriptedController {
 public:
  void Woken(controller::RobotId robot, controller::Wake, controller::RobotWorld& io) override {
    if (woken++ > 0) {
      stepping_later = io.robot(robot).stepping;
      return;
    }
    const Eigen::Vector2d from = io.robot(robot).position, idle = io.robot(controller::Assembler(1)).position;
    const Eigen::Vector2d beyond = idle + 0.5 * (idle - from).normalized();
    through = io.Step(robot, {{from, beyond}, (beyond - from).norm(), {}});
    // a sideways offset of four radii: clear of a1's body by two radii
    const Eigen::Vector2d side = idle + 4.0 * io.map().robots.radius * Eigen::Vector2d(-(idle - from).y(), (idle - from).x()).normalized();
    past = io.Step(robot, {{from, side}, (side - from).norm(), {}});
    stepping_then = io.robot(robot).stepping;
    io.WakeAt(robot, 5.0);  // its step (under 2 m at 0.5 m/s) is done by then
  }

  static inline int woken = 0;
  static inline controller::Outcome through, past;
  static inline bool stepping_then = false, stepping_later = true;
};

// Nobody passes through a robot: an idle assembly robot is in the way of a
// drive like any other robot (it has to step aside first, by a drive of its
// own), so the engine refuses a step through it. A robot on a step is seen
// stepping until the step is done.
TEST(Run, NoRobotDrivesThroughAnIdleOne) {
  controller::RegisterController("test-crowder", [](const models::World&) { return std::make_unique<Crowder>(); });
  const models::World world = testing_worlds::Room("");
  RunOptions options;
  options.controller = "test-crowder";
  options.assembly = 2;
  options.delivery = 1;
  options.stall_limit_s = 10.0;
  const RunReport r = RunConstruction(world, options);
  EXPECT_FALSE(Crowder::through.done);
  EXPECT_NE(Crowder::through.why.find("path_collision"), std::string::npos) << Crowder::through.why;
  EXPECT_TRUE(Crowder::past.done) << Crowder::past.why;
  // the others see it stepping until its step is done
  EXPECT_TRUE(Crowder::stepping_then);
  EXPECT_FALSE(Crowder::stepping_later);
  ASSERT_EQ(r.refused.size(), 1u);
  EXPECT_EQ(r.refused[0].robot, "a0");
  EXPECT_EQ(r.refused[0].action, "step");
}

// A controller whose delivery robot d0 brings the part to a0, which waits
// beside the part's place; as a0 sets to placing it, d1 sets off on a long
// drive that crosses the place and goes on beyond it. a0 tries to put the
// part down every time its placement is done.
class CrossingDrive final : public ScriptedController {
 public:
  void Start(controller::RobotWorld& io) override {
    io.WakeAt(controller::Assembler(0), 0.0);
    io.WakeAt(controller::Deliverer(0), 0.0);
  }
  void Woken(controller::RobotId robot, controller::Wake, controller::RobotWorld& io) override {
    using controller::Assembler, controller::Deliverer;
    const Eigen::Vector2d at = io.robot(robot).position;
    auto straight = [&](std::vector<Eigen::Vector2d> points) {
      double length = 0.0;
      for (std::size_t k = 1; k < points.size(); ++k) length += (points[k] - points[k - 1]).norm();
      return controller::FloorPath{std::move(points), length, {}};
    };
    if (robot == Assembler(0)) {
      if (!at_spot) {
        at_spot = true;
        drive_a0 = io.Drive(robot, straight({at, kSpot}));
        return;
      }
      if (io.robot(robot).working) {  // its placement is done: put the part down
        const controller::Outcome down = io.PutDown(robot);
        put_downs.push_back({io.now(), down});
        if (down) return;
      }
      if (!io.Place(robot, 0, straight({at}))) return;
      if (!d1_set_off) {
        d1_set_off = true;
        const Eigen::Vector2d from = io.robot(Deliverer(1)).position;
        drive_d1 = io.Drive(Deliverer(1), straight({from, {5.5, 0.85}, {5.5, -0.85}, {3.0, -0.85}}));
        d1_ends = io.now() + drive_d1_length(from) / io.map().robots.speed;
      }
      return;
    }
    if (robot == Deliverer(0)) {
      if (io.robot(robot).carrying < 0 && !loaded) {
        loaded = true;
        io.Load(robot, 0);
      } else if (!delivering) {
        delivering = true;
        io.Drive(robot, straight({at, {4.6, -0.225}}));
      } else if (io.HandOver(robot, Assembler(0))) {
        io.WakeAt(Assembler(0), io.now());
      }
    }
  }
  static double drive_d1_length(const Eigen::Vector2d& from) {
    return (Eigen::Vector2d(5.5, 0.85) - from).norm() + 1.7 + 2.5;
  }

  static inline const Eigen::Vector2d kSpot{5.0, 0.0};  // 0.5 m from the part: within reach
  static inline bool at_spot = false, loaded = false, delivering = false, d1_set_off = false;
  static inline controller::Outcome drive_a0, drive_d1;
  static inline double d1_ends = 0.0;
  static inline std::vector<std::pair<double, controller::Outcome>> put_downs;
};

// A part does not go down where a robot is driving through: the engine
// refuses the put-down while the rest of a drive under way (from where the
// robot is now, with its load) would meet the part, and allows it once the
// drive has gone past, though the robot is still driving.
TEST(Run, APartDoesNotGoDownOnADriveUnderWay) {
  controller::RegisterController("test-crossing", [](const models::World&) { return std::make_unique<CrossingDrive>(); });
  const models::World world = testing_worlds::Room("");
  RunOptions options;
  options.controller = "test-crossing";
  options.assembly = 1;
  options.delivery = 2;
  options.stall_limit_s = 60.0;
  const RunReport r = RunConstruction(world, options);
  ASSERT_TRUE(CrossingDrive::drive_a0.done) << CrossingDrive::drive_a0.why;
  ASSERT_TRUE(CrossingDrive::drive_d1.done) << CrossingDrive::drive_d1.why;
  const auto& tries = CrossingDrive::put_downs;
  ASSERT_GE(tries.size(), 2u);
  EXPECT_FALSE(tries.front().second.done);
  EXPECT_EQ(tries.front().second.why, "it would meet d1 on the way it is driving now");
  EXPECT_TRUE(tries.back().second.done) << tries.back().second.why;
  // down while d1 still drives, on the last leg, past the part
  EXPECT_LT(tries.back().first, CrossingDrive::d1_ends);
  EXPECT_GT(tries.back().first, CrossingDrive::d1_ends - 2.5 / world.robots.speed);
  for (std::size_t k = 0; k + 1 < tries.size(); ++k) EXPECT_FALSE(tries[k].second.done);
  EXPECT_EQ(r.placed, 1);
  EXPECT_TRUE(r.violations.empty());
}

// A controller that sends a0 off to the wall and drives d0 and d1 head on
// along the room's axis, each to turn off it past the other's start: d0
// from (1, 0) to (4, 0) and up to (4, 0.8), d1 from (5, 0) to (2, 0) and
// down to (2, -0.8). Where each ends is clear of the other's way; they would
// meet halfway, at t0 + 3.7 s (the gap, 4 - 0.5 (t - t0) - 0.5 (t - t0),
// down to two radii).
class HeadOn final : public ScriptedController {
 public:
  void Woken(controller::RobotId robot, controller::Wake, controller::RobotWorld& io) override {
    using controller::Assembler, controller::Deliverer;
    auto straight = [](std::vector<Eigen::Vector2d> points) {
      double length = 0.0;
      for (std::size_t k = 1; k < points.size(); ++k) length += (points[k] - points[k - 1]).norm();
      return controller::FloorPath{std::move(points), length, {}};
    };
    (void)robot;
    switch (stage++) {
      case 0: {  // a0 out of the way, by the wall
        const Eigen::Vector2d a0 = io.robot(Assembler(0)).position;
        setup.push_back(io.Drive(Assembler(0), straight({a0, {a0.x(), -0.75}, {3.0, -0.75}})));
        return;
      }
      case 1: {  // d0 to its start
        const Eigen::Vector2d d0 = io.robot(Deliverer(0)).position;
        setup.push_back(io.Drive(Deliverer(0), straight({d0, {1.0, 0.0}})));
        return;
      }
      case 2: {  // d0 is there: d1 to its own, by the side of the room
        const Eigen::Vector2d d1 = io.robot(Deliverer(1)).position;
        setup.push_back(io.Drive(Deliverer(1), straight({d1, {d1.x(), 0.7}, {5.0, 0.7}, {5.0, 0.0}})));
        return;
      }
      case 3:  // both stand at their starts: head on
        t0 = io.now();
        first = io.Drive(Deliverer(0), straight({{1.0, 0.0}, {4.0, 0.0}, {4.0, 0.8}}));
        second = io.Drive(Deliverer(1), straight({{5.0, 0.0}, {2.0, 0.0}, {2.0, -0.8}}));
        return;
      case 4:  // d0 is there: d1 goes now
        after = io.Drive(Deliverer(1), straight({{5.0, 0.0}, {2.0, 0.0}, {2.0, -0.8}}));
        return;
      default:
        return;
    }
  }
  static inline int stage = 0;
  static inline double t0 = 0.0;
  static inline controller::Outcome first, second, after;
  static inline std::vector<controller::Outcome> setup;
};

// Two robots on their ways at the same time are checked against each other:
// the engine refuses the second head-on drive where the two would meet
// (each alone is clear of the other where it stands and where it ends), and
// carries it out once the first has arrived.
TEST(Run, TwoRobotsDrivingAtTheSameTimeDoNotPassThroughEachOther) {
  controller::RegisterController("test-head-on", [](const models::World&) { return std::make_unique<HeadOn>(); });
  const models::World world = testing_worlds::Room("");
  RunOptions options;
  options.controller = "test-head-on";
  options.assembly = 1;
  options.delivery = 2;
  options.stall_limit_s = 30.0;
  const RunReport r = RunConstruction(world, options);
  for (const controller::Outcome& o : HeadOn::setup) ASSERT_TRUE(o.done) << o.why;
  ASSERT_GE(HeadOn::stage, 5) << RunSummary(r) << " first: " << HeadOn::first.why << " second: " << HeadOn::second.why;
  EXPECT_TRUE(HeadOn::first.done) << HeadOn::first.why;
  EXPECT_FALSE(HeadOn::second.done);
  char expected[96];
  std::snprintf(expected, sizeof expected, "it would meet d0 on the way: their bodies at (3.000, 0.000) at t = %.2f s",
                HeadOn::t0 + 3.7);
  EXPECT_EQ(HeadOn::second.why, expected);
  EXPECT_TRUE(HeadOn::after.done) << HeadOn::after.why;
  EXPECT_TRUE(r.violations.empty());
}

// A controller that wakes its robot again at the same instant, for ever.
class NoTimePasses final : public ScriptedController {
 public:
  void Woken(controller::RobotId robot, controller::Wake, controller::RobotWorld& io) override {
    io.WakeAt(robot, io.now());
  }
};

// A run whose robots never let time pass is stopped, stuck, saying so,
// instead of running for ever.
TEST(Run, ARunInWhichTimeNeverPassesIsStopped) {
  controller::RegisterController("test-no-time", [](const models::World&) { return std::make_unique<NoTimePasses>(); });
  const models::World world = testing_worlds::Room("");
  RunOptions options;
  options.controller = "test-no-time";
  const RunReport r = RunConstruction(world, options);
  EXPECT_TRUE(r.stuck);
  EXPECT_FALSE(r.complete);
  ASSERT_FALSE(r.stuck_detail.empty());
  EXPECT_NE(r.stuck_detail[0].blocked_by.find("events at t = 0.000 s and time never passed"), std::string::npos)
      << r.stuck_detail[0].blocked_by;
}

TEST(Run, AnUnknownControllerIsABadInput) {
  const models::World world = models::LoadWorldOrBlueprintFile(kSource + "/worlds/examples/tower3.yaml");
  RunOptions options;
  options.controller = "nobody";
  try {
    RunConstruction(world, options);
    FAIL() << "no error";
  } catch (const models::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown controller 'nobody' (known: centralized, paper"), std::string::npos) << e.what();
  }
}

// The robots never see the referee's verdicts: with a tolerance so tight that
// every placement is flagged, they make the same decisions.
TEST(Run, RobotsDoNotPerceiveTheReferee) {
  models::World world = models::LoadWorldFile(kSource + "/worlds/examples/hallway_world.yaml");
  const RunReport strict_before = RunConstruction(world, {});
  world.physics.tol_position = 1e-9;
  const RunReport strict = RunConstruction(world, {});
  EXPECT_TRUE(strict_before.violations.empty());
  EXPECT_FALSE(strict.violations.empty());
  ASSERT_EQ(strict.placements.size(), strict_before.placements.size());
  for (std::size_t k = 0; k < strict.placements.size(); ++k) {
    EXPECT_EQ(strict.placements[k].part, strict_before.placements[k].part);
    EXPECT_EQ(strict.placements[k].t, strict_before.placements[k].t);
    EXPECT_EQ(strict.placements[k].robot, strict_before.placements[k].robot);
  }
  EXPECT_EQ(strict.messages, strict_before.messages);
}


// The corridor of tests/test_worlds.h: wide enough for the plank lengthwise,
// it is built, with no violation and no refusal; narrower than the plank,
// validate and run both say it cannot be reached (and the run places nothing).
TEST(Run, ALongPartGoesThroughACorridorLengthwiseOrHonestlyNot) {
  const models::World wide = testing_worlds::Corridor(0.6);
  const RunReport built = RunConstruction(wide, {});
  EXPECT_TRUE(built.ok()) << RunSummary(built);
  EXPECT_EQ(built.refusals, 0) << RunSummary(built);
  PhysicalValidationOptions quick;
  quick.random_orders = 1;
  EXPECT_TRUE(ValidateWorld(wide, quick).unreachable.empty());

  const models::World narrow = testing_worlds::Corridor(0.34);
  RunOptions options;
  options.stall_limit_s = 120.0;
  const RunReport stuck = RunConstruction(narrow, options);
  EXPECT_FALSE(stuck.complete);
  EXPECT_TRUE(stuck.violations.empty()) << RunSummary(stuck);
  EXPECT_EQ(stuck.placed, 0);
  const ValidationReport v = ValidateWorld(narrow, quick);
  ASSERT_EQ(v.unreachable.size(), 1u);
  EXPECT_EQ(v.unreachable[0], "plank");
  std::printf("[ corridor 0.6 m ] %s\n[ corridor 0.34 m ] %s\n[ corridor 0.34 m, validate ] %s\n",
              RunSummary(built).c_str(), RunSummary(stuck).c_str(), ValidationSummary(v).c_str());
}

// A controller whose delivery robot loads a 1.6 m rail at the depot with
// its heading along the rail, into the wall behind it, then turns across
// and loads it again.
class Loader final : public ScriptedController {
 public:
  void Start(controller::RobotWorld& io) override { io.WakeAt(controller::Deliverer(0), 0.0); }
  void Woken(controller::RobotId robot, controller::Wake, controller::RobotWorld& io) override {
    const Eigen::Vector2d at = io.robot(robot).position;
    if (woken++ == 0) {
      into_the_wall = io.Load(robot, 0);
      turned = io.Drive(robot, {{at, at}, 0.0, {io.robot(robot).heading, M_PI / 2}});
    } else if (woken == 2) {
      across = io.Load(robot, 0);
    }
  }

  static inline int woken = 0;
  static inline controller::Outcome into_the_wall, turned, across;
};

// A part is loaded, and taken, only where the robot holds it clear of the
// walls and the placed parts at its heading.
TEST(Run, APartIsLoadedOnlyWhereItFitsHeld) {
  controller::RegisterController("test-loader", [](const models::World&) { return std::make_unique<Loader>(); });
  const models::World world = models::LoadWorldText(R"(blueprint:
  types: {rail: {box: [1.6, 0.1, 0.05], mass: 1.0}}
  parts: [{id: rail, type: rail, at: [3, 0, 0.025]}]
site: {min: [0, -1], max: [6, 1]}
depot: [0.4, 0]
robots: {assembly: 1, delivery: 1, radius: 0.15, reach: 0.5}
walls:
  - {box: [6, 0.1, 1], at: [3, -1.05, 0.5]}
  - {box: [6, 0.1, 1], at: [3, 1.05, 0.5]}
  - {box: [0.1, 2.2, 1], at: [-0.05, 0, 0.5]}
)",
                                                    "rail.yaml", ".");
  RunOptions options;
  options.controller = "test-loader";
  options.stall_limit_s = 20.0;
  const RunReport r = RunConstruction(world, options);
  EXPECT_FALSE(Loader::into_the_wall.done);
  EXPECT_NE(Loader::into_the_wall.why.find("held at its heading, rail would meet something"), std::string::npos)
      << Loader::into_the_wall.why;
  EXPECT_TRUE(Loader::turned.done) << Loader::turned.why;
  EXPECT_TRUE(Loader::across.done) << Loader::across.why;
  ASSERT_EQ(r.refused.size(), 1u);
  EXPECT_EQ(r.refused[0].action, "load rail");
}

// A controller that has a0 put a post down into a rail d0 holds: d0 brings
// a0 the post, fetches the rail and stops with the rail held across the
// post's place (y from -0.3 to 1.3); then a0 places the post from the other
// side, its carried post (y up to -0.35) clear of the rail's end.
class IntoALoad final : public ScriptedController {
 public:
  void Start(controller::RobotWorld& io) override { io.WakeAt(controller::Deliverer(0), 0.0); }
  void Woken(controller::RobotId robot, controller::Wake, controller::RobotWorld& io) override {
    if (robot.team != controller::Team::kDelivery) return;  // a0's placement is done: the engine puts it down
    const controller::RobotId a0 = controller::Assembler(0);
    const Eigen::Vector2d at = io.robot(robot).position, a = io.robot(a0).position;
    auto drive = [&](const Eigen::Vector2d& to, std::vector<double> headings = {}) {
      return io.Drive(robot, {{at, to}, (to - at).norm(), std::move(headings)}).done;
    };
    switch (step++) {
      case 0: ok &= io.Load(robot, 0).done; break;                              // the post
      case 1: ok &= drive(a + Eigen::Vector2d(0.0, 0.4)); break;                 // to a0
      case 2: ok &= io.HandOver(robot, a0).done && drive(io.map().depot); break;  // and back
      case 3: ok &= io.Load(robot, 1).done; break;                              // the rail
      case 4: ok &= drive({2.0, 0.5}, {0.0, M_PI / 2}); break;                  // across the post's place
      case 5: {
        const Eigen::Vector2d spot(2.0, -0.45);
        place = io.Place(a0, 0, {{a, {a.x(), -1.5}, {2.0, -1.5}, spot}, 0.0, {}});
        break;
      }
      default: break;
    }
  }

  static inline int step = 0;
  static inline bool ok = true;
  static inline controller::Outcome place;
};

// No part goes down into a load a delivery robot carries: the engine refuses the put
// down, as it refuses one where a robot stands.
TEST(Run, NoPartGoesDownIntoAHeldOne) {
  controller::RegisterController("test-into-a-load", [](const models::World&) { return std::make_unique<IntoALoad>(); });
  const models::World world = models::LoadWorldText(R"(blueprint:
  types: {post: {box: [0.2, 0.2, 0.4], mass: 1.0}, rail: {box: [1.6, 0.1, 0.05], mass: 1.0}}
  parts: [{id: post, type: post, at: [2, 0, 0.2]}, {id: rail, type: rail, at: [4, 1, 0.025]}]
site: {min: [0, -2], max: [6, 2]}
depot: [1, 0]
robots: {assembly: 1, delivery: 1, radius: 0.15, reach: 0.5}
)",
                                                    "into.yaml", ".");
  RunOptions options;
  options.controller = "test-into-a-load";
  options.stall_limit_s = 60.0;
  const RunReport r = RunConstruction(world, options);
  EXPECT_TRUE(IntoALoad::ok);
  EXPECT_TRUE(IntoALoad::place.done) << IntoALoad::place.why;
  ASSERT_EQ(r.refused.size(), 1u) << RunReportJson(r);
  EXPECT_EQ(r.refused[0].action, "put down post");
  EXPECT_EQ(r.refused[0].why, "it would meet rail, which d0 holds");
  EXPECT_EQ(r.placed, 0);
}

// A solid box ten blocks wide in its default hallway, one assembly robot:
// parts put down beside it leave its load within the planner's clearance of
// them, where no turn of it looks free; it still sets off (the engine's
// sweep of the turn decides), where it once found no way and stopped at 88
// of 100 parts.
TEST(Run, ALoadStandingCloseToAPartStillSetsOff) {
  const std::optional<worlds::GeneratedWorld> generated = worlds::GenerateWorld("solid-box", {.size = 10, .layers = 1});
  ASSERT_TRUE(generated.has_value());
  const models::World world = models::LoadWorldText(generated->yaml, "box.yaml", kSource);
  RunOptions options;
  options.assembly = 1;
  options.delivery = 4;
  options.seed = 4;
  const RunReport r = RunConstruction(world, options);
  EXPECT_TRUE(r.ok()) << RunSummary(r);
  ExpectOrderObeysTheRules(world, r);
}

// A team, a seed and a controller to build a world with.
struct Team {
  int a, d;
  std::uint64_t seed;
  const char* controller{"paper"};
};

// Builds `world` with the team, expects it complete without violations and
// its order to obey the rules; the report for further checks.
RunReport ExpectBuilt(const models::World& world, const Team& team) {
  RunOptions options;
  options.assembly = team.a;
  options.delivery = team.d;
  options.seed = team.seed;
  options.controller = team.controller;
  RunReport r = RunConstruction(world, options);
  EXPECT_TRUE(r.ok()) << team.controller << " " << team.a << "+" << team.d << " seed " << team.seed << ": "
                      << RunSummary(r);
  ExpectOrderObeysTheRules(world, r);
  return r;
}

// tests/data/worlds/pergola.yaml: cross beams 1.2 m long carried through a
// corridor 1.8 m wide and down a lane 0.8 m wide. Stuck before: robots
// loaded a cross beam into the corridor's wall (the engine did not check a
// load held still) and then found no way; a lattice plan turned the load at
// its start without looking; a post went down into a beam a delivery robot
// held. Each team and seed here stopped stuck or refused hundreds of actions.
TEST(Run, LongLoadsAreHeldClearOfWallsAndParts) {
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/pergola.yaml");
  for (const Team& team : {Team{3, 3, 1}, Team{3, 3, 3}, Team{2, 4, 2119201619}, Team{3, 4, 2119201619, "centralized"}}) {
    const RunReport r = ExpectBuilt(world, team);
    EXPECT_LE(r.refusals, 5) << RunSummary(r);
  }
}

// tests/data/worlds/plank_in_a_corridor.yaml: with the blocks at x = 0.4
// down, the disc that holds the plank at any heading passes nowhere, but the
// plank carried lengthwise does. Stuck at 3 of 6 parts when the floor rules
// judged a part's way by that disc only (the near block "would shut a
// placeable part out" for ever); built for every seed and team now.
TEST(Run, APartIsShutOutOnlyWhenNoHeadingGetsItThere) {
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/plank_in_a_corridor.yaml");
  for (const auto& [a, d] : {std::pair{3, 3}, std::pair{1, 1}, std::pair{2, 3}}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) ExpectBuilt(world, {a, d, seed});
  }
}

// tests/data/worlds/colonnade.yaml: cylinder columns carried, placed and
// checked (Bullet's cylinder shape), beams resting on their tops.
TEST(Run, CylinderColumnsCarryBeams) {
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/colonnade.yaml");
  for (const Team& team : {Team{1, 1, 1}, Team{3, 2, 2}, Team{2, 3, 3, "centralized"}}) {
    const RunReport r = ExpectBuilt(world, team);
    EXPECT_EQ(r.placed, world.blueprint->size()) << RunSummary(r);
  }
}

// tests/data/worlds/turned_corridor.yaml: walls and parts turned 25 degrees
// off the axes. The floor is what they cover (their shadows), not their
// bounding boxes, which fill the corridor: validate finds every part
// reachable and the robots build it.
TEST(Run, ACorridorTurnedOffTheAxesIsTheCorridorItIs) {
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/turned_corridor.yaml");
  const ValidationReport v = ValidateWorld(world, {});
  EXPECT_TRUE(v.unreachable.empty()) << v.unreachable.front();
  for (const Team& team : {Team{1, 1, 1}, Team{1, 1, 2}, Team{1, 2, 3}, Team{2, 2, 1}, Team{1, 1, 1, "centralized"}}) {
    ExpectBuilt(world, team);
  }
}

// tests/data/worlds/beam_by_a_door.yaml: the beam's carrier stands in a
// door turned 45 degrees with an assembly robot under the beam's end. Its
// first turn, untested against the walls when its load stood too near a
// robot, swept the beam through the door post: refused 588 times, stuck.
// Now its first moves are tested against the walls and placed parts
// whatever robots stand near.
TEST(Run, ABeamHeldOverARobotTurnsClearOfTheDoorPost) {
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/beam_by_a_door.yaml");
  for (const Team& team : {Team{2, 1, 2}, Team{1, 1, 2}, Team{3, 2, 1}, Team{2, 1, 2, "centralized"}}) {
    const RunReport r = ExpectBuilt(world, team);
    EXPECT_EQ(r.refusals, 0) << RunSummary(r);
  }
}

// The same corridor with more robots than parts can keep busy: a slab put
// down before its frame's posts left the frame's beam no standing spot once
// the posts were up (`no way to place b1`), and two robots each held a part
// that shut out the other's. Each of these stopped stuck at 3 to 7 of the
// 8 parts; a part one step from going down is now kept from being shut out
// as it will be then, with its parents down, and the robots beside a beam
// carried lengthwise stay put.
TEST(Run, ASlabWaitsForTheBeamItWouldShutOutOnceThePostsAreUp) {
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/turned_corridor.yaml");
  for (const Team& team : {Team{2, 2, 3}, Team{2, 3, 1}, Team{3, 3, 1}, Team{4, 2, 3}}) ExpectBuilt(world, team);
}

// tests/data/worlds/post_before_a_wide_slab.yaml: a post that narrows the
// way of a wide load far behind it (beyond the reach of the floor it cuts
// off) waits for that load's part; validate and the run agree.
TEST(Run, APostThatNarrowsAWideLoadsWayWaitsForIt) {
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/post_before_a_wide_slab.yaml");
  EXPECT_TRUE(ValidateWorld(world, {}).ok);
  for (const Team& team : {Team{1, 1, 1}, Team{1, 1, 2}, Team{2, 2, 3}, Team{1, 1, 1, "centralized"}}) {
    const RunReport r = ExpectBuilt(world, team);
    ASSERT_EQ(r.placements.size(), 2u);
    EXPECT_EQ(r.placements.front().part, "w") << RunSummary(r);
  }
}

// The same world with three delivery robots: the slab's carrier leaves the
// corridor past robots waiting at its mouth and beside the walls, where the
// disc round the slab (0.47 m) fits nowhere within reach. Asked to make way,
// each steps aside to where it fits as it is (its body), off the loaded way.
// Stuck before, with every robot named in the way.
TEST(Run, RobotsInAWideLoadsWayStepAsideWhereTheyFitAsTheyAre) {
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/post_before_a_wide_slab.yaml");
  // (the post may go down first once the slab's carrier has driven past it)
  for (const Team& team : {Team{1, 3, 1}, Team{3, 3, 3}, Team{2, 3, 1, "centralized"}, Team{3, 3, 2, "centralized"}}) {
    EXPECT_EQ(ExpectBuilt(world, team).placements.size(), 2u);
  }
}

// The ground team sees the way ahead of each robot on its way and holds a
// part back while a robot still drives where it goes: in the two rooms, 3 + 2
// robots, the engine refused four put-downs on a drive under way ("it would
// meet d1 on the way it is driving now") before the controller waited for
// them; now it asks for none.
TEST(Run, APlacerWaitsForARobotDrivingWhereItsPartGoes) {
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/two_rooms.yaml");
  const RunReport r = ExpectBuilt(world, Team{3, 2, 1});
  EXPECT_TRUE(r.refused.empty()) << r.refused.front().action << ": " << r.refused.front().why;
}

// A delivery robot driving to meet its assembly robot does not make that
// robot step aside from where the drive ends: in the turned corridor, 1 + 5
// robots (centralized, seed 1), a0 stepped away from d3 coming to hand it a
// beam, stepped back onto the lasting floor 0.55 s later, and d3 waited for
// it to finish a step every 2 s until the stall limit.
TEST(Run, ARobotIsNotSentAsideByTheOneComingToMeetIt) {
  const models::World world = models::LoadWorldFile(kSource + "/tests/data/worlds/turned_corridor.yaml");
  ExpectBuilt(world, Team{1, 5, 1, "centralized"});
}

}  // namespace
}  // namespace cobuild::engine
