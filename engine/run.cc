#include "engine/run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <queue>
#include <random>
#include <span>

#include "controller/agents.h"
#include "controller/demanding_mass.h"
#include "controller/hull_vertex_swap.h"
#include "controller/floor_planner.h"
#include "engine/drive_checker.h"
#include "engine/stability.h"
#include "models/error.h"
#include "models/geometry.h"
#include "models/json_writer.h"

namespace cobuild::engine {
namespace {

using controller::Message;
using controller::PartStatus;
using controller::FloorPath;
using controller::FloorPlanner;
using controller::LoadedRadius;
using models::PartIndex;
using Clock = std::chrono::steady_clock;

// For ConnectedCells: no part about to be placed (a box far off the floor).
const Eigen::AlignedBox2d kNoPart(Eigen::Vector2d(1e9, 1e9), Eigen::Vector2d(1e9, 1e9));

// The direction of v, or `otherwise` when v is (nearly) zero.
Eigen::Vector2d DirectionOr(const Eigen::Vector2d& v, const Eigen::Vector2d& otherwise) {
  return v.norm() > 1e-6 ? v.normalized() : otherwise;
}

// Wall time spent in a block, added to `total` (the run's shares).
class Timed {
 public:
  explicit Timed(double& total) : total_(total), start_(Clock::now()) {}
  ~Timed() { total_ += std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  double& total_;
  Clock::time_point start_;
};

enum class EventType { kDeliveryDecide, kDeliveryAtAssembler, kDeliveryToDepot, kDeliveryAtDepot, kDeliveryLoaded,
                       kDeliveryHandOver, kDeliveryBackedOff, kDeliveryBackedOffEmpty, kAssemblyRetry,
                       kAssemblyPlaced, kPartitionRound };

struct Event {
  double t;
  std::uint64_t seq;  // ties in time keep the order they were scheduled in
  EventType type;
  int robot;
  bool operator>(const Event& o) const { return t != o.t ? t > o.t : seq > o.seq; }
};

struct AssemblyRobot {
  controller::AssemblyAgent agent;
  Eigen::Vector2d position;
  bool busy{false};
  PartIndex placing{-1};
};

struct DeliveryRobot {
  controller::DeliveryAgent agent;
  Eigen::Vector2d position;
  bool moving{false};
  int assembler{-1};   // whom it serves now
  PartIndex part{-1};  // what it carries or fetches
  Eigen::Vector2d destination{Eigen::Vector2d::Zero()};
};

class Simulation {
 public:
  Simulation(const models::World& world, const RunOptions& options)
      : world_(world),
        bp_(*world.blueprint),
        options_(options),
        ordering_(options.ordering.value_or(world.controller.ordering)),
        mass_(bp_, {ordering_, world.controller.gamma}),
        structure_(world, StabilitySettings::FromWorld(world.physics)),
        planner_(world),
        loaded_planner_(world, {.radius = LoadedRadius(world)}),
        drive_checker_(world),
        rng_(options.seed.value_or(world.seed)) {
    report_.world = world.name;
    report_.world_source = world.source;
    report_.seed = options.seed.value_or(world.seed);
    report_.ordering = ordering_ == models::Ordering::kMass ? "mass" : "uniform";
    report_.assembly = options.assembly.value_or(world.robots.assembly);
    report_.delivery = options.delivery.value_or(world.robots.delivery);
    report_.parts = bp_.size();
    report_.physics = options.physics;
    report_.placed_by.assign(report_.assembly, 0);
    COBUILD_DEMAND(report_.assembly <= 32767 && report_.delivery <= 32767);  // LogEvent::robot
    placed_flags_.assign(bp_.size(), 0);
    if (options.log) report_.log.reserve(8 * static_cast<std::size_t>(bp_.size()) + 64);  // about 6 events a part: no regrowth
    report_.placements.reserve(static_cast<std::size_t>(bp_.size()));
    Deploy();
    if (options.physics) {
      // the floor that stays connected to the depot when everything is built
      std::vector<char> all(bp_.size(), 1);
      planner_.SetPlaced(all);
      loaded_planner_.SetPlaced(all);
      lasting_empty_ = planner_.ConnectedCells(world.depot, kNoPart);
      lasting_loaded_ = loaded_planner_.ConnectedCells(world.depot, kNoPart);
      planner_.SetPlaced(placed_flags_);
      loaded_planner_.SetPlaced(placed_flags_);
    }
  }

  RunReport Run() {
    const auto start = Clock::now();
    Schedule(0.0, EventType::kPartitionRound, -1);
    for (int j = 0; j < report_.delivery; ++j) Schedule(0.0, EventType::kDeliveryDecide, j);
    if (options_.timeline) RecordTimeline(0.0);
    while (!events_.empty() && !finished_) {
      const Event e = events_.top();
      events_.pop();
      now_ = e.t;
      ++report_.events;
      Handle(e);
      if (now_ - last_placement_t_ > options_.stall_limit_s && mass_.remaining() > 0) {
        report_.deadlock = true;
        report_.deadlock_blockers.push_back("stalled: no placement for " + std::to_string(options_.stall_limit_s) + " s");
        break;
      }
    }
    Finish();
    report_.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    return std::move(report_);
  }

 private:
  void Schedule(double t, EventType type, int robot) { events_.push({t, next_seq_++, type, robot}); }

  static_assert(sizeof(LogEvent) == 32, "the run log's events stay compact");
  void Log(LogKind kind, bool delivery, int robot, PartIndex part, const Eigen::Vector2d& p) {
    if (!options_.log) return;
    report_.log.push_back({now_, part, static_cast<std::int16_t>(robot), kind, delivery, p});
  }
  static std::string A(int i) { return "a" + std::to_string(i); }
  static std::string D(int j) { return "d" + std::to_string(j); }

  // A drive, as a violation names it ("d0 carrying b3 to a1"); spelt out
  // only then.
  enum class LegKind { kToAssembler, kToDepot, kBackingOff, kCarrying, kToPlace };
  struct Leg {
    LegKind kind;
    int robot;            // the driver: a delivery robot, or an assembly robot for kToPlace
    int assembler{-1};    // where it goes (kToAssembler, kCarrying)
    PartIndex part{-1};   // what it carries or places
  };
  std::string Describe(const Leg& leg) const {
    switch (leg.kind) {
      case LegKind::kToAssembler: return D(leg.robot) + " to " + A(leg.assembler);
      case LegKind::kToDepot: return D(leg.robot) + " to the depot";
      case LegKind::kBackingOff: return D(leg.robot) + " backing off";
      case LegKind::kCarrying: return D(leg.robot) + " carrying " + bp_.part(leg.part).id + " to " + A(leg.assembler);
      case LegKind::kToPlace: return A(leg.robot) + " to place " + bp_.part(leg.part).id;
    }
    return {};
  }

  void Violate(const std::string& kind, PartIndex part, const std::string& detail) {
    report_.violations.push_back({kind, part >= 0 ? bp_.part(part).id : "", now_, detail});
  }

