#include "engine/report.h"

#include <cstdio>

#include "models/json_writer.h"

namespace cobuild::engine {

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
  json.Key("wall_s").Number(r.wall_s);
  json.Key("wall_shares_s").BeginObject();
  json.Key("physics").Number(r.physics_s).Key("paths").Number(r.paths_s);
  json.Key("ordering").Number(r.ordering_s).Key("partitioning").Number(r.partition_s);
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
  return buf;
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
constexpr const char* kLogWords[] = {"deploy", "move", "claim", "load", "handover", "place", "step"};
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
