#include "controller/ground_team.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "controller/access_graph.h"
#include "models/geometry.h"

namespace cobuild::controller {
namespace {

// The direction of v, or `otherwise` when v is (nearly) zero.
Eigen::Vector2d DirectionOr(const Eigen::Vector2d& v, const Eigen::Vector2d& otherwise) {
  return v.norm() > 1e-6 ? v.normalized() : otherwise;
}

// A robot's rank for ties: the assembly team first, by index.
int Order(RobotId r) { return (r.team == Team::kAssembly ? 0 : 1 << 20) + r.index; }

}  // namespace

GroundTeam::GroundTeam(const models::World& map)
    : map_(map),
      bp_(*map.blueprint),
      mass_(bp_, {map.controller.ordering, map.controller.gamma}),
      planner_(map),
      loaded_planner_(map, {.radius = LoadedRadius(map)}),
      part_bounds_(models::PartBounds(bp_)) {
  claim_timeout_ = std::max(120.0, 4.0 * models::DeliveryRoundTrip(map));
}

void GroundTeam::Start(RobotWorld& io) {
  io_ = &io;
  physics_ = io.floor_checked();
  // the floor rules that ask what a part covers run only on a checked floor
  part_shadows_.clear();
  for (PartIndex v = 0; physics_ && v < bp_.size(); ++v) part_shadows_.push_back(models::PartShadow(bp_, v));
  placed_.assign(bp_.size(), 0);
  const int na = io.team_size(Team::kAssembly), nd = io.team_size(Team::kDelivery);
  blocked_a_.assign(na, "");
  retry_at_.assign(na, -1.0);
  blocked_d_.assign(nd, "");
  unreached_d_.assign(nd, {});
  for (int i = 0; i < na; ++i) assembly_.emplace_back(i);
  delivery_.assign(nd, {});
  claims_.assign(static_cast<std::size_t>(bp_.size()), {});
  dead_a_.assign(na, 0);
  lost_a_.assign(na, 0);
  dead_d_.assign(nd, 0);
  lost_d_.assign(nd, 0);
  SetUp();
  if (physics_) FindLastingFloor();
  for (int j = 0; j < nd; ++j) io.WakeAt(Deliverer(j), 0.0);
}

// The floor that stays connected to the depot when everything is built
// (and the robots taken for lost stand where they stopped, for good).
void GroundTeam::FindLastingFloor() {
  std::vector<char> all(bp_.size(), 1);
  planner_.SetPlaced(all);
  loaded_planner_.SetPlaced(all);
  planner_.SetParked({});
  loaded_planner_.SetParked({});
  lasting_empty_ = planner_.ConnectedCells(map_.depot, kNoExtraObstacle);
  lasting_loaded_ = loaded_planner_.ConnectedCells(map_.depot, kNoExtraObstacle);
  planner_.SetPlaced(placed_);
  loaded_planner_.SetPlaced(placed_);
}

void GroundTeam::Woken(RobotId robot, Wake why, RobotWorld& io) {
  io_ = &io;
  if (robot.team == Team::kAssembly) {
    if (why == Wake::kDone) return AssemblyPlaced(robot.index);
    return TryPlace(robot.index);
  }
  const int j = robot.index;
  if (HandleLostAssembler(j)) return;
  switch (delivery_[j].next) {
    case Step::kAwaitReply: return;  // the answer, or the tick that gives up on it, goes on
    case Step::kDecide: return DeliveryDecide(j);
    case Step::kAtAssembler: return DeliveryAtAssembler(j);
    case Step::kToDepot: return DeliveryToDepot(j);
    case Step::kAtDepot: return DeliveryAtDepot(j);
    case Step::kLoaded: return DeliveryLoaded(j);
    case Step::kHandOver: return DeliveryHandOver(j);
    case Step::kBackedOff:
    case Step::kBackedOffEmpty:
      delivery_[j].next = delivery_[j].after_backing_off;
      return Woken(robot, Wake::kTimer, io);
  }
}

void GroundTeam::Hear(RobotId to, const Message& m, RobotWorld& io) {
  io_ = &io;
  if (m.kind == Message::Kind::kLost) return TakeForLost({m.from_team, m.from});
  if (to.team == Team::kAssembly && m.kind == Message::Kind::kHandOver) {
    // a part whose claim was released on the way (it came late) is claimed
    // again: it is here now
    if (mass_.status(m.part) == PartStatus::kUnplaced) {
      ScopedTimer timed(times_.ordering_s);
      mass_.Claim(m.part);
      masses_changed_ = true;
    }
    std::erase(open_claims_, m.part);
    claims_[m.part] = {ClaimRecord::State::kHanded, to.index, m.from, io.now()};
    assembly_[to.index].Receive(m.part);  // Alg. 4 line 11
    return TryPlace(to.index);
  }
  if (to.team == Team::kAssembly && m.kind == Message::Kind::kDecline) {
    const ClaimRecord& c = claims_[m.part];
    if (c.state != ClaimRecord::State::kHanded && c.state != ClaimRecord::State::kNone && c.deliverer == m.from) {
      ReleaseClaim(m.part);
    }
    return;
  }
  OnMessage(to, m);  // a "make way" is answered by the team's step (ClearTheWay, MakeWay)
}

void GroundTeam::Tick(RobotWorld& io) {
  io_ = &io;
  ReviewClaims();
  OnTick();
}

void GroundTeam::Lost(RobotId robot, RobotWorld& io) {
  io_ = &io;
  (robot.team == Team::kAssembly ? dead_a_ : dead_d_)[robot.index] = 1;
}

// ---- claims and lost robots (README "Faults")

void GroundTeam::RecordClaim(PartIndex v, int assembler, int deliverer) {
  claims_[v] = {ClaimRecord::State::kOffered, assembler, deliverer, io_->now()};
  open_claims_.push_back(v);
}

// The claim on v is released: v may be offered again (a delivery robot
// fetches another from the depot).
void GroundTeam::ReleaseClaim(PartIndex v) {
  claims_[v] = {};
  std::erase(open_claims_, v);
  if (mass_.status(v) != PartStatus::kClaimed) return;
  {
    ScopedTimer timed(times_.ordering_s);
    mass_.Unclaim(v);
  }
  masses_changed_ = true;
  ++released_claims_;
}

// An assembly robot whose offered part has not come after claim_timeout_
// releases its claim (the offer or the delivery robot may be lost).
void GroundTeam::ReviewClaims() {
  const double now = io_->now();
  std::vector<PartIndex> late;
  for (PartIndex v : open_claims_) {
    if (now - claims_[v].since > claim_timeout_) late.push_back(v);
  }
  for (PartIndex v : late) ReleaseClaim(v);
}

// The radio says `robot` is silent: every robot takes it for lost. Its
// claims are settled: the parts handed to a lost assembly robot, or offered
// to a lost delivery robot, are offered again; a delivery robot with a part
// for a lost assembly robot takes it to another (HandleLostAssembler). It
// stands where it stopped, in everyone's way, for good.
void GroundTeam::TakeForLost(RobotId robot) {
  std::vector<char>& lost = robot.team == Team::kAssembly ? lost_a_ : lost_d_;
  if (lost[robot.index]) return;  // every robot hears the notice: once is enough
  lost[robot.index] = 1;
  for (PartIndex v = 0; v < bp_.size(); ++v) {
    const ClaimRecord& c = claims_[v];
    if (c.state == ClaimRecord::State::kNone) continue;
    if (robot.team == Team::kDelivery) {
      if (c.deliverer == robot.index && c.state != ClaimRecord::State::kHanded) ReleaseClaim(v);
    } else if (c.assembler == robot.index) {
      // an offer whose delivery robot is not on it (the offer was lost) is released now
      const bool on_it = c.state != ClaimRecord::State::kHanded && c.deliverer >= 0 && !lost_d_[c.deliverer] &&
                         delivery_[c.deliverer].part == v;
      if (!on_it) ReleaseClaim(v);
    }
  }
  if (robot.team == Team::kAssembly) assembly_[robot.index].DropAll();
  else delivery_[robot.index].part = -1;
  OnRobotLost(robot);
  if (physics_) {
    // it is in the way for good: every plan keeps clear of it, and the
    // floor it cuts off is no place to wait
    std::vector<Eigen::Vector2d> fixed;
    for (int i = 0; i < na(); ++i) {
      if (lost_a_[i]) fixed.push_back(A(i).position);
    }
    for (int j = 0; j < nd(); ++j) {
      if (lost_d_[j]) fixed.push_back(D(j).position);
    }
    planner_.SetFixed(fixed);
    loaded_planner_.SetFixed(std::move(fixed));
    FindLastingFloor();
  }
  // the others go on: a part that waited for it may go now
  if (mass_.remaining() > 0) {
    for (int k = 0; k < na(); ++k) TryPlace(k);
  }
}

int GroundTeam::Redirect(int j) {
  const Eigen::Vector2d at = bp_.part(delivery_[j].part).position.head<2>();
  int best = -1;
  for (int i = 0; i < na(); ++i) {
    if (!lost_a_[i] && (best < 0 || (A(i).position - at).norm() < (A(best).position - at).norm())) best = i;
  }
  return best;
}

// Delivery robot j works for an assembly robot the team takes for lost:
// with a part on board it takes it to another; without, it gives the job
// up. Whether it did either (and its next step is under way).
bool GroundTeam::HandleLostAssembler(int j) {
  DeliveryRobot& d = delivery_[j];
  if (d.assembler < 0 || !lost_a_[d.assembler] || d.next == Step::kAwaitReply) return false;
  if (d.part < 0) {
    if (d.next != Step::kAtAssembler) return false;
    d.next = Step::kDecide;  // it was on its way to ask it
    DeliveryDecide(j);
    return true;
  }
  if (D(j).carrying < 0) {
    if (claims_[d.part].deliverer == j) ReleaseClaim(d.part);
    d.part = -1;
    d.next = Step::kDecide;
    DeliveryDecide(j);
    return true;
  }
  const int other = Redirect(j);
  if (other < 0) {
    blocked_d_[j] = "it carries " + bp_.part(d.part).id + " for a lost assembly robot and knows no other";
    io_->WakeAt(Deliverer(j), io_->now() + kRetry);
    return true;
  }
  d.assembler = other;
  if (claims_[d.part].deliverer == j) claims_[d.part].assembler = other;
  d.next = Step::kLoaded;
  DeliveryLoaded(j);
  return true;
}

std::vector<RobotStatus> GroundTeam::Stuck(const RobotWorld& io) const {
  std::vector<RobotStatus> out;
  for (std::size_t i = 0; i < assembly_.size(); ++i) {
    const RobotId id = Assembler(static_cast<int>(i));
    if (dead_a_[i]) continue;  // the engine reports the lost robots
    // a robot at work or with nothing held is not stuck (a blocked robot
    // keeps the part it could not place: TryPlace)
    if (io.robot(id).working || assembly_[i].held() == 0) continue;
    std::string wants = "place";
    for (PartIndex v : assembly_[i].held_parts()) wants += " " + bp_.part(v).id;
    out.push_back({id, wants, blocked_a_[i].empty() ? "waiting until a held part may be placed" : blocked_a_[i]});
  }
  for (std::size_t j = 0; j < delivery_.size(); ++j) {
    const DeliveryRobot& d = delivery_[j];
    const RobotId id = Deliverer(static_cast<int>(j));
    if (dead_d_[j]) continue;
    std::string wants = d.part >= 0 ? "deliver " + bp_.part(d.part).id + " to a" + std::to_string(d.assembler)
                                    : "find an assembly robot with a part to deliver";
    // nothing recorded: the world's reason (no placement for so long) stands
    std::string why = blocked_d_[j];
    if (why.empty() && d.part < 0) {
      why = "no assembly robot offered a part";
      // and those it could not get to, to ask
      for (const auto& [i, reason] : unreached_d_[j]) why += "; it could not get to a" + std::to_string(i) + ": " + reason;
    }
    out.push_back({id, wants, why});
  }
  return out;
}

// The robots standing in the way of a drive: delivery robots at rest (a
// moving one has its destination reserved), and assembly robots at work.
// An idle assembly robot steps aside for a robot that needs to pass.
std::vector<Eigen::Vector2d> GroundTeam::Parked(int except_assembly, int except_delivery) const {
  std::vector<Eigen::Vector2d> out = AtWork(except_assembly);
  for (int j = 0; j < nd(); ++j) {
    if (j != except_delivery) out.push_back(Spot(D(j)));
  }
  return out;
}

// The assembly robots at work (placing a part): they stay put; so do the
// ones taken for lost. One that holds a part it may not place yet waits, and
// steps aside like an idle one.
std::vector<Eigen::Vector2d> GroundTeam::AtWork(int except_assembly) const {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < na(); ++i) {
    if (i != except_assembly && (A(i).working || lost_a_[i])) out.push_back(A(i).position);
  }
  return out;
}