  // Algorithm 1 line 1: assembly robots at random free poses in Q; delivery
  // robots parked in a row at the depot.
  void Deploy() {
    const double r = world_.robots.radius;
    std::uniform_real_distribution<double> ux(world_.site.min.x(), world_.site.max.x());
    std::uniform_real_distribution<double> uy(world_.site.min.y(), world_.site.max.y());
    std::vector<Eigen::Vector3d> poses;
    for (int i = 0; i < report_.assembly; ++i) {
      Eigen::Vector2d p(ux(rng_), uy(rng_));
      for (int tries = 0; tries < 1000 && !loaded_planner_.Free(p); ++tries) p = {ux(rng_), uy(rng_)};
      AssemblyRobot robot{controller::AssemblyAgent(i), p};
      assembly_.push_back(std::move(robot));
      poses.push_back({p.x(), p.y(), 0.0});
    }
    for (int j = 0; j < report_.delivery; ++j) {
      const Eigen::Vector2d p = world_.depot + Eigen::Vector2d(0.0, (j - 0.5 * (report_.delivery - 1)) * 3.0 * r);
      DeliveryRobot robot{controller::DeliveryAgent(j, report_.seed * 7919 + static_cast<std::uint64_t>(j)), p};
      robot.destination = p;
      delivery_.push_back(std::move(robot));
      // the team's roster: every assembly robot announced itself at deployment
      for (const auto& a : assembly_) delivery_[j].agent.Hear({Message::Kind::kHello, a.agent.id(), -1, -1, a.position});
      Log(LogKind::kDeploy, true, j, -1, p);
    }
    report_.messages += report_.assembly;  // the deployment hellos
    for (int i = 0; i < report_.assembly; ++i) Log(LogKind::kDeploy, false, i, -1, assembly_[i].position);
    // the partition space: parts sharing a floor location form one site
    std::vector<Eigen::Vector3d> points;
    for (PartIndex v = 0; v < bp_.size(); ++v) points.push_back(bp_.part(v).position);
    const bool planar = world_.controller.partition_space == models::PartitionSpace::kFloor;
    std::vector<controller::Site> sites = controller::MergeSites(points, std::vector<double>(bp_.size(), 0.0), planar);
    site_of_.assign(bp_.size(), -1);
    site_start_.assign(1, 0);
    for (std::size_t s = 0; s < sites.size(); ++s) {
      for (int v : sites[s].members) {
        site_of_[v] = static_cast<int>(s);
        site_parts_.push_back(v);
      }
      site_start_.push_back(static_cast<int>(site_parts_.size()));
    }
    site_count_ = sites.size();
    for (const auto& [site, mass] : SiteMasses()) sites[site].mass = mass;  // the first call: every site
    controller::PartitionSettings ps;
    ps.planar = planar;
    ps.comm_radius = world_.robots.comm_radius;
    partition_ = std::make_unique<controller::HullVertexSwap>(std::move(sites), poses, ps);
  }

  // A part's mass in the partition: φ relative to 2^ref_log2_ (a recent
  // largest φ, so that 2^-1000 scores do not all read 0 at once), and never 0
  // for a part with φ > 0 (its site must have an owner to be delivered). The
  // partition's choices do not depend on the scale (SPEC §5: ΔH's sign).
  // The parts of a site of the partition space.
  std::span<const int> SiteParts(int site) const {
    return {site_parts_.data() + site_start_[site], site_parts_.data() + site_start_[site + 1]};
  }

  double PartitionMass(PartIndex v) const { return PartitionMass(mass_.Mass(v).log2()); }
  double PartitionMass(double log2) const {  // of a part whose φ is 2^log2
    if (!std::isfinite(log2)) return 0.0;
    return std::max(std::exp2(log2 - ref_log2_), std::numeric_limits<double>::min());
  }

  // Σ PartitionMass over each site's parts, as (site, mass) for the sites
  // whose parts' φ changed since the last call (DemandingMass::TakeChanges);
  // every site, against a new reference, when every φ changed or a changed φ
  // left 2^±900 of the reference. The list stands until the next call.
  const std::vector<std::pair<int, double>>& SiteMasses() {
    Timed ordering(report_.ordering_s);
    bool all = false;
    const std::vector<PartIndex>& changed = mass_.TakeChanges(&all);
    for (PartIndex v : changed) {
      const double log2 = mass_.Mass(v).log2();
      if (std::isfinite(log2) && std::abs(log2 - ref_log2_) > 900.0) all = true;
    }
    std::vector<std::pair<int, double>>& out = site_masses_;
    out.clear();
    if (all) {
      std::vector<double>& log2 = scratch_log2_;  // every φ, read once
      log2.resize(static_cast<std::size_t>(bp_.size()));
      double top = -std::numeric_limits<double>::infinity();
      for (PartIndex v = 0; v < bp_.size(); ++v) top = std::max(top, log2[v] = mass_.Mass(v).log2());
      ref_log2_ = std::isfinite(top) ? top : 0.0;
      std::vector<double> sums(site_count_, 0.0);
      for (PartIndex v = 0; v < bp_.size(); ++v) sums[site_of_[v]] += PartitionMass(log2[v]);
      for (std::size_t site = 0; site < site_count_; ++site) out.emplace_back(static_cast<int>(site), sums[site]);
      return out;
    }
    std::vector<int>& sites = scratch_sites_;
    sites.clear();
    for (PartIndex v : changed) sites.push_back(site_of_[v]);
    std::sort(sites.begin(), sites.end());
    sites.erase(std::unique(sites.begin(), sites.end()), sites.end());
    for (int site : sites) {
      double sum = 0.0;
      for (int v : SiteParts(site)) sum += PartitionMass(v);
      out.emplace_back(site, sum);
    }
    return out;
  }

  // The robots standing in the way of a drive: delivery robots at rest, and
  // assembly robots at work (placing, or holding parts). An idle assembly
  // robot steps aside for a robot that needs to pass (README: congestion).
  std::vector<Eigen::Vector2d> Parked(int except_assembly, int except_delivery) const {
    std::vector<Eigen::Vector2d> out = AtWork(except_assembly);
    // a moving delivery robot has its destination reserved
    for (std::size_t j = 0; j < delivery_.size(); ++j) {
      if (static_cast<int>(j) == except_delivery) continue;
      out.push_back(delivery_[j].moving ? delivery_[j].destination : delivery_[j].position);
    }
    return out;
  }

  // The assembly robots at work (placing a part): they stay put. One that
  // holds a part it may not place yet waits, and steps aside like an idle one.
  std::vector<Eigen::Vector2d> AtWork(int except_assembly) const {
    std::vector<Eigen::Vector2d> out;
    for (std::size_t i = 0; i < assembly_.size(); ++i) {
      const AssemblyRobot& a = assembly_[i];
      if (static_cast<int>(i) != except_assembly && a.busy) out.push_back(a.position);
    }
    return out;
  }

