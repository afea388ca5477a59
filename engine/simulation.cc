// The engine of a construction run: time, the robots' bodies and loads,
// message delivery, and the actions a controller asks for, each carried out
// only when it is physically possible (else refused, with the reason, and
// reported). The rules are the referee's (engine/referee.h); what the robots
// do is the controller's (controller/controller.h).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <queue>
#include <random>
#include <type_traits>

#include "controller/controller.h"
#include "controller/floor_planner.h"
#include "engine/bullet_scene.h"
#include "engine/referee.h"
#include "engine/run.h"
#include "models/error.h"
#include "models/geometry.h"

namespace cobuild::engine {
namespace {

using controller::Message;
using controller::Motion;
using controller::Outcome;
using controller::RobotId;
using controller::RobotState;
using controller::Team;
using models::PartIndex;
using Clock = std::chrono::steady_clock;

constexpr double kDepotReach = 0.5;  // m: a part is picked up this close to the depot
constexpr std::size_t kRefusalsKept = 100;
// More events than this at one instant: the controller loops without ever
// letting time pass (a few hundred is a busy instant of a large team).
constexpr std::int64_t kEventsAtOneInstant = 100000;

RobotId LostId(const models::FaultsConfig::LostRobot& lost) {
  return {lost.delivery ? Team::kDelivery : Team::kAssembly, lost.index};
}

// A message that goes by radio (may be out of range, lost or late); a
// handover's is said face to face, however long the load between the two.
bool ByRadio(const Message& m) { return m.kind != Message::Kind::kHandOver; }

struct Event {
  // kLose: the robot stops for good; kNotice: the others take it for lost;
  // kMessage: a delayed message arrives (payload: its index in `in_flight_`)
  enum class Kind : std::uint8_t { kTimer, kDone, kTick, kStepDone, kLose, kNotice, kMessage };
  double t;
  std::uint64_t seq;  // ties in time keep the order they were scheduled in
  Kind kind;
  RobotId robot;
  std::uint32_t payload{0};
  bool operator>(const Event& o) const { return t != o.t ? t > o.t : seq > o.seq; }
};

// A robot's body as the engine knows it.
struct Body {
  RobotState state;
  enum class Doing : std::uint8_t { kNothing, kDriving, kLoading, kPlacing } doing{Doing::kNothing};
  PartIndex loading{-1};        // the part being picked up
  std::vector<PartIndex> held;  // an assembly robot's parts, handed over and not placed
  double busy_until{0.0};       // its steps end then; its next action starts no earlier
  double done_at{0.0};          // when its action (doing) is done
  std::uint64_t done_seq{0};    // the event that says so (a step on the way moves it later)
  bool lost{false};             // stopped for good (a fault): it stands where it stopped
  // its drives and steps, in order, the last one under way or still to come
  // (where it is on the floor between its waypoints, at any time)
  std::vector<Motion> motions;
};

class Simulation final : public controller::RobotWorld {
 public:
  // `map` is the world as the robots know it (no faults: they do not know
  // what will fail)
  Simulation(const models::World& world, const models::World& map, const RunOptions& options,
             std::unique_ptr<controller::Controller> controller)
      : world_(world),
        map_(map),
        bp_(*world.blueprint),
        options_(options),
        controller_(std::move(controller)),
        referee_(world, options.physics),
        handover_reach_(controller::LoadedRadius(world) + world.robots.radius + 0.1 + 1e-6),
        stall_limit_s_(options.stall_limit_s.value_or(StallLimit(world))) {
    report_.world = world.name;
    report_.world_source = world.source;
    report_.seed = world.seed;
    report_.ordering = world.controller.ordering == models::Ordering::kMass ? "mass" : "uniform";
    report_.controller = world.controller.name;
    report_.assembly = world.robots.assembly;
    report_.delivery = world.robots.delivery;
    report_.parts = bp_.size();
    report_.physics = options.physics;
    report_.placed_by.assign(report_.assembly, 0);
    COBUILD_DEMAND(report_.assembly <= 32767 && report_.delivery <= 32767);  // LogEvent::robot
    placed_.assign(bp_.size(), 0);
    if (options.log) report_.log.reserve(8 * static_cast<std::size_t>(bp_.size()) + 64);  // about 6 events a part: no regrowth
    report_.placements.reserve(static_cast<std::size_t>(bp_.size()));
    if (options.physics) floor_.emplace(world);
    part_bounds_ = models::PartBounds(bp_);
    if (world.faults.any()) report_.faults.emplace().injected = world.faults;
    Deploy();
  }

  RunReport Run() {
    for (const auto& lost : world_.faults.lose_robot) {
      Schedule(lost.t, Event::Kind::kLose, LostId(lost));
    }
    controller_->Start(*this);
    if (options_.timeline) RecordTimeline();
    std::int64_t at_this_instant = 0;
    while (!events_.empty() && !finished_) {
      const Event e = events_.top();
      events_.pop();
      at_this_instant = e.t > now_ ? 0 : at_this_instant + 1;
      now_ = e.t;
      if (at_this_instant > kEventsAtOneInstant) {
        // the robots keep acting and never let time pass: nothing moves forward
        char why[96];
        std::snprintf(why, sizeof why, "%lld events at t = %.3f s and time never passed", static_cast<long long>(at_this_instant), now_);
        Stop(why);
        break;
      }
      ++report_.events;
      Handle(e);
      if (placed_now_) {
        placed_now_ = false;
        if (options_.timeline) RecordTimeline();
        if (report_.placed == bp_.size()) finished_ = true;
      }
      if (!finished_ && now_ - last_placement_t_ > stall_limit_s_) {
        char why[96];
        std::snprintf(why, sizeof why, "no part was placed for %.0f s", stall_limit_s_);
        Stop(why);
      }
    }
    Finish();
    const controller::TeamTimes t = controller_->times();
    report_.ordering_s += t.ordering_s + referee_.ordering_s();
    report_.partition_s += t.partition_s;
    report_.paths_s += t.paths_s + referee_.paths_s();
    report_.path_checks_s += referee_.paths_s();
    report_.physics_s += referee_.physics_s();
    report_.final_check_s += referee_.final_check_s();
    report_.checks = referee_.checks();
    report_.unstable_checks = referee_.unstable_checks();
    report_.final_positions = referee_.final_positions();
    if (report_.faults) report_.faults->released_claims = controller_->Figures(*this).released_claims;
    return std::move(report_);
  }