// Every other robot, idle or not (where a moving one is going): the spots a
// robot that steps aside must keep clear of. Delivery robots driving for
// assembly robot `coming_to` are left out (they meet it wherever it is).
std::vector<Eigen::Vector2d> GroundTeam::Everyone(int except_assembly, int except_delivery, int coming_to) const {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < na(); ++i) {
    if (i != except_assembly) out.push_back(A(i).position);
  }
  for (int j = 0; j < nd(); ++j) {
    const RobotState& d = D(j);
    if (j == except_delivery || (coming_to >= 0 && d.moving && delivery_[j].assembler == coming_to)) continue;
    out.push_back(Spot(d));
  }
  return out;
}

// Plans a drive: the path, or nothing when other robots stand in the way
// (the robot waits and tries again: congestion is not a violation) or the
// floor has no way at all (the structure or the walls close it: `why`
// says so, and the robot waits too; the world never teleports it).
std::optional<FloorPath> GroundTeam::PlanDrive(const Eigen::Vector2d& from, const Eigen::Vector2d& target, double within,
                                               int except_assembly, int except_delivery, PartIndex load,
                                               const models::FloorShadow* keep_clear, std::string* why) {
  std::vector<char> connected;
  if (!physics_) {
    const double d = (target - from).norm();
    if (d <= within) return FloorPath{{from}, 0.0, {}};
    const Eigen::Vector2d end = target + (from - target) * (within / d);
    return FloorPath{{from, end}, (end - from).norm(), {}};
  }
  ScopedTimer timed(times_.paths_s);
  const RobotId driver = except_delivery >= 0 ? Deliverer(except_delivery) : Assembler(std::max(0, except_assembly));
  const HeldLoadsGuard held_loads(*this, planner_, driver, from, load);
  const double heading = io_->robot(driver).heading;
  const Eigen::Vector2d extent = ExtentOf(load);
  const WayFootprint way_footprint{map_.robots.radius, extent, heading};
  // the robot as it is: its body, and its load at the headings it takes
  auto plan_now = [&](const std::vector<char>* goals) {
    return load >= 0 ? planner_.PlanCarrying(from, heading, extent, target, within, keep_clear, goals)
                     : planner_.Plan(from, target, within, keep_clear, goals);
  };
  // the parts other robots are putting down now count as down where the way
  // would run into them (a part does not go down on a drive under way:
  // planned across its place, the drive would hold it up), when that
  // leaves a way
  const std::vector<PartIndex> going_down = physics_ ? PartsGoingDown(except_assembly) : std::vector<PartIndex>{};
  auto plan = [&](const std::vector<char>* goals) {
    std::optional<FloorPath> way = plan_now(goals);
    if (!way || going_down.empty()) return way;
    std::vector<PartIndex> met;
    for (PartIndex u : going_down) {
      if (WayMeetsPart(*way, way_footprint, u)) met.push_back(u);
    }
    if (met.empty()) return way;
    for (PartIndex u : met) placed_[u] = 1;
    planner_.SetPlaced(placed_);
    std::optional<FloorPath> around = plan_now(goals);
    for (PartIndex u : met) placed_[u] = 0;
    planner_.SetPlaced(placed_);
    return around ? around : way;
  };
  std::vector<Eigen::Vector2d> parked = Parked(except_assembly, except_delivery);
  // a delivery robot going to meet its assembly robot goes round it (and
  // stops beside it): that one stays where it is, for the meeting
  int met = except_delivery >= 0 ? delivery_[except_delivery].assembler : -1;
  if (met >= 0 && (A(met).position - target).norm() > within) met = -1;
  if (met >= 0) parked.push_back(A(met).position);
  planner_.SetParked(parked);
  // where to end up: preferably where the finished structure still leaves a
  // way to the depot (no later placement can shut a robot in there); else,
  // for a placement, where this part once placed does
  const std::vector<char>& lasting = load >= 0 ? lasting_loaded_ : lasting_empty_;
  std::optional<FloorPath> path = plan(&lasting);
  const std::vector<char>* goals = nullptr;
  if (!path && keep_clear != nullptr) {
    planner_.SetParked({});
    connected = planner_.ConnectedCells(map_.depot, *keep_clear);
    planner_.SetParked(parked);
    goals = &connected;
    path = plan(goals);
  } else if (!path) {
    path = plan(nullptr);
  }
  const double footprint = way_footprint.radius();
  if (!path && ClearTheWay([&] { return plan(goals); }, way_footprint, except_assembly, except_delivery)) {
    parked = Parked(except_assembly, except_delivery);  // where they stand now
    if (met >= 0) parked.push_back(A(met).position);
    planner_.SetParked(parked);
    path = plan(goals);
  }
  // a robot that others stand close round (two loaded robots side by side
  // by the depot, say) goes past them, away from them
  if (!path) path = PlanPastNeighbours([&] { return plan(goals); }, from, footprint, parked);
  // idle assembly robots do not block a way: the one where it ends steps
  // aside, the others on it step off it (PushOff, each by a drive of its own);
  // one that cannot is gone round, the way planned again with it parked
  for (int round = 0; path; ++round) {
    StepAside(path->points.back(), footprint, except_assembly >= 0 ? except_assembly : met);  // not the one it meets
    if (!IdleOnTheWay(*path, way_footprint, driver, met).empty()) {
      PushChain chain;
      if (met >= 0) chain.robots.push_back(Assembler(met));  // it stays: the driver meets it there
      chain.robots.push_back(driver);
      PushOff(*path, way_footprint, chain, na() + nd());
    }
    const std::vector<int> staying = IdleOnTheWay(*path, way_footprint, driver, met);
    if (staying.empty()) break;
    if (round == na()) {
      path.reset();
      break;
    }
    for (int i : staying) parked.push_back(A(i).position);
    planner_.SetParked(parked);
    path = plan(goals);
  }
  if (!path) {
    planner_.SetParked({});
    const std::optional<FloorPath> alone = plan(goals);
    const bool any_lost = std::find(lost_a_.begin(), lost_a_.end(), 1) != lost_a_.end() ||
                          std::find(lost_d_.begin(), lost_d_.end(), 1) != lost_d_.end();
    // (the assembly robot it goes to meet is not in its way: it ends by it)
    *why = alone    ? "other robots stand in the way" + InTheWay(*alone, way_footprint, driver, met)
           : any_lost ? "no way on the floor with only the lost robots on it (they, the walls and placed parts close it)"
                      : "no way on the floor even with no other robot on it (walls and placed parts close it)";
    return std::nullopt;
  }
  return path;
}

// A robot steps to `to` (near where it is): a drive like any other, planned
// with its own footprint (and load), clear of every other robot. Whether it
// went.
bool GroundTeam::StepTo(RobotId robot, const Eigen::Vector2d& to) {
  if ((to - Spot(io_->robot(robot))).norm() < 1e-9) return true;
  return StepWithin(robot, to, 0.75 * PlannerSettings{}.cell, nullptr);
}