  // the lasting floor of a loaded robot, once known (physics on)
  const std::vector<char>* Lasting() const { return lasting_loaded_.empty() ? nullptr : &lasting_loaded_; }

  // Every other robot, idle or not (where a moving one is going): the spots a
  // robot that steps aside must keep clear of. Delivery robots driving to
  // assembly robot `coming_to` are left out (they meet it wherever it is).
  std::vector<Eigen::Vector2d> Everyone(int except_assembly, int except_delivery, int coming_to = -1) const {
    std::vector<Eigen::Vector2d> out;
    for (std::size_t i = 0; i < assembly_.size(); ++i) {
      if (static_cast<int>(i) != except_assembly) out.push_back(assembly_[i].position);
    }
    for (std::size_t j = 0; j < delivery_.size(); ++j) {
      const DeliveryRobot& d = delivery_[j];
      if (static_cast<int>(j) == except_delivery || (coming_to >= 0 && d.moving && d.assembler == coming_to)) continue;
      out.push_back(d.moving ? d.destination : d.position);
    }
    return out;
  }

  // Plans a drive and checks it with sweeps: the time it takes and where the
  // robot ends up, or nothing when other robots stand in the way (the robot
  // waits and tries again: congestion is not a violation). When even an empty
  // floor has no way, the structure has shut the goal in: a violation, and the
  // robot is assumed to get there so that the run goes on and reports all.
  std::optional<std::pair<double, Eigen::Vector2d>> Drive(const Eigen::Vector2d& from, const Eigen::Vector2d& target,
                                                          double within, int except_assembly, int except_delivery,
                                                          PartIndex load, const Leg& leg,
                                                          const Eigen::AlignedBox2d* keep_clear = nullptr,
                                                          bool must_arrive = true) {
    std::vector<char> connected;
    const double speed = world_.robots.speed;
    if (!options_.physics) {
      const double d = (target - from).norm();
      if (d <= within) return std::pair{0.0, from};
      const Eigen::Vector2d end = target + (from - target) * (within / d);
      return std::pair{(end - from).norm() / speed, end};
    }
    Timed timed(report_.paths_s);
    FloorPlanner& planner = load >= 0 ? loaded_planner_ : planner_;
    std::vector<Eigen::Vector2d> parked = Parked(except_assembly, except_delivery);
    planner.SetParked(parked);
    // where to end up: preferably where the finished structure still leaves a
    // way to the depot (no later placement can shut a robot in there); else,
    // for a placement, where this part once placed does
    const std::vector<char>& lasting = load >= 0 ? lasting_loaded_ : lasting_empty_;
    std::optional<FloorPath> path = planner.Plan(from, target, within, keep_clear, &lasting);
    const std::vector<char>* goals = nullptr;
    if (!path && keep_clear != nullptr) {
      planner.SetParked({});
      connected = planner.ConnectedCells(world_.depot, *keep_clear);
      planner.SetParked(parked);
      goals = &connected;
      path = planner.Plan(from, target, within, keep_clear, goals);
    } else if (!path) {
      path = planner.Plan(from, target, within, keep_clear, nullptr);
    }
    if (!path && ClearTheWay(planner, from, target, within, keep_clear, goals, except_assembly, except_delivery)) {
      parked = Parked(except_assembly, except_delivery);  // where they stand now
      planner.SetParked(parked);
      path = planner.Plan(from, target, within, keep_clear, goals);
    }
    if (!path) {
      planner.SetParked({});
      const bool structure_blocks = !planner.Plan(from, target, within, keep_clear, goals).has_value();
      if (!structure_blocks || !must_arrive) return std::nullopt;
      Violate("unreachable", load, "no way for " + Describe(leg) + " even with no other robot on the floor");
      return std::pair{(target - from).norm() / speed, target};
    }
    Eigen::Vector3d load_extents = Eigen::Vector3d::Zero();
    if (load >= 0) load_extents = models::ShapeBounds(bp_.type_of(load).shape).sizes();
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    const int hit = drive_checker_.FirstCollidingSegment(placed_flags_, parked, *path, load_extents, &at);
    if (hit >= 0) {
      char where[96];
      std::snprintf(where, sizeof where, " hits something at (%.3f, %.3f, %.3f)", at.x(), at.y(), at.z());
      Violate("path_collision", load, Describe(leg) + ": segment " + std::to_string(hit) + " of " +
                                          std::to_string(path->points.size() - 1) + where);
    }
    StepAside(path->points.back(), planner.radius(), except_assembly);
    return std::pair{path->length / speed, path->points.back()};
  }

  // Whether placing a part with this footprint would cut an assembly robot at
  // work off from the depot. Idle robots and delivery robots are sent out of
  // the way instead (ClearFootprint).
  bool WouldTrapWorkingRobot(const Eigen::AlignedBox2d& foot, int placer) {
    Timed timed(report_.paths_s);
    planner_.SetParked({});
    const std::vector<char> before = planner_.ConnectedCells(world_.depot, kNoPart);
    const std::vector<char> after = planner_.ConnectedCells(world_.depot, foot);
    auto trapped = [&](const Eigen::Vector2d& p) { return planner_.InCells(before, p) && !planner_.InCells(after, p); };
    for (std::size_t k = 0; k < assembly_.size(); ++k) {
      if (static_cast<int>(k) != placer && assembly_[k].busy && trapped(assembly_[k].position)) return true;
    }
    return false;  // delivery robots are sent out of the way instead (ClearFootprint)
  }

  // Whether putting v down now would leave a placeable part nearby that a
  // robot with a load can drive to and place now with no way to it after.
  // The reachability graph says where a part can be reached from, not
  // whether a loaded robot fits there (a board's place between two laid
  // boards is too narrow for a robot carrying one): so v waits until that
  // part is placed.
  bool WouldShutOut(PartIndex v) {
    Timed timed(report_.paths_s);
    const double near = world_.robots.reach + 2.0 * loaded_planner_.radius() + 0.5;
    const Eigen::Vector2d at = bp_.part(v).position.head<2>();
    const Eigen::AlignedBox3d vb = part_bounds_[v];
    // the parts other robots are putting down now count as down (here only):
    // two placements that each leave a spot may together leave none
    const std::vector<PartIndex> going_down = PartsGoingDown(-1);
    for (PartIndex u : going_down) placed_flags_[u] = 1;
    const std::vector<char> before = FloorReachableNow();
    const std::vector<char> after =
        loaded_planner_.ConnectedCells(world_.depot, Eigen::AlignedBox2d(vb.min().head<2>(), vb.max().head<2>()));
    bool shut_out = false;
    for (PartIndex u = 0; u < bp_.size() && !shut_out; ++u) {
      if (u == v || placed_flags_[u] || (bp_.part(u).position.head<2>() - at).norm() > near) continue;
      bool placeable;
      {
        Timed ordering(report_.ordering_s);
        placeable = mass_.Placeable(u);
      }
      if (!placeable) continue;
      const Eigen::AlignedBox3d ub = part_bounds_[u];
      const Eigen::AlignedBox2d ufoot(ub.min().head<2>(), ub.max().head<2>());
      const Eigen::AlignedBox2d* keep = controller::InTheWayOfRobots(ub) ? &ufoot : nullptr;
      const Eigen::Vector2d target = bp_.part(u).position.head<2>();
      shut_out = loaded_planner_.AnyStandingSpot(before, target, world_.robots.reach, keep) &&
                 !loaded_planner_.AnyStandingSpot(after, target, world_.robots.reach, keep);
    }
    for (PartIndex u : going_down) placed_flags_[u] = 0;
    loaded_planner_.SetPlaced(placed_flags_);  // without the parts going down
    return shut_out;
  }

