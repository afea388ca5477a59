#include "engine/validation.h"

#include "controller/demanding_mass.h"
#include "models/json_writer.h"

namespace cobuild::engine {

ValidationReport ValidateStructure(const models::World& world) {
  const models::Blueprint& bp = *world.blueprint;
  ValidationReport report;
  report.source = world.source;
  report.parts = bp.size();
  report.gp_edges = bp.GpEdgeCount();
  report.gr_edges = bp.GrEdgeCount();
  const std::vector<int> dist = controller::AccessDistance(bp);
  for (models::PartIndex v = 0; v < bp.size(); ++v) {
    if (dist[v] == controller::kUnreachable) report.unreachable.push_back(bp.part(v).id);
  }
  report.ok = report.unreachable.empty();
  return report;
}

ValidationReport FailedLoadReport(const std::string& source, const models::InputError& error) {
  ValidationReport report;
  report.source = source;
  report.ok = false;
  report.error = error.what();
  if (!error.cycle.empty()) report.cycles.push_back(error.cycle);
  return report;
}

std::string ValidationReportJson(const ValidationReport& report) {
  models::JsonWriter json;
  json.BeginObject();
  json.Key("ok").Bool(report.ok);
  json.Key("parts").Integer(report.parts);
  json.Key("missing").BeginArray();
  for (const auto& m : report.missing) {
    json.BeginObject().Key("part").String(m.part).Key("detail").String(m.detail).EndObject();
  }
  json.EndArray();
  json.Key("superfluous").BeginArray();
  for (const auto& s : report.superfluous) {
    json.BeginObject().Key("from").String(s.from).Key("to").String(s.to).EndObject();
  }
  json.EndArray();
  json.Key("cycles").BeginArray();
  for (const auto& cycle : report.cycles) {
    json.BeginArray();
    for (const auto& id : cycle) json.String(id);
    json.EndArray();
  }
  json.EndArray();
  json.Key("unreachable").BeginArray();
  for (const auto& id : report.unreachable) json.String(id);
  json.EndArray();
  json.Key("unstable").BeginArray();
  for (const auto& id : report.unstable) json.String(id);
  json.EndArray();
  json.Key("source").String(report.source);
  json.Key("gp_edges").Integer(static_cast<std::int64_t>(report.gp_edges));
  json.Key("gr_edges").Integer(static_cast<std::int64_t>(report.gr_edges));
  json.Key("physics_checked").Bool(report.physics_checked);
  if (!report.error.empty()) json.Key("error").String(report.error);
  json.EndObject();
  return json.str() + "\n";
}

std::string ValidationSummary(const ValidationReport& report) {
  std::string out;
  if (!report.error.empty()) return report.error + "\n";
  out += report.source + ": " + std::to_string(report.parts) + " parts, " +
         std::to_string(report.gp_edges) + " Gp edges, " + std::to_string(report.gr_edges) +
         " Gr edges\n";
  for (const auto& id : report.unreachable) {
    out += "  unreachable: " + id + " (no access chain to an entry part)\n";
  }
  for (const auto& m : report.missing) out += "  missing dependency: " + m.part + ": " + m.detail + "\n";
  for (const auto& s : report.superfluous) out += "  superfluous edge: " + s.from + " -> " + s.to + "\n";
  for (const auto& id : report.unstable) out += "  unstable: " + id + "\n";
  if (!report.physics_checked) {
    out += "  note: physical checks of Gp are not built yet; only structural checks ran\n";
  }
  out += report.ok ? "ok\n" : "FAILED\n";
  return out;
}

}  // namespace cobuild::engine