// A robot steps to a spot within `within` of `to` (among `goals` when
// given): a drive like any other, planned with its own footprint (and
// load), clear of every other robot. Whether it went.
bool GroundTeam::StepWithin(RobotId robot, const Eigen::Vector2d& to, double within, const std::vector<char>* goals) {
  const RobotState& s = io_->robot(robot);
  const Eigen::Vector2d from = Spot(s);
  // at work (placing, loading), or lost: it stays; on a step already: it takes
  // that one first (robots waiting for it to pass would wait for ever more steps)
  if (s.working || s.stepping || Dead(robot)) return false;
  const PartIndex load = robot.team == Team::kDelivery ? s.carrying : -1;
  const HeldLoadsGuard held_loads(*this, planner_, robot, from, load);
  auto plan = [&] {
    return load >= 0 ? planner_.PlanCarrying(from, s.heading, LoadExtent(bp_.type_of(load)), to, within, nullptr, goals)
                     : planner_.Plan(from, to, within, nullptr, goals);
  };
  // clear of every other robot; when they stand too close round it for
  // that, clear of those further off, and never closer to a near one than
  // it starts nor within two bodies of it
  const std::vector<Eigen::Vector2d> others = robot.team == Team::kDelivery ? Everyone(-1, robot.index) : Everyone(robot.index, -1);
  planner_.SetParked(others);
  std::optional<FloorPath> path = plan();
  if (!path) path = PlanPastNeighbours(plan, from, FootprintRadius(robot), others);
  if (!path || path->points.size() < 2 || ClearToGo(robot, *path, load) != 0.0 || !io_->Step(robot, *path).done) return false;
  // an assembly robot sent off the lasting floor comes back when it can (LeaveClosingFloor)
  if (robot.team == Team::kAssembly && !lasting_loaded_.empty() && !loaded_planner_.InCells(lasting_loaded_, Spot(s))) {
    RetryLater(robot.index);
  }
  return true;
}

// When the robots parked round `from` stand too close for any way at all (a
// robot with this footprint radius starting there overlaps their planning
// discs): a way clear of the others that never comes closer to a near one
// than it starts, nor within touching of it; none when there is none.
std::optional<FloorPath> GroundTeam::PlanPastNeighbours(const std::function<std::optional<FloorPath>()>& plan,
                                                        const Eigen::Vector2d& from, double footprint,
                                                        std::vector<Eigen::Vector2d> parked) {
  const double near = footprint + map_.robots.radius + 2.0 * PlannerSettings{}.clearance + PlannerSettings{}.cell;
  std::vector<Eigen::Vector2d> close;
  for (const Eigen::Vector2d& q : parked) {
    if ((q - from).norm() < near) close.push_back(q);
  }
  if (close.empty()) return std::nullopt;
  std::erase_if(parked, [&](const Eigen::Vector2d& q) { return (q - from).norm() < near; });
  planner_.SetParked(parked);
  std::optional<FloorPath> path = plan();
  const double touch = footprint + map_.robots.radius + 0.01;
  for (const Eigen::Vector2d& q : close) {
    if (!path) break;
    const double d = DistanceToWay(q, *path).distance;
    if (d < touch && d < (q - from).norm() - 1e-9) path.reset();
  }
  return path;
}

// The robot that placing a part with this footprint would cut off from the
// depot: an assembly robot at work (idle robots and delivery robots are sent
// out of the way first: ClearFootprint), or, with `idle_too`, any robot
// (after they were sent out: one that did not get out keeps the part from
// going down). The assembly robot `placer` is not counted (-1: none is).
std::optional<RobotId> GroundTeam::WouldShutIn(const models::FloorShadow& foot, int placer, bool idle_too) {
  ScopedTimer timed(times_.paths_s);
  planner_.SetParked({});
  const std::vector<char> after = planner_.ConnectedCells(map_.depot, foot);
  const std::vector<char>* before = nullptr;  // the floor open to the depot now: only when a robot is off `after`
  auto trapped = [&](const Eigen::Vector2d& p) {
    if (planner_.InCells(after, p)) return false;
    if (before == nullptr) before = &planner_.ConnectedCellsNow(map_.depot);
    return planner_.InCells(*before, p);
  };
  for (int k = 0; k < na(); ++k) {
    if (k != placer && !lost_a_[k] && (idle_too || A(k).working) && trapped(A(k).position)) return Assembler(k);
  }
  for (int j = 0; idle_too && j < nd(); ++j) {
    if (!lost_d_[j] && trapped(Spot(D(j)))) return Deliverer(j);
  }
  return std::nullopt;
}

// Whether putting v down now would leave a part not yet placed and not
// needing v, that a robot with a load can drive to and place now, with no
// way to it after: a part within reach of the floor v cuts off, or one that
// may go down now and that only a robot carrying it at the lattice's
// headings reaches (v may narrow its way anywhere). The floor only closes
// as parts go down, so such a part could never be placed. The reachability
// graph says where a part can be reached from, not whether a loaded robot
// can get there or fits there (a board's place
// between two laid boards is too narrow for a robot carrying one; the back
// of a box that fills a hallway's end is cut off by its front): so v waits
// until that part is placed. A part has a spot when the disc round the
// widest load gets there (it fits wherever any loaded robot does, at any
// heading) or, failing that, a robot carrying that part does at the
// lattice's headings, as a delivery plans (a long part goes lengthwise
// through a gap the disc does not pass).
bool GroundTeam::WouldShutOut(PartIndex v) {
  ScopedTimer timed(times_.paths_s);
  const models::FloorShadow& vfoot = part_shadows_[v];
  // the parts other robots are putting down now count as down (here only):
  // two placements that each leave a spot may together leave none
  const std::vector<PartIndex> going_down = PartsGoingDown(-1);
  for (PartIndex u : going_down) placed_[u] = 1;
  const std::vector<char> before = FloorReachableNow();
  const std::vector<char> after = loaded_planner_.ConnectedCells(map_.depot, vfoot);
  planner_.SetPlaced(placed_);
  planner_.SetParked({});
  const std::vector<char> body_after = planner_.ConnectedCells(map_.depot, vfoot);
  const std::vector<char>& body_before = planner_.ConnectedCellsNow(map_.depot);
  // only a part within reach of floor that v's placement cuts off can lose
  // its last standing spot: beside v, or a whole region behind it (floor
  // the disc or the body loses: a loaded robot fits somewhere between the two)
  std::vector<char> lost(before.size());
  for (std::size_t c = 0; c < before.size(); ++c) {
    lost[c] = (before[c] && !after[c]) || (body_before[c] && !body_after[c]);
  }
  const Eigen::AlignedBox2d cut = loaded_planner_.CellBounds(lost);
  bool shut_out = false;
  std::vector<char> needs_v;  // the parts that need v (Gp), once a part is asked about
  auto needs = [&](PartIndex u) {
    if (needs_v.empty()) needs_v = models::GpDescendantMask(bp_, v);
    return needs_v[u] != 0;
  };
  auto parents_placed = [&](PartIndex u) {
    const auto parents = bp_.GpParents(u);
    return std::all_of(parents.begin(), parents.end(), [&](PartIndex w) { return placed_[w] != 0; });
  };
  auto parents_placeable = [&](PartIndex u) {
    const auto parents = bp_.GpParents(u);
    return std::all_of(parents.begin(), parents.end(), [&](PartIndex w) { return placed_[w] != 0 || parents_placed(w); });
  };
  for (PartIndex u = 0; u < bp_.size() && !shut_out; ++u) {
    if (u == v || placed_[u]) continue;
    const bool near_cut = !cut.isEmpty() && cut.exteriorDistance(bp_.part(u).position.head<2>()) <= map_.robots.reach;
    // a part near the cut one step from going down (its parents may go down
    // now) is asked about as it will be then, with its parents down too: a
    // slab put down before a frame's posts may leave the frame's beam no
    // standing spot once the posts are up
    if (near_cut && !parents_placed(u) && parents_placeable(u)) {
      if (!needs(u)) shut_out = ShutOutOnceItsParentsAreDown(u, v);
      continue;
    }
    // a part the disc reaches nowhere now is reached, if at all, by a robot
    // carrying it at the lattice's headings, through gaps v may narrow
    // wherever it stands: asked about when it may go down now
    if (!near_cut && !parents_placed(u)) continue;
    const bool disc_before = loaded_planner_.AnyStandingSpot(before, bp_.part(u).position.head<2>(),
                                                             map_.robots.reach, KeepClearOf(u));
    if (!near_cut && disc_before) continue;
    // a part that needs v goes down after it, whatever v waits for
    if (needs(u)) continue;
    shut_out = LosesEverySpot(u, v, near_cut ? &after : nullptr, disc_before);
  }
  for (PartIndex u : going_down) placed_[u] = 0;
  loaded_planner_.SetPlaced(placed_);  // without the parts going down
  planner_.SetPlaced(placed_);
  return shut_out;
}

// WouldShutOut's question for part u, one step from going down, asked as it
// will be then: with u's parents down (placed_ holds the parts counted as
// down, and is as it was on return), whether v cuts u off from every
// standing spot (the disc's, then a robot carrying u at the lattice's
// headings) that it would have without v.
bool GroundTeam::ShutOutOnceItsParentsAreDown(PartIndex u, PartIndex v) {
  std::vector<PartIndex> raised;
  for (PartIndex w : bp_.GpParents(u)) {
    if (!placed_[w]) {
      placed_[w] = 1;
      raised.push_back(w);
    }
  }
  const std::vector<char> before = FloorReachableNow();
  const std::vector<char> after = loaded_planner_.ConnectedCells(map_.depot, part_shadows_[v]);
  const bool disc_before =
      loaded_planner_.AnyStandingSpot(before, bp_.part(u).position.head<2>(), map_.robots.reach, KeepClearOf(u));
  const bool shut_out = LosesEverySpot(u, v, &after, disc_before);
  for (PartIndex w : raised) placed_[w] = 0;
  loaded_planner_.SetPlaced(placed_);
  planner_.SetPlaced(placed_);
  return shut_out;
}

// WouldShutOut's verdict for part u, reached by the disc from the floor
// open now (`disc_before`) or not: whether v cuts u off from its last
// standing spot. u keeps one when the disc reaches it on `after` (the floor
// open with v down; not asked when null) or a robot carrying u gets there
// with v down; else it had one to lose when the disc reached it or a robot
// carrying u got there without v.
bool GroundTeam::LosesEverySpot(PartIndex u, PartIndex v, const std::vector<char>* after, bool disc_before) {
  const models::FloorShadow* keep = KeepClearOf(u);
  if (after != nullptr &&
      loaded_planner_.AnyStandingSpot(*after, bp_.part(u).position.head<2>(), map_.robots.reach, keep)) {
    return false;
  }
  if (CarriedThere(u, keep, v)) return false;
  return disc_before || CarriedThere(u, keep, -1);
}

// The footprint a robot putting u down keeps clear of: u's shadow when u is
// in the robots' way, none when it is above them.
const models::FloorShadow* GroundTeam::KeepClearOf(PartIndex u) const {
  return InTheWayOfRobots(part_bounds_[u]) ? &part_shadows_[u] : nullptr;
}

