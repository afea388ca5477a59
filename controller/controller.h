#pragma once
// The controller interface: what a robot team perceives of the world, what
// it may ask the world to do, and the registry of controllers by name.
//
// The engine (engine/simulation.h) implements RobotWorld: it owns time, the
// robots' bodies, loads and poses, the floor and the Bullet world, delivers
// messages within comm_radius, and carries out an action only when it is
// physically possible (else it refuses it and says why). A controller only
// decides: it sees the world through RobotWorld and nothing else, so a test
// can drive it with a fake world, and a real robot could run it on board.
// This header includes nothing of the engine.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "controller/floor_planner.h"
#include "controller/traffic.h"
#include "models/world.h"

namespace cobuild::controller {

using models::PartIndex;

enum class Team : std::uint8_t { kAssembly, kDelivery };

/// A robot: its team and its index in the team ("a0", "d1").
struct RobotId {
  Team team{Team::kAssembly};
  int index{0};
  bool operator==(const RobotId&) const = default;
};
inline RobotId Assembler(int i) { return {Team::kAssembly, i}; }
inline RobotId Deliverer(int j) { return {Team::kDelivery, j}; }
/// "a0", "d1".
std::string RobotName(RobotId robot);

/// A message between robots (SPEC §6). The engine stamps `position` with the
/// sender's position when it delivers it.
struct Message {
  enum class Kind {
    kHello,        ///< a robot announces itself and where it is
    kRequestPart,  ///< delivery → assembly: which part shall I bring? (Alg. 3 line 3)
    kOffer,        ///< assembly → delivery: bring `part` (claimed for you)
    kNothing,      ///< assembly → delivery: nothing to bring now
    kHandOver,     ///< delivery → assembly: here is `part`
    kPlaced,       ///< assembly → neighbours: I placed `part` (Alg. 4 line 12)
    kMakeWay,      ///< any → any: step out of my way
    kDecline,      ///< delivery → assembly: I will not bring `part` (its claim is released)
    /// the radio → every robot: no heartbeat came from robot `from` of team
    /// `from_team` for a while; it is taken for lost (README "Faults")
    kLost,
  };
  Kind kind{Kind::kHello};
  int from{-1};  ///< robot index in its team
  int to{-1};    ///< robot index in its team; -1 for a broadcast
  PartIndex part{-1};
  Eigen::Vector2d position{Eigen::Vector2d::Zero()};  ///< the sender's, m
  Team from_team{Team::kAssembly};  ///< the sender's team (stamped by the engine)
  double sent_at{0.0};              ///< s, when it was sent (stamped by the engine)
};

/// What every robot can see of another (SPEC §10 robots.sense_radius; the
/// controllers' shared map, README "What robots perceive"): where it stands,
/// where it is driving to, whether it is at work and on which part, and what
/// it carries.
struct RobotState {
  Eigen::Vector2d position{Eigen::Vector2d::Zero()};     ///< m; for a robot at work, its working spot
  bool moving{false};                                    ///< on a drive (its destination reserved)
  bool stepping{false};  ///< on a step (a short drive out of another's way: `position` is where it ends) not yet done
  Eigen::Vector2d destination{Eigen::Vector2d::Zero()};  ///< where the drive ends, when moving
  double heading{0.0};                                   ///< rad, where it faces at Spot (its load turns with it)
  bool working{false};                                   ///< an assembly robot driving to place and placing, a delivery robot loading
  PartIndex working_on{-1};                              ///< the part it is putting down
  PartIndex carrying{-1};                                ///< a delivery robot's load
  int serving{-1};                                       ///< the assembly robot a delivery robot works for
};

/// The outcome of an action: carried out, or refused with the reason.
struct Outcome {
  bool done{true};
  std::string why;  ///< when refused
  explicit operator bool() const { return done; }
  static Outcome Refused(std::string why) { return {false, std::move(why)}; }
};

/// Why a robot is woken.
enum class Wake : std::uint8_t {
  kTimer,  ///< a WakeAt it asked for
  kDone,   ///< its drive, load or placement is finished
};

/// What a controller says of a robot that cannot go on (the run's
/// `stuck_detail`): what it wants and what blocks it.
struct RobotStatus {
  RobotId robot;
  std::string wants;       ///< "place b3", "deliver b3 to a1", ...; empty: nothing to do
  std::string blocked_by;  ///< "no way on the floor: the placed parts close it", ...
};

/// Figures a controller reports over time (the run's timeline, SPEC §6).
struct TeamFigures {
  int availability{0};             ///< parts with positive mass (paper Fig. 5)
  int throughput{0};               ///< assembly robots holding a placeable unclaimed part, capped
  std::vector<double> robot_mass;  ///< per assembly robot (M_P, or what the controller balances)
  /// per assembly robot, the messages it sent so far to balance the work
  /// (hull vertex swap's); empty for a controller with no such protocol
  std::vector<std::int64_t> partition_messages;
  /// claims released so far (their part offered again): a lost robot's, a
  /// declined offer's, one that timed out
  std::int64_t released_claims{0};
};

/// Wall time a controller spent, s (the run's shares).
struct TeamTimes {
  double ordering_s{0.0}, partition_s{0.0}, paths_s{0.0};
};

/// The world as a robot team perceives it and acts on it. Everything a
/// controller knows comes from here; every change it makes goes through it.
class RobotWorld {
 public:
  virtual ~RobotWorld() = default;

