#pragma once
// What a construction run reports (SPEC §8, §10): the report, its JSON, the
// summary line, the timeline and the run log.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "models/world.h"

namespace cobuild::engine {

/// A check that found a structure unstable, to be seen again: the parts
/// placed before it and the part placed (-1: the full check of them all).
struct UnstableCheck {
  models::PartIndex part{-1};
  std::vector<models::PartIndex> placed;
};

/// A violation of a rule or a physical check, recorded, never thrown.
struct Violation {
  std::string kind;  ///< order_gp, shut_in, unstable, final_unstable
  std::string part;
  double t{0.0};     ///< simulated s
  std::string detail;
};

/// An action the engine would not carry out (SPEC §10 `refused`).
struct Refusal {
  double t{0.0};
  std::string robot;   ///< "a0", "d1"
  std::string action;  ///< "drive", "place b3", "load b3", "handover to a1", "step"
  std::string why;
};

/// A robot that could not go on when the run stopped (SPEC §10 `stuck_detail`).
struct StuckRobot {
  std::string robot;
  Eigen::Vector2d at{Eigen::Vector2d::Zero()};
  std::string wants, blocked_by;
};

struct Placement {
  double t{0.0};
  std::string part;
  int robot{0};
};

/// One row of the timeline CSV (after each placement, and at t = 0).
struct TimelineRow {
  double t{0.0};
  int placed{0};
  int availability{0};  ///< parts with positive mass (paper Fig. 5)
  int throughput{0};    ///< assembly robots holding a placeable unclaimed part, capped at the delivery robots
  std::vector<double> robot_mass;  ///< M_P of each assembly robot (scaled, see README)
  std::vector<std::int64_t> partition_messages;  ///< each assembly robot's, sent so far (TeamFigures)
};

/// What a run log row records.
/// kStep: a small move out of the way starts (where it starts; its end is
/// the "move" that follows). kLost: the robot stops for good there (a fault),
/// with the part it carries.
enum class LogKind : std::uint8_t { kDeploy, kMove, kClaim, kLoad, kHandover, kPlace, kStep, kLost };
/// "deploy", "move", "claim", "load", "handover", "place", "step", "lost" (the log's words).
const char* LogKindName(LogKind kind);
/// The kind a log word names, if any.
std::optional<LogKind> ParseLogKind(std::string_view word);

/// An event of the run log, for replays (`cobuild render`). Compact (32
/// bytes): a run logs about six a part, and the names are written out only
/// in the CSV.
struct LogEvent {
  double t{0.0};
  models::PartIndex part{-1};  ///< or -1
  std::int16_t robot{0};       ///< its index in its team (a team has at most 1000)
  LogKind kind{LogKind::kMove};
  bool delivery{false};  ///< a delivery robot ("d1"), else an assembly robot ("a0")
  Eigen::Vector2d position{Eigen::Vector2d::Zero()};
};

/// What faults were injected into a run and what they cost (SPEC §10 `faults`).
struct FaultReport {
  models::FaultsConfig injected;
  /// a robot lost: when, where it stopped, and what went with it
  struct Lost {
    std::string robot;
    double t{0.0};
    Eigen::Vector2d at{Eigen::Vector2d::Zero()};
    std::string carrying;           ///< the part it carried or was putting down, or empty
    std::vector<std::string> held;  ///< an assembly robot's parts, handed over and not placed
  };
  std::vector<Lost> lost;
  std::int64_t messages_lost{0};     ///< radio messages that never arrived
  std::int64_t messages_delayed{0};  ///< radio messages that arrived late
  std::int64_t released_claims{0};   ///< claims released and their parts offered again
  /// the same run without faults (RunOptions::fault_cost)
  struct Cost {
    bool measured{false};
    bool complete{false};
    double makespan_s{0.0};
    std::int64_t messages{0};
  } fault_free;
};

/// The run report (SPEC §8) and the rest of what a run records.
struct RunReport {
  std::string world;
  std::string world_source;  ///< the file it came from (for replays)
  std::uint64_t seed{1};
  std::string ordering;
  int assembly{0}, delivery{0};
  int parts{0}, placed{0};
  bool complete{false};
  std::string controller;
  bool deadlock{false};
  std::vector<std::string> deadlock_blockers;
  bool stuck{false};  ///< no robot could go on and parts remain (SPEC §10)
  std::vector<StuckRobot> stuck_detail;
  std::vector<std::string> unplaced;  ///< when not complete
  std::vector<Refusal> refused;       ///< actions the engine would not carry out
  std::int64_t refusals{0};           ///< all of them (`refused` keeps the first 100)
  std::vector<Violation> violations;
  std::vector<Placement> placements;
  double makespan_s{0.0};
  std::vector<int> placed_by;  ///< per assembly robot
  std::int64_t messages{0};
  double wall_s{0.0};
  bool physics{true};
  double physics_s{0.0}, paths_s{0.0}, ordering_s{0.0}, partition_s{0.0};  ///< wall time shares
  double final_check_s{0.0};  ///< of physics_s: the final check of the whole structure
  double path_checks_s{0.0};  ///< of paths_s: the engine's sweeps of the drives (the rest is the robots' planning)
  std::int64_t events{0};
  /// how the placements were judged (physics on): locally with the static
  /// screen finding equilibrium, by the full check when it found none, locally
  /// while a full check had judged that structure already; and what the final
  /// check saw creep (solver drift, not a fall)
  struct Checks {
    std::int64_t local{0}, whole{0}, suspended{0};
    std::string drift;
  } checks;
  /// the placements (and final check) found unstable, to be seen again
  /// (RecordCheck; not in the JSON report)
  std::vector<UnstableCheck> unstable_checks;
  /// where each part ended up in the final full check (physics on), by id
  std::vector<std::pair<std::string, Eigen::Vector3d>> final_positions;
  std::vector<TimelineRow> timeline;
  std::vector<LogEvent> log;
  std::optional<FaultReport> faults;  ///< when faults were injected

  /// Built completely, by actions the engine carried out, breaking no rule.
  bool ok() const { return complete && !deadlock && !stuck && violations.empty(); }
};

/// The report as JSON (SPEC §8 fields first; `wall_s` and the wall-time shares last).
std::string RunReportJson(const RunReport& report);
/// One line for people.
std::string RunSummary(const RunReport& report);
/// t,placed,availability,throughput,mass_a0,mass_a1,...[,pmsg_a0,pmsg_a1,...]
/// (pmsg: the partitioning messages each assembly robot sent so far, for a
/// controller that has such a protocol)
std::string TimelineCsv(const RunReport& report);
/// t,event,robot,part,x,y
std::string RunLogCsv(const RunReport& report, const models::Blueprint& blueprint);

}  // namespace cobuild::engine