// Whether a robot carrying u from the depot gets to a spot where it can put
// u down, with `also` placed too when it is a part, at the lattice's
// headings, the robots left out (WouldShutOut's precise test; placed_ holds
// the parts counted as down). A part in the robots' way (`keep`, its
// footprint) is put down from where the robot, its body clear of it, still
// has a way back to the depot once it is down, as PlanDrive asks.
bool GroundTeam::CarriedThere(PartIndex u, const models::FloorShadow* keep, PartIndex also) {
  std::vector<char> placed = placed_;
  if (also >= 0) placed[also] = 1;
  planner_.SetPlaced(placed);
  planner_.SetParked({});
  std::vector<char> way_back;
  if (keep != nullptr) way_back = planner_.ConnectedCells(map_.depot, *keep);
  const Eigen::Vector2d target = bp_.part(u).position.head<2>();
  return planner_
      .PlanCarrying(map_.depot, 0.0, LoadExtent(bp_.type_of(u)), target, map_.robots.reach, keep,
                    keep != nullptr ? &way_back : nullptr)
      .has_value();
}

// The parts the assembly robots other than `except` are putting down now
// (each robot sees what the others hold at their working spots).
std::vector<PartIndex> GroundTeam::PartsGoingDown(int except) const {
  std::vector<PartIndex> out;
  for (int k = 0; k < na(); ++k) {
    const RobotState& other = A(k);
    if (k != except && other.working && other.working_on >= 0 && !placed_[other.working_on]) {
      out.push_back(other.working_on);
    }
  }
  return out;
}

// Whether the parts the other assembly robots are putting down now, once
// down, cut `spot` off from the depot (it is not cut off now). A robot must
// not start work there: WouldShutIn let those placements go
// ahead because it was idle, and idle robots are sent out first.
bool GroundTeam::ShutInByWorkInProgress(const Eigen::Vector2d& spot, int i) {
  std::vector<char> after = placed_;
  bool any = false;
  for (PartIndex u : PartsGoingDown(i)) {
    if (!InTheWayOfRobots(part_bounds_[u])) continue;  // above the robots
    after[u] = 1;
    any = true;
  }
  if (!any) return false;
  ScopedTimer timed(times_.paths_s);
  planner_.SetParked({});
  const bool now_out = planner_.Reachable(spot, map_.depot, 1.0);
  planner_.SetPlaced(after);
  const bool then_out = planner_.Reachable(spot, map_.depot, 1.0);
  planner_.SetPlaced(placed_);
  return now_out && !then_out;
}

// Robots standing where part v goes (delivery robots at rest, idle assembly
// robots) see it coming (within sense_radius) and move out of its way
// before it is put down.
void GroundTeam::ClearFootprint(PartIndex v, int placer) {
  ScopedTimer timed(times_.paths_s);
  const models::FloorShadow& foot = part_shadows_[v];
  if (!InTheWayOfRobots(part_bounds_[v])) return;  // above the robots
  const double sensing = map_.robots.sensing();
  const Eigen::Vector2d at = bp_.part(v).position.head<2>();
  const char was = placed_[v];
  placed_[v] = 1;
  auto in_the_way = [&](const Eigen::Vector2d& p) {
    return foot.Distance(p) < loaded_planner_.radius() + 0.04 && (p - at).norm() <= sensing;
  };
  auto move = [&](RobotId robot, int except_a, int except_d) {
    const Eigen::Vector2d position = Spot(io_->robot(robot));
    if (!in_the_way(position)) return;
    loaded_planner_.SetPlaced(placed_);
    const std::vector<Eigen::Vector2d> others = Everyone(except_a, except_d);
    loaded_planner_.SetParked(others);
    auto free = loaded_planner_.NearestFree(position, 1.5, Lasting(), &position);
    if (!free) {
      const std::vector<char> reachable = FloorReachableNow();
      loaded_planner_.SetParked(others);
      free = loaded_planner_.NearestFree(position, 1.5, &reachable, &position);
    }
    bool moved = free && StepTo(robot, *free);
    if (!moved) {
      // any spot out of its way it can drive to, within 1.5 m
      const std::vector<char> out = planner_.CellsWhere([&](const Eigen::Vector2d& c) { return !in_the_way(c); });
      moved = StepWithin(robot, position, 1.5, &out);
    }
    if (moved && robot.team == Team::kAssembly && Spot(io_->robot(robot)) != position) {
      Announce(robot.index);  // where to find it now
    }
  };
  for (int k = 0; k < na(); ++k) {
    if (k == placer || A(k).working) continue;
    move(Assembler(k), k, -1);
  }
  // a delivery robot on its way stops short of the part instead
  for (int j = 0; j < nd(); ++j) move(Deliverer(j), -1, j);
  // a robot the part would shut in (a door closing behind it) leaves first,
  // for the depot side; whether it got out
  auto evacuate = [&](RobotId robot, int except_a, int except_d) {
    const Eigen::Vector2d position = Spot(io_->robot(robot));
    if ((position - at).norm() > sensing) return false;
    // the floor with v down and no robot on it (set again for each robot:
    // a drive out leaves the others parked on the planner)
    planner_.SetParked({});
    planner_.SetPlaced(placed_);
    if (planner_.Reachable(position, map_.depot, 1.0)) return false;
    placed_[v] = was;
    planner_.SetPlaced(placed_);
    const auto out = planner_.Plan(position, map_.depot, 1.0);
    placed_[v] = 1;
    planner_.SetPlaced(placed_);
    if (!out) return false;
    // a free spot there, clear of every other robot
    loaded_planner_.SetPlaced(placed_);
    loaded_planner_.SetParked(Everyone(except_a, except_d));
    const auto spot = loaded_planner_.NearestFree(out->points.back(), 1.5, Lasting(), &out->points.back());
    if (!spot) return false;
    // the drive out, before v is down; robots at rest in its way move off it
    // first when they block it (PushOff)
    placed_[v] = was;
    planner_.SetPlaced(placed_);
    bool left = StepTo(robot, *spot);
    if (!left) {
      planner_.SetParked(StayingPut());
      if (const auto way = planner_.Plan(position, *spot, 0.75 * PlannerSettings{}.cell)) {
        PushChain chain;
        chain.robots.push_back(robot);
        PushOff(*way, {FootprintRadius(robot)}, chain, na() + nd());  // as the disc round its load
        left = StepTo(robot, *spot);
      }
    }
    if (left && robot.team == Team::kAssembly && *spot != position) Announce(robot.index);
    placed_[v] = 1;
    planner_.SetPlaced(placed_);
    return left;
  };
  // one robot's way out may pass where another one to be sent out stands:
  // again while any got out (one that did is out for good: at most a round a robot)
  for (int round = 0, robots = na() + nd(); round < robots; ++round) {
    bool any = false;
    for (int k = 0; k < na(); ++k) {
      if (k != placer && !A(k).working) any |= evacuate(Assembler(k), k, -1);
    }
    for (int j = 0; j < nd(); ++j) any |= evacuate(Deliverer(j), -1, j);
    if (!any) break;
  }
  placed_[v] = was;
  planner_.SetPlaced(placed_);  // v is not down until PutDown says so
  loaded_planner_.SetPlaced(placed_);
}

// The floor a loaded robot can reach from the depot now (the placed parts
// as they are, no robots): where a robot steps aside to when the lasting
// floor has no room nearby, so that it never ends up behind a wall.
std::vector<char> GroundTeam::FloorReachableNow() {
  loaded_planner_.SetPlaced(placed_);
  loaded_planner_.SetParked({});
  return loaded_planner_.ConnectedCellsNow(map_.depot);
}

// An idle assembly robot standing where a robot is going moves to the
// nearest free spot (it yields: a step, planned, swept and timed).
void GroundTeam::StepAside(const Eigen::Vector2d& spot, double footprint, int except_assembly) {
  for (int i = 0; i < na(); ++i) {
    const RobotState& a = A(i);
    if (i == except_assembly || a.working) continue;
    if ((a.position - spot).norm() >= footprint + map_.robots.radius + 0.04) continue;
    const Eigen::Vector2d position = a.position;
    std::vector<Eigen::Vector2d> others = Everyone(i, -1);
    others.push_back(spot);
    loaded_planner_.SetParked(others);
    // clear of the arriving robot's footprint, and where it could take a load
    const Eigen::Vector2d away =
        spot + DirectionOr(position - spot, Eigen::Vector2d::UnitX()) * (footprint + map_.robots.radius + 0.05);
    auto free = loaded_planner_.NearestFree(away, 1.0, Lasting(), &position);
    if (!free) {
      const std::vector<char> reachable = FloorReachableNow();  // only when needed: it rebuilds the grid
      loaded_planner_.SetParked(others);
      free = loaded_planner_.NearestFree(away, 1.0, &reachable, &position);
    }
    if (free && StepTo(Assembler(i), *free)) Announce(i);
  }
}

