#pragma once
// A team of ground robots on the floor, as the controllers of this library
// run it: delivery robots fetch a part from the depot and hand it to an
// assembly robot, which places it once it may (Algorithm 4's queue, the
// demanding mass's placeability), and the floor rules keep the team moving
// (step aside, make way, back off, never shut a robot in or a part out).
// What a controller adds is how work is handed out: the paper's team
// (controller/paper/team.h: hull vertex swap partitions and requests) or
// the centralized scheduler (controller/centralized/scheduler.h).
//
// Every robot decides from what RobotWorld lets it perceive: its own pose
// and load, the placed parts, and where the other robots stand and are
// driving to (README "What robots perceive").

#include <Eigen/Geometry>
#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "controller/controller.h"
#include "controller/demanding_mass.h"
#include "controller/floor_planner.h"
#include "controller/paper/agents.h"

namespace cobuild::controller {

/// Adds the wall time spent in a block to `total` (a run's shares).
class ScopedTimer {
 public:
  explicit ScopedTimer(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

class GroundTeam : public Controller {
 public:
  explicit GroundTeam(const models::World& map);

  void Start(RobotWorld& io) override;
  void Woken(RobotId robot, Wake why, RobotWorld& io) override;
  void Hear(RobotId to, const Message& m, RobotWorld& io) override;
  void Tick(RobotWorld& io) override;
  void Lost(RobotId robot, RobotWorld& io) override;
  std::vector<RobotStatus> Stuck(const RobotWorld& io) const override;
  TeamTimes times() const override { return times_; }

 protected:
  static constexpr double kRetry = 2.0;  ///< s a blocked robot waits before it tries again
  static constexpr double kTrafficStep = 0.5;  ///< s between the first starts ClearToGo tries (then twice as far each)
  static constexpr double kTrafficWait = 16.0;  ///< s at most a robot waits for others to pass before it sets off
  // What a delivery robot does when it is woken next (Algorithm 3's steps).
  // kAwaitReply: it asked an assembly robot for a part and waits for the
  // answer (until reply_deadline: the controller's tick gives up then)
  enum class Step { kDecide, kAtAssembler, kToDepot, kAtDepot, kLoaded, kHandOver, kBackedOff, kBackedOffEmpty, kAwaitReply };

  struct DeliveryRobot {
    Step next{Step::kDecide};
    Step after_backing_off{Step::kDecide};  // kBackedOff*: what it tries again
    int assembler{-1};   // whom it serves now
    PartIndex part{-1};  // what it carries or fetches
    double reply_deadline{0.0};  // kAwaitReply: when it stops waiting
  };

  // A claim as the two robots that made it know it: the assembly robot that
  // offered the part, the delivery robot it is for, since when, and how far
  // it got. Released (the part offered again) when the delivery robot
  // declines it, when either robot is taken for lost, or when the part has
  // not come after claim_timeout_.
  struct ClaimRecord {
    enum class State : std::uint8_t { kNone, kOffered, kCarried, kHanded };
    State state{State::kNone};
    int assembler{-1}, deliverer{-1};
    double since{0.0};
  };

  // ---- what a controller adds
  /// At the start, after the robots are set up (before the first wakes).
  virtual void SetUp() {}
  /// A TickAt the controller asked for.
  virtual void OnTick() {}
  /// A free delivery robot j chooses its next job.
  virtual void DeliveryDecide(int j) = 0;
  /// Delivery robot j arrived at the assembly robot it drove to (kAtAssembler).
  virtual void DeliveryAtAssembler(int j) { DeliveryDecide(j); }
  /// A message the team does not handle itself.
  virtual void OnMessage(RobotId /*to*/, const Message& /*m*/) {}
  /// Assembly robot i stands somewhere new: tell whoever needs to know.
  virtual void Announce(int /*i*/) {}
  /// Part v is down, placed by assembly robot i.
  virtual void AfterPlacement(int /*i*/, PartIndex /*v*/) {}
  /// The team takes `robot` for lost (the radio's notice), after the claims
  /// it was part of are settled: hand its work on.
  virtual void OnRobotLost(RobotId /*robot*/) {}
  /// Another assembly robot for delivery robot j, whose part's assembly robot
  /// is lost; -1 when it knows of none. By default the one not taken for
  /// lost nearest where the part goes.
  virtual int Redirect(int j);

  // ---- the team's moves, for the controllers
  const RobotState& A(int i) const { return io_->robot(Assembler(i)); }
  const RobotState& D(int j) const { return io_->robot(Deliverer(j)); }
  int na() const { return static_cast<int>(assembly_.size()); }
  int nd() const { return static_cast<int>(delivery_.size()); }
  // where a robot is, or where it is going when it is on its way
  static const Eigen::Vector2d& Spot(const RobotState& s) { return s.moving ? s.destination : s.position; }
  // how close a robot comes to another to talk and hand over: just outside its footprint
  double MeetDistance(bool loaded) const;
  // Starts delivery robot j's drive (then `arrival` is its next step), or
  // has it wait for robots on their way across it to pass (then it tries
  // `again`); false when it cannot go (`blocked_d_` says why).
  bool StartDrive(int j, const Eigen::Vector2d& target, double within, PartIndex load, Step arrival, Step again);
  void Retreat(int j, Step again);
  void DeliveryToDepot(int j);
  void CheckDeadlock();
  // the claims (README "Faults")
  void RecordClaim(PartIndex v, int assembler, int deliverer);
  void ReleaseClaim(PartIndex v);
  void ReviewClaims();
  bool Dead(RobotId r) const { return (r.team == Team::kAssembly ? dead_a_ : dead_d_)[r.index] != 0; }

  const models::World& map_;
  const models::Blueprint& bp_;
  RobotWorld* io_{nullptr};
  bool physics_{true};
  DemandingMass mass_;
  std::vector<AssemblyAgent> assembly_;
  std::vector<DeliveryRobot> delivery_;
  std::vector<std::string> blocked_a_, blocked_d_;  // why each robot could not go on, last time it tried
  // by delivery robot: the assembly robots it last failed to drive to, and why
  std::vector<std::map<int, std::string>> unreached_d_;
  bool masses_changed_{true};  // since the last tick
  bool deadlocked_{false};
  TeamTimes times_;
  std::vector<ClaimRecord> claims_;  // by part
  std::vector<PartIndex> open_claims_;  // offered or carried, not handed over yet
  std::int64_t released_claims_{0};
  double claim_timeout_{0.0};  // s: four delivery round trips, at least 120 s
  std::vector<char> dead_a_, dead_d_;  // robots whose own decisions ended (lost)
  std::vector<char> lost_a_, lost_d_;  // robots the team takes for lost (the radio's notice)

 private:
  std::vector<Eigen::Vector2d> Parked(int except_assembly, int except_delivery) const;
  std::vector<Eigen::Vector2d> AtWork(int except_assembly) const;
  const std::vector<char>* Lasting() const { return lasting_loaded_.empty() ? nullptr : &lasting_loaded_; }
  std::vector<Eigen::Vector2d> Everyone(int except_assembly, int except_delivery, int coming_to = -1) const;
  bool StepTo(RobotId robot, const Eigen::Vector2d& to);
  bool StepWithin(RobotId robot, const Eigen::Vector2d& to, double within, const std::vector<char>* goals);
  std::optional<FloorPath> PlanDrive(const Eigen::Vector2d& from, const Eigen::Vector2d& target, double within,
                                     int except_assembly, int except_delivery, PartIndex load,
                                     const models::FloorShadow* keep_clear, std::string* why);
  std::optional<RobotId> WouldShutIn(const models::FloorShadow& foot, int placer, bool idle_too);
  bool WouldShutOut(PartIndex v);
  std::optional<FloorPath> TurnToHold(RobotId robot, PartIndex part);
  std::optional<Eigen::Vector2d> SpotToHold(const Eigen::Vector2d& near, double search, PartIndex part);
  bool ShutOutOnceItsParentsAreDown(PartIndex u, PartIndex v);
  bool LosesEverySpot(PartIndex u, PartIndex v, const std::vector<char>* after, bool disc_before);
  const models::FloorShadow* KeepClearOf(PartIndex u) const;
  bool CarriedThere(PartIndex u, const models::FloorShadow* keep, PartIndex also);
  std::vector<PartIndex> PartsGoingDown(int except) const;
  bool ShutInByWorkInProgress(const Eigen::Vector2d& spot, int i);
  void ClearFootprint(PartIndex v, int placer);
  std::vector<char> FloorReachableNow();
  void StepAside(const Eigen::Vector2d& spot, double footprint, int except_assembly);
  bool ClearTheWay(const std::function<std::optional<FloorPath>()>& plan, const WayFootprint& footprint,
                   int except_assembly, int except_delivery);
  void MakeWay(int i);
  bool Movable(RobotId robot) const;
  std::vector<Eigen::Vector2d> StayingPut() const;
  // the robots making way for one another, and the ways they keep off (PushOff)
  struct PushChain {
    std::vector<FloorPath> ways;
    std::vector<RobotId> robots;     // the first asker, then each robot asked
    std::vector<WayFootprint> footprints;  // of the robots driving the ways
  };
  void PushOff(const FloorPath& way, const WayFootprint& footprint, PushChain& chain, int depth);
  // " (a0, d1)": the robots but the driver and the one it meets that a way runs into, or "".
  std::string InTheWay(const FloorPath& way, const WayFootprint& footprint, RobotId driver, int met) const;
  double FootprintRadius(RobotId r) const;
  // The loads every robot but `driver` holds, where it stands or where its
  // drive ends: `load` (the driver's, or the part it is `taking_up`),
  // carried from `from`, keeps clear of them (FloorPlanner::SetParkedLoads).
  // Set for as long as the guard lives (plans nest: a drive's plan has
  // others step aside).
  class HeldLoadsGuard {
   public:
    HeldLoadsGuard(const GroundTeam& team, FloorPlanner& planner, RobotId driver, const Eigen::Vector2d& from,
                   PartIndex load, bool taking_up = false);
    ~HeldLoadsGuard() { planner_.RestoreParkedLoads(std::move(before_)); }
    HeldLoadsGuard(const HeldLoadsGuard&) = delete;
    HeldLoadsGuard& operator=(const HeldLoadsGuard&) = delete;

   private:
    FloorPlanner& planner_;
    std::vector<FloorPlanner::HeldLoad> before_;
  };
  Eigen::Vector2d ExtentOf(PartIndex load) const;
  // Whether a way, driven with this footprint, runs into part u once u is down.
  bool WayMeetsPart(const FloorPath& way, const WayFootprint& footprint, PartIndex u) const;
  // Every robot, assembly robots first.
  std::vector<RobotId> Robots() const;
  // What a robot holds in the traffic's sense: its load, or the part it is placing.
  static PartIndex HeldBy(const RobotState& s);
  // Robot o as the traffic check sees it: where it stands (or where its drive
  // ends), what it holds, and its motions `ahead` as it announces them.
  Traveller Announced(RobotId o, const std::vector<Motion>& ahead) const;
  // A robot whose body stands (or whose drive ends) where part v goes, v
  // low enough to be in the robots' way.
  std::optional<RobotId> StandingWhere(PartIndex v) const;
  // A robot (not assembly robot `placer`) whose way ahead runs into part v once v is down.
  std::optional<RobotId> DrivingThrough(PartIndex v, int placer) const;
  // How long robot r waits before it sets off on `path` with `load`, after
  // what it does now, so as to meet no robot on the way it announces
  // (controller/traffic.h): 0 for at once; nothing when not within
  // kTrafficWait (`who` then names one it would meet).
  struct Crossing {
    RobotId who;
    Meeting where;
  };
  std::optional<double> ClearToGo(RobotId r, const FloorPath& path, PartIndex load, Crossing* met = nullptr) const;
  // Whether robot r, standing, may take up `part` at its heading: held, the
  // load meets no other robot's, where it stands or on its way (`who` else).
  bool ClearToTakeUp(RobotId r, PartIndex part, RobotId* who) const;
  // "waits for the robots on their way to pass" or "it would meet d1 on the
  // way (their loads at ...)": why r does not set off.
  std::string TrafficWhy(const std::optional<double>& wait, const Crossing& met) const;
  // The nearest spot within `search` where robot r fits as it is (its body and its own load).
  std::optional<Eigen::Vector2d> SpotAsItIs(RobotId r, double search,
                                            const std::function<bool(const Eigen::Vector2d&)>& accept);
  std::optional<FloorPath> PlanPastNeighbours(const std::function<std::optional<FloorPath>()>& plan,
                                              const Eigen::Vector2d& from, double footprint,
                                              std::vector<Eigen::Vector2d> parked);
  std::vector<int> IdleOnTheWay(const FloorPath& way, const WayFootprint& footprint, RobotId driver, int met) const;
  void StepBackOntoLastingFloor(int i);
  void LeaveClosingFloor(int i);
  void RetryLater(int i);
  void RetryAt(int i, double t);
  void TakeForLost(RobotId robot);
  void FindLastingFloor();
  bool HandleLostAssembler(int j);
  void DeliveryAtDepot(int j);
  void DeliveryLoaded(int j);
  void DeliveryHandOver(int j);
  void TryPlace(int i);
  void AssemblyPlaced(int i);
  void CloseStandingRoundPart(PartIndex v);
  void SetAside(PartIndex v);

  FloorPlanner planner_;         // for robots as they are: their body, and their load (PlanCarrying)
  FloorPlanner loaded_planner_;  // where any robot fits, whatever it carries (a disc round the widest load)
  std::vector<char> placed_;     // the parts the team knows are placed
  std::vector<double> retry_at_;  // when each assembly robot's pending retry wakes it (RetryLater)
  std::vector<Eigen::AlignedBox3d> part_bounds_;
  std::vector<models::FloorShadow> part_shadows_;  // what each part covers of the floor (physics on)
  std::vector<char> lasting_empty_, lasting_loaded_;  // floor cells connected to the depot when all is built
};

}  // namespace cobuild::controller
