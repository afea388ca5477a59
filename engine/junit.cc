#include "engine/junit.h"

#include <cstdio>
#include <map>

namespace cobuild::engine {
namespace {

// Text in an attribute or element: the five entities, and the control
// characters XML 1.0 does not allow dropped.
std::string Escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(ch) >= 0x20 || ch == '\n' || ch == '\t' || ch == '\r') out += ch;
    }
  }
  return out;
}

std::string Seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s < 0 ? 0.0 : s);
  return buf;
}

struct Case {
  std::string name;
  std::vector<std::string> failures;  // empty: passed
  std::string out;                    // system-out
  double seconds{0.0};
};

// The first line of a failure, for the message attribute.
std::string FirstLine(const std::string& text) {
  const std::size_t end = text.find('\n');
  return end == std::string::npos ? text : text.substr(0, end);
}

std::string Suite(const std::string& suite, const std::string& classname, const std::vector<Case>& cases,
                  double seconds) {
  int failing = 0;
  for (const Case& c : cases) failing += !c.failures.empty();
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"cobuild\" tests=\"" + std::to_string(cases.size()) + "\" failures=\"" +
       std::to_string(failing) + "\" errors=\"0\" time=\"" + Seconds(seconds) + "\">\n";
  x += "  <testsuite name=\"" + Escape(suite) + "\" tests=\"" + std::to_string(cases.size()) + "\" failures=\"" +
       std::to_string(failing) + "\" errors=\"0\" skipped=\"0\" time=\"" + Seconds(seconds) + "\">\n";
  for (const Case& c : cases) {
    x += "    <testcase name=\"" + Escape(c.name) + "\" classname=\"" + Escape(classname) + "\" time=\"" +
         Seconds(c.seconds) + "\"";
    if (c.failures.empty() && c.out.empty()) {
      x += "/>\n";
      continue;
    }
    x += ">\n";
    if (!c.failures.empty()) {
      std::string text;
      for (const std::string& f : c.failures) text += f + "\n";
      x += "      <failure message=\"" + Escape(FirstLine(c.failures.front())) + "\" type=\"" +
           Escape(c.failures.size() == 1 ? "failure" : std::to_string(c.failures.size()) + " failures") + "\">" +
           Escape(text) + "</failure>\n";
    }
    if (!c.out.empty()) x += "      <system-out>" + Escape(c.out) + "</system-out>\n";
    x += "    </testcase>\n";
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

}  // namespace

std::string ValidationJUnit(const ValidationReport& report, const models::Blueprint* blueprint, double seconds) {
  const std::string suite = "validate " + report.source;
  if (!report.error.empty() || blueprint == nullptr) {
    return Suite(suite, "cobuild.validate", {{"load", {report.error}, "", seconds}}, seconds);
  }
  std::map<std::string, Case> by_id;
  std::vector<std::string> ids;
  for (models::PartIndex v = 0; v < blueprint->size(); ++v) {
    ids.push_back(blueprint->part(v).id);
    by_id[ids.back()].name = ids.back();
  }
  for (const MissingDependency& m : report.missing) by_id[m.part].failures.push_back("missing dependency: " + m.detail);
  for (const std::string& id : report.unreachable) {
    std::string why = "unreachable";
    for (const std::string& d : report.unreachable_detail) {
      if (d.rfind(id + ": ", 0) == 0) why += ": " + d.substr(id.size() + 2);
    }
    by_id[id].failures.push_back(why);
  }
  for (const UnstableOrder& o : report.unstable_orders) {
    if (o.part == "final check") continue;
    std::string prefix;
    for (const std::string& p : o.prefix) prefix += (prefix.empty() ? "" : ",") + p;
    by_id[o.part].failures.push_back("unstable in build order " + std::to_string(o.order) + " (prefix of " +
                                     std::to_string(o.prefix.size()) + ": " + prefix + "): " + o.detail);
  }
  for (const std::string& id : report.unstable) {
    Case& c = by_id[id];
    if (c.failures.empty()) c.failures.push_back("moved in the final check of a build order");
  }
  for (const SuperfluousEdge& e : report.superfluous) {
    by_id[e.to].out += "warning: superfluous edge " + e.from + " -> " + e.to + ": it stands without " + e.from + "\n";
  }
  std::vector<Case> cases;
  for (const std::string& id : ids) cases.push_back(by_id[id]);
  Case cycles{"Gp has no cycle", {}, "", 0.0};
  for (const auto& cycle : report.cycles) {
    std::string text = "dependency cycle in Gp:";
    for (const std::string& id : cycle) text += " " + id;
    cycles.failures.push_back(text);
  }
  cases.push_back(cycles);
  return Suite(suite, "cobuild.validate." + blueprint->name(), cases, seconds);
}

namespace {

// Why a run is not complete: how far it got, who is stuck and why, what is left.
std::string NotComplete(const RunReport& report) {
  std::string text = "not complete: " + std::to_string(report.placed) + " of " + std::to_string(report.parts) +
                     " parts placed";
  if (report.deadlock) text += "; deadlock";
  for (const std::string& b : report.deadlock_blockers) text += "\nblocked: " + b;
  for (const StuckRobot& s : report.stuck_detail) {
    text += "\nstuck: " + s.robot + (s.wants.empty() ? "" : " wants to " + s.wants) + ": " + s.blocked_by;
  }
  if (!report.unplaced.empty()) {
    text += "\nunplaced:";
    for (const std::string& id : report.unplaced) text += " " + id;
  }
  return text;
}

std::string ViolationText(const Violation& v) {
  char t[32];
  std::snprintf(t, sizeof t, "%.2f", v.t);
  return v.kind + (v.part.empty() ? "" : " " + v.part) + " at t = " + t + " s: " + v.detail;
}

}  // namespace

std::string RunJUnit(const RunReport& report) {
  const std::string classname = "cobuild.run." + report.world;
  Case complete{"complete", {}, RunSummary(report) + "\n", report.wall_s};
  if (!report.complete) complete.failures.push_back(NotComplete(report));
  std::vector<Case> cases{complete};
  for (const char* rule : {"order_gp", "shut_in", "unstable", "final_unstable"}) {
    Case c{rule, {}, "", 0.0};
    for (const Violation& v : report.violations) {
      if (v.kind == rule) c.failures.push_back(ViolationText(v));
    }
    cases.push_back(c);
  }
  const std::string suite = "run " + report.world + " " + std::to_string(report.assembly) + "+" +
                            std::to_string(report.delivery) + " seed " + std::to_string(report.seed);
  return Suite(suite, classname, cases, report.wall_s);
}

SweepCase SweepCaseOf(std::string name, const RunReport& report) {
  std::string summary = RunSummary(report);
  if (!report.complete) summary += "\n" + NotComplete(report);
  for (const Violation& v : report.violations) summary += "\nviolation: " + ViolationText(v);
  return {std::move(name), report.ok(), std::move(summary), report.wall_s};
}

std::string SweepJUnit(const std::string& world, const std::vector<SweepCase>& cases) {
  std::vector<Case> out;
  double total = 0.0;
  for (const SweepCase& c : cases) {
    out.push_back({c.name, c.ok ? std::vector<std::string>{} : std::vector<std::string>{c.summary}, c.summary + "\n",
                   c.seconds});
    total += c.seconds;
  }
  return Suite("sweep " + world, "cobuild.sweep." + world, out, total);
}

}  // namespace cobuild::engine