// A drive blocked by robots only: when the way is free of delivery robots
// (assembly robots at work stay where they are), the delivery robots at
// rest on or beside that way are asked to step off it (one message each,
// relayed through the team). Whether any moved.
bool GroundTeam::ClearTheWay(const std::function<std::optional<FloorPath>()>& plan, const WayFootprint& footprint,
                             int except_assembly, int except_delivery) {
  planner_.SetParked(AtWork(except_assembly));
  const std::optional<FloorPath> way = plan();
  if (!way) return false;
  // a robot with any load clear of the way, with 5 cm to spare
  auto on_the_way = [&](const Eigen::Vector2d& p) {
    return FootprintMeets(*way, footprint, p, loaded_planner_.radius() + 0.05);
  };
  const RobotId asker = except_delivery >= 0 ? Deliverer(except_delivery) : Assembler(std::max(0, except_assembly));
  // those at rest on or beside the way, and those driving empty to a spot
  // there; a loaded one keeps its drive (loaded robots redirecting each other
  // would keep each other from ever arriving), and so does one driving to
  // the depot to load (it would only have to drive there again)
  std::vector<int> asked;
  for (int j = 0; j < nd(); ++j) {
    const RobotState& d = D(j);
    const bool keeps_its_drive = d.moving && (d.carrying >= 0 || delivery_[j].next == Step::kAtDepot);
    if (j == except_delivery || keeps_its_drive || !on_the_way(Spot(d))) continue;
    io_->Relay(asker, Deliverer(j), {Message::Kind::kMakeWay, asker.index, j, -1});
    asked.push_back(j);
  }
  // each steps (or ends its drive) at the nearest free spot, if that is off
  // the way; when none is, each at the nearest spot off the way within 2 m;
  // when none is either (a loaded robot's disc fits nowhere near: a narrow
  // lane), at the nearest spot off the way where it fits as it is
  const auto off_the_way = [&](const Eigen::Vector2d& q) { return !on_the_way(q); };
  bool moved = false;
  for (const bool anywhere_off : {false, true}) {
    for (int j : asked) {
      const Eigen::Vector2d position = Spot(D(j));
      if (anywhere_off && off_the_way(position)) continue;
      std::vector<Eigen::Vector2d> others = Everyone(-1, j);
      for (const auto& q : way->points) others.push_back(q);  // keep off the way itself
      loaded_planner_.SetParked(others);
      const auto spot = anywhere_off ? loaded_planner_.NearestFree(position, 2.0, Lasting(), &position, off_the_way)
                                     : loaded_planner_.NearestFree(position, 2.0, Lasting(), &position);
      if (!spot || !off_the_way(*spot)) continue;
      if (StepTo(Deliverer(j), *spot)) moved = true;
    }
    if (moved) return true;
  }
  for (int j : asked) {
    const RobotId r = Deliverer(j);
    const Eigen::Vector2d position = Spot(D(j));
    const auto clear = [&, own = FootprintRadius(r)](const Eigen::Vector2d& q) {
      return !FootprintMeets(*way, footprint, q, own + 0.05);
    };
    if (clear(position)) continue;
    const auto spot = SpotAsItIs(r, 2.0, clear);
    if (spot && StepTo(r, *spot)) moved = true;
  }
  return moved;
}

// The nearest spot within `search` of where robot r stands (or is going)
// that it fits on as it is (its body and the load it carries; the disc
// round the widest load only when it carries one), on the floor it can
// leave for the depot, in a straight line from it, clear of every other
// robot and `accept`ed.
std::optional<Eigen::Vector2d> GroundTeam::SpotAsItIs(RobotId r, double search,
                                                      const std::function<bool(const Eigen::Vector2d&)>& accept) {
  const RobotState& s = io_->robot(r);
  const Eigen::Vector2d from = Spot(s);
  const bool loaded = r.team == Team::kDelivery && s.carrying >= 0;
  FloorPlanner& fits = loaded ? loaded_planner_ : planner_;
  const std::vector<char>* lasting = loaded ? Lasting() : (lasting_empty_.empty() ? nullptr : &lasting_empty_);
  fits.SetParked(r.team == Team::kDelivery ? Everyone(-1, r.index) : Everyone(r.index, -1));
  return fits.NearestFree(from, search, lasting, &from, accept);
}

// Whether `robot` stands still and may be asked to move: an assembly robot
// not at work, a delivery robot neither at work nor on its way; neither lost.
bool GroundTeam::Movable(RobotId robot) const {
  const RobotState& s = io_->robot(robot);
  const bool lost = (robot.team == Team::kAssembly ? lost_a_ : lost_d_)[robot.index] != 0;
  return !s.working && !s.moving && !lost && !Dead(robot);
}

// Where the robots that do not move for others stand (or are going).
std::vector<Eigen::Vector2d> GroundTeam::StayingPut() const {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < na(); ++i) {
    if (!Movable(Assembler(i))) out.push_back(A(i).position);
  }
  for (int j = 0; j < nd(); ++j) {
    if (!Movable(Deliverer(j))) out.push_back(Spot(D(j)));
  }
  return out;
}

// The robots at rest that `way` (the last asker's drive, with this
// footprint: FootprintMeets) would run into move off it first, and off the ways of
// the robots they make way for: each to the nearest free spot on the lasting
// floor within 3 m that is clear of all those ways, by a planned, swept and
// timed step, the one furthest along the way first. One whose own step runs
// into others at rest asks them in turn (at most `depth` deep): so a robot
// that must leave a dead end gets out past a queue of robots waiting in a
// lane one robot wide. No robot of the chain, and none that moved for it
// already, is asked.
void GroundTeam::PushOff(const FloorPath& way, const WayFootprint& footprint, PushChain& chain, int depth) {
  const RobotId asker = chain.robots.back();
  std::vector<std::pair<double, RobotId>> in_the_way;  // how far along the way, who
  auto consider = [&](RobotId r) {
    if (!Movable(r) || std::find(chain.robots.begin(), chain.robots.end(), r) != chain.robots.end()) return;
    const Eigen::Vector2d at = Spot(io_->robot(r));
    if (FootprintMeets(way, footprint, at, FootprintRadius(r) + 0.01)) in_the_way.push_back({DistanceToWay(at, way).arc, r});
  };
  for (int i = 0; i < na(); ++i) consider(Assembler(i));
  for (int j = 0; j < nd(); ++j) consider(Deliverer(j));
  if (in_the_way.empty()) return;
  std::sort(in_the_way.begin(), in_the_way.end(), [](const auto& x, const auto& y) {
    return x.first > y.first || (x.first == y.first && Order(x.second) < Order(y.second));
  });
  chain.ways.push_back(way);
  chain.footprints.push_back(footprint);
  for (const auto& [arc, r] : in_the_way) {
    const RobotState& s = io_->robot(r);
    const Eigen::Vector2d from = Spot(s);
    if (std::find(chain.robots.begin(), chain.robots.end(), r) != chain.robots.end()) continue;  // moved already
    chain.robots.push_back(r);
    const auto off_every_way = [&, own = FootprintRadius(r)](const Eigen::Vector2d& q) {
      for (std::size_t k = 0; k < chain.ways.size(); ++k) {
        if (FootprintMeets(chain.ways[k], chain.footprints[k], q, own + 0.05)) return false;
      }
      return true;
    };
    loaded_planner_.SetParked(r.team == Team::kDelivery ? Everyone(-1, r.index) : Everyone(r.index, -1));
    std::optional<Eigen::Vector2d> spot = loaded_planner_.NearestFree(from, 3.0, Lasting(), &from, off_every_way);
    if (!spot) spot = SpotAsItIs(r, 3.0, off_every_way);  // a loaded robot's disc fits nowhere near
    // its own step, past the robots that stay put; those at rest on it go first
    const PartIndex load = r.team == Team::kDelivery ? s.carrying : -1;
    const Eigen::Vector2d extent = ExtentOf(load);
    std::optional<FloorPath> step;
    if (spot) {
      planner_.SetParked(StayingPut());
      step = load >= 0 ? planner_.PlanCarrying(from, s.heading, extent, *spot, 0.75 * PlannerSettings{}.cell)
                       : planner_.Plan(from, *spot, 0.75 * PlannerSettings{}.cell);
    }
    if (step && depth > 0) {
      PushOff(*step, {map_.robots.radius, extent, s.heading}, chain, depth - 1);
    }
    if (!step) continue;
    io_->Relay(asker, r, {Message::Kind::kMakeWay, asker.index, r.index, -1});  // and it answers by moving
    if (StepTo(r, *spot) && r.team == Team::kAssembly) Announce(r.index);  // where to find it now
  }
  chain.ways.pop_back();
  chain.footprints.pop_back();
}

// Whether `way`, driven with this footprint, runs into part u's floor
// shadow (u down): the body and the load swept along the way
// (FootprintMeets) against discs that cover the shadow. A part above the
// robots is in no way.
bool GroundTeam::WayMeetsPart(const FloorPath& way, const WayFootprint& footprint, PartIndex u) const {
  if (way.points.size() < 2 || !InTheWayOfRobots(part_bounds_[u])) return false;
  const models::FloorShadow& foot = part_shadows_[u];
  const Eigen::AlignedBox2d& box = foot.bounds();
  // discs of radius r on a grid of r·√2 cover every point of the shadow
  constexpr double kCover = 0.05;
  const double spacing = kCover * std::sqrt(2.0);
  Eigen::AlignedBox2d swept;
  for (const Eigen::Vector2d& q : way.points) swept.extend(q);
  if (models::BoxGap(swept, box).norm() > footprint.radius() + kCover) return false;
  for (double y = box.min().y(); y < box.max().y() + spacing; y += spacing) {
    for (double x = box.min().x(); x < box.max().x() + spacing; x += spacing) {
      const Eigen::Vector2d c(std::min(x, box.max().x()), std::min(y, box.max().y()));
      if (foot.Distance(c) <= kCover && FootprintMeets(way, footprint, c, kCover)) return true;
    }
  }
  return false;
}

std::vector<RobotId> GroundTeam::Robots() const {
  std::vector<RobotId> all;
  for (int i = 0; i < na(); ++i) all.push_back(Assembler(i));
  for (int j = 0; j < nd(); ++j) all.push_back(Deliverer(j));
  return all;
}

PartIndex GroundTeam::HeldBy(const RobotState& s) { return s.carrying >= 0 ? s.carrying : s.working_on; }

Traveller GroundTeam::Announced(RobotId o, const std::vector<Motion>& ahead) const {
  const RobotState& s = io_->robot(o);
  return TravellerOf(Spot(s), s.heading, ExtentOf(HeldBy(s)), ahead, io_->now());
}

bool GroundTeam::ClearToTakeUp(RobotId r, PartIndex part, RobotId* who) const {
  if (!physics_) return true;
  const RobotState& me = io_->robot(r);
  const Traveller holder = TravellerOf(me.position, me.heading, ExtentOf(part), {}, io_->now());
  for (RobotId o : Robots()) {
    if (o == r) continue;
    const std::vector<Motion> ahead = io_->MotionsAhead(o);
    if (TakingUpMeets(holder, Announced(o, ahead), io_->now(), map_.robots.radius, TimingOf(map_.robots))) {
      *who = o;
      return false;
    }
  }
  return true;
}

GroundTeam::HeldLoadsGuard::HeldLoadsGuard(const GroundTeam& team, FloorPlanner& planner, RobotId driver,
                                           const Eigen::Vector2d& from, PartIndex load, bool taking_up)
    : planner_(planner), before_(planner.parked_loads()) {
  std::vector<FloorPlanner::HeldLoad> loads;
  for (RobotId o : team.physics_ ? team.Robots() : std::vector<RobotId>{}) {
    const RobotState& s = team.io_->robot(o);
    if (!(o == driver) && HeldBy(s) >= 0) loads.push_back({Spot(s), s.heading, team.ExtentOf(HeldBy(s))});
  }
  planner_.SetParkedLoads(std::move(loads), from, team.io_->robot(driver).heading, team.ExtentOf(load), !taking_up);
}