  // ---- perception
  virtual double now() const = 0;
  /// The map every robot carries: the blueprint, the site, the depot, the
  /// walls, the robots' specification, the controller settings.
  virtual const models::World& map() const = 0;
  virtual int team_size(Team team) const = 0;
  /// What `robot` can see of `other` (another robot, or itself).
  virtual const RobotState& robot(RobotId other) const = 0;
  /// The parts that are placed, one flag a part (announced by the placer).
  virtual std::span<const char> placed() const = 0;
  /// Whether drives are planned on the floor and checked (physics on); off,
  /// robots drive in straight lines and nothing is checked but the rules.
  virtual bool floor_checked() const = 0;
  /// The run's seed (for a controller's own random choices).
  virtual std::uint64_t seed() const = 0;
  /// How `other` drives from now on, as a robot on its way announces it:
  /// its drive, its steps and its drive to place a part that are not over,
  /// in order, each with its path, when it sets off and arrives, its heading
  /// and load (controller/traffic.h: where it is at each moment, WayAhead
  /// the rest of its way). Empty when it is not on its way or is lost.
  virtual std::vector<Motion> MotionsAhead(RobotId other) const = 0;

  // ---- actions: each is carried out only when physically possible
  /// Drives `robot` along `path` (which starts where it stands, at the
  /// heading it has). Done after the path's length (as the engine measures
  /// it) / speed, plus its turns / turn_rate, + `linger_s` (it lingers at the
  /// end, still on its way: the spot stays reserved), when it is woken with
  /// Wake::kDone.
  /// Refused when the path hits a wall, a placed part or a robot at rest.
  virtual Outcome Drive(RobotId robot, const FloorPath& path, double linger_s = 0.0) = 0;
  /// A small move out of the way along `path`, which starts at the robot's
  /// Spot (where it stands, or where its drive ends): swept like a drive and
  /// timed like one. Others see the robot at the end of it at once; its next
  /// action starts when the step is done (a robot on its way arrives that
  /// much later). No wake: the robot goes on with what it was doing.
  virtual Outcome Step(RobotId robot, const FloorPath& path) = 0;
  /// A delivery robot at the depot picks `part` up; done after load_time.
  virtual Outcome Load(RobotId robot, PartIndex part) = 0;
  /// A delivery robot gives its load to an assembly robot within reach.
  virtual Outcome HandOver(RobotId from, RobotId to) = 0;
  /// An assembly robot drives along `path` to within reach of `part`, which
  /// it holds, and places it: done after the drive and place_time, when the
  /// controller confirms with PutDown.
  virtual Outcome Place(RobotId robot, PartIndex part, const FloorPath& path) = 0;
  /// The part being placed goes down now (after Place's Wake::kDone, once the
  /// controller has cleared its footprint). The referee checks it.
  virtual Outcome PutDown(RobotId robot) = 0;
  /// The part being placed does not go down (after Place's Wake::kDone): the
  /// robot keeps holding it at its working spot, idle, and may Place it again.
  virtual Outcome HoldOn(RobotId robot) = 0;
  /// A radio message, sent when `to` is within comm_radius of the sender
  /// (else false). With faults it may be lost on the way (silently) or take
  /// a while to arrive (README "Faults"); a kHandOver is said face to face
  /// at a handover and always arrives at once.
  virtual bool Send(RobotId from, RobotId to, Message message) = 0;
  /// A message relayed through the team to `to`, wherever it is (one
  /// message); false when it is lost on the way.
  virtual bool Relay(RobotId from, RobotId to, Message message) = 0;
  /// One message heard by every robot of `team` (within comm_radius when `radio`).
  virtual void Broadcast(RobotId from, Team team, Message message, bool radio) = 0;
  /// Messages exchanged inside a protocol the controller simulates itself
  /// (hull vertex swap's rounds), for the run's count.
  virtual void CountMessages(std::int64_t n) = 0;
  /// Wakes `robot` at t (Wake::kTimer).
  virtual void WakeAt(RobotId robot, double t) = 0;
  /// Calls Controller::Tick at t.
  virtual void TickAt(double t) = 0;
  /// A part is claimed for delivery (recorded in the run log).
  virtual void NoteClaim(RobotId robot, PartIndex part) = 0;
  /// The blueprint cannot be finished by any robot (every part blocked by a
  /// rule): the run ends, with these reasons.
  virtual void Deadlock(std::vector<std::string> reasons) = 0;
};

/// A team's controller: the decisions of every robot of the run.
class Controller {
 public:
  virtual ~Controller() = default;
  /// t = 0, the robots deployed: set up, and ask for the first wakes.
  virtual void Start(RobotWorld& world) = 0;
  /// `robot` is woken (its timer, or its action is done).
  virtual void Woken(RobotId robot, Wake why, RobotWorld& world) = 0;
  /// `to` hears a message.
  virtual void Hear(RobotId to, const Message& message, RobotWorld& world) = 0;
  /// `robot` stops for good now (a fault): its own decisions end here. The
  /// others learn of it only from the radio's kLost notice, later.
  virtual void Lost(RobotId /*robot*/, RobotWorld& /*world*/) {}
  /// A TickAt the controller asked for.
  virtual void Tick(RobotWorld& world) = 0;
  /// Each robot that has something to do and cannot, and why (for a run that
  /// stopped with parts left).
  virtual std::vector<RobotStatus> Stuck(const RobotWorld& world) const = 0;
  /// The timeline's figures now.
  virtual TeamFigures Figures(const RobotWorld& world) const = 0;
  virtual TeamTimes times() const = 0;
};

/// Makes a controller for a world (its settings are in world.controller).
using ControllerFactory = std::function<std::unique_ptr<Controller>(const models::World& world)>;

/// Registers a controller under `name` (false when the name is taken).
/// "paper" and "centralized" are registered by the library.
bool RegisterController(const std::string& name, ControllerFactory factory);
/// A new controller by name; none when no controller has that name.
std::unique_ptr<Controller> MakeController(const std::string& name, const models::World& world);
/// The registered names, sorted.
std::vector<std::string> ControllerNames();

}  // namespace cobuild::controller