  // ---- RobotWorld: perception
  double now() const override { return now_; }
  const models::World& map() const override { return map_; }
  int team_size(Team team) const override { return team == Team::kAssembly ? report_.assembly : report_.delivery; }
  const RobotState& robot(RobotId r) const override { return body(r).state; }
  std::span<const char> placed() const override { return placed_; }
  bool floor_checked() const override { return options_.physics; }
  std::uint64_t seed() const override { return report_.seed; }
  std::vector<controller::Motion> MotionsAhead(RobotId other) const override {
    const Body& b = body(other);
    std::vector<controller::Motion> ahead;
    if (b.lost) return ahead;
    for (const Motion& m : b.motions) {
      if (m.end > now_) ahead.push_back(m);
    }
    return ahead;
  }

  // ---- RobotWorld: actions
  Outcome Drive(RobotId r, const controller::FloorPath& path, double linger_s) override {
    Body& b = body(r);
    if (const auto why = Idle(b)) return Refuse(r, "drive", *why);
    if (const auto why = BadPath(path, b.state.position)) return Refuse(r, "drive", *why);
    if (options_.physics) {
      if (const auto hit = referee_.CheckDrive(placed_, OtherRobots(r), path, b.state.carrying, b.state.heading)) {
        return Refuse(r, "drive", *hit);
      }
      if (const auto met = MeetsOnTheWay(r, path, Start(b), b.state.carrying)) return Refuse(r, "drive", *met);
    }
    b.doing = Body::Doing::kDriving;
    b.state.moving = true;
    b.state.destination = path.points.back();
    const double t = DriveTime(path, b.state.heading);
    Moves(b, path, Start(b), t, b.state.carrying);
    if (!path.headings.empty()) b.state.heading = path.headings.back();
    ScheduleDone(b, Start(b) + t + linger_s, r);
    return {};
  }

  Outcome Step(RobotId r, const controller::FloorPath& path) override {
    Body& b = body(r);
    if (b.lost) return Refuse(r, "step", "it is lost");
    if (b.state.working) return Refuse(r, "step", "it is at work");
    const Eigen::Vector2d from = b.state.moving ? b.state.destination : b.state.position;
    if (const auto why = BadPath(path, from)) return Refuse(r, "step", *why);
    if (options_.physics) {
      if (const auto hit = referee_.CheckDrive(placed_, OtherRobots(r), path, b.state.carrying, b.state.heading)) {
        return Refuse(r, "step", *hit);
      }
      if (const auto met = MeetsOnTheWay(r, path, StepStart(b), b.state.carrying)) return Refuse(r, "step", *met);
    }
    const double t = DriveTime(path, b.state.heading);
    Moves(b, path, StepStart(b), t, b.state.carrying);
    if (!path.headings.empty()) b.state.heading = path.headings.back();
    if (b.doing == Body::Doing::kDriving) {
      // on its way: the drive ends there instead, that much later
      b.state.destination = path.points.back();
      ScheduleDone(b, b.done_at + t, r);
      return {};
    }
    Log(LogKind::kStep, r, r.team == Team::kDelivery ? b.state.carrying : -1, b.state.position);
    b.state.position = path.points.back();
    b.state.stepping = true;
    b.busy_until = Start(b) + t;
    Schedule(b.busy_until, Event::Kind::kStepDone, r);
    return {};
  }

  Outcome Load(RobotId r, PartIndex part) override {
    Body& b = body(r);
    const auto action = [&] { return "load " + PartName(part); };
    if (r.team != Team::kDelivery) return Refuse(r, action, "only delivery robots fetch parts");
    if (const auto why = Idle(b)) return Refuse(r, action, *why);
    if (part < 0 || part >= bp_.size()) return Refuse(r, action, "no such part");
    if (b.state.carrying >= 0) return Refuse(r, action, "it carries " + PartName(b.state.carrying) + " already");
    if ((b.state.position - world_.depot).norm() > kDepotReach + 1e-9) return Refuse(r, action, "it is not at the depot");
    if (placed_[part] || InUse(part)) return Refuse(r, action, "the part is placed or on its way already");
    if (options_.physics) {
      if (const auto hit = referee_.CheckHold(placed_, b.state.position, part, b.state.heading)) return Refuse(r, action, *hit);
      if (const auto met = TakingUpMeets(r, part)) return Refuse(r, action, *met);
    }
    b.doing = Body::Doing::kLoading;
    b.state.working = true;
    b.loading = part;
    Log(LogKind::kLoad, r, part, b.state.position);
    ScheduleDone(b, Start(b) + world_.robots.load_time, r);
    return {};
  }

