#pragma once
// The construction run (SPEC §6, §8 `run`): assembly and delivery robots as
// agents in a deterministic discrete-event simulation, ordered by the
// demanding mass, partitioned by hull vertex swap, every placement checked by
// the Bullet world and every drive by convex sweeps.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "models/world.h"

namespace cobuild::engine {

/// Overrides of the world's settings, and what to record.
struct RunOptions {
  std::optional<int> assembly;             ///< --assembly N
  std::optional<int> delivery;             ///< --delivery M
  std::optional<std::uint64_t> seed;       ///< --seed S
  std::optional<models::Ordering> ordering;  ///< --ordering mass|uniform
  bool physics{true};                      ///< false: --no-physics (no Bullet checks, straight drives)
  double partition_period_s{1.0};          ///< simulated s between partition rounds
  int partition_steps{8};                  ///< hull vertex swap rounds per partition round
  double stall_limit_s{3000.0};            ///< no placement for this long ends the run as stalled
  bool timeline{false};                    ///< record availability / throughput after each placement
  bool log{true};                          ///< record the run log (RunReport::log: replays, rendering)
};

/// A violation of a rule or a physical check, recorded, never thrown.
struct Violation {
  std::string kind;  ///< order_gp, shut_in, unstable, final_unstable, path_collision, unreachable
  std::string part;
  double t{0.0};     ///< simulated s
  std::string detail;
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
};

/// What a run log row records.
enum class LogKind : std::uint8_t { kDeploy, kMove, kClaim, kLoad, kHandover, kPlace };
/// "deploy", "move", "claim", "load", "handover", "place" (the log's words).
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

/// The run report (SPEC §8) and the rest of what a run records.
struct RunReport {
  std::string world;
  std::string world_source;  ///< the file it came from (for replays)
  std::uint64_t seed{1};
  std::string ordering;
  int assembly{0}, delivery{0};
  int parts{0}, placed{0};
  bool complete{false};
  bool deadlock{false};
  std::vector<std::string> deadlock_blockers;
  std::vector<Violation> violations;
  std::vector<Placement> placements;
  double makespan_s{0.0};
  std::vector<int> placed_by;  ///< per assembly robot
  std::int64_t messages{0};
  double wall_s{0.0};
  bool physics{true};
  double physics_s{0.0}, paths_s{0.0}, ordering_s{0.0}, partition_s{0.0};  ///< wall time shares
  std::int64_t events{0};
  std::vector<TimelineRow> timeline;
  std::vector<LogEvent> log;

  bool ok() const { return complete && !deadlock && violations.empty(); }
};

/// Simulates a build. Deterministic: the same world, options and build give
/// the same report except wall times.
RunReport RunConstruction(const models::World& world, const RunOptions& options);

/// The report as JSON (SPEC §8 fields first; `wall_s` and the wall-time shares last).
std::string RunReportJson(const RunReport& report);
/// One line for people.
std::string RunSummary(const RunReport& report);
/// t,placed,availability,throughput,mass_a0,mass_a1,...
std::string TimelineCsv(const RunReport& report);
/// t,event,robot,part,x,y
std::string RunLogCsv(const RunReport& report, const models::Blueprint& blueprint);

}  // namespace cobuild::engine
