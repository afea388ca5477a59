// The paper's team against a fake world: it acts only through RobotWorld,
// and what it decides follows from what it perceives there.
#include "controller/paper/team.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "models/load.h"

namespace cobuild::controller {
namespace {

// A world of one assembly and one delivery robot that carries out every
// action at once and writes each down; no physics, no floor checks.
class FakeWorld final : public RobotWorld {
 public:
  FakeWorld(const models::World& map, Eigen::Vector2d a0, Eigen::Vector2d d0) : map_(map), placed_(map.blueprint->size(), 0) {
    a_.position = a0;
    d_.position = d0;
  }
  void Attach(Controller* c) { controller_ = c; }

  double now() const override { return 0.0; }
  const models::World& map() const override { return map_; }
  int team_size(Team) const override { return 1; }
  const RobotState& robot(RobotId r) const override { return r.team == Team::kAssembly ? a_ : d_; }
  std::span<const char> placed() const override { return placed_; }
  bool floor_checked() const override { return false; }
  std::uint64_t seed() const override { return 7; }
  std::vector<Motion> MotionsAhead(RobotId) const override { return {}; }  // drives are done at once

  Outcome Drive(RobotId r, const FloorPath& path, double) override {
    Note(RobotName(r) + " drives to " + Point(path.points.back()));
    RobotState& s = r.team == Team::kAssembly ? a_ : d_;
    s.moving = true;
    s.destination = path.points.back();
    return {};
  }
  Outcome Step(RobotId r, const FloorPath& path) override {
    Note(RobotName(r) + " steps to " + Point(path.points.back()));
    return {};
  }
  Outcome Load(RobotId r, PartIndex p) override {
    Note(RobotName(r) + " loads " + map_.blueprint->part(p).id);
    return {};
  }
  Outcome HandOver(RobotId from, RobotId to) override {
    Note(RobotName(from) + " hands over to " + RobotName(to));
    return {};
  }
  Outcome Place(RobotId r, PartIndex p, const FloorPath&) override {
    Note(RobotName(r) + " places " + map_.blueprint->part(p).id);
    return {};
  }
  Outcome PutDown(RobotId r) override {
    Note(RobotName(r) + " puts down");
    return {};
  }
  Outcome HoldOn(RobotId r) override {
    Note(RobotName(r) + " holds on");
    return {};
  }
  bool Send(RobotId from, RobotId to, Message m) override {
    Note(RobotName(from) + " sends to " + RobotName(to));
    m.position = robot(from).position;
    controller_->Hear(to, m, *this);
    return true;
  }
  bool Relay(RobotId from, RobotId to, Message m) override { return Send(from, to, m); }
  void Broadcast(RobotId from, Team team, Message m, bool) override { Send(from, {team, 0}, m); }
  void CountMessages(std::int64_t) override {}
  void WakeAt(RobotId r, double) override { Note("wake " + RobotName(r)); }
  void TickAt(double) override { Note("tick"); }
  void NoteClaim(RobotId r, PartIndex p) override { Note(RobotName(r) + " claims " + map_.blueprint->part(p).id); }
  void Deadlock(std::vector<std::string>) override { Note("deadlock"); }

  std::vector<std::string> actions;

 private:
  void Note(std::string s) { actions.push_back(std::move(s)); }
  static std::string Point(const Eigen::Vector2d& p) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%.3f, %.3f)", p.x(), p.y());
    return buf;
  }

  const models::World& map_;
  Controller* controller_{nullptr};
  RobotState a_, d_;
  std::vector<char> placed_;
};

// The team starts, its delivery robot is woken, arrives where it drove, and
// is woken again: what it asked for, in order.
std::vector<std::string> Decisions(const models::World& map, Eigen::Vector2d a0, Eigen::Vector2d d0) {
  FakeWorld world(map, a0, d0);
  const std::unique_ptr<Controller> team = MakePaperTeam(map);
  world.Attach(team.get());
  team->Start(world);
  team->Woken(Deliverer(0), Wake::kTimer, world);   // Algorithm 3: to an assembly robot
  team->Woken(Deliverer(0), Wake::kDone, world);    // there: ask it for a part
  return world.actions;
}

TEST(PaperTeam, DecidesFromWhatItPerceives) {
  const models::World map = models::LoadWorldOrBlueprintFile(std::string(COBUILD_SOURCE_DIR) + "/worlds/examples/tower3.yaml");
  const Eigen::Vector2d a0(0.0, 2.0), d0(3.0, 2.0);
  const std::vector<std::string> first = Decisions(map, a0, d0);
  EXPECT_EQ(first, Decisions(map, a0, d0));  // the same perception, the same decisions
  // it announces itself, ticks, wakes the delivery robot, which drives to
  // just outside a0's footprint (0.4 m from where a0 was seen) and asks
  ASSERT_GE(first.size(), 6u);
  EXPECT_EQ(first[0], "a0 sends to d0");  // the roster hello
  EXPECT_EQ(first[1], "tick");
  EXPECT_EQ(first[2], "wake d0");
  EXPECT_EQ(first[3], "d0 drives to (0.400, 2.000)");
  EXPECT_EQ(first[4], "d0 sends to a0");  // the request
  // seen elsewhere, a0 is driven to elsewhere: the decision follows perception
  const std::vector<std::string> moved = Decisions(map, {1.0, 0.0}, d0);
  EXPECT_EQ(moved[3], "d0 drives to (1.283, 0.283)");  // 0.4 m from (1, 0) towards (3, 2)
}

}  // namespace
}  // namespace cobuild::controller