  Outcome HandOver(RobotId from, RobotId to) override {
    Body& d = body(from);
    const auto action = [&] { return "handover to " + controller::RobotName(to); };
    if (from.team != Team::kDelivery || to.team != Team::kAssembly) return Refuse(from, action, "delivery robots hand over to assembly robots");
    if (const auto why = Idle(d)) return Refuse(from, action, *why);
    if (d.state.carrying < 0) return Refuse(from, action, "it carries nothing");
    Body& a = body(to);
    if (a.lost) return Refuse(from, action, controller::RobotName(to) + " is lost: it takes nothing");
    if (d.busy_until > now_ || a.busy_until > now_) return Refuse(from, action, "a robot is still stepping aside");
    if ((a.state.position - d.state.position).norm() > handover_reach_) return Refuse(from, action, "too far apart");
    if (options_.physics) {
      // the assembly robot holds it at its own heading
      if (const auto hit = referee_.CheckHold(placed_, a.state.position, d.state.carrying, a.state.heading)) {
        return Refuse(from, action, controller::RobotName(to) + " cannot take it: " + *hit);
      }
    }
    Log(LogKind::kHandover, from, d.state.carrying, d.state.position);
    a.held.push_back(d.state.carrying);
    d.state.carrying = -1;
    return {};
  }

  Outcome Place(RobotId r, PartIndex part, const controller::FloorPath& path) override {
    Body& b = body(r);
    const auto action = [&] { return "place " + PartName(part); };
    if (r.team != Team::kAssembly) return Refuse(r, action, "only assembly robots place parts");
    if (const auto why = Idle(b)) return Refuse(r, action, *why);
    const auto held = std::find(b.held.begin(), b.held.end(), part);
    if (held == b.held.end()) return Refuse(r, action, "it does not hold the part");
    if (placed_[part]) return Refuse(r, action, "the part is placed already");
    if (const auto why = BadPath(path, b.state.position)) return Refuse(r, action, *why);
    const Eigen::Vector2d spot = path.points.back(), target = bp_.part(part).position.head<2>();
    const bool in_reach = floor_ ? floor_->CanReach(spot, target, world_.robots.reach + 1e-9)
                                 : (spot - target).norm() <= world_.robots.reach + 1e-9;
    if (!in_reach) return Refuse(r, action, "the part is out of reach from where the path ends");
    if (options_.physics) {
      if (const auto hit = referee_.CheckDrive(placed_, OtherRobots(r), path, part, b.state.heading)) return Refuse(r, action, *hit);
      if (const auto met = MeetsOnTheWay(r, path, Start(b), part)) return Refuse(r, action, *met);
    }
    b.held.erase(held);
    b.doing = Body::Doing::kPlacing;
    b.state.working = true;
    b.state.working_on = part;
    b.state.position = spot;  // its working spot, reserved from now on
    const double t = DriveTime(path, b.state.heading);
    Moves(b, path, Start(b), t, part);
    if (!path.headings.empty()) b.state.heading = path.headings.back();
    ScheduleDone(b, Start(b) + t + world_.robots.place_time, r);
    return {};
  }

  Outcome PutDown(RobotId r) override {
    Body& b = body(r);
    if (b.doing != Body::Doing::kPlacing || !placing_due_) return Refuse(r, "put down", "it is not placing a part now");
    const PartIndex v = StopPlacing(b);
    if (const auto on = options_.physics ? RobotUnder(v) : std::nullopt) {  // off: no floor is modelled
      b.held.push_back(v);  // it still holds the part, at its working spot
      return Refuse(r, "put down " + PartName(v), "a robot stands where it goes: " + controller::RobotName(*on));
    }
    if (const auto load = options_.physics ? LoadInTheWay(v) : std::nullopt) {
      b.held.push_back(v);
      return Refuse(r, "put down " + PartName(v), "it would meet " + PartName(load->second) + ", which " +
                                                     controller::RobotName(load->first) + " holds");
    }
    if (const auto driving = options_.physics ? DrivingThrough(v) : std::nullopt) {
      b.held.push_back(v);
      return Refuse(r, "put down " + PartName(v),
                    "it would meet " + controller::RobotName(*driving) + " on the way it is driving now");
    }
    referee_.PartDown(v, placed_, now_);
    placed_[v] = 1;
    last_placement_t_ = now_;
    placed_now_ = true;
    Log(LogKind::kPlace, r, v, b.state.position);
    report_.placements.push_back({now_, bp_.part(v).id, r.index});
    ++report_.placed_by[r.index];
    ++report_.placed;
    return {};
  }

  Outcome HoldOn(RobotId r) override {
    Body& b = body(r);
    if (b.doing != Body::Doing::kPlacing || !placing_due_) return Refuse(r, "hold on", "it is not placing a part now");
    b.held.push_back(StopPlacing(b));  // at its working spot
    return {};
  }

  bool Send(RobotId from, RobotId to, Message m) override {
    if (body(from).lost) return false;
    if (ByRadio(m) && (body(from).state.position - body(to).state.position).norm() > world_.robots.comm_radius) return false;
    ++report_.messages;
    Transmit(from, to, m);
    return true;  // sent; with faults it may still be lost on the way
  }

  bool Relay(RobotId from, RobotId to, Message m) override {
    if (body(from).lost) return false;
    ++report_.messages;
    return Transmit(from, to, m);
  }

  void Broadcast(RobotId from, Team team, Message m, bool radio) override {
    if (body(from).lost) return;
    ++report_.messages;
    for (int k = 0; k < team_size(team); ++k) {
      const RobotId to{team, k};
      if (to == from) continue;
      if (radio && (body(to).state.position - body(from).state.position).norm() > world_.robots.comm_radius) continue;
      Transmit(from, to, m);
    }
  }