  // The parts the assembly robots other than `except` are putting down now.
  std::vector<PartIndex> PartsGoingDown(int except) const {
    std::vector<PartIndex> out;
    for (std::size_t k = 0; k < assembly_.size(); ++k) {
      const AssemblyRobot& other = assembly_[k];
      if (static_cast<int>(k) != except && other.busy && other.placing >= 0 && !placed_flags_[other.placing]) {
        out.push_back(other.placing);
      }
    }
    return out;
  }

  // Whether the parts the other assembly robots are putting down now, once
  // down, cut `spot` off from the depot (it is not cut off now). A robot must
  // not start work there: WouldTrapWorkingRobot let those placements go
  // ahead because it was idle, and idle robots are sent out first.
  bool ShutInByWorkInProgress(const Eigen::Vector2d& spot, int i) {
    std::vector<char> after = placed_flags_;
    bool any = false;
    for (PartIndex u : PartsGoingDown(i)) {
      if (!controller::InTheWayOfRobots(part_bounds_[u])) continue;  // above the robots
      after[u] = 1;
      any = true;
    }
    if (!any) return false;
    Timed timed(report_.paths_s);
    planner_.SetParked({});
    const bool now_out = planner_.Reachable(spot, world_.depot, 1.0);
    planner_.SetPlaced(after);
    const bool then_out = planner_.Reachable(spot, world_.depot, 1.0);
    planner_.SetPlaced(placed_flags_);
    return now_out && !then_out;
  }

  // Robots standing where part v goes (delivery robots at rest, idle assembly
  // robots) move out of its way before it is put down.
  void ClearFootprint(PartIndex v, int placer) {
    Timed timed(report_.paths_s);
    const Eigen::AlignedBox3d box = part_bounds_[v];
    const Eigen::AlignedBox2d foot(box.min().head<2>(), box.max().head<2>());
    if (!controller::InTheWayOfRobots(box)) return;  // above the robots
    const char was = placed_flags_[v];
    placed_flags_[v] = 1;
    auto in_the_way = [&](const Eigen::Vector2d& p) {
      return models::BoxDistance(foot, p) < loaded_planner_.radius() + 0.04;
    };
    auto move = [&](Eigen::Vector2d& position, int except_a, int except_d) {
      if (!in_the_way(position)) return;
      loaded_planner_.SetPlaced(placed_flags_);
      const std::vector<Eigen::Vector2d> others = Everyone(except_a, except_d);
      loaded_planner_.SetParked(others);
      auto free = loaded_planner_.NearestFree(position, 1.5, Lasting(), &position);
      if (!free) {
        const std::vector<char> reachable = FloorReachableNow();
        loaded_planner_.SetParked(others);
        free = loaded_planner_.NearestFree(position, 1.5, &reachable, &position);
      }
      if (free) {
        position = *free;
        Log(LogKind::kMove, except_d >= 0, except_d >= 0 ? except_d : except_a, -1, position);
      }
    };
    for (std::size_t k = 0; k < assembly_.size(); ++k) {
      if (static_cast<int>(k) == placer || assembly_[k].busy) continue;
      const Eigen::Vector2d before = assembly_[k].position;
      move(assembly_[k].position, static_cast<int>(k), -1);
      if (assembly_[k].position != before) Announce(static_cast<int>(k));  // where to find it now
    }
    // a delivery robot on its way stops short of the part instead
    for (std::size_t j = 0; j < delivery_.size(); ++j) {
      DeliveryRobot& d = delivery_[j];
      move(d.moving ? d.destination : d.position, -1, static_cast<int>(j));
    }
    // a robot the part would shut in (a door closing behind it) leaves first,
    // for the depot side (the drive out is not timed: README)
    planner_.SetParked({});
    planner_.SetPlaced(placed_flags_);
    auto evacuate = [&](Eigen::Vector2d& position, int except_a, int except_d) {
      if (planner_.Reachable(position, world_.depot, 1.0)) return;
      placed_flags_[v] = was;
      planner_.SetPlaced(placed_flags_);
      const auto out = planner_.Plan(position, world_.depot, 1.0);
      placed_flags_[v] = 1;
      planner_.SetPlaced(placed_flags_);
      if (!out) return;
      // a free spot there, clear of every other robot
      loaded_planner_.SetPlaced(placed_flags_);
      loaded_planner_.SetParked(Everyone(except_a, except_d));
      if (const auto spot = loaded_planner_.NearestFree(out->points.back(), 1.5, Lasting(), &out->points.back())) {
        position = *spot;
        Log(LogKind::kMove, except_d >= 0, except_d >= 0 ? except_d : except_a, -1, position);
      }
    };
    for (std::size_t k = 0; k < assembly_.size(); ++k) {
      if (static_cast<int>(k) != placer && !assembly_[k].busy) {
        const Eigen::Vector2d before = assembly_[k].position;
        evacuate(assembly_[k].position, static_cast<int>(k), -1);
        if (assembly_[k].position != before) Announce(static_cast<int>(k));
      }
    }
    for (std::size_t j = 0; j < delivery_.size(); ++j) {
      DeliveryRobot& d = delivery_[j];
      evacuate(d.moving ? d.destination : d.position, -1, static_cast<int>(j));
    }
    placed_flags_[v] = was;
  }

  // The floor a loaded robot can reach from the depot now (the placed parts
  // as they are, no robots): where a robot steps aside to when the lasting
  // floor has no room nearby, so that it never ends up behind a wall.
  std::vector<char> FloorReachableNow() {
    loaded_planner_.SetPlaced(placed_flags_);
    loaded_planner_.SetParked({});
    return loaded_planner_.ConnectedCells(world_.depot, kNoPart);
  }

