#include "engine/report.h"

#include <cstdio>

#include "controller/controller.h"
#include "models/json_writer.h"

namespace cobuild::engine {

namespace {

std::string LostName(const models::FaultsConfig::LostRobot& lost) {
  return controller::RobotName({lost.delivery ? controller::Team::kDelivery : controller::Team::kAssembly, lost.index});
}

// SPEC §10 `faults`: what was injected, what happened, what it cost.
void WriteFaults(models::JsonWriter& json, const RunReport& r) {
  const FaultReport& f = *r.faults;
  json.Key("faults").BeginObject();
  json.Key("lose_robot").BeginArray();
  for (const auto& lost : f.injected.lose_robot) json.BeginObject().Key("robot").String(LostName(lost)).Key("t").Number(lost.t).EndObject();
  json.EndArray();
  json.Key("message_loss").Number(f.injected.message_loss).Key("message_delay").Number(f.injected.message_delay);
  json.Key("lost").BeginArray();
  for (const auto& lost : f.lost) {
    json.BeginObject().Key("robot").String(lost.robot).Key("t").Number(lost.t);
    json.Key("at").BeginArray().Number(lost.at.x()).Number(lost.at.y()).EndArray();
    json.Key("carrying").String(lost.carrying).Key("held").BeginArray();
    for (const auto& id : lost.held) json.String(id);
    json.EndArray().EndObject();
  }
  json.EndArray();
  json.Key("messages_lost").Integer(f.messages_lost).Key("messages_delayed").Integer(f.messages_delayed);
  json.Key("released_claims").Integer(f.released_claims);
  if (f.fault_free.measured) {
    json.Key("cost").BeginObject();
    json.Key("fault_free_complete").Bool(f.fault_free.complete).Key("fault_free_makespan_s").Number(f.fault_free.makespan_s);
    json.Key("fault_free_messages").Integer(f.fault_free.messages);
    json.Key("extra_makespan_s").Number(r.makespan_s - f.fault_free.makespan_s);
    json.Key("extra_messages").Integer(r.messages - f.fault_free.messages);
    json.EndObject();
  }
  json.EndObject();
}

}  // namespace

std::string RunReportJson(const RunReport& r) {
  models::JsonWriter json;
  json.BeginObject();
  json.Key("world").String(r.world);
  json.Key("seed").Integer(static_cast<std::int64_t>(r.seed));
  json.Key("ordering").String(r.ordering);
  json.Key("controller").String(r.controller);
  json.Key("assembly").Integer(r.assembly);
  json.Key("delivery").Integer(r.delivery);
  json.Key("parts").Integer(r.parts);
  json.Key("placed").Integer(r.placed);
  json.Key("complete").Bool(r.complete);
  json.Key("deadlock").Bool(r.deadlock);
  json.Key("deadlock_blockers").BeginArray();
  for (const auto& b : r.deadlock_blockers) json.String(b);
  json.EndArray();
  json.Key("stuck").Bool(r.stuck);
  json.Key("stuck_detail").BeginArray();
  for (const auto& s : r.stuck_detail) {
    json.BeginObject().Key("robot").String(s.robot);
    json.Key("at").BeginArray().Number(s.at.x()).Number(s.at.y()).EndArray();
    json.Key("wants").String(s.wants).Key("blocked_by").String(s.blocked_by).EndObject();
  }
  json.EndArray();
  json.Key("unplaced").BeginArray();
  for (const auto& id : r.unplaced) json.String(id);
  json.EndArray();
  json.Key("refusals").Integer(r.refusals);
  json.Key("refused").BeginArray();
  for (const auto& f : r.refused) {
    json.BeginObject().Key("t").Number(f.t).Key("robot").String(f.robot).Key("action").String(f.action);
    json.Key("why").String(f.why).EndObject();
  }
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
  json.Key("checks").BeginObject().Key("local").Integer(r.checks.local).Key("whole").Integer(r.checks.whole);
  json.Key("suspended").Integer(r.checks.suspended).Key("drift").String(r.checks.drift).EndObject();
  if (r.faults) WriteFaults(json, r);
  json.Key("wall_s").Number(r.wall_s);
  json.Key("wall_shares_s").BeginObject();
  json.Key("physics").Number(r.physics_s).Key("paths").Number(r.paths_s);
  json.Key("ordering").Number(r.ordering_s).Key("partitioning").Number(r.partition_s);
  json.Key("final_check").Number(r.final_check_s).Key("path_checks").Number(r.path_checks_s);
  json.EndObject();
  json.EndObject();
  return json.str() + "\n";
}

std::string RunSummary(const RunReport& r) {
  char buf[1024];
  std::string by;
  for (std::size_t i = 0; i < r.placed_by.size(); ++i) by += (i ? "/" : "") + std::to_string(r.placed_by[i]);
  std::snprintf(buf, sizeof buf,
                "%s: %s %d/%d parts in %.1f s simulated (%d assembly, %d delivery, seed %llu, %s ordering, %s "
                "controller%s), %zu violations, %lld refused, placed per robot %s, %lld messages, wall %.2f s",
                r.world.c_str(), r.complete ? "complete" : (r.stuck ? "STUCK" : (r.deadlock ? "DEADLOCK" : "incomplete")),
                r.placed, r.parts, r.makespan_s, r.assembly, r.delivery, static_cast<unsigned long long>(r.seed),
                r.ordering.c_str(), r.controller.c_str(), r.physics ? "" : ", physics off", r.violations.size(),
                static_cast<long long>(r.refusals), by.c_str(), static_cast<long long>(r.messages), r.wall_s);
  std::string out = buf;
  if (r.faults) {
    const FaultReport& f = *r.faults;
    out += "\n  faults:";
    for (const auto& lost : f.lost) {
      std::snprintf(buf, sizeof buf, " %s lost at %.1f s%s%s,", lost.robot.c_str(), lost.t,
                    lost.carrying.empty() ? "" : " with ", lost.carrying.c_str());
      out += buf;
    }
    std::snprintf(buf, sizeof buf, " %lld messages lost, %lld delayed, %lld claims released",
                  static_cast<long long>(f.messages_lost), static_cast<long long>(f.messages_delayed),
                  static_cast<long long>(f.released_claims));
    out += buf;
    if (f.fault_free.measured) {
      std::snprintf(buf, sizeof buf, "; without faults %s in %.1f s, %lld messages (cost %+.1f s, %+lld messages)",
                    f.fault_free.complete ? "complete" : "not complete", f.fault_free.makespan_s,
                    static_cast<long long>(f.fault_free.messages), r.makespan_s - f.fault_free.makespan_s,
                    static_cast<long long>(r.messages - f.fault_free.messages));
      out += buf;
    }
  }
  return out;
}

std::string TimelineCsv(const RunReport& r) {
  std::string out = "t,placed,availability,throughput";
  for (int i = 0; i < r.assembly; ++i) out += ",mass_a" + std::to_string(i);
  const bool messages = !r.timeline.empty() && !r.timeline.front().partition_messages.empty();
  for (int i = 0; messages && i < r.assembly; ++i) out += ",pmsg_a" + std::to_string(i);
  out += "\n";
  char buf[64];
  for (const auto& row : r.timeline) {
    std::snprintf(buf, sizeof buf, "%.3f,%d,%d,%d", row.t, row.placed, row.availability, row.throughput);
    out += buf;
    for (double m : row.robot_mass) {
      std::snprintf(buf, sizeof buf, ",%.6g", m);
      out += buf;
    }
    for (std::int64_t m : row.partition_messages) out += "," + std::to_string(m);
    out += "\n";
  }
  return out;
}

namespace {
constexpr const char* kLogWords[] = {"deploy", "move", "claim", "load", "handover", "place", "step", "lost"};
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