  void CountMessages(std::int64_t n) override { report_.messages += n; }
  void WakeAt(RobotId r, double t) override {
    if (!body(r).lost) Schedule(std::max(t, now_), Event::Kind::kTimer, r);
  }
  void TickAt(double t) override { Schedule(std::max(t, now_), Event::Kind::kTick, {}); }
  void NoteClaim(RobotId r, PartIndex part) override { Log(LogKind::kClaim, r, part, body(r).state.position); }

  void Deadlock(std::vector<std::string> reasons) override {
    report_.deadlock = true;
    for (auto& reason : reasons) report_.deadlock_blockers.push_back(std::move(reason));
    finished_ = true;
  }

 private:
  // The placement in progress ends (put down or not): the part placed.
  PartIndex StopPlacing(Body& b) {
    const PartIndex v = b.state.working_on;
    placing_due_ = false;
    b.doing = Body::Doing::kNothing;
    b.state.working = false;
    b.state.working_on = -1;
    return v;
  }
  Body& body(RobotId r) { return r.team == Team::kAssembly ? assembly_[r.index] : delivery_[r.index]; }
  const Body& body(RobotId r) const { return r.team == Team::kAssembly ? assembly_[r.index] : delivery_[r.index]; }
  std::string PartName(PartIndex v) const { return v >= 0 && v < bp_.size() ? bp_.part(v).id : "?"; }

  void Schedule(double t, Event::Kind kind, RobotId r, std::uint32_t payload = 0) {
    events_.push({t, next_seq_++, kind, r, payload});
  }
  // The robot's action is done at t (an earlier event saying otherwise is stale).
  void ScheduleDone(Body& b, double t, RobotId r) {
    b.done_at = t;
    b.done_seq = next_seq_;
    Schedule(t, Event::Kind::kDone, r);
  }
  // When an action asked for now starts: after the robot's steps.
  double Start(const Body& b) const { return std::max(now_, b.busy_until); }
  // When a step asked for now starts: after the robot's steps, and for a
  // robot on its way once it has arrived (before it lingers there, if it
  // was to: it lingers after the step), as its announced motions say.
  double StepStart(const Body& b) const {
    if (b.doing != Body::Doing::kDriving || b.motions.empty()) return Start(b);
    return std::max(now_, b.motions.back().end);
  }

  // What is wrong with a path for a robot at `from`, if anything.
  static std::optional<std::string> BadPath(const controller::FloorPath& path, const Eigen::Vector2d& from) {
    if (path.points.empty() || (path.points.front() - from).norm() > 1e-9) return "the path does not start where the robot stands";
    if (!path.headings.empty() && path.headings.size() != path.points.size()) return "the path has a heading for some waypoints only";
    return std::nullopt;
  }

  // A path's time as the engine measures it (not as the controller says):
  // its length at the robots' speed and its turns (of the robot's load,
  // from `heading`) at their turn rate.
  double DriveTime(const controller::FloorPath& path, double heading) const {
    return controller::DriveDuration(path, heading, timing_);
  }

  static_assert(sizeof(LogEvent) == 32, "the run log's events stay compact");
  void Log(LogKind kind, RobotId r, PartIndex part, const Eigen::Vector2d& p) {
    if (!options_.log) return;
    report_.log.push_back({now_, part, static_cast<std::int16_t>(r.index), kind, r.team == Team::kDelivery, p});
  }

  // Why a robot cannot start an action now, if it cannot.
  static std::optional<std::string> Idle(const Body& b) {
    if (b.lost) return "it is lost";
    switch (b.doing) {
      case Body::Doing::kNothing: return std::nullopt;
      case Body::Doing::kDriving: return "it is driving";
      case Body::Doing::kLoading: return "it is loading";
      case Body::Doing::kPlacing: return "it is placing a part";
    }
    return std::nullopt;
  }

  // A robot whose body stands where part v goes (v low enough to be in the
  // robots' way), if any.
  std::optional<RobotId> RobotUnder(PartIndex v) const {
    const Eigen::AlignedBox3d box = part_bounds_[v];
    if (!controller::InTheWayOfRobots(box)) return std::nullopt;
    const models::FloorShadow foot = models::PartShadow(bp_, v);
    for (int t = 0; t < 2; ++t) {
      const std::vector<Body>& team = t == 0 ? assembly_ : delivery_;
      for (std::size_t k = 0; k < team.size(); ++k) {
        const RobotState& s = team[k].state;
        for (const Eigen::Vector2d& p : {s.position, s.moving ? s.destination : s.position}) {
          if (foot.Distance(p) < world_.robots.radius) {
            return RobotId{t == 0 ? Team::kAssembly : Team::kDelivery, static_cast<int>(k)};
          }
        }
      }
    }
    return std::nullopt;
  }

  // A delivery robot and the load it carries (at its heading) that part v,
  // once down, would meet, if any. An assembly robot's parts are stowed as
  // its sweeps have them: only the one it places is carried out with it.
  std::optional<std::pair<RobotId, PartIndex>> LoadInTheWay(PartIndex v) {
    const models::FloorShadow foot = models::PartShadow(bp_, v);
    std::vector<char> with_v(placed_.begin(), placed_.end());
    with_v[v] = 1;
    auto meets = [&](const Body& b, PartIndex load) {
      const double near = 0.5 * models::ShapeBounds(bp_.type_of(load).shape).sizes().head<2>().norm() + 0.01;
      for (const Eigen::Vector2d& p : {b.state.position, b.state.moving ? b.state.destination : b.state.position}) {
        if (foot.Distance(p) <= near && referee_.CheckHold(with_v, p, load, b.state.heading)) return true;
      }
      return false;
    };
    for (std::size_t k = 0; k < delivery_.size(); ++k) {
      const PartIndex load = delivery_[k].state.carrying;
      if (load >= 0 && load != v && meets(delivery_[k], load)) return std::pair{controller::Deliverer(static_cast<int>(k)), load};
    }
    return std::nullopt;
  }