  // An idle assembly robot standing where a robot is going moves to the
  // nearest free spot (it yields; the few centimetres take no modelled time).
  void StepAside(const Eigen::Vector2d& spot, double footprint, int except_assembly) {
    for (std::size_t i = 0; i < assembly_.size(); ++i) {
      AssemblyRobot& a = assembly_[i];
      if (static_cast<int>(i) == except_assembly || a.busy) continue;
      if ((a.position - spot).norm() >= footprint + world_.robots.radius + 0.04) continue;
      std::vector<Eigen::Vector2d> others = Everyone(static_cast<int>(i), -1);
      others.push_back(spot);
      loaded_planner_.SetParked(others);
      // clear of the arriving robot's footprint, and where it could take a load
      const Eigen::Vector2d away =
          spot + DirectionOr(a.position - spot, Eigen::Vector2d::UnitX()) * (footprint + world_.robots.radius + 0.05);
      auto free = loaded_planner_.NearestFree(away, 1.0, Lasting(), &a.position);
      if (!free) {
        const std::vector<char> reachable = FloorReachableNow();  // only when needed: it rebuilds the grid
        loaded_planner_.SetParked(others);
        free = loaded_planner_.NearestFree(away, 1.0, &reachable, &a.position);
      }
      if (free) {
        a.position = *free;
        Log(LogKind::kMove, false, static_cast<int>(i), -1, a.position);
        Announce(static_cast<int>(i));
      }
    }
  }

  // A drive blocked by robots only: when the way is free of delivery robots
  // (assembly robots at work stay where they are), the delivery robots at
  // rest on or beside that way are asked to step off it (one message each;
  // untimed, like every step aside). Whether any moved.
  bool ClearTheWay(FloorPlanner& planner, const Eigen::Vector2d& from, const Eigen::Vector2d& target, double within,
                   const Eigen::AlignedBox2d* keep_clear, const std::vector<char>* goals, int except_assembly,
                   int except_delivery) {
    planner.SetParked(AtWork(except_assembly));
    const std::optional<FloorPath> way = planner.Plan(from, target, within, keep_clear, goals);
    if (!way) return false;
    const double clearance = planner.radius() + loaded_planner_.radius() + 0.05;
    auto distance_to_way = [&](const Eigen::Vector2d& p) {
      double best = (p - way->points.front()).norm();
      for (std::size_t k = 1; k < way->points.size(); ++k) {
        const Eigen::Vector2d a = way->points[k - 1], ab = way->points[k] - a;
        const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        best = std::min(best, (p - (a + t * ab)).norm());
      }
      return best;
    };
    bool moved = false;
    for (std::size_t j = 0; j < delivery_.size(); ++j) {
      DeliveryRobot& d = delivery_[j];
      if (static_cast<int>(j) == except_delivery || d.moving || distance_to_way(d.position) >= clearance) continue;
      ++report_.messages;  // "make way"
      std::vector<Eigen::Vector2d> others = Everyone(-1, static_cast<int>(j));
      for (const auto& q : way->points) others.push_back(q);  // keep off the way itself
      loaded_planner_.SetParked(others);
      const auto spot = loaded_planner_.NearestFree(d.position, 2.0, Lasting(), &d.position);
      if (!spot || distance_to_way(*spot) < clearance) continue;
      d.position = *spot;
      Log(LogKind::kMove, true, static_cast<int>(j), d.part, d.position);
      moved = true;
    }
    return moved;
  }

  // An assembly robot that cannot drive off because delivery robots wait
  // around it, or are about to, asks them to make way: each one at rest
  // within a meeting distance steps back, away from it, to where a loaded
  // robot fits; each one driving there stops at such a spot instead.
  void MakeWay(int i) {
    const Eigen::Vector2d at = assembly_[i].position;
    const double near = MeetDistance(true) + 0.1;
    for (std::size_t j = 0; j < delivery_.size(); ++j) {
      DeliveryRobot& d = delivery_[j];
      Eigen::Vector2d& where = d.moving ? d.destination : d.position;
      if ((where - at).norm() >= near) continue;
      ++report_.messages;  // "make way", and it answers by moving
      std::vector<Eigen::Vector2d> others = Parked(-1, static_cast<int>(j));
      loaded_planner_.SetParked(others);
      // away from it; towards the depot from where it stands on top of it
      const Eigen::Vector2d toward = DirectionOr(where - at, DirectionOr(world_.depot - at, Eigen::Vector2d::UnitX()));
      const Eigen::Vector2d away = at + toward * (near + loaded_planner_.radius());
      const auto spot = loaded_planner_.NearestFree(away, 1.0, Lasting(), &where);  // never into a closing box
      if (!spot) continue;
      where = *spot;
      if (!d.moving) Log(LogKind::kMove, true, static_cast<int>(j), d.part, d.position);
    }
  }

  // An assembly robot's new position, relayed through the team to every
  // delivery robot (README: messages).
  void Announce(int i) {
    for (auto& d : delivery_) d.agent.Hear({Message::Kind::kHello, i, -1, -1, assembly_[i].position});
    report_.messages += static_cast<std::int64_t>(delivery_.size());
  }

  // After a placement, an assembly robot that stands off the lasting floor
  // (say, inside a box whose walls are still going up) drives back onto it,
  // to the nearest such spot within 2 m by a planned path, so that a loaded
  // delivery robot can always meet it and no later placement shuts it in
  // (the drive is not timed, as other steps aside: README).
  void StepBackOntoLastingFloor(int i) {
    AssemblyRobot& a = assembly_[i];
    if (lasting_loaded_.empty() || loaded_planner_.InCells(lasting_loaded_, a.position)) return;
    Timed timed(report_.paths_s);
    // where it waits for its next part (lasting floor where a loaded robot
    // fits): driving as if loaded, clear of every robot, idle ones too, so
    // that two robots at work side by side can each leave; else, from where
    // a loaded robot does not fit, empty; else a spot that idle robots step
    // aside from (two robots never stand in one place). Delivery robots on
    // their way to it are not in the way: they meet it wherever it is.
    const std::vector<Eigen::Vector2d> everyone = Everyone(i, -1, i);
    loaded_planner_.SetParked(everyone);
    std::optional<FloorPath> out = loaded_planner_.Plan(a.position, a.position, 4.0, nullptr, &lasting_loaded_);
    if (!out) {
      planner_.SetParked(everyone);
      out = planner_.Plan(a.position, a.position, 4.0, nullptr, &lasting_loaded_);
    }
    if (!out) {
      planner_.SetParked(Parked(i, -1));
      out = planner_.Plan(a.position, a.position, 4.0, nullptr, &lasting_loaded_);
      if (out) StepAside(out->points.back(), planner_.radius(), i);
    }
    if (out) {
      a.position = out->points.back();
      Log(LogKind::kMove, false, i, -1, a.position);
      Announce(i);
    }
  }

  static constexpr double kRetry = 2.0;  // s a blocked robot waits before it tries again

