#include "engine/cli/commands.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "controller/demanding_mass.h"
#include "engine/validation.h"
#include "models/json_writer.h"
#include "models/load.h"

namespace cobuild::cli {
namespace {

using models::InputError;

// Options of one command: flags take no value, the others take one.
struct Parsed {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;
  std::set<std::string> flags;

  bool Has(const std::string& name) const { return values.count(name) || flags.count(name); }
  std::string Get(const std::string& name, const std::string& fallback = "") const {
    auto it = values.find(name);
    return it == values.end() ? fallback : it->second;
  }
};

[[noreturn]] void UsageError(const std::string& message) {
  throw InputError({"cobuild", 0, 0}, message);
}

Parsed Parse(const std::string& command, const Args& args, const std::set<std::string>& with_value,
             const std::set<std::string>& flags, std::size_t positional) {
  Parsed p;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) == 0) {
      std::string name = a, value;
      const auto eq = a.find('=');
      if (eq != std::string::npos) {
        name = a.substr(0, eq);
        value = a.substr(eq + 1);
      }
      if (with_value.count(name)) {
        if (eq == std::string::npos) {
          if (i + 1 >= args.size()) UsageError("option " + name + " of '" + command + "' needs a value");
          value = args[++i];
        }
        p.values[name] = value;
      } else if (flags.count(name) && eq == std::string::npos) {
        p.flags.insert(name);
      } else {
        UsageError("unknown option '" + a + "' for '" + command + "' (see 'cobuild " + command +
                   " --help')");
      }
    } else {
      p.positional.push_back(a);
    }
  }
  if (p.positional.size() != positional) {
    UsageError("'" + command + "' takes " + std::to_string(positional) + " file argument" +
               (positional == 1 ? "" : "s") + ", got " + std::to_string(p.positional.size()) +
               " (see 'cobuild " + command + " --help')");
  }
  return p;
}

bool WriteOutput(const std::string& path, const std::string& content) {
  std::string error;
  if (!models::WriteFileAtomically(path, content, &error)) {
    std::fprintf(stderr, "cobuild: error: %s\n", error.c_str());
    return false;
  }
  return true;
}

std::string FormatMass(controller::LogMass m) {
  if (m.is_zero()) return "0";
  char buf[48];
  if (m.log2() > -1000.0) {
    std::snprintf(buf, sizeof buf, "%.6g", m.ToDouble());
  } else {
    std::snprintf(buf, sizeof buf, "2^%.4f", m.log2());
  }
  return buf;
}