  // Whether a part is on its way: being loaded, carried or held (by a
  // robot that is not lost: the depot has another of a part a lost robot
  // took with it).
  bool InUse(PartIndex part) const {
    for (const Body& b : delivery_) {
      if (!b.lost && (b.state.carrying == part || b.loading == part)) return true;
    }
    for (const Body& b : assembly_) {
      if (!b.lost && (b.state.working_on == part || std::find(b.held.begin(), b.held.end(), part) != b.held.end())) {
        return true;
      }
    }
    return false;
  }

  // A refusal, recorded; `action` names it (a string, or something that
  // makes one: it is spelt out only here).
  template <class Action>
  Outcome Refuse(RobotId r, const Action& action, const std::string& why) {
    ++report_.refusals;
    if (report_.refused.size() < kRefusalsKept) {
      if constexpr (std::is_invocable_v<Action>) {
        report_.refused.push_back({now_, controller::RobotName(r), action(), why});
      } else {
        report_.refused.push_back({now_, controller::RobotName(r), std::string(action), why});
      }
    }
    return Outcome::Refused(why);
  }

  // The robots a drive of `driver` must not touch: every other one, where it
  // stands or, on its way, where its drive ends (an idle robot in the way
  // has to step aside first, by a drive of its own: nobody passes through
  // a robot).
  std::vector<Eigen::Vector2d> OtherRobots(RobotId driver) const {
    std::vector<Eigen::Vector2d> out;
    for (const RobotId o : OthersThan(driver)) {
      const RobotState& s = body(o).state;
      out.push_back(s.moving ? s.destination : s.position);
    }
    return out;
  }

  // A robot from now on, as the traffic check sees it: a lost one stands
  // where it stopped.
  controller::Traveller TravellerOf(const Body& b) const {
    const PartIndex load = b.state.carrying >= 0 ? b.state.carrying : b.state.working_on;
    const Eigen::Vector2d extent = load >= 0 ? controller::LoadExtent(bp_.type_of(load)) : Eigen::Vector2d::Zero();
    return controller::TravellerOf(b.state.moving ? b.state.destination : b.state.position, b.state.heading, extent,
                                   b.lost ? std::span<const Motion>{} : std::span<const Motion>(b.motions), now_);
  }

  // Another robot that robot r, on its way with `next` after what it does
  // now, would meet on the way (bodies or loads), and where.
  std::optional<std::pair<RobotId, controller::Meeting>> MeetsOnTheWay(RobotId r, const Motion& next) const {
    controller::Traveller me = TravellerOf(body(r));
    me.motions.push_back(&next);
    for (const RobotId o : OthersThan(r)) {
      if (const auto meeting = controller::FirstMeeting(me, TravellerOf(body(o)), now_, world_.robots.radius, timing_)) {
        return std::pair{o, *meeting};
      }
    }
    return std::nullopt;
  }

  // Every robot but r.
  std::vector<RobotId> OthersThan(RobotId r) const {
    std::vector<RobotId> out;
    for (int i = 0; i < report_.assembly; ++i) {
      if (!(controller::Assembler(i) == r)) out.push_back(controller::Assembler(i));
    }
    for (int j = 0; j < report_.delivery; ++j) {
      if (!(controller::Deliverer(j) == r)) out.push_back(controller::Deliverer(j));
    }
    return out;
  }

  // Why robot r, standing, may not take up `part` at its heading: the load
  // would meet another robot's, where it stands or on its way.
  std::optional<std::string> TakingUpMeets(RobotId r, PartIndex part) const {
    const Body& b = body(r);
    const controller::Traveller me = controller::TravellerOf(b.state.position, b.state.heading,
                                                             controller::LoadExtent(bp_.type_of(part)), {}, now_);
    for (const RobotId o : OthersThan(r)) {
      if (const auto m = controller::TakingUpMeets(me, TravellerOf(body(o)), now_, world_.robots.radius, timing_)) {
        char why[160];
        std::snprintf(why, sizeof why, "held, it would meet %s's load at (%.3f, %.3f) at t = %.2f s",
                      controller::RobotName(o).c_str(), m->at.x(), m->at.y(), m->t);
        return std::string(why);
      }
    }
    return std::nullopt;
  }

  // Why robot r may not set off now on `path` (from `start`, with `load`)
  // after what it does now: another robot it would meet on the way, if any.
  std::optional<std::string> MeetsOnTheWay(RobotId r, const controller::FloorPath& path, double start, PartIndex load) const {
    const Body& b = body(r);
    const Motion next{path, start, start + DriveTime(path, b.state.heading), b.state.heading, load,
                      load >= 0 ? controller::LoadExtent(bp_.type_of(load)) : Eigen::Vector2d::Zero()};
    const auto met = MeetsOnTheWay(r, next);
    if (!met) return std::nullopt;
    char why[160];
    std::snprintf(why, sizeof why, "it would meet %s on the way: %s at (%.3f, %.3f) at t = %.2f s",
                  controller::RobotName(met->first).c_str(), met->second.loads ? "their loads" : "their bodies",
                  met->second.at.x(), met->second.at.y(), met->second.t);
    return std::string(why);
  }