  // A delivery robot that cannot get through backs off towards the depot, out
  // of the way of the others, and tries again from there.
  void Retreat(int j, EventType again) {
    DeliveryRobot& d = delivery_[j];
    if ((d.position - world_.depot).norm() > 1.0) {
      const auto back = Drive(d.position, world_.depot, 1.0, -1, j, d.part, {LegKind::kBackingOff, j}, nullptr, false);
      if (back) {
        d.moving = true;
        d.destination = back->second;
        return Schedule(now_ + back->first + kRetry, again == EventType::kDeliveryLoaded ? EventType::kDeliveryBackedOff
                                                                                          : EventType::kDeliveryBackedOffEmpty,
                        j);
      }
    }
    // already by the depot: make room, moving to where a loaded robot fits
    loaded_planner_.SetParked(Everyone(-1, j));
    if (!loaded_planner_.Free(d.position)) {
      if (const auto spot = loaded_planner_.NearestFree(d.position, 3.0, Lasting(), &d.position)) {
        d.position = *spot;
        Log(LogKind::kMove, true, j, d.part, d.position);
      }
    }
    Schedule(now_ + kRetry, again, j);
  }

  void DeliveryBackedOff(int j, EventType again) {
    DeliveryRobot& d = Arrive(j);
    Log(LogKind::kMove, true, j, d.part, d.position);
    Handle({now_, 0, again, j});
  }

  void Handle(const Event& e) {
    switch (e.type) {
      case EventType::kDeliveryDecide: return DeliveryDecide(e.robot);
      case EventType::kDeliveryAtAssembler: return DeliveryAtAssembler(e.robot);
      case EventType::kDeliveryToDepot: return DeliveryToDepot(e.robot);
      case EventType::kDeliveryAtDepot: return DeliveryAtDepot(e.robot);
      case EventType::kDeliveryLoaded: return DeliveryLoaded(e.robot);
      case EventType::kDeliveryHandOver: return DeliveryHandOver(e.robot);
      case EventType::kDeliveryBackedOff: return DeliveryBackedOff(e.robot, EventType::kDeliveryLoaded);
      case EventType::kDeliveryBackedOffEmpty: return DeliveryBackedOff(e.robot, EventType::kDeliveryDecide);
      case EventType::kAssemblyRetry: return TryPlace(e.robot);
      case EventType::kAssemblyPlaced: return AssemblyPlaced(e.robot);
      case EventType::kPartitionRound: return PartitionRound();
    }
  }

  // how close a robot comes to another to talk and hand over: just outside its footprint
  double MeetDistance(bool loaded) const {
    return (loaded ? loaded_planner_ : planner_).radius() + world_.robots.radius + 0.1;
  }

  // Starts delivery robot j's drive; false when others block the way.
  bool StartDrive(int j, const Eigen::Vector2d& target, double within, PartIndex load, const Leg& leg,
                  EventType arrival) {
    DeliveryRobot& d = delivery_[j];
    const auto drive = Drive(d.position, target, within, -1, j, load, leg);
    if (!drive) return false;
    d.moving = true;
    d.destination = drive->second;
    Schedule(now_ + drive->first, arrival, j);
    return true;
  }

  // Delivery robot j is where it was going.
  DeliveryRobot& Arrive(int j) {
    DeliveryRobot& d = delivery_[j];
    d.moving = false;
    d.position = d.destination;
    return d;
  }

  // Algorithm 3 line 2: to a random assembly robot.
  void DeliveryDecide(int j) {
    DeliveryRobot& d = delivery_[j];
    const auto r = d.agent.ChooseAssembler();
    if (!r) return Schedule(now_ + 1.0, EventType::kDeliveryDecide, j);
    d.assembler = *r;
    const Eigen::Vector2d target = *d.agent.LastKnownPosition(*r);
    if (!StartDrive(j, target, MeetDistance(false), -1, {LegKind::kToAssembler, j, *r}, EventType::kDeliveryAtAssembler)) {
      Retreat(j, EventType::kDeliveryDecide);
    }
  }

  // Algorithm 3 line 3: ask for the highest-mass unclaimed part of its partition.
  void DeliveryAtAssembler(int j) {
    DeliveryRobot& d = Arrive(j);
    Log(LogKind::kMove, true, j, -1, d.position);
    AssemblyRobot& a = assembly_[d.assembler];
    if ((a.position - d.position).norm() > world_.robots.comm_radius) {
      // it moved away since we last heard from it: try again
      return Schedule(now_ + 0.5, EventType::kDeliveryDecide, j);
    }
    d.agent.Hear({Message::Kind::kHello, d.assembler, -1, -1, a.position});
    const Message request{Message::Kind::kRequestPart, j, d.assembler, -1, d.position};
    controller::PartitionView& view = view_;  // kept between requests: no allocations
    view.parts.clear();
    view.masses.clear();
    {
      Timed timed(report_.ordering_s);
      for (int s : partition_->sites_of(d.assembler)) {
        for (int v : SiteParts(s)) {
          if (mass_.status(v) != PartStatus::kUnplaced) continue;
          view.parts.push_back(v);
          view.masses.push_back(mass_.Mass(v));
        }
      }
    }
    const Message reply = a.agent.Answer(request, view);
    report_.messages += 2;
    if (reply.kind != Message::Kind::kOffer) {
      CheckDeadlock();
      if (finished_) return;
      return Retreat(j, EventType::kDeliveryDecide);  // wait by the depot, out of the way
    }
    {
      Timed timed(report_.ordering_s);
      mass_.Claim(reply.part);  // SPEC §6: nobody else may claim it
    }
    masses_changed_ = true;
    d.part = reply.part;
    Log(LogKind::kClaim, true, j, reply.part, d.position);
    DeliveryToDepot(j);
  }

  void DeliveryToDepot(int j) {
    if (!StartDrive(j, world_.depot, 0.5, -1, {LegKind::kToDepot, j}, EventType::kDeliveryAtDepot)) {
      Schedule(now_ + kRetry, EventType::kDeliveryToDepot, j);
    }
  }

  void DeliveryAtDepot(int j) {
    DeliveryRobot& d = Arrive(j);
    Log(LogKind::kLoad, true, j, d.part, d.position);
    Schedule(now_ + world_.robots.load_time, EventType::kDeliveryLoaded, j);
  }

  void DeliveryLoaded(int j) {
    DeliveryRobot& d = delivery_[j];
    const Eigen::Vector2d target = assembly_[d.assembler].position;  // it answered our request: we know where
    if (!StartDrive(j, target, MeetDistance(true), d.part, {LegKind::kCarrying, j, d.assembler, d.part},
                    EventType::kDeliveryHandOver)) {
      Retreat(j, EventType::kDeliveryLoaded);
    }
  }

  void DeliveryHandOver(int j) {
    DeliveryRobot& d = Arrive(j);
    AssemblyRobot& a = assembly_[d.assembler];
    if ((a.position - d.position).norm() > MeetDistance(true) + 1e-6) {
      // the assembly robot moved while we loaded: follow it
      return Schedule(now_, EventType::kDeliveryLoaded, j);  // drive again, to where it is now
    }
    Log(LogKind::kHandover, true, j, d.part, d.position);
    a.agent.Receive(d.part);
    ++report_.messages;
    d.part = -1;
    TryPlace(d.assembler);
    Schedule(now_, EventType::kDeliveryDecide, j);
  }