std::optional<RobotId> GroundTeam::StandingWhere(PartIndex v) const {
  if (!InTheWayOfRobots(part_bounds_[v])) return std::nullopt;
  const models::FloorShadow& foot = part_shadows_[v];
  for (RobotId r : Robots()) {
    const RobotState& s = io_->robot(r);
    if (foot.Distance(s.position) < map_.robots.radius || foot.Distance(Spot(s)) < map_.robots.radius) return r;
  }
  return std::nullopt;
}

std::optional<double> GroundTeam::ClearToGo(RobotId r, const FloorPath& path, PartIndex load, Crossing* met) const {
  if (!physics_ || path.points.size() < 2) return 0.0;  // no floor modelled: drives meet nothing
  const double now = io_->now();
  const Timing timing = TimingOf(map_.robots);
  std::vector<std::vector<Motion>> ahead;
  std::vector<RobotId> others;
  for (RobotId o : Robots()) {
    if (o == r) continue;
    others.push_back(o);
    ahead.push_back(io_->MotionsAhead(o));
  }
  const std::vector<Motion> mine = io_->MotionsAhead(r);
  double start = now;
  for (const Motion& m : mine) start = std::max(start, m.end);
  const double heading = io_->robot(r).heading;
  const double duration = DriveDuration(path, heading, timing);
  const Eigen::Vector2d extent = ExtentOf(load);
  // the starts tried: soon after one another at first, then further apart;
  // none after every other robot has arrived (waiting longer changes nothing)
  double last_end = now;
  for (const std::vector<Motion>& a : ahead) {
    for (const Motion& m : a) last_end = std::max(last_end, m.end);
  }
  for (double wait = 0.0; wait <= kTrafficWait + 1e-9; wait = wait < 2.0 ? wait + kTrafficStep : 2.0 * wait) {
    const Motion next{path, start + wait, start + wait + duration, heading, load, extent};
    Traveller me = Announced(r, mine);
    me.motions.push_back(&next);
    bool clear = true;
    for (std::size_t k = 0; k < others.size() && clear; ++k) {
      if (const auto meeting = FirstMeeting(me, Announced(others[k], ahead[k]), now, map_.robots.radius, timing)) {
        clear = false;
        if (met != nullptr) *met = {others[k], *meeting};
      }
    }
    if (clear) return wait;
    if (start + wait > last_end) break;
  }
  return std::nullopt;
}

std::string GroundTeam::TrafficWhy(const std::optional<double>& wait, const Crossing& met) const {
  if (wait) return "waits for the robots on their way to pass";
  char where[96];
  std::snprintf(where, sizeof where, " (%s at (%.2f, %.2f))", met.where.loads ? "their loads" : "their bodies",
                met.where.at.x(), met.where.at.y());
  return "it would meet " + RobotName(met.who) + " on the way" + where;
}

// A robot (not assembly robot `placer`) whose way ahead, as it announced
// it, runs into part v once v is down (WayMeetsPart, with its load).
std::optional<RobotId> GroundTeam::DrivingThrough(PartIndex v, int placer) const {
  auto drives_through = [&](RobotId r) {
    const RobotState& s = io_->robot(r);
    if (Dead(r) || !(s.moving || s.stepping || s.working)) return false;
    const FloorPath way = WayAhead(io_->MotionsAhead(r), io_->now(), TimingOf(map_.robots));
    if (way.points.size() < 2) return false;
    const PartIndex load = HeldBy(s);
    const WayFootprint footprint{map_.robots.radius, ExtentOf(load), way.headings.empty() ? s.heading : way.headings.front()};
    return WayMeetsPart(way, footprint, v);
  };
  for (int k = 0; k < na(); ++k) {
    if (k != placer && drives_through(Assembler(k))) return Assembler(k);
  }
  for (int j = 0; j < nd(); ++j) {
    if (drives_through(Deliverer(j))) return Deliverer(j);
  }
  return std::nullopt;
}

// The floor extent of a load as a robot carries it (LoadExtent); none for no load (-1).
Eigen::Vector2d GroundTeam::ExtentOf(PartIndex load) const {
  return load >= 0 ? LoadExtent(bp_.type_of(load)) : Eigen::Vector2d::Zero();
}

// The radius of a robot's floor footprint: its body, and the load it carries.
double GroundTeam::FootprintRadius(RobotId r) const {
  const PartIndex load = r.team == Team::kDelivery ? io_->robot(r).carrying : -1;
  return EnclosingRadius(map_.robots.radius, ExtentOf(load));
}

// " (a0, d1)": the robots but `driver` and assembly robot `met` (-1: none)
// that `way` (with this footprint) runs into where they stand, or ""
// when none does.
std::string GroundTeam::InTheWay(const FloorPath& way, const WayFootprint& footprint, RobotId driver, int met) const {
  std::string names;
  auto consider = [&](RobotId r) {
    if (r == driver || (met >= 0 && r == Assembler(met)) || Dead(r)) return;
    if (FootprintMeets(way, footprint, Spot(io_->robot(r)), FootprintRadius(r) + 0.01)) {
      names += (names.empty() ? "" : ", ") + RobotName(r);
    }
  };
  for (int i = 0; i < na(); ++i) consider(Assembler(i));
  for (int j = 0; j < nd(); ++j) consider(Deliverer(j));
  return names.empty() ? "" : " (" + names + ")";
}

// The idle assembly robots (not at work, not lost, not `met`: the one the
// driver goes to meet) whose bodies the way, with this footprint, runs
// into, by index.
std::vector<int> GroundTeam::IdleOnTheWay(const FloorPath& way, const WayFootprint& footprint, RobotId driver,
                                          int met) const {
  std::vector<int> out;
  for (int i = 0; i < na(); ++i) {
    if (Assembler(i) == driver || i == met || !Movable(Assembler(i))) continue;
    if (FootprintMeets(way, footprint, A(i).position, map_.robots.radius + 0.01)) out.push_back(i);
  }
  return out;
}

// An assembly robot that cannot drive off because delivery robots wait
// around it, or are about to, asks them to make way: each one at rest
// within a meeting distance steps back, away from it, to where a loaded
// robot fits; each one driving there stops at such a spot instead.
void GroundTeam::MakeWay(int i) {
  const Eigen::Vector2d at = A(i).position;
  const double near = MeetDistance(true) + 0.1;
  for (int j = 0; j < nd(); ++j) {
    const Eigen::Vector2d where = Spot(D(j));
    if ((where - at).norm() >= near) continue;
    io_->Relay(Assembler(i), Deliverer(j), {Message::Kind::kMakeWay, i, j, -1});  // and it answers by moving
    std::vector<Eigen::Vector2d> others = Parked(-1, j);
    loaded_planner_.SetParked(others);
    // away from it; towards the depot from where it stands on top of it
    const Eigen::Vector2d toward = DirectionOr(where - at, DirectionOr(map_.depot - at, Eigen::Vector2d::UnitX()));
    const Eigen::Vector2d away = at + toward * (near + loaded_planner_.radius());
    const auto spot = loaded_planner_.NearestFree(away, 1.0, Lasting(), &where);  // never into a closing box
    if (spot) StepTo(Deliverer(j), *spot);
  }
}

// After a placement, an assembly robot that stands off the lasting floor
// (say, inside a box whose walls are still going up) drives back onto it,
// to the nearest such spot within 2 m by a planned path, so that a loaded
// delivery robot can always meet it and no later placement shuts it in
// (a step: planned, swept and timed like any drive).
void GroundTeam::StepBackOntoLastingFloor(int i) {
  const Eigen::Vector2d position = A(i).position;
  if (lasting_loaded_.empty() || loaded_planner_.InCells(lasting_loaded_, position)) return;
  ScopedTimer timed(times_.paths_s);
  // where it waits for its next part (lasting floor where a loaded robot
  // fits): driving as if loaded, clear of every robot, idle ones too, so
  // that two robots at work side by side can each leave; else, from where
  // a loaded robot does not fit, empty; else a spot that idle robots step
  // aside from (two robots never stand in one place). Delivery robots on
  // their way to it are not in the way: they meet it wherever it is.
  const std::vector<Eigen::Vector2d> everyone = Everyone(i, -1, i);
  loaded_planner_.SetParked(everyone);
  std::optional<FloorPath> out = loaded_planner_.Plan(position, position, 4.0, nullptr, &lasting_loaded_);
  if (!out) {
    planner_.SetParked(everyone);
    out = planner_.Plan(position, position, 4.0, nullptr, &lasting_loaded_);
  }
  if (!out) {
    // past the robots at rest, which move out of its way (a queue in a lane
    // one robot wide backs out: PushOff)
    planner_.SetParked(StayingPut());
    out = planner_.Plan(position, position, 4.0, nullptr, &lasting_loaded_);
    if (out) {
      StepAside(out->points.back(), planner_.radius(), i);
      PushChain chain;
      chain.robots.push_back(Assembler(i));
      PushOff(*out, {planner_.radius()}, chain, na() + nd());
    }
  }
  const bool went = out && StepTo(Assembler(i), out->points.back());
  if (went) Announce(i);
}

// A delivery robot that cannot get through backs off towards the depot, out
// of the way of the others, and tries again from there.
void GroundTeam::Retreat(int j, Step again) {
  DeliveryRobot& d = delivery_[j];
  const Eigen::Vector2d position = D(j).position;
  if ((position - map_.depot).norm() > 1.0) {
    std::string why;
    const auto back = PlanDrive(position, map_.depot, 1.0, -1, j, d.part, nullptr, &why);
    if (back && ClearToGo(Deliverer(j), *back, D(j).carrying) == 0.0 && io_->Drive(Deliverer(j), *back, kRetry)) {
      d.next = again == Step::kLoaded ? Step::kBackedOff : Step::kBackedOffEmpty;
      d.after_backing_off = again;
      return;
    }
  }
  // already by the depot: make room, moving to where a loaded robot fits
  loaded_planner_.SetParked(Everyone(-1, j));
  if (!loaded_planner_.Free(position)) {
    if (const auto spot = loaded_planner_.NearestFree(position, 3.0, Lasting(), &position)) StepTo(Deliverer(j), *spot);
  }
  d.next = again;
  io_->WakeAt(Deliverer(j), io_->now() + kRetry);
}