  // A message on its way from `from` to `to` (counted by the caller): heard
  // now, or after the radio's delay, or never (lost on the way, or its
  // receiver is lost). Whether it arrives (now or later). A handover's
  // message is said face to face: never lost, never late.
  bool Transmit(RobotId from, RobotId to, Message m) {
    m.position = body(from).state.position;
    m.from_team = from.team;
    m.sent_at = now_;
    if (body(to).lost) return false;
    const bool radio = ByRadio(m);
    if (radio && world_.faults.message_loss > 0.0 &&
        std::uniform_real_distribution<double>(0.0, 1.0)(radio_rng_) < world_.faults.message_loss) {
      ++report_.faults->messages_lost;
      return false;
    }
    if (radio && world_.faults.message_delay > 0.0) {
      in_flight_.push_back({to, m});
      ++report_.faults->messages_delayed;
      Schedule(now_ + world_.faults.message_delay, Event::Kind::kMessage, to, static_cast<std::uint32_t>(in_flight_.size() - 1));
      return true;
    }
    controller_->Hear(to, m, *this);
    return true;
  }

  // A drive, step or placement's drive of robot b from `start`, taking t s.
  // Those that are over are forgotten.
  void Moves(Body& b, const controller::FloorPath& path, double start, double t, PartIndex load) const {
    std::erase_if(b.motions, [&](const Motion& m) { return m.end <= now_; });
    if (path.points.size() < 2) return;
    b.motions.push_back({path, start, start + t, b.state.heading, load,
                         load >= 0 ? controller::LoadExtent(bp_.type_of(load)) : Eigen::Vector2d::Zero()});
  }

  // What is left at `now` of a motion: all of it when it has not set off
  // (a step queued after a drive), the rest of its path from where the robot
  // is when it is under way, at the heading it has turned to there (the
  // drive's timing: each leg takes its length at the robot's speed plus its
  // turn at the turn rate, after the turn in place to the first heading),
  // or nothing when it has arrived.
  std::optional<controller::FloorPath> Ahead(const Motion& m, double now) const { return controller::RestOf(m, now, timing_); }

  // Where a driving robot is now along its drive.
  Eigen::Vector2d PositionOnDrive(const Body& b, double now) const {
    for (const Motion& m : b.motions) {
      if (const auto rest = Ahead(m, now)) return rest->points.front();
    }
    return b.state.destination;
  }

  // A robot on its way now (driving, stepping, or driving to place a part)
  // whose drive, from where it is to where it ends, or a step it is to take
  // next, part v once down would meet (with the load it carries): the part
  // may not go down on it. Each
  // drive was swept against the parts placed when it set off, and each part
  // put down since was asked this: only v can meet it now.
  std::optional<RobotId> DrivingThrough(PartIndex v) {
    const models::FloorShadow foot = models::PartShadow(bp_, v);
    std::vector<char> with_v(placed_.begin(), placed_.end());
    with_v[v] = 1;
    for (int t = 0; t < 2; ++t) {
      std::vector<Body>& team = t == 0 ? assembly_ : delivery_;
      for (std::size_t k = 0; k < team.size(); ++k) {
        const Body& b = team[k];
        if (b.lost) continue;
        for (const Motion& m : b.motions) {
          const auto rest = Ahead(m, now_);
          if (!rest) continue;
          // nowhere near: the load's disc round the way's box misses the part
          const double near = world_.robots.radius + 0.01 +
                              (m.load >= 0 ? 0.5 * models::ShapeBounds(bp_.type_of(m.load).shape).sizes().head<2>().norm() : 0.0);
          Eigen::AlignedBox2d way;
          for (const Eigen::Vector2d& q : rest->points) way.extend(q);
          if (models::BoxGap(way, foot.bounds()).norm() > near) continue;
          const double heading = rest->headings.empty() ? m.heading : rest->headings.front();
          if (referee_.CheckDrive(with_v, {}, *rest, m.load, heading) &&
              !referee_.CheckDrive(placed_, {}, *rest, m.load, heading)) {
            return RobotId{t == 0 ? Team::kAssembly : Team::kDelivery, static_cast<int>(k)};
          }
        }
      }
    }
    return std::nullopt;
  }

  // Robot r stops for good (a fault): where it is now along what it was
  // doing, with what it carries. It stays there, in the way of the others.
  void Lose(RobotId r) {
    Body& b = body(r);
    if (b.lost) return;
    FaultReport::Lost lost;
    lost.robot = controller::RobotName(r);
    lost.t = now_;
    if (b.doing == Body::Doing::kDriving) b.state.position = PositionOnDrive(b, now_);
    if (b.doing == Body::Doing::kPlacing) b.held.push_back(b.state.working_on);  // in its gripper
    b.loading = -1;  // a part being picked up stays at the depot
    b.doing = Body::Doing::kNothing;
    b.state.moving = false;
    b.state.destination = b.state.position;
    b.state.working = false;
    b.state.working_on = -1;
    b.lost = true;
    if (b.state.carrying >= 0) lost.carrying = PartName(b.state.carrying);
    else if (!b.held.empty()) lost.carrying = PartName(b.held.back());
    for (PartIndex v : b.held) lost.held.push_back(PartName(v));
    lost.at = b.state.position;
    Log(LogKind::kLost, r, b.state.carrying, b.state.position);
    report_.faults->lost.push_back(std::move(lost));
    controller_->Lost(r, *this);
    Schedule(now_ + kLostAfterSilence + world_.faults.message_delay, Event::Kind::kNotice, r);
  }

  // No heartbeat came from robot r for kLostAfterSilence: every other robot
  // takes it for lost (the notice is the silence: never lost itself).
  void Notice(RobotId r) {
    Message m{Message::Kind::kLost, r.index, -1, -1, body(r).state.position, r.team, now_};
    for (int t = 0; t < 2; ++t) {
      const Team team = t == 0 ? Team::kAssembly : Team::kDelivery;
      for (int k = 0; k < team_size(team); ++k) {
        const RobotId to{team, k};
        if (!(to == r) && !body(to).lost) controller_->Hear(to, m, *this);
      }
    }
  }