  // Algorithm 4 lines 10-12: place a held part once it may be placed.
  void TryPlace(int i) {
    AssemblyRobot& a = assembly_[i];
    if (a.busy || a.agent.held() == 0) return;
    std::optional<PartIndex> v;
    {
      Timed timed(report_.ordering_s);
      v = a.agent.NextToPlace([&](PartIndex p) { return mass_.Placeable(p); });  // re-checked on arrival
    }
    if (!v) return;
    const Eigen::Vector2d target = bp_.part(*v).position.head<2>();
    // stand where the part, once placed, will not be in the way of the robot
    const Eigen::AlignedBox3d box = part_bounds_[*v];
    const Eigen::AlignedBox2d foot(box.min().head<2>(), box.max().head<2>());
    if (options_.physics && controller::InTheWayOfRobots(box) && (WouldTrapWorkingRobot(foot, i) || WouldShutOut(*v))) {
      a.agent.Receive(*v);  // a robot at work would be shut in, or a part out: wait
      return Schedule(now_ + kRetry, EventType::kAssemblyRetry, i);
    }
    const auto drive = Drive(a.position, target, world_.robots.reach, i, -1, *v, {LegKind::kToPlace, i, -1, *v},
                             controller::InTheWayOfRobots(box) ? &foot : nullptr);
    if (!drive) {
      MakeWay(i);
      a.agent.Receive(*v);  // keep it; try again soon
      return Schedule(now_ + kRetry, EventType::kAssemblyRetry, i);
    }
    if (options_.physics && ShutInByWorkInProgress(drive->second, i)) {
      // a part another robot is putting down would close the way out behind
      // it: wait (idle robots are sent out before such a part goes down)
      a.agent.Receive(*v);
      return Schedule(now_ + kRetry, EventType::kAssemblyRetry, i);
    }
    a.busy = true;
    a.placing = *v;
    a.position = drive->second;
    Announce(i);  // where it works now
    Schedule(now_ + drive->first + world_.robots.place_time, EventType::kAssemblyPlaced, i);
  }

  void AssemblyPlaced(int i) {
    AssemblyRobot& a = assembly_[i];
    const PartIndex v = a.placing;
    a.busy = false;
    a.placing = -1;
    // the rules, checked independently of the controller that should obey them
    for (PartIndex u : bp_.GpParents(v)) {
      if (!placed_flags_[u]) Violate("order_gp", v, "placed before its Gp parent " + bp_.part(u).id);
    }
    {
      Timed timed(report_.ordering_s);
      mass_.Place(v);
    }
    masses_changed_ = true;
    // robots in its way, or that it would shut in, move first (with v not yet
    // down: the way out of a closing box is through v's place)
    if (options_.physics) ClearFootprint(v, i);
    placed_flags_[v] = 1;
    last_placement_t_ = now_;
    for (PartIndex u : bp_.Accessors(v)) {
      if (mass_.status(u) != PartStatus::kPlaced && mass_.dist(u) == controller::kUnreachable) {
        Violate("shut_in", v, "placing it left " + bp_.part(u).id + " with no access chain to an entry");
      }
    }
    if (options_.physics) {
      Timed timed(report_.physics_s);
      const CheckResult r = structure_.Place(v);
      if (!r.stable) Violate("unstable", v, r.Describe(bp_));
      planner_.SetPlaced(placed_flags_);
      loaded_planner_.SetPlaced(placed_flags_);
    }
    Log(LogKind::kPlace, false, i, v, a.position);
    if (options_.physics) StepBackOntoLastingFloor(i);
    report_.placements.push_back({now_, bp_.part(v).id, i});
    ++report_.placed_by[i];
    ++report_.placed;
    ++report_.messages;  // "placed v" to its neighbours (Alg. 4 line 12)
    for (auto& d : delivery_) {
      if ((d.position - a.position).norm() <= world_.robots.comm_radius) {
        d.agent.Hear({Message::Kind::kPlaced, i, -1, v, a.position});
      }
    }
    if (options_.timeline) RecordTimeline(now_);
    if (mass_.remaining() == 0) {
      finished_ = true;
      return;
    }
    for (std::size_t k = 0; k < assembly_.size(); ++k) TryPlace(static_cast<int>(k));
  }

  // the partition keeps rebalancing as the masses change (paper III)
  void PartitionRound() {
    if (mass_.remaining() > 0) Schedule(now_ + options_.partition_period_s, EventType::kPartitionRound, -1);
    if (!masses_changed_ && partition_->converged()) return;  // nothing new to balance
    masses_changed_ = false;
    const std::vector<std::pair<int, double>>& changes = SiteMasses();  // ordering's share
    Timed timed(report_.partition_s);
    for (const auto& [site, mass] : changes) {
      if (mass != partition_->sites()[site].mass) partition_->SetSiteMass(site, mass);
    }
    const auto before = PartitionMessages();
    for (int k = 0; k < options_.partition_steps && !partition_->converged(); ++k) partition_->Step();
    report_.messages += PartitionMessages() - before;
  }

  std::int64_t PartitionMessages() const {
    std::int64_t m = 0;
    for (int r = 0; r < partition_->robots(); ++r) m += partition_->messages_sent(r);
    return m;
  }

  void CheckDeadlock() {
    if (mass_.claimed_count() > 0) return;
    for (const auto& a : assembly_) {
      if (a.busy || a.agent.held() > 0) return;
    }
    std::vector<controller::Blocker> blockers;
    {
      Timed timed(report_.ordering_s);
      blockers = mass_.FindDeadlock();
    }
    if (blockers.empty()) return;
    report_.deadlock = true;
    for (const auto& b : blockers) report_.deadlock_blockers.push_back(controller::DescribeBlocker(bp_, b));
    finished_ = true;
  }

  void RecordTimeline(double t) {
    Timed timed(report_.ordering_s);
    TimelineRow row;
    row.t = t;
    row.placed = report_.placed;
    row.availability = mass_.PositiveMassCount();
    int holding = 0;
    for (int i = 0; i < report_.assembly; ++i) {
      double m = 0.0;
      bool has = false;
      for (int s : partition_->sites_of(i)) {
        for (int v : SiteParts(s)) {
          const auto phi = mass_.Mass(v);
          if (phi.is_positive()) has = true;
          m += phi.ToDouble();
        }
      }
      holding += has;
      row.robot_mass.push_back(m);
    }
    row.throughput = std::min(holding, report_.delivery);
    report_.timeline.push_back(std::move(row));
  }

  void Finish() {
    report_.makespan_s = last_placement_t_;
    report_.complete = mass_.remaining() == 0;
    if (options_.physics && report_.placed > 0) {
      Timed timed(report_.physics_s);
      const CheckResult r = structure_.CheckAll();  // one full dynamic check of the whole structure
      if (!r.stable) Violate("final_unstable", -1, r.Describe(bp_));
    }
    if (!report_.complete && !report_.deadlock) {
      report_.deadlock = true;
      report_.deadlock_blockers.push_back("the run ended with " + std::to_string(mass_.remaining()) + " parts left");
    }
  }