std::vector<std::string> SplitIds(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : text) {
    if (ch == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (ch != ' ') {
      cur += ch;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

}  // namespace

int Validate(const Args& args) {
  const Parsed p = Parse("validate", args, {"--report"}, {}, 1);
  const std::string& file = p.positional[0];
  engine::ValidationReport report;
  bool load_failed = false;
  try {
    const models::World world = models::LoadWorldOrBlueprintFile(file);
    report = engine::ValidateStructure(world);
  } catch (const InputError& e) {
    report = engine::FailedLoadReport(file, e);
    load_failed = true;
  }
  if (p.Has("--report") && !WriteOutput(p.Get("--report"), engine::ValidationReportJson(report))) {
    return kBadInput;
  }
  if (load_failed) {
    std::fprintf(stderr, "%s\n", report.error.c_str());
    return kBadInput;
  }
  std::fputs(engine::ValidationSummary(report).c_str(), stdout);
  return report.ok ? kOk : kFailed;
}

int Inspect(const Args& args) {
  const Parsed p = Parse("inspect", args, {"--placed", "--ordering", "--gamma"}, {"--json"}, 1);
  const models::World world = models::LoadWorldOrBlueprintFile(p.positional[0]);
  const models::Blueprint& bp = *world.blueprint;
  controller::OrderingOptions options{world.controller.ordering, world.controller.gamma};
  if (p.Has("--ordering")) {
    const std::string o = p.Get("--ordering");
    if (o == "mass") options.ordering = models::Ordering::kMass;
    else if (o == "uniform") options.ordering = models::Ordering::kUniform;
    else UsageError("--ordering must be 'mass' or 'uniform', got '" + o + "'");
  }
  if (p.Has("--gamma")) {
    const std::string g = p.Get("--gamma");
    if (g == "-1" || g == "0" || g == "1") options.gamma = std::stoi(g);
    else UsageError("--gamma must be -1, 0 or 1, got '" + g + "'");
  }
  controller::DemandingMass state(bp, options);
  std::vector<std::string> notes;
  const std::vector<std::string> placed = SplitIds(p.Get("--placed"));
  for (const std::string& id : placed) {
    const auto v = bp.Find(id);
    if (!v) UsageError("unknown part id '" + id + "' in --placed");
    if (state.status(*v) == controller::PartStatus::kPlaced) UsageError("part '" + id + "' is listed twice in --placed");
    if (!state.Placeable(*v)) notes.push_back(id + " was not placeable when it was placed");
    state.Place(*v);
  }
  const bool uniform = options.ordering == models::Ordering::kUniform;
  if (p.Has("--json")) {
    models::JsonWriter json;
    json.BeginObject();
    json.Key("blueprint").String(bp.name());
    json.Key("parts").Integer(bp.size());
    json.Key("c").Integer(state.c());
    json.Key("ordering").String(uniform ? "uniform" : "mass");
    json.Key("gamma").Integer(options.gamma);
    json.Key("log2_epsilon").Number(state.log2_epsilon());
    json.Key("placed").BeginArray();
    for (const auto& id : placed) json.String(id);
    json.EndArray();
    json.Key("notes").BeginArray();
    for (const auto& n : notes) json.String(n);
    json.EndArray();
    json.Key("state").BeginArray();
    for (models::PartIndex v = 0; v < bp.size(); ++v) {
      const controller::MassTerms t = state.Terms(v);
      const bool is_placed = state.status(v) == controller::PartStatus::kPlaced;
      json.BeginObject();
      json.Key("id").String(bp.part(v).id);
      json.Key("placed").Bool(is_placed);
      if (t.dist == controller::kUnreachable) json.Key("dist").Null();
      else json.Key("dist").Integer(t.dist);
      json.Key("phi_c").Integer(t.phi_c);
      json.Key("xi_p").Bool(t.xi_p);
      json.Key("xi_r").Bool(t.xi_r);
      json.Key("kdist").Number(t.kdist);
      json.Key("phi_p").Number(t.phi_p.ToDouble());
      json.Key("phi_r").Number(t.phi_r.ToDouble());
      json.Key("phi").Number(t.phi.ToDouble());
      json.Key("log2_phi").Number(t.phi.log2());
      json.Key("placeable").Bool(t.placeable);
      json.EndObject();
    }
    json.EndArray();
    json.EndObject();
    std::printf("%s\n", json.str().c_str());
    return kOk;
  }
  std::printf("blueprint %s: %d parts, c = %d, ordering %s, gamma %d, placed: %s\n", bp.name().c_str(),
              bp.size(), state.c(), uniform ? "uniform" : "mass", options.gamma,
              placed.empty() ? "(none)" : p.Get("--placed").c_str());
  std::size_t width = 4;
  for (const auto& part : bp.parts()) width = std::max(width, part.id.size());
  std::printf("%-*s  %-8s %5s %5s %12s %12s %12s  %s\n", static_cast<int>(width), "id", "status",
              "dist", "phi_c", "phi_p", "phi_r", "phi", "placeable");
  for (models::PartIndex v = 0; v < bp.size(); ++v) {
    const controller::MassTerms t = state.Terms(v);
    const char* status = state.status(v) == controller::PartStatus::kPlaced ? "placed" : "unplaced";
    const std::string dist = t.dist == controller::kUnreachable ? "inf" : std::to_string(t.dist);
    std::string why;
    if (!t.placeable && state.status(v) != controller::PartStatus::kPlaced) {
      why = t.dist == controller::kUnreachable ? " (unreachable)" : t.xi_p ? " (needs a part)" : " (would shut a part in)";
    }
    std::printf("%-*s  %-8s %5s %5d %12s %12s %12s  %s%s\n", static_cast<int>(width), bp.part(v).id.c_str(),
                status, dist.c_str(), t.phi_c, FormatMass(t.phi_p).c_str(), FormatMass(t.phi_r).c_str(),
                FormatMass(t.phi).c_str(), t.placeable ? "yes" : "no", why.c_str());
  }
  for (const auto& n : notes) std::printf("note: %s\n", n.c_str());
  if (const auto blockers = state.FindDeadlock(); !blockers.empty()) {
    std::printf("deadlock: no part can be placed\n");
    for (const auto& b : blockers) std::printf("  %s\n", controller::DescribeBlocker(bp, b).c_str());
  }
  return kOk;
}

std::string HelpText(const std::string& command) {
  if (command == "validate") {
    return "usage: cobuild validate BLUEPRINT|WORLD [--report FILE.json]\n"
           "\n"
           "Checks a blueprint (or a world's blueprint): ids, types and references,\n"
           "Gp acyclic, every part reachable through Gr from an entry part.\n"
           "Physical checks of Gp with Bullet are not built yet.\n"
           "  --report FILE.json  write the JSON report (SPEC 8), also when loading fails\n"
           "Exit: 0 ok, 1 the blueprint fails a check, 2 bad input.\n";
  }
  if (command == "inspect") {
    return "usage: cobuild inspect BLUEPRINT|WORLD [--placed ID,ID,...] [--json]\n"
           "                      [--ordering mass|uniform] [--gamma -1|0|1]\n"
           "\n"
           "Prints per part: dist, phi_c, phi_p, phi'_r, phi and whether it is placeable,\n"
           "for the initial state or after the listed parts are placed (in that order).\n"
           "  --json      machine-readable output (adds xi_p, xi_r, kdist, log2 phi)\n"
           "Exit: 0, or 2 for bad input.\n";
  }
  if (command == "run") {
    return "usage: cobuild run WORLD [--assembly N] [--delivery M] [--seed S]\n"
           "                  [--ordering mass|uniform] [--report FILE.json] [--timeline FILE.csv]\n"
           "                  [--frames DIR] [--movie FILE.mp4]\n"
           "Simulates a build (not built yet: issue #6).\n";
  }
  if (command == "partition") {
    return "usage: cobuild partition [--points FILE.csv | --random N --dist uniform|gauss --sets K]\n"
           "                        --robots R [--seed S] [--json]\n"
           "Runs hull vertex swap standalone (not built yet: issue #4).\n";
  }
  if (command == "sweep") return "usage: cobuild sweep WORLD ...\nMany runs (not built yet: issue #6).\n";
  if (command == "render") return "usage: cobuild render RUNLOG ...\nReplays a run (not built yet: issue #8).\n";
  if (command == "generate") return "usage: cobuild generate ...\nWrites shipped worlds (not built yet: issue #7).\n";
  return "cobuild - a physics-backed simulator for decentralized robot construction\n"
         "\n"
         "usage: cobuild <command> [options]     (cobuild <command> --help for each)\n"
         "\n"
         "commands:\n"
         "  validate   check a blueprint's graphs (structural checks)\n"
         "  inspect    show the demanding mass of every part\n"
         "  run        simulate a construction run          (not built yet)\n"
         "  partition  run hull vertex swap standalone      (not built yet)\n"
         "  sweep      many runs over robots x seeds         (not built yet)\n"
         "  render     replay a run log into frames/movie    (not built yet)\n"
         "  generate   write the shipped worlds              (not built yet)\n"
         "\n"
         "  --version  print the version\n"
         "\n"
         "exit codes: 0 success, 1 the build or blueprint failed, 2 bad input or usage,\n"
         "            3 internal error\n";
}

}  // namespace cobuild::cli