  // Algorithm 1 line 1: assembly robots at random free poses in Q (free for
  // a robot carrying the widest part, and clear of the robots already
  // there); delivery robots parked in a row at the depot. A robot whose
  // pose is not free (Q has no room left, the row runs into a wall) starts
  // at the free spot nearest it on floor open to the depot; one that fits
  // nowhere is an error of the world, not a robot inside a wall.
  void Deploy() {
    controller::FloorPlanner loaded(world_, {.radius = controller::LoadedRadius(world_)});
    controller::FloorPlanner empty(world_);
    const std::vector<char> open = empty.ConnectedCells(world_.depot, controller::kNoExtraObstacle);
    const Eigen::AlignedBox2d extent = models::FloorExtent(world_);
    std::vector<Eigen::Vector2d> deployed;
    // `planner` has the robots deployed so far parked
    auto place = [&](const controller::FloorPlanner& planner, const Eigen::Vector2d& p, const std::string& name) {
      if (planner.Free(p) && planner.InCells(open, p)) return p;
      const auto free = planner.NearestFree(p, extent.diagonal().norm(), &open);
      if (!free) {
        throw models::InputError({}, "there is no room for " + name + " on the floor open to the depot (" +
                                         std::to_string(report_.assembly) + " assembly and " +
                                         std::to_string(report_.delivery) + " delivery robots)");
      }
      return *free;
    };
    std::mt19937_64 rng(report_.seed);
    const double r = world_.robots.radius;
    std::uniform_real_distribution<double> ux(world_.site.min.x(), world_.site.max.x());
    std::uniform_real_distribution<double> uy(world_.site.min.y(), world_.site.max.y());
    for (int i = 0; i < report_.assembly; ++i) {
      loaded.SetParked(deployed);
      Eigen::Vector2d p(ux(rng), uy(rng));
      for (int tries = 0; tries < 1000 && !loaded.Free(p); ++tries) p = {ux(rng), uy(rng)};
      Body b;
      b.state.position = place(loaded, p, controller::RobotName(controller::Assembler(i)));
      deployed.push_back(b.state.position);
      assembly_.push_back(b);
    }
    for (int j = 0; j < report_.delivery; ++j) {
      Body b;
      const Eigen::Vector2d row = world_.depot + Eigen::Vector2d(0.0, (j - 0.5 * (report_.delivery - 1)) * 3.0 * r);
      empty.SetParked(deployed);
      b.state.position = place(empty, row, controller::RobotName(controller::Deliverer(j)));
      b.state.destination = b.state.position;
      deployed.push_back(b.state.position);
      delivery_.push_back(b);
      Log(LogKind::kDeploy, controller::Deliverer(j), -1, b.state.position);
    }
    for (int i = 0; i < report_.assembly; ++i) Log(LogKind::kDeploy, controller::Assembler(i), -1, assembly_[i].state.position);
  }

  void Handle(const Event& e) {
    if (e.kind == Event::Kind::kTick) return controller_->Tick(*this);
    if (e.kind == Event::Kind::kLose) return Lose(e.robot);
    if (e.kind == Event::Kind::kNotice) return Notice(e.robot);
    Body& b = body(e.robot);
    if (b.lost) return;  // a lost robot hears nothing and does nothing
    if (e.kind == Event::Kind::kMessage) return controller_->Hear(e.robot, in_flight_[e.payload].second, *this);
    if (e.kind == Event::Kind::kTimer) return controller_->Woken(e.robot, controller::Wake::kTimer, *this);
    if (e.kind == Event::Kind::kStepDone) {
      b.state.stepping = b.busy_until > now_;  // a later step of its own is still on
      return Log(LogKind::kMove, e.robot, e.robot.team == Team::kDelivery ? b.state.carrying : -1, b.state.position);
    }
    if (e.seq != b.done_seq) return;  // a step on the way moved the end later
    switch (b.doing) {
      case Body::Doing::kDriving:
        b.doing = Body::Doing::kNothing;
        b.state.moving = false;
        b.state.position = b.state.destination;
        Log(LogKind::kMove, e.robot, b.state.carrying, b.state.position);
        return controller_->Woken(e.robot, controller::Wake::kDone, *this);
      case Body::Doing::kLoading:
        b.doing = Body::Doing::kNothing;
        b.state.working = false;
        b.state.carrying = b.loading;
        b.loading = -1;
        return controller_->Woken(e.robot, controller::Wake::kDone, *this);
      case Body::Doing::kPlacing:
        // the part is in position: the controller clears its footprint and
        // puts it down; a controller that does not, has it put down after
        placing_due_ = true;
        controller_->Woken(e.robot, controller::Wake::kDone, *this);
        if (placing_due_) PutDown(e.robot);
        return;
      case Body::Doing::kNothing: return;
    }
  }

  void RecordTimeline() {
    const controller::TeamFigures f = controller_->Figures(*this);
    report_.timeline.push_back({now_, report_.placed, f.availability, f.throughput, f.robot_mass, f.partition_messages});
  }

  // Nothing moves forward: the run stops, saying who is stuck and why.
  void Stop(const std::string& why) {
    report_.stuck = true;
    finished_ = true;
    for (const controller::RobotStatus& s : controller_->Stuck(*this)) {
      if (body(s.robot).lost) continue;
      report_.stuck_detail.push_back({controller::RobotName(s.robot), body(s.robot).state.position, s.wants,
                                      s.blocked_by.empty() ? why : s.blocked_by});
    }
    if (report_.faults) {
      for (const FaultReport::Lost& lost : report_.faults->lost) {
        char when[64];
        std::snprintf(when, sizeof when, "lost at t = %.1f s", lost.t);
        report_.stuck_detail.push_back({lost.robot, lost.at, lost.carrying.empty() ? "" : "carry " + lost.carrying, when});
      }
    }
    if (report_.stuck_detail.empty()) report_.stuck_detail.push_back({"", Eigen::Vector2d::Zero(), "", why});
  }