  const models::World& world_;
  const models::Blueprint& bp_;
  RunOptions options_;
  models::Ordering ordering_;
  controller::DemandingMass mass_;
  Structure structure_;
  FloorPlanner planner_;         // for robots without a load
  FloorPlanner loaded_planner_;  // for robots carrying a part (the widest load)
  DriveChecker drive_checker_;   // the sweeps of every drive
  std::mt19937_64 rng_;
  std::unique_ptr<controller::HullVertexSwap> partition_;
  std::vector<int> site_of_;
  std::size_t site_count_{0};
  controller::PartitionView view_;  // DeliveryAtAssembler: the assembler's parts
  std::vector<int> site_start_, site_parts_;  // the parts of site s: site_parts_[site_start_[s] .. site_start_[s + 1])
  std::vector<int> scratch_sites_;           // SiteMasses: the sites whose parts changed
  std::vector<std::pair<int, double>> site_masses_;  // what SiteMasses returned last
  double ref_log2_{0.0};  // the scale of the partition's masses (PartitionMass)
  std::vector<double> scratch_log2_;  // SiteMasses: every part's log2 φ
  std::vector<AssemblyRobot> assembly_;
  std::vector<DeliveryRobot> delivery_;
  std::vector<char> placed_flags_;
  std::vector<Eigen::AlignedBox3d> part_bounds_{models::PartBounds(bp_)};
  std::vector<char> lasting_empty_, lasting_loaded_;  // floor cells connected to the depot when all is built
  std::priority_queue<Event, std::vector<Event>, std::greater<>> events_;
  std::uint64_t next_seq_{0};
  double now_{0.0};
  double last_placement_t_{0.0};
  bool finished_{false};
  bool masses_changed_{true};  // since the last partition round
  RunReport report_;
};

}  // namespace

RunReport RunConstruction(const models::World& world, const RunOptions& options) {
  Simulation simulation(world, options);
  return simulation.Run();
}

std::string RunReportJson(const RunReport& r) {
  models::JsonWriter json;
  json.BeginObject();
  json.Key("world").String(r.world);
  json.Key("seed").Integer(static_cast<std::int64_t>(r.seed));
  json.Key("ordering").String(r.ordering);
  json.Key("assembly").Integer(r.assembly);
  json.Key("delivery").Integer(r.delivery);
  json.Key("parts").Integer(r.parts);
  json.Key("placed").Integer(r.placed);
  json.Key("complete").Bool(r.complete);
  json.Key("deadlock").Bool(r.deadlock);
  json.Key("deadlock_blockers").BeginArray();
  for (const auto& b : r.deadlock_blockers) json.String(b);
  json.EndArray();
  json.Key("violations").BeginArray();
  for (const auto& v : r.violations) {
    json.BeginObject().Key("kind").String(v.kind).Key("part").String(v.part).Key("t").Number(v.t);
    json.Key("detail").String(v.detail).EndObject();
  }
  json.EndArray();
  json.Key("placements").BeginArray();
  for (const auto& p : r.placements) {
    json.BeginObject().Key("t").Number(p.t).Key("part").String(p.part).Key("robot").Integer(p.robot).EndObject();
  }
  json.EndArray();
  json.Key("makespan_s").Number(r.makespan_s);
  json.Key("placed_by").BeginObject();
  for (std::size_t i = 0; i < r.placed_by.size(); ++i) json.Key("a" + std::to_string(i)).Integer(r.placed_by[i]);
  json.EndObject();
  json.Key("messages").Integer(r.messages);
  json.Key("physics").Bool(r.physics);
  json.Key("events").Integer(r.events);
  json.Key("wall_s").Number(r.wall_s);
  json.Key("wall_shares_s").BeginObject();
  json.Key("physics").Number(r.physics_s).Key("paths").Number(r.paths_s);
  json.Key("ordering").Number(r.ordering_s).Key("partitioning").Number(r.partition_s);
  json.EndObject();
  json.EndObject();
  return json.str() + "\n";
}

std::string RunSummary(const RunReport& r) {
  char buf[512];
  std::string by;
  for (std::size_t i = 0; i < r.placed_by.size(); ++i) by += (i ? "/" : "") + std::to_string(r.placed_by[i]);
  std::snprintf(buf, sizeof buf,
                "%s: %s %d/%d parts in %.1f s simulated (%d assembly, %d delivery, seed %llu, %s ordering%s), "
                "%zu violations, placed per robot %s, %lld messages, wall %.2f s",
                r.world.c_str(), r.complete ? "complete" : (r.deadlock ? "DEADLOCK" : "incomplete"), r.placed, r.parts,
                r.makespan_s, r.assembly, r.delivery, static_cast<unsigned long long>(r.seed), r.ordering.c_str(),
                r.physics ? "" : ", physics off", r.violations.size(), by.c_str(), static_cast<long long>(r.messages),
                r.wall_s);
  return buf;
}

std::string TimelineCsv(const RunReport& r) {
  std::string out = "t,placed,availability,throughput";
  for (int i = 0; i < r.assembly; ++i) out += ",mass_a" + std::to_string(i);
  out += "\n";
  char buf[64];
  for (const auto& row : r.timeline) {
    std::snprintf(buf, sizeof buf, "%.3f,%d,%d,%d", row.t, row.placed, row.availability, row.throughput);
    out += buf;
    for (double m : row.robot_mass) {
      std::snprintf(buf, sizeof buf, ",%.6g", m);
      out += buf;
    }
    out += "\n";
  }
  return out;
}

namespace {
constexpr const char* kLogWords[] = {"deploy", "move", "claim", "load", "handover", "place"};
}  // namespace

const char* LogKindName(LogKind kind) { return kLogWords[static_cast<int>(kind)]; }

std::optional<LogKind> ParseLogKind(std::string_view word) {
  for (int k = 0; k < static_cast<int>(std::size(kLogWords)); ++k) {
    if (word == kLogWords[k]) return static_cast<LogKind>(k);
  }
  return std::nullopt;
}

std::string RunLogCsv(const RunReport& r, const models::Blueprint& blueprint) {
  std::string out = "# world: " + r.world_source + "\nt,event,robot,part,x,y\n";
  char buf[200];
  for (const auto& e : r.log) {
    std::snprintf(buf, sizeof buf, "%.3f,%s,%c%d,%s,%.4f,%.4f\n", e.t, LogKindName(e.kind), e.delivery ? 'd' : 'a',
                  e.robot, e.part >= 0 ? blueprint.part(e.part).id.c_str() : "", e.position.x(), e.position.y());
    out += buf;
  }
  return out;
}

}  // namespace cobuild::engine