// how close a robot comes to another to talk and hand over: just outside its footprint
double GroundTeam::MeetDistance(bool loaded) const {
  return (loaded ? loaded_planner_ : planner_).radius() + map_.robots.radius + 0.1;
}

// Starts delivery robot j's drive; false when it cannot go (`blocked_d_` says why).
bool GroundTeam::StartDrive(int j, const Eigen::Vector2d& target, double within, PartIndex load, Step arrival, Step again) {
  std::string why;
  const auto path = PlanDrive(D(j).position, target, within, -1, j, load, nullptr, &why);
  Outcome drove;
  if (path) {
    // robots on their way across it pass first: it tries again once they have
    Crossing met;
    const std::optional<double> wait = ClearToGo(Deliverer(j), *path, load, &met);
    if (wait != 0.0) {
      blocked_d_[j] = TrafficWhy(wait, met);
      delivery_[j].next = again;
      io_->WakeAt(Deliverer(j), io_->now() + (wait ? *wait : kRetry));
      return true;
    }
    drove = io_->Drive(Deliverer(j), *path);
  }
  if (!path || !drove) {
    blocked_d_[j] = path ? "the world refused the drive: " + drove.why : why;
    if (arrival == Step::kAtAssembler) unreached_d_[j][delivery_[j].assembler] = blocked_d_[j];
    return false;
  }
  if (arrival == Step::kAtAssembler) unreached_d_[j].erase(delivery_[j].assembler);
  blocked_d_[j].clear();
  delivery_[j].next = arrival;
  return true;
}

void GroundTeam::DeliveryToDepot(int j) {
  if (!StartDrive(j, map_.depot, 0.5, -1, Step::kAtDepot, Step::kToDepot)) {
    delivery_[j].next = Step::kToDepot;
    io_->WakeAt(Deliverer(j), io_->now() + kRetry);
  }
}

// The turn in place (its spot twice) that brings `robot` to the lattice
// heading nearest its own at which it holds `part` clear of the walls and
// placed parts, as the engine checks when a part is loaded or taken (a load
// passes over robots); an empty path when it holds it so as it stands; none
// when no heading does there.
std::optional<FloorPath> GroundTeam::TurnToHold(RobotId robot, PartIndex part) {
  const RobotState& s = io_->robot(robot);
  const Eigen::Vector2d at = Spot(s);
  const Eigen::Vector2d load = LoadExtent(bp_.type_of(part));
  ScopedTimer timed(times_.paths_s);
  planner_.SetPlaced(placed_);
  planner_.SetParked({});
  if (planner_.FreeCarrying(at, s.heading, load)) return FloorPath{};
  std::optional<FloorPath> best;
  double smallest = M_PI;
  for (int k = 0; k < FloorPlanner::kHeadings; ++k) {
    const double turn = LoadTurn(s.heading, k * M_PI / FloorPlanner::kHeadings);
    if (std::abs(turn) < smallest && planner_.FreeCarrying(at, s.heading + turn, load)) {
      smallest = std::abs(turn);
      best = FloorPath{{at, at}, 0.0, {s.heading, s.heading + turn}};
    }
  }
  return best;
}

// The free spot nearest `near` (within `search`) where some lattice heading
// holds `part` clear of the walls and placed parts (TurnToHold's test).
std::optional<Eigen::Vector2d> GroundTeam::SpotToHold(const Eigen::Vector2d& near, double search, PartIndex part) {
  const Eigen::Vector2d load = LoadExtent(bp_.type_of(part));
  ScopedTimer timed(times_.paths_s);
  planner_.SetPlaced(placed_);
  planner_.SetParked({});
  return planner_.NearestFree(near, search, nullptr, nullptr,
                              [&](const Eigen::Vector2d& p) { return planner_.FreeCarryingAtSomeHeading(p, load); });
}

void GroundTeam::DeliveryAtDepot(int j) {
  DeliveryRobot& d = delivery_[j];
  if (physics_) {
    // it loads the part at a heading where the part, held, meets nothing
    // (nor the loads other robots hold there): it turns first, or goes
    // where near the depot some heading does
    const HeldLoadsGuard held_loads(*this, planner_, Deliverer(j), D(j).position, d.part, true);
    const std::optional<FloorPath> turn = TurnToHold(Deliverer(j), d.part);
    if (!turn || !turn->points.empty()) {
      d.next = Step::kAtDepot;
      if (turn) {
        Crossing met;
        if (const std::optional<double> clear = ClearToGo(Deliverer(j), *turn, -1, &met); clear != 0.0) {
          blocked_d_[j] = TrafficWhy(clear, met);
          return io_->WakeAt(Deliverer(j), io_->now() + (clear ? *clear : kRetry));
        }
        if (io_->Drive(Deliverer(j), *turn)) return;  // woken when it has turned
      }
      // (one within the drive's tolerance of where it stands is no other spot:
      // driving there would end where it is)
      const double within = 0.75 * PlannerSettings{}.cell;
      const auto spot = SpotToHold(map_.depot, 0.5 - PlannerSettings{}.cell, d.part);
      if (!spot || (*spot - D(j).position).norm() <= within ||
          !StartDrive(j, *spot, within, -1, Step::kAtDepot, Step::kAtDepot)) {
        blocked_d_[j] = "no spot by the depot where a heading holds " + bp_.part(d.part).id +
                        " clear of the walls, the placed parts and the loads other robots hold";
        io_->WakeAt(Deliverer(j), io_->now() + kRetry);
      }
      return;
    }
  }
  if ((D(j).position - map_.depot).norm() > 0.5 + 1e-9) {
    // sent off on a step: back first, nearer than a cell inside the depot's
    // reach (the planner's goal test is a cell's centre)
    if (!StartDrive(j, map_.depot, 0.5 - PlannerSettings{}.cell, -1, Step::kAtDepot, Step::kAtDepot)) {
      d.next = Step::kAtDepot;
      io_->WakeAt(Deliverer(j), io_->now() + kRetry);
    }
    return;
  }
  if (RobotId who; !ClearToTakeUp(Deliverer(j), d.part, &who)) {
    // held, the part would meet another robot's load: it waits for that one to go by
    blocked_d_[j] = "waits for " + RobotName(who) + "'s load to go by to take up " + bp_.part(d.part).id;
    d.next = Step::kAtDepot;
    return io_->WakeAt(Deliverer(j), io_->now() + kTrafficStep);
  }
  const Outcome loaded = io_->Load(Deliverer(j), d.part);
  if (!loaded) {
    blocked_d_[j] = "the world refused the load: " + loaded.why;
    if ((D(j).position - map_.depot).norm() > 0.5) return DeliveryToDepot(j);  // not there after all: again
    // there, and the part is not to be had (another robot has it on its
    // way, after this claim was released): it declines the job
    io_->Relay(Deliverer(j), Assembler(d.assembler), {Message::Kind::kDecline, j, d.assembler, d.part});
    d.part = -1;
    d.next = Step::kDecide;
    return io_->WakeAt(Deliverer(j), io_->now() + kRetry);
  }
  if (claims_[d.part].deliverer == j && claims_[d.part].state == ClaimRecord::State::kOffered) {
    claims_[d.part].state = ClaimRecord::State::kCarried;
  }
  d.next = Step::kLoaded;
}

void GroundTeam::DeliveryLoaded(int j) {
  DeliveryRobot& d = delivery_[j];
  const Eigen::Vector2d target = A(d.assembler).position;  // it answered our request: we know where
  if (!StartDrive(j, target, MeetDistance(true), d.part, Step::kHandOver, Step::kLoaded)) Retreat(j, Step::kLoaded);
}

void GroundTeam::DeliveryHandOver(int j) {
  DeliveryRobot& d = delivery_[j];
  if ((A(d.assembler).position - D(j).position).norm() > MeetDistance(true) + 1e-6) {
    // the assembly robot moved while we loaded: follow it
    d.next = Step::kLoaded;  // drive again, to where it is now
    return io_->WakeAt(Deliverer(j), io_->now());
  }
  if (A(d.assembler).stepping || D(j).stepping) {
    // one of the two is stepping out of another's way: hand over once it stands
    blocked_d_[j] = "waits for " + RobotName(A(d.assembler).stepping ? Assembler(d.assembler) : Deliverer(j)) + " to finish a step";
    d.next = Step::kLoaded;
    return io_->WakeAt(Deliverer(j), io_->now() + kRetry);
  }
  if (physics_) {
    // the assembly robot takes the part at its own heading: it turns to one
    // where the part, held, meets nothing
    const std::optional<FloorPath> turn = TurnToHold(Assembler(d.assembler), d.part);
    if (!turn || !turn->points.empty()) {
      if (A(d.assembler).working) {  // placing another part: it turns once done
        blocked_d_[j] = "waits for " + RobotName(Assembler(d.assembler)) + " to finish its work to take " + bp_.part(d.part).id;
        d.next = Step::kLoaded;
        return io_->WakeAt(Deliverer(j), io_->now() + kRetry);
      }
      const bool turning = turn && ClearToGo(Assembler(d.assembler), *turn, -1) == 0.0 && io_->Step(Assembler(d.assembler), *turn);
      const std::string taker = RobotName(Assembler(d.assembler));
      blocked_d_[j] = turning ? "waits for " + taker + " to turn to take " + bp_.part(d.part).id
                      : turn  ? "the world refused " + taker + "'s turn to take " + bp_.part(d.part).id
                              : taker + " cannot take " + bp_.part(d.part).id +
                                    " where it stands: no heading holds it clear of the walls and placed parts";
      if (!turning) {
        if (const auto spot = SpotToHold(A(d.assembler).position, 1.0, d.part)) StepTo(Assembler(d.assembler), *spot);
      }
      d.next = Step::kLoaded;
      return io_->WakeAt(Deliverer(j), io_->now() + kRetry);
    }
  }
  const Outcome given = io_->HandOver(Deliverer(j), Assembler(d.assembler));
  if (!given) {
    blocked_d_[j] = "the world refused the handover: " + given.why;
    d.next = Step::kLoaded;
    return io_->WakeAt(Deliverer(j), io_->now() + kRetry);
  }
  const PartIndex part = d.part;
  d.part = -1;
  io_->Send(Deliverer(j), Assembler(d.assembler), {Message::Kind::kHandOver, j, d.assembler, part});
  d.next = Step::kDecide;
  io_->WakeAt(Deliverer(j), io_->now());
}