  void Finish() {
    report_.makespan_s = last_placement_t_;
    report_.complete = report_.placed == bp_.size();
    if (report_.placed > 0) referee_.Finish(now_);
    report_.violations = referee_.violations();
    if (!report_.complete && !report_.deadlock && !report_.stuck) {
      Stop("no robot has anything left to do, with " + std::to_string(bp_.size() - report_.placed) + " parts left");
    }
    if (!report_.complete) {
      for (PartIndex v = 0; v < bp_.size(); ++v) {
        if (!placed_[v]) report_.unplaced.push_back(bp_.part(v).id);
      }
    }
  }

  const models::World& world_;
  const models::World& map_;  // what the robots know of it
  const models::Blueprint& bp_;
  RunOptions options_;
  std::unique_ptr<controller::Controller> controller_;
  Referee referee_;
  std::optional<controller::FloorPlanner> floor_;  // physics on: the walls an arm does not reach across
  std::vector<Eigen::AlignedBox3d> part_bounds_;
  double handover_reach_;           // m between two robots' centres for a handover
  controller::Timing timing_{controller::TimingOf(world_.robots)};
  double stall_limit_s_;
  std::vector<Body> assembly_, delivery_;
  std::vector<char> placed_;
  std::priority_queue<Event, std::vector<Event>, std::greater<>> events_;
  std::vector<std::pair<RobotId, Message>> in_flight_;  // delayed messages (Event::payload)
  std::mt19937_64 radio_rng_{world_.seed ^ 0x9e3779b97f4a7c15ULL};  // which messages are lost
  std::uint64_t next_seq_{0};
  double now_{0.0};
  double last_placement_t_{0.0};
  bool finished_{false};
  bool placed_now_{false};   // a part went down in this event
  bool placing_due_{false};  // a placement's part is in position, not yet down
  RunReport report_;
};

}  // namespace

double StallLimit(const models::World& world) { return std::max(600.0, 10.0 * models::DeliveryRoundTrip(world)); }

std::string ControllerName(const models::World& world, const RunOptions& options) {
  return options.controller.value_or(world.controller.name);
}

RunReport RunConstruction(const models::World& world, const RunOptions& options) {
  const auto start = Clock::now();  // wall_s: the whole run, its setup included
  if (options.physics) CheckSolidsForPhysics(world);
  models::World w = world;  // with the run's overrides
  if (options.assembly) w.robots.assembly = *options.assembly;
  if (options.delivery) w.robots.delivery = *options.delivery;
  if (options.seed) w.seed = *options.seed;
  if (options.ordering) w.controller.ordering = *options.ordering;
  w.controller.name = ControllerName(world, options);
  w.faults = RunFaults(w, options);
  models::World map = w;  // the robots do not know what will fail
  map.faults = {};
  std::unique_ptr<controller::Controller> controller = controller::MakeController(map.controller.name, map);
  if (!controller) {
    std::string known;
    for (const std::string& name : controller::ControllerNames()) known += (known.empty() ? "" : ", ") + name;
    const models::SourceLocation at = options.controller ? models::SourceLocation{} : world.controller.name_at;
    throw models::InputError(at, "unknown controller '" + w.controller.name + "' (known: " + known + ")");
  }
  Simulation simulation(w, map, options, std::move(controller));
  RunReport report = simulation.Run();
  if (report.faults && options.fault_cost) {
    // what the faults cost: the same run without them
    models::World fault_free = world;
    fault_free.faults = {};
    RunOptions o = options;
    o.lose_robot.clear();
    o.message_loss.reset();
    o.message_delay.reset();
    o.log = o.timeline = o.fault_cost = false;
    const RunReport base = RunConstruction(fault_free, o);
    report.faults->fault_free = {true, base.complete, base.makespan_s, base.messages};
  }
  report.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

models::FaultsConfig RunFaults(const models::World& world, const RunOptions& options) {
  models::FaultsConfig faults = world.faults;
  for (const auto& lost : options.lose_robot) faults.lose_robot.push_back(lost);
  if (options.message_loss) faults.message_loss = *options.message_loss;
  if (options.message_delay) faults.message_delay = *options.message_delay;
  const int assembly = options.assembly.value_or(world.robots.assembly);
  const int delivery = options.delivery.value_or(world.robots.delivery);
  for (std::size_t k = 0; k < faults.lose_robot.size(); ++k) {
    const auto& lost = faults.lose_robot[k];
    const std::string name = controller::RobotName(LostId(lost));
    const int team = lost.delivery ? delivery : assembly;
    const std::string where = lost.at.file.empty() ? "--lose-robot: " : "";
    if (lost.index >= team) {
      throw models::InputError(lost.at, where + "cannot lose " + name + ": the run has " + std::to_string(team) +
                                            (lost.delivery ? " delivery" : " assembly") + " robots (" +
                                            (lost.delivery ? "d0" : "a0") + ".." + (lost.delivery ? "d" : "a") +
                                            std::to_string(team - 1) + ")");
    }
    for (std::size_t e = 0; e < k; ++e) {
      if (faults.lose_robot[e].delivery == lost.delivery && faults.lose_robot[e].index == lost.index) {
        throw models::InputError(lost.at, where + name + " is lost twice");
      }
    }
  }
  return faults;
}

}  // namespace cobuild::engine