// Algorithm 4 lines 10-12: place a held part once it may be placed.
void GroundTeam::TryPlace(int i) {
  AssemblyAgent& a = assembly_[i];
  if (A(i).working || dead_a_[i]) return;
  std::optional<PartIndex> v;
  if (a.held() > 0) {
    ScopedTimer timed(times_.ordering_s);
    v = a.NextToPlace([&](PartIndex p) { return mass_.Placeable(p); });  // re-checked on arrival
  }
  if (!v) return LeaveClosingFloor(i);
  const Eigen::Vector2d target = bp_.part(*v).position.head<2>();
  // stand where the part, once placed, will not be in the way of the robot
  const models::FloorShadow& foot = physics_ ? part_shadows_[*v] : kNoExtraObstacle;  // asked on a checked floor only
  const bool low = InTheWayOfRobots(part_bounds_[*v]);
  auto wait = [&](std::string why) {
    blocked_a_[i] = std::move(why);
    a.Receive(*v);  // keep it; try again soon, waiting where no placement shuts it in
    StepBackOntoLastingFloor(i);
    RetryLater(i);
  };
  const std::string& id = bp_.part(*v).id;
  const double body = map_.robots.radius + PlannerSettings{}.clearance;
  auto on_a_lost_robot = [&] {
    for (int k = 0; k < na(); ++k) {
      if (lost_a_[k] && foot.Distance(A(k).position) < map_.robots.radius) return true;
    }
    for (int j = 0; j < nd(); ++j) {
      if (lost_d_[j] && foot.Distance(D(j).position) < map_.robots.radius) return true;
    }
    return false;
  };
  auto on_a_robot_at_work = [&] {
    for (int k = 0; k < na(); ++k) {
      if (k != i && A(k).working && foot.Distance(A(k).position) < body) return true;
    }
    return false;
  };
  if (physics_ && low && on_a_robot_at_work()) return wait("placing " + id + " would put it where a robot at work stands");
  if (physics_ && low && on_a_lost_robot()) return wait("placing " + id + " would put it where a lost robot stands");
  if (physics_ && low && WouldShutIn(foot, i, false)) return wait("placing " + id + " would shut a robot at work in");
  if (physics_ && low && WouldShutOut(*v)) {
    SetAside(*v);
    return wait("placing " + id + " now would shut a placeable part out");
  }
  std::string why;
  const auto path = PlanDrive(A(i).position, target, map_.robots.reach, i, -1, *v, low ? &foot : nullptr, &why);
  if (!path) {
    MakeWay(i);
    return wait("no way to place " + bp_.part(*v).id + ": " + why);
  }
  if (physics_) {
    // nor work where a part another robot is putting down goes
    for (PartIndex u : PartsGoingDown(i)) {
      if (InTheWayOfRobots(part_bounds_[u]) && part_shadows_[u].Distance(path->points.back()) < body) {
        return wait("a part another robot is putting down goes where it would work");
      }
    }
  }
  if (physics_ && ShutInByWorkInProgress(path->points.back(), i)) {
    // a part another robot is putting down would close the way out behind
    // it: wait (idle robots are sent out before such a part goes down)
    return wait("a part another robot is putting down would shut it in where it would work");
  }
  // robots on their way across its drive to work pass first
  Crossing met;
  if (const std::optional<double> clear = ClearToGo(Assembler(i), *path, *v, &met); clear != 0.0) {
    blocked_a_[i] = TrafficWhy(clear, met);
    a.Receive(*v);
    return RetryAt(i, io_->now() + (clear ? *clear : kRetry));
  }
  const Outcome placing = io_->Place(Assembler(i), *v, *path);
  if (!placing) {
    MakeWay(i);
    return wait("the world refused to place " + bp_.part(*v).id + ": " + placing.why);
  }
  if (mass_.set_aside(*v)) {
    ScopedTimer timed(times_.ordering_s);
    mass_.TakeUp(*v);  // about to go down: no way through its place
    masses_changed_ = true;
  }
  blocked_a_[i].clear();
  Announce(i);  // where it works now
}

// A held part that may not go down now (it would cut the floor off from
// another part) is set aside: its place relays access again until its robot
// takes it up.
void GroundTeam::SetAside(PartIndex v) {
  if (mass_.status(v) != PartStatus::kClaimed || mass_.set_aside(v)) return;
  {
    ScopedTimer timed(times_.ordering_s);
    mass_.SetAside(v);
  }
  masses_changed_ = true;
}

void GroundTeam::AssemblyPlaced(int i) {
  const PartIndex v = A(i).working_on;
  // robots in its way, or that it would shut in, move first (with v not yet
  // down: the way out of a closing box is through v's place)
  if (physics_) {
    ClearFootprint(v, i);
    if (InTheWayOfRobots(part_bounds_[v])) {
      // the placer too: its spot, chosen when it set off, may have been cut
      // off since by parts put down on the way (it then places from elsewhere)
      if (const auto shut = WouldShutIn(part_shadows_[v], -1, true)) {
        // one did not get out: v waits (the floor rules never shut a robot in)
        io_->HoldOn(Assembler(i));
        assembly_[i].Receive(v);
        blocked_a_[i] = "putting " + bp_.part(v).id + " down would shut " + RobotName(*shut) + " in";
        RetryLater(i);
        return;
      }
    }
  }
  if (const auto under = physics_ ? StandingWhere(v) : std::nullopt) {
    // a robot that could not step out of its way stands where v goes: v waits
    io_->HoldOn(Assembler(i));
    assembly_[i].Receive(v);
    blocked_a_[i] = "waits for " + RobotName(*under) + " to leave where " + bp_.part(v).id + " goes";
    RetryLater(i);
    return;
  }
  if (const auto driving = physics_ ? DrivingThrough(v, i) : std::nullopt) {
    // a robot on its way drives where v goes: v waits until it has gone by
    io_->HoldOn(Assembler(i));
    assembly_[i].Receive(v);
    blocked_a_[i] = "waits for " + RobotName(*driving) + " to drive past where " + bp_.part(v).id + " goes";
    RetryLater(i);
    return;
  }
  if (const Outcome down = io_->PutDown(Assembler(i)); !down) {
    // a robot did not get out of its way: it holds the part and tries again
    assembly_[i].Receive(v);
    blocked_a_[i] = "the world refused to put " + bp_.part(v).id + " down: " + down.why;
    RetryLater(i);
    return;
  }
  {
    ScopedTimer timed(times_.ordering_s);
    mass_.Place(v);
  }
  masses_changed_ = true;
  placed_[v] = 1;
  claims_[v] = {};
  if (physics_) {
    planner_.SetPlaced(placed_);
    loaded_planner_.SetPlaced(placed_);
    CloseStandingRoundPart(v);
    StepBackOntoLastingFloor(i);
  }
  AfterPlacement(i, v);
  if (mass_.remaining() == 0) return;
  for (int k = 0; k < na(); ++k) TryPlace(k);
}

// Part v is down: the parts on the floor beside it where a robot no longer
// fits anywhere on their footprint (a hole between laid blocks narrower
// than a robot) are no standing place of the reachability graph from now on
// (DemandingMass::CloseStanding). A lane between laid blocks as wide as a
// robot stays one: a robot fits on the line between two rows' parts.
void GroundTeam::CloseStandingRoundPart(PartIndex v) {
  if (!InTheWayOfRobots(part_bounds_[v])) return;
  const models::FloorShadow& foot = part_shadows_[v];
  const double near = map_.robots.radius + PlannerSettings{}.clearance;
  const double step = 0.5 * PlannerSettings{}.cell;
  planner_.SetParked({});
  auto room_on = [&](const models::FloorShadow& shadow) {
    const Eigen::AlignedBox2d& box = shadow.bounds();
    for (double y = box.min().y(); y <= box.max().y() + 1e-9; y += step) {
      for (double x = box.min().x(); x <= box.max().x() + 1e-9; x += step) {
        if (shadow.Distance({x, y}) <= 1e-9 && planner_.Free({x, y})) return true;
      }
    }
    return false;
  };
  for (PartIndex w = 0; w < bp_.size(); ++w) {
    const Eigen::AlignedBox3d& wb = part_bounds_[w];
    if (placed_[w] || mass_.standing_closed(w) || bp_.Accessors(w).empty()) continue;
    if (wb.min().z() > kOnTheFloor || !InTheWayOfRobots(wb)) continue;
    const models::FloorShadow& wfoot = part_shadows_[w];
    if (foot.Distance(wfoot.bounds().center()) >= near + wfoot.bounds().diagonal().norm() || room_on(wfoot)) continue;
    ScopedTimer timed(times_.ordering_s);
    mass_.CloseStanding(w);
    masses_changed_ = true;
  }
}

// An assembly robot with nothing to place now that stands off the lasting
// floor (where a later placement may shut it in: a room behind a door, a
// box going up round it) keeps trying to get back onto it.
void GroundTeam::LeaveClosingFloor(int i) {
  if (!physics_ || lasting_loaded_.empty() || loaded_planner_.InCells(lasting_loaded_, A(i).position)) return;
  StepBackOntoLastingFloor(i);
  if (!loaded_planner_.InCells(lasting_loaded_, Spot(A(i)))) RetryLater(i);
}

// Assembly robot i tries again in a while (one wake pending at a time).
void GroundTeam::RetryLater(int i) { RetryAt(i, io_->now() + kRetry); }

void GroundTeam::RetryAt(int i, double t) {
  if (retry_at_[i] > io_->now()) return;
  retry_at_[i] = t;
  io_->WakeAt(Assembler(i), retry_at_[i]);
}

// The blueprint itself blocks every part (nothing claimed, nothing held,
// nothing at work): a deadlock of the rules, not of the floor.
void GroundTeam::CheckDeadlock() {
  if (mass_.claimed_count() > 0) return;
  for (int i = 0; i < na(); ++i) {
    if (A(i).working || assembly_[i].held() > 0) return;
  }
  std::vector<Blocker> blockers;
  {
    ScopedTimer timed(times_.ordering_s);
    blockers = mass_.FindDeadlock();
  }
  if (blockers.empty()) return;
  std::vector<std::string> reasons;
  for (const auto& b : blockers) reasons.push_back(DescribeBlocker(bp_, b));
  deadlocked_ = true;
  io_->Deadlock(std::move(reasons));
}

}  // namespace cobuild::controller
