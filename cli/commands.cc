#include "cli/commands.h"

#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

#include "controller/controller.h"
#include "controller/demanding_mass.h"
#include "controller/partition_experiment.h"
#include "cli/replay.h"
#include "cli/sweep.h"
#include "engine/baseline.h"
#include "engine/derivation.h"
#include "engine/junit.h"
#include "engine/run.h"
#include "engine/validation.h"
#include "models/atomic_file.h"
#include "models/json_writer.h"
#include "models/load.h"
#include "render/frame_writer.h"
#include "worlds/generators/shipped.h"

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

namespace {

int ParseInt(const Parsed& p, const std::string& name, int fallback, int lo, int hi) {
  if (!p.Has(name)) return fallback;
  const std::string text = p.Get(name);
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < lo || v > hi) {
    UsageError(name + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" +
               text + "'");
  }
  return static_cast<int>(v);
}

double ParseDouble(const Parsed& p, const std::string& name, double fallback) {
  if (!p.Has(name)) return fallback;
  const std::string text = p.Get(name);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(v > 0.0)) UsageError(name + " must be a positive number, got '" + text + "'");
  return v;
}

// "X,Y,Z" in metres → a point; a usage error otherwise.
Eigen::Vector3d ParsePoint(const Parsed& p, const std::string& name, const Eigen::Vector3d& fallback) {
  if (!p.Has(name)) return fallback;
  const std::string text = p.Get(name);
  double x = 0, y = 0, z = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &x, &y, &z, &tail) != 3 || !std::isfinite(x) ||
      !std::isfinite(y) || !std::isfinite(z) || std::abs(x) > 1e6 || std::abs(y) > 1e6 || std::abs(z) > 1e6) {
    UsageError(name + " must be X,Y,Z in metres, got '" + text + "'");
  }
  return {x, y, z};
}

// A number in [lo, hi]; a usage error otherwise.
double ParseBounded(const Parsed& p, const std::string& name, double fallback, double lo, double hi) {
  if (!p.Has(name)) return fallback;
  const std::string text = p.Get(name);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(v >= lo && v <= hi)) {
    char range[64];
    std::snprintf(range, sizeof range, "[%g, %g]", lo, hi);
    UsageError(name + " must be a number in " + range + ", got '" + text + "'");
  }
  return v;
}

}  // namespace

namespace {

// A baseline file's text; a missing or unreadable one is bad input.
std::string ReadBaseline(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot read the baseline");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// --baseline FILE: prints what differs; whether nothing does.
bool MatchesBaseline(const std::vector<std::string>& differences, const std::string& path) {
  if (differences.empty()) {
    std::printf("baseline %s: the same\n", path.c_str());
    return true;
  }
  std::printf("baseline %s: %zu difference%s\n", path.c_str(), differences.size(), differences.size() == 1 ? "" : "s");
  for (const std::string& d : differences) std::printf("  %s\n", d.c_str());
  return false;
}

// --failure-movies DIR: the clips of the unstable checks; false when they
// could not be written (the error is printed).
bool WroteFailureMovies(const models::World& world, const std::vector<engine::UnstableCheck>& checks,
                        const std::string& dir) {
  constexpr int kMaxClips = 20;
  std::string error;
  const int clips = WriteFailureMovies(world, checks, dir, kMaxClips, &error);
  if (clips < 0) {
    std::fprintf(stderr, "cobuild: error: %s\n", error.c_str());
    return false;
  }
  std::printf("failure movies: %d clip%s in %s%s\n", clips, clips == 1 ? "" : "s", dir.c_str(),
              static_cast<int>(checks.size()) > clips ? (" (the first " + std::to_string(clips) + ")").c_str() : "");
  return true;
}

}  // namespace

int Validate(const Args& args) {
  const Parsed p =
      Parse("validate", args, {"--report", "--orders", "--seed", "--failure-movies", "--junit", "--baseline", "--save-baseline"},
            {"--no-physics"}, 1);
  if (p.Has("--baseline") && p.Has("--save-baseline")) UsageError("give --baseline or --save-baseline, not both");
  const auto started = std::chrono::steady_clock::now();
  const std::string& file = p.positional[0];
  engine::PhysicalValidationOptions options;
  options.random_orders = ParseInt(p, "--orders", 3, 0, 1000);
  options.seed = static_cast<std::uint64_t>(ParseInt(p, "--seed", 1, 0, 2147483647));
  if (p.Has("--failure-movies") && p.Has("--no-physics")) UsageError("--failure-movies needs the physics checks");
  engine::ValidationReport report;
  bool load_failed = false;
  std::optional<models::World> world;
  try {
    world = models::LoadWorldOrBlueprintFile(file);
    report = p.Has("--no-physics") ? engine::ValidateStructure(*world) : engine::ValidateWorld(*world, options);
  } catch (const InputError& e) {
    report = engine::FailedLoadReport(file, e);
    load_failed = true;
  }
  if (p.Has("--report") && !WriteOutput(p.Get("--report"), engine::ValidationReportJson(report))) {
    return kBadInput;
  }
  if (p.Has("--junit")) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const std::string xml = engine::ValidationJUnit(report, world ? world->blueprint.get() : nullptr, seconds);
    if (!WriteOutput(p.Get("--junit"), xml)) return kBadInput;
  }
  if (load_failed) {
    std::fprintf(stderr, "%s\n", report.error.c_str());
    return kBadInput;
  }
  std::fputs(engine::ValidationSummary(report).c_str(), stdout);
  if (p.Has("--failure-movies") && !WroteFailureMovies(*world, report.unstable_checks, p.Get("--failure-movies"))) {
    return kBadInput;
  }
  if (p.Has("--save-baseline") && !WriteOutput(p.Get("--save-baseline"), engine::ValidationBaselineYaml(report))) {
    return kBadInput;
  }
  if (p.Has("--baseline")) {
    const std::string& path = p.Get("--baseline");
    return MatchesBaseline(engine::CompareValidationBaseline(ReadBaseline(path), path, report), path) ? kOk : kFailed;
  }
  return report.ok ? kOk : kFailed;
}


namespace {

// The frame options shared by `run` and `render`, checked before any work.
render::FrameSettings ParseFrameSettings(const Parsed& p, const models::World& world) {
  render::FrameSettings settings;
  settings.width = ParseInt(p, "--width", 1280, 16, 7680);
  settings.height = ParseInt(p, "--height", 720, 16, 4320);
  if (p.Has("--movie")) {  // yuv420p wants even sizes
    settings.width -= settings.width % 2;
    settings.height -= settings.height % 2;
  }
  settings.camera = render::DefaultCamera(world, static_cast<double>(settings.width) / settings.height);
  settings.camera.eye = ParsePoint(p, "--camera", settings.camera.eye);
  settings.camera.target = ParsePoint(p, "--look-at", settings.camera.target);
  if ((settings.camera.eye - settings.camera.target).norm() < 1e-3) {
    UsageError("--camera and --look-at must be apart (the camera looks from one to the other)");
  }
  settings.camera.fov_deg = ParseBounded(p, "--fov", settings.camera.fov_deg, 5.0, 150.0);
  settings.camera.orbit_deg_per_s = ParseBounded(p, "--orbit", 0.0, -3600.0, 3600.0);
  settings.ghosts = !p.Has("--no-ghosts");
  if (p.Has("--frame-every")) ParseDouble(p, "--frame-every", 1.0);
  if (p.Has("--movie") && !render::FfmpegAvailable()) {
    UsageError("--movie needs ffmpeg, which is not installed (apt-get install ffmpeg, or run scripts/setup.sh)");
  }
  return settings;
}

// Renders `replay` with `settings`: the number of frames, or -1 and *error.
int RenderFrames(const Parsed& p, const models::World& world, const render::FrameSettings& settings,
                 const Replay& replay, std::string* error) {
  // default: about 300 frames (10 s at 30 frames/s) over the whole build
  const double every = ParseDouble(p, "--frame-every", std::max(0.1, (replay.end_time() + 1.0) / 300.0));
  return RenderReplay(world, replay, settings, every, p.Get("--frames"), p.Get("--movie"), error);
}

}  // namespace

int Render(const Args& args) {
  const Parsed p = Parse("render", args,
                         {"--world", "--frames", "--movie", "--frame-every", "--width", "--height", "--orbit", "--camera",
                          "--look-at", "--fov"},
                         {"--no-ghosts"}, 1);
  if (!p.Has("--frames") && !p.Has("--movie")) UsageError("'render' needs --frames DIR and/or --movie FILE.mp4");
  std::string world_path = p.Get("--world");
  if (world_path.empty()) world_path = Replay::LoggedWorld(p.positional[0]);
  if (world_path.empty()) UsageError("the run log names no world: give --world WORLD");
  const models::World world = models::LoadWorldOrBlueprintFile(world_path);
  std::vector<engine::LogEvent> events = Replay::ReadLog(p.positional[0], world);
  const render::FrameSettings settings = ParseFrameSettings(p, world);
  std::string error;
  const int frames = RenderFrames(p, world, settings, Replay(world, std::move(events)), &error);
  if (frames < 0) {
    std::fprintf(stderr, "cobuild: error: %s\n", error.c_str());
    return kBadInput;
  }
  std::printf("rendered %d frames of %s\n", frames, world.name.c_str());
  return kOk;
}

namespace {

// A --controller value: a registered controller's name.
std::string ControllerOption(const std::string& name) {
  const std::vector<std::string> names = controller::ControllerNames();
  if (std::find(names.begin(), names.end(), name) != names.end()) return name;
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  UsageError("--controller must be one of " + known + ", got '" + name + "'");
}

// --lose-robot ID@T[,ID@T...], --message-loss P, --message-delay S (README "Faults").
void ParseFaults(const Parsed& p, engine::RunOptions& options) {
  if (p.Has("--lose-robot")) {
    const std::string text = p.Get("--lose-robot");
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t comma = std::min(text.find(',', start), text.size());
      const std::string item = text.substr(start, comma - start);
      const std::size_t at = item.find('@');
      auto robot = at == std::string::npos ? std::nullopt : models::ParseRobotName(item.substr(0, at));
      char* end = nullptr;
      const std::string when = at == std::string::npos ? "" : item.substr(at + 1);
      const double t = std::strtod(when.c_str(), &end);
      if (!robot || when.empty() || *end != '\0' || !(t >= 0.0) || !std::isfinite(t)) {
        UsageError("--lose-robot takes ID@T (as a1@120, several comma-separated), got '" + item + "'");
      }
      robot->t = t;
      options.lose_robot.push_back(*robot);
      start = comma + 1;
    }
  }
  if (p.Has("--message-loss")) {
    const double loss = ParseBounded(p, "--message-loss", 0.0, 0.0, 1.0);
    if (!(loss < 1.0)) UsageError("--message-loss is a probability below 1, got '" + p.Get("--message-loss") + "'");
    options.message_loss = loss;
  }
  if (p.Has("--message-delay")) {
    options.message_delay = ParseBounded(p, "--message-delay", 0.0, 0.0, models::FaultsConfig::kMaxDelay);
  }
  options.fault_cost = !p.Has("--no-fault-cost");
}

}  // namespace

int Run(const Args& args) {
  const Parsed p = Parse("run", args,
                         {"--assembly", "--delivery", "--seed", "--ordering", "--controller", "--report", "--timeline",
                          "--log", "--frames", "--movie", "--frame-every", "--width", "--height", "--orbit", "--camera", "--look-at",
                          "--fov", "--failure-movies", "--junit", "--baseline", "--save-baseline", "--baseline-level",
                          "--lose-robot", "--message-loss", "--message-delay"},
                         {"--no-physics", "--no-ghosts", "--no-fault-cost"}, 1);
  if (p.Has("--baseline") && p.Has("--save-baseline")) UsageError("give --baseline or --save-baseline, not both");
  engine::BaselineLevel level = engine::BaselineLevel::kStrict;
  if (p.Has("--baseline-level")) {
    const std::string l = p.Get("--baseline-level");
    if (l == "completion") level = engine::BaselineLevel::kCompletion;
    else if (l != "strict") UsageError("--baseline-level must be 'strict' or 'completion', got '" + l + "'");
    if (!p.Has("--save-baseline")) UsageError("--baseline-level goes with --save-baseline");
  }
  const std::string baseline = p.Has("--baseline") ? ReadBaseline(p.Get("--baseline")) : "";
  const models::World world = models::LoadWorldOrBlueprintFile(p.positional[0]);
  engine::RunOptions options;
  if (p.Has("--assembly")) options.assembly = ParseInt(p, "--assembly", 1, 1, 1000);
  if (p.Has("--delivery")) options.delivery = ParseInt(p, "--delivery", 1, 1, 1000);
  if (p.Has("--seed")) options.seed = static_cast<std::uint64_t>(ParseInt(p, "--seed", 1, 0, 2147483647));
  if (p.Has("--ordering")) {
    const std::string o = p.Get("--ordering");
    if (o == "mass") options.ordering = models::Ordering::kMass;
    else if (o == "uniform") options.ordering = models::Ordering::kUniform;
    else UsageError("--ordering must be 'mass' or 'uniform', got '" + o + "'");
  }
  if (p.Has("--controller")) options.controller = ControllerOption(p.Get("--controller"));
  ParseFaults(p, options);
  options.physics = !p.Has("--no-physics");
  options.timeline = p.Has("--timeline");
  const bool frames_wanted = p.Has("--frames") || p.Has("--movie");
  options.log = p.Has("--log") || frames_wanted;  // recorded only for what uses it
  const render::FrameSettings settings = frames_wanted ? ParseFrameSettings(p, world) : render::FrameSettings{};
  const engine::RunReport report = engine::RunConstruction(world, options);
  bool written = true;
  if (p.Has("--report")) written = WriteOutput(p.Get("--report"), engine::RunReportJson(report)) && written;
  if (p.Has("--timeline")) written = WriteOutput(p.Get("--timeline"), engine::TimelineCsv(report)) && written;
  if (p.Has("--log")) written = WriteOutput(p.Get("--log"), engine::RunLogCsv(report, *world.blueprint)) && written;
  if (p.Has("--junit")) written = WriteOutput(p.Get("--junit"), engine::RunJUnit(report)) && written;
  if (p.Has("--save-baseline")) {
    written = WriteOutput(p.Get("--save-baseline"), engine::RunBaselineYaml(report, level)) && written;
  }
  std::printf("%s\n", engine::RunSummary(report).c_str());
  if (frames_wanted) {
    std::string error;
    const int frames = RenderFrames(p, world, settings, Replay(world, report.log), &error);
    if (frames < 0) {
      std::fprintf(stderr, "cobuild: error: %s\n", error.c_str());
      return kBadInput;
    }
    std::printf("rendered %d frames%s%s%s%s\n", frames, p.Has("--frames") ? " into " : "", p.Get("--frames").c_str(),
                p.Has("--movie") ? ", movie " : "", p.Get("--movie").c_str());
  }
  for (const auto& v : report.violations) {
    std::printf("  violation: %s %s at t = %.2f s: %s\n", v.kind.c_str(), v.part.c_str(), v.t, v.detail.c_str());
  }
  for (const auto& b : report.deadlock_blockers) std::printf("  blocked: %s\n", b.c_str());
  for (const auto& s : report.stuck_detail) {
    std::printf("  stuck: %s at (%.2f, %.2f)%s%s: %s\n", s.robot.c_str(), s.at.x(), s.at.y(), s.wants.empty() ? "" : " wants to ",
                s.wants.c_str(), s.blocked_by.c_str());
  }
  if (!report.unplaced.empty()) {
    std::string ids;
    for (std::size_t k = 0; k < report.unplaced.size() && k < 20; ++k) ids += (k ? " " : "") + report.unplaced[k];
    if (report.unplaced.size() > 20) ids += " ... (" + std::to_string(report.unplaced.size()) + " in all)";
    std::printf("  unplaced: %s\n", ids.c_str());
  }
  if (p.Has("--failure-movies") && !WroteFailureMovies(world, report.unstable_checks, p.Get("--failure-movies"))) {
    return kBadInput;
  }
  if (!written) return kBadInput;
  if (p.Has("--baseline")) {
    const std::string& path = p.Get("--baseline");
    return MatchesBaseline(engine::CompareRunBaseline(baseline, path, report), path) ? kOk : kFailed;
  }
  return report.ok() ? kOk : kFailed;
}

namespace {

// "3" or "1-5" → the integers in it.
std::vector<int> ParseRange(const Parsed& p, const std::string& name, int fallback, int lo, int hi) {
  const std::string text = p.Get(name, std::to_string(fallback));
  int a = 0, b = 0;
  char dash = 0;
  const int n = std::sscanf(text.c_str(), "%d%c%d", &a, &dash, &b);
  if (n == 1) b = a;
  else if (n != 3 || dash != '-') UsageError(name + " must be N or A-B, got '" + text + "'");
  if (a < lo || b > hi || a > b) {
    UsageError(name + " must lie in " + std::to_string(lo) + "-" + std::to_string(hi) + ", got '" + text + "'");
  }
  std::vector<int> out;
  for (int v = a; v <= b; ++v) out.push_back(v);
  return out;
}

}  // namespace

int Sweep(const Args& args) {
  Args normalized;  // -j N and -jN are --jobs N
  for (const std::string& a : args) {
    if (a == "-j") normalized.push_back("--jobs");
    else if (a.rfind("-j", 0) == 0 && a.rfind("--", 0) != 0) normalized.push_back("--jobs=" + a.substr(2));
    else normalized.push_back(a);
  }
  const Parsed p = Parse("sweep", normalized,
                         {"--assembly", "--delivery", "--seeds", "--runs", "--seed", "--orderings", "--controller",
                          "--index", "--csv", "--junit", "--out", "--jobs"},
                         {"--no-physics", "--list"}, 1);
  const models::World world = models::LoadWorldOrBlueprintFile(p.positional[0]);
  std::vector<std::string> controllers;
  for (const std::string& c : SplitIds(p.Get("--controller", world.controller.name))) {
    controllers.push_back(ControllerOption(c));
  }
  std::vector<models::Ordering> orderings;
  for (const std::string& o : SplitIds(p.Get("--orderings", "mass"))) {
    if (o == "mass") orderings.push_back(models::Ordering::kMass);
    else if (o == "uniform") orderings.push_back(models::Ordering::kUniform);
    else UsageError("--orderings takes mass and/or uniform, got '" + o + "'");
  }
  // the seeds: listed (--seeds A-B), or derived from a base seed (--runs N)
  std::vector<std::uint64_t> seeds;
  if (p.Has("--runs")) {
    if (p.Has("--seeds")) UsageError("give --seeds A-B or --runs N, not both");
    const int n = ParseInt(p, "--runs", 1, 1, 100000);
    const std::uint64_t base = static_cast<std::uint64_t>(ParseInt(p, "--seed", static_cast<int>(world.seed), 0, 2147483647));
    for (int r = 0; r < n; ++r) seeds.push_back(DeriveSeed(base, r));
  } else {
    if (p.Has("--seed")) UsageError("--seed is the base seed of --runs N (for listed seeds: --seeds A-B)");
    for (int s : ParseRange(p, "--seeds", static_cast<int>(world.seed), 0, 2147483647)) {
      seeds.push_back(static_cast<std::uint64_t>(s));
    }
  }
  // the runs, in a fixed order so that an index names the same run everywhere
  std::vector<SweepRun> runs;
  for (const std::string& c : controllers) {
    for (models::Ordering o : orderings) {
      for (int a : ParseRange(p, "--assembly", world.robots.assembly, 1, 1000)) {
        for (int d : ParseRange(p, "--delivery", world.robots.delivery, 1, 1000)) {
          for (std::size_t r = 0; r < seeds.size(); ++r) {
            runs.push_back({runs.size(), c, o, a, d, static_cast<int>(r), seeds[r]});
          }
        }
      }
    }
  }
  if (p.Has("--index")) {
    const int k = ParseInt(p, "--index", 0, 0, static_cast<int>(runs.size()) - 1);
    runs = {runs[static_cast<std::size_t>(k)]};
  }
  if (p.Has("--list")) {
    for (const SweepRun& c : runs) {
      std::printf("%zu assembly %d delivery %d seed %llu %s%s%s\n", c.index, c.assembly, c.delivery,
                  static_cast<unsigned long long>(c.seed), c.ordering == models::Ordering::kMass ? "mass" : "uniform",
                  controllers.size() > 1 ? " " : "", controllers.size() > 1 ? c.controller.c_str() : "");
    }
    return kOk;
  }
  SweepSettings settings;
  settings.out_dir = p.Get("--out");
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  settings.jobs = ParseInt(p, "--jobs", static_cast<int>(std::max(1L, cores)), 1, 1024);
  settings.physics = !p.Has("--no-physics");
  const SweepResult result = RunSweep(world, runs, settings);
  if (p.Has("--csv")) {
    std::string csv = SweepCsvHeader() + ",wall_s\n";
    for (std::size_t k = 0; k < result.rows.size(); ++k) {
      char wall[32];
      std::snprintf(wall, sizeof wall, ",%.3f\n", result.wall_s[k]);
      csv += result.rows[k] + wall;
    }
    if (!WriteOutput(p.Get("--csv"), csv)) return kBadInput;
  }
  if (p.Has("--junit") && !WriteOutput(p.Get("--junit"), engine::SweepJUnit(world.name, result.cases))) return kBadInput;
  return result.failed == 0 ? kOk : kFailed;
}

namespace {

// The plotting script: $COBUILD_PLOT_SCRIPT, else the installed one next to
// the binary (../share/cobuild), else the source tree's.
std::string PlotScript() {
  if (const char* env = std::getenv("COBUILD_PLOT_SCRIPT")) return env;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = exe.parent_path() / ".." / "share" / "cobuild" / "plot_sweep.py";
    if (std::filesystem::exists(installed)) return installed.string();
  }
  return COBUILD_SOURCE_DIR "/scripts/plot_sweep.py";
}

}  // namespace

int Plot(const Args& args) {
  const Parsed p = Parse("plot", args, {"--output"}, {"--svg"}, 1);
  const std::string script = PlotScript();
  std::error_code ec;
  if (!std::filesystem::exists(script, ec)) UsageError("the plotting script is missing: " + script);
  // Debian's python3 (where python3-matplotlib installs), unless told otherwise
  std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  if (const char* env = std::getenv("COBUILD_PYTHON")) python = env;
  std::vector<std::string> argv = {python, script, p.positional[0]};
  if (p.Has("--output")) argv.insert(argv.end(), {"--output", p.Get("--output")});
  if (p.Has("--svg")) argv.push_back("--svg");
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> c;
    for (std::string& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    execvp(c[0], c.data());
    std::fprintf(stderr, "cobuild: error: 'cobuild plot' needs python3 with matplotlib: apt-get install python3-matplotlib\n");
    _exit(kBadInput);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) < 0) UsageError("cannot start python3");
  return WIFEXITED(status) ? WEXITSTATUS(status) : kInternal;
}

int Derive(const Args& args) {
  const Parsed p = Parse("derive", args, {"--output"}, {"--diff"}, 1);
  const models::World world = models::LoadWorldOrBlueprintFile(p.positional[0]);
  const engine::Derivation derived = engine::DeriveGraphs(world);
  const std::string yaml = engine::DerivedBlueprintYaml(*world.blueprint, derived);
  if (p.Has("--output") && !WriteOutput(p.Get("--output"), yaml)) return kBadInput;
  if (!p.Has("--diff")) {
    if (!p.Has("--output")) std::fputs(yaml.c_str(), stdout);
    return kOk;
  }
  const std::string diff = engine::DerivationDiff(world, derived);
  std::fputs(diff.c_str(), stdout);
  // like diff(1): 1 when the hand-written graphs differ from the derived ones
  return diff.find('\n') + 1 == diff.size() ? kOk : kFailed;
}

int Generate(const Args& args) {
  const Parsed p = Parse("generate", args, {"--size", "--layers", "--hallway-width", "--output"}, {}, 1);
  worlds::GenerateOptions options;
  options.size = ParseInt(p, "--size", 0, 2, 200);
  options.layers = ParseInt(p, "--layers", 0, 1, 200);
  if (p.Has("--hallway-width")) options.hallway_width = ParseBounded(p, "--hallway-width", 0.0, 0.1, 100.0);
  const std::optional<worlds::GeneratedWorld> world = worlds::GenerateWorld(p.positional[0], options);
  if (!world) UsageError("unknown world '" + p.positional[0] + "' (see 'cobuild generate --help')");
  if (!world->refused.empty()) UsageError(p.positional[0] + ": " + world->refused);
  if (!p.Has("--output")) {
    if (!world->files.empty()) UsageError("'" + p.positional[0] + "' refers to mesh files: give --output FILE");
    std::fputs(world->yaml.c_str(), stdout);
    return kOk;
  }
  // the meshes first, next to the world file, so that the world never refers to missing ones
  const std::filesystem::path dir = std::filesystem::path(p.Get("--output")).parent_path();
  for (const auto& [relative, content] : world->files) {
    const std::filesystem::path path = dir / relative;
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (!WriteOutput(path.string(), content)) return kBadInput;
  }
  return WriteOutput(p.Get("--output"), world->yaml) ? kOk : kBadInput;
}

int Partition(const Args& args) {
  const Parsed p = Parse("partition", args,
                         {"--points", "--random", "--dist", "--sets", "--robots", "--seed", "--comm-radius",
                          "--space", "--variant"},
                         {"--json"}, 0);
  if (!p.Has("--robots")) UsageError("'partition' needs --robots R");
  controller::ExperimentConfig config;
  config.robots = ParseInt(p, "--robots", 5, 1, 10000);
  config.sets = ParseInt(p, "--sets", 1, 1, 1000000);
  config.seed = static_cast<std::uint64_t>(ParseInt(p, "--seed", 1, 0, 2147483647));
  config.settings.comm_radius = ParseDouble(p, "--comm-radius", 1e9);
  const std::string space = p.Get("--space", "floor");
  if (space != "floor" && space != "cones3d") UsageError("--space must be 'floor' or 'cones3d', got '" + space + "'");
  config.settings.planar = space == "floor";
  const std::string variant = p.Get("--variant", "plain");
  if (variant != "plain" && variant != "swap") UsageError("--variant must be 'plain' or 'swap', got '" + variant + "'");
  config.settings.pair_swaps = variant == "swap";
  const std::string dist = p.Get("--dist", "uniform");
  if (dist != "uniform" && dist != "gauss") UsageError("--dist must be 'uniform' or 'gauss', got '" + dist + "'");
  const auto distribution = dist == "gauss" ? controller::PointDistribution::kGauss : controller::PointDistribution::kUniform;
  std::vector<controller::PointSet> given;
  int points = 0;
  if (p.Has("--points")) {
    if (p.Has("--random")) UsageError("give either --points FILE.csv or --random N, not both");
    given.push_back(controller::ParsePointsCsv(models::ReadInputFile(p.Get("--points")), p.Get("--points")));
    points = static_cast<int>(given[0].positions.size());
  } else {
    points = ParseInt(p, "--random", 250, 1, 10000000);
  }
  const controller::ExperimentResult r = controller::RunExperiment(config, points, distribution, given);
  const std::string source = p.Has("--points") ? p.Get("--points") : dist;
  if (p.Has("--json")) {
    models::JsonWriter json;
    json.BeginObject();
    json.Key("points").Integer(points).Key("robots").Integer(config.robots).Key("source").String(source);
    json.Key("space").String(space).Key("variant").String(variant);
    json.Key("comm_radius").Number(config.settings.comm_radius).Key("seed").Integer(static_cast<std::int64_t>(config.seed));
    json.Key("sets").Integer(r.sets);
    json.Key("steps_mean").Number(r.steps_mean).Key("steps_max").Number(r.steps_max);
    json.Key("messages_per_robot").Number(r.messages_per_robot_mean);
    json.Key("wall_ms_mean").Number(r.wall_ms_mean).Key("wall_ms_median").Number(r.wall_ms_median);
    json.Key("wall_ms_max").Number(r.wall_ms_max);
    json.Key("sigma_ratio_mean").Number(r.sigma_ratio_mean).Key("sigma_ratio_worst").Number(r.sigma_ratio_worst);
    json.Key("voronoi_sigma_ratio_mean").Number(r.voronoi_ratio_mean);
    json.Key("voronoi_sigma_ratio_worst").Number(r.voronoi_ratio_worst);
    json.Key("disjoint_hulls").Bool(r.invariant_held).Key("hulls_match_partitions").Bool(r.hulls_matched);
    json.Key("hulls_rebuilt_every_step").Bool(r.rebuilt_every_step).Key("converged").Bool(r.all_converged);
    json.EndObject();
    std::printf("%s\n", json.str().c_str());
  } else {
    std::printf("hull vertex swap (%s, %s): %d points, %d robots, %s, comm_radius %g m, seed %llu\n", variant.c_str(),
                space.c_str(), points, config.robots, source.c_str(), config.settings.comm_radius,
                static_cast<unsigned long long>(config.seed));
    std::printf("  sets                     %d\n", r.sets);
    std::printf("  steps to converge        mean %.1f, max %.0f\n", r.steps_mean, r.steps_max);
    std::printf("  messages per robot       %.1f\n", r.messages_per_robot_mean);
    std::printf("  wall time                mean %.3f ms, median %.3f ms, max %.3f ms\n", r.wall_ms_mean, r.wall_ms_median,
                r.wall_ms_max);
    std::printf("  sigma(M)/mean point mass mean %.3f, worst %.3f\n", r.sigma_ratio_mean, r.sigma_ratio_worst);
    std::printf("  initial Voronoi          mean %.3f, worst %.3f\n", r.voronoi_ratio_mean, r.voronoi_ratio_worst);
    std::printf("  hulls pairwise disjoint  %s (checked after every step)\n", r.invariant_held ? "yes" : "NO");
    std::printf("  hulls match partitions   %s (recomputed from scratch %s)\n", r.hulls_matched ? "yes" : "NO",
                r.rebuilt_every_step ? "after every step" : "every 1000 steps and at the end");
    std::printf("  converged                %s\n", r.all_converged ? "all sets" : "NOT all sets");
  }
  return r.invariant_held && r.hulls_matched && r.all_converged ? kOk : kFailed;
}

// The frame options of `run` and `render`.
constexpr const char* kFrameOptionsHelp =
    "  --frames DIR          PNG frames (frame_000000.png ...) every --frame-every S s\n"
    "                        (default: about 300 frames over the whole build)\n"
    "  --movie FILE.mp4      the same frames through ffmpeg (libx264, yuv420p)\n"
    "  --width W --height H  frame size (default 1280 x 720)\n"
    "  --camera X,Y,Z --look-at X,Y,Z --fov DEG   the camera (default: framing the structure)\n"
    "  --orbit DEG/s         turn the camera around the --look-at point; --no-ghosts\n";

std::string HelpText(const std::string& command) {
  if (command == "validate") {
    return "usage: cobuild validate BLUEPRINT|WORLD [--report FILE.json] [--orders N] [--seed S]\n"
           "                       [--no-physics] [--failure-movies DIR] [--junit FILE.xml]\n"
           "                       [--save-baseline FILE | --baseline FILE]\n"
           "\n"
           "Checks a blueprint (or a world's blueprint): ids, types and references, Gp acyclic,\n"
           "every part reachable through Gr from an entry part; then physically, with Bullet:\n"
           "  missing dependency  a part not stable with exactly its Gp ancestors placed\n"
           "                      (and which touching part would make it stable)\n"
           "  superfluous edge    a part that stands without that parent (a warning)\n"
           "  unstable            a random build order allowed by Gp in which a placement\n"
           "                      falls (shortest prefix), or a final structure that falls\n"
           "  --orders N          random build orders to simulate (default 3)\n"
           "  --no-physics        structural checks only\n"
           "  --report FILE.json  write the JSON report (SPEC 8), also when loading fails\n"
           "  --junit FILE.xml    JUnit XML: a test case per part (and one for Gp's cycles)\n"
           "  --save-baseline FILE  the verdicts as a baseline (YAML); --baseline FILE compares\n"
           "                      with one: exit 0 the same, 1 with what differs\n"
           "  --failure-movies DIR  a clip of each check that found a collapse (at most 20):\n"
           "                      frames in DIR/NN_PART/, DIR/NN_PART.mp4 with ffmpeg; 8x slower,\n"
           "                      the parts that moved red, the part placed amber\n"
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
           "                  [--ordering mass|uniform] [--controller NAME] [--report FILE.json]\n"
           "                  [--timeline FILE.csv] [--log FILE.csv] [--no-physics] [--frames DIR]\n"
           "                  [--movie FILE.mp4] [--failure-movies DIR] [--junit FILE.xml]\n"
           "                  [--save-baseline FILE [--baseline-level strict|completion] | --baseline FILE]\n"
           "                  [--lose-robot ID@T] [--message-loss P] [--message-delay S] [--no-fault-cost]\n"
           "                  [frame options below]\n"
           "\n"
           "Simulates a build. The engine carries out what the robots ask only when it is\n"
           "physically possible (every placement checked with Bullet, every drive with convex\n"
           "sweeps) and refuses the rest; a run where nothing moves forward stops as stuck.\n"
           "  --controller NAME     paper (default: hull vertex swap partitions, delivery robots\n"
           "                        fetch the highest-mass part of a random assembly robot) or\n"
           "                        centralized (one scheduler assigns every part)\n"
           "  --report FILE.json    the run report (SPEC 8)\n"
           "  --timeline FILE.csv   t, placed, availability, throughput, mass per assembly robot,\n"
           "                        partition messages each has sent (paper controller)\n"
           "  --log FILE.csv        every event (t, event, robot, part, x, y) for replays\n"
           "  --no-physics          no Bullet checks and straight-line drives (fast sweeps);\n"
           "                        the ordering and reachability rules still apply\n"
           "  --junit FILE.xml      JUnit XML: a test case per rule (complete, order_gp, shut_in,\n"
           "                        unstable, final_unstable)\n"
           "  --save-baseline FILE  what must not change, as YAML: completion, violations and\n"
           "                        (--baseline-level strict, the default) each robot's order and\n"
           "                        the final positions; --baseline-level completion: not those\n"
           "  --baseline FILE       compares the run with a baseline: exit 0 the same, 1 with\n"
           "                        what differs (positions within the file's tolerance, 1 mm)\n"
           "  --failure-movies DIR  a clip of each unstable placement and final check (at most\n"
           "                        20), as in 'cobuild validate --failure-movies'\n"
           "  --lose-robot ID@T[,ID@T]  faults (besides the world's 'faults:'): robot ID (a1, d0)\n"
           "                        stops for good at T s, with what it carries\n"
           "  --message-loss P      each radio message is lost with probability P (from the seed)\n"
           "  --message-delay S     each radio message arrives S s late\n"
           "  --no-fault-cost       with faults, skip the fault-free run that measures their cost\n" +
           std::string(kFrameOptionsHelp) +
           "Exit: 0 complete without violations, 1 a violation, a deadlock or stuck, 2 bad input.\n";
  }
  if (command == "partition") {
    return "usage: cobuild partition [--points FILE.csv | --random N --dist uniform|gauss --sets K]\n"
           "                        --robots R [--seed S] [--json] [--comm-radius M]\n"
           "                        [--space floor|cones3d] [--variant plain|swap]\n"
           "\n"
           "Runs hull vertex swap (paper section III) to convergence on K random point sets in\n"
           "Q = [0, 10 m]^2 (random masses in (0.1, 1]; z in [0, 3] m for cones3d) or on the\n"
           "points of a CSV file (header x,y,mass or x,y,z,mass), robots deployed at random\n"
           "poses. Prints steps, messages per robot, wall time, sigma(M)/mean point mass for\n"
           "the result and the initial Voronoi partition, whether the closed hulls stayed\n"
           "pairwise disjoint after every step, and whether the robots' hulls equal hulls\n"
           "recomputed from scratch (every step up to 20000 points, else every 1000 and at the end).\n"
           "  --comm-radius M  robots whose hulls are within M metres talk (default: all)\n"
           "  --variant swap   also let neighbours swap a site each when no steal helps\n"
           "Exit: 0 ok, 1 the invariant failed or a set did not converge, 2 bad input.\n";
  }
  if (command == "sweep") {
    return "usage: cobuild sweep WORLD [--assembly A-B] [--delivery A-B] [--seeds A-B | --runs N [--seed S]]\n"
           "                    [--orderings mass,uniform] [--controller NAME,...] [--index K] [--list]\n"
           "                    [--out DIR] [-j N] [--csv FILE] [--junit FILE.xml] [--no-physics]\n"
           "\n"
           "Many runs over controllers x orderings x robot counts x seeds (defaults: the world's),\n"
           "each in a worker process of its own, -j N at a time (default: the cores).\n"
           "  --seeds A-B     the seeds themselves\n"
           "  --runs N        N seeds derived from the base seed --seed S (default: the world's)\n"
           "                  and the replicate number r (SplitMix64): every configuration's run r\n"
           "                  has the same seed\n"
           "  --out DIR       one directory a run (DIR/runs/K: report.json, timeline.csv, row.csv,\n"
           "                  summary.txt, wall.txt), each written whole; DIR/runs.csv (a row a run,\n"
           "                  no wall times: the same for any -j), DIR/summary.csv (per configuration:\n"
           "                  runs, failures, makespan, mean availability and throughput, messages)\n"
           "                  and DIR/wall.csv. Runs finished in DIR are skipped: a killed sweep\n"
           "                  resumes where it stopped.\n"
           "  --index K       only run K: the same run on every machine (Slurm job arrays, GNU\n"
           "                  parallel; scripts/slurm_sweep.sh)\n"
           "  --list          the runs and their numbers (controller, ordering, assembly,\n"
           "                  delivery, replicate)\n"
           "  --csv FILE      runs.csv's rows of the runs asked for, with wall_s\n"
           "  --junit FILE    JUnit XML, a test case per run\n"
           "A line a run as it finishes; on a terminal a progress line (done, failed, time left).\n"
           "Exit: 0 when every run completed without violations, 1 otherwise, 2 bad input.\n";
  }
  if (command == "plot") {
    return "usage: cobuild plot DIR [--output DIR2] [--svg]\n"
           "\n"
           "Plots of a 'cobuild sweep --out DIR' directory into DIR/plots (or DIR2), PNG (and SVG):\n"
           "  availability.png     parts with positive mass over time, mean and 10-90 % band over\n"
           "                       runs, mass ordering against uniform (the paper's Fig. 5)\n"
           "  throughput.png       assembly robots holding a placeable part over time, likewise\n"
           "  parts_per_robot.png  parts each assembly robot placed, over runs\n"
           "  makespan.png         makespan against assembly robots, a line per delivery count\n"
           "  partition_sigma.png  with DIR/partition.jsonl (lines of 'cobuild partition --json'):\n"
           "                       sigma of partition masses against points and robots\n"
           "Runs scripts/plot_sweep.py with python3 and matplotlib (python3-matplotlib).\n"
           "Exit: 0 ok, 2 bad input or matplotlib missing.\n";
  }
  if (command == "render") {
    return "usage: cobuild render RUNLOG [--world WORLD] [--frames DIR] [--movie FILE.mp4]\n"
           "                     [--frame-every S] [--width W] [--height H] [--camera X,Y,Z]\n"
           "                     [--look-at X,Y,Z] [--fov DEG] [--orbit DEG/s] [--no-ghosts]\n"
           "\n"
           "Replays a run log written by 'cobuild run --log' into frames or a movie, without\n"
           "simulating again. The world is the one the log names, or --world.\n" +
           std::string(kFrameOptionsHelp) + "Exit: 0 ok, 2 bad input (or ffmpeg missing for --movie).\n";
  }
  if (command == "derive") {
    return "usage: cobuild derive WORLD|BLUEPRINT [--output FILE] [--diff]\n"
           "\n"
           "Reads Gp and Gr from the blueprint's geometry and the world's robots and writes\n"
           "the blueprint with them (to standard output without --output):\n"
           "  Gp  the parts each part rests on (contact from below within 5 mm), reduced\n"
           "      with validate's physics check: no missing and no superfluous edge\n"
           "  Gr  a part is accessible from where another part on the floor goes when a\n"
           "      robot carrying it fits there and reaches it; an entry when it is within\n"
           "      reach of floor that stays open to the depot\n"
           "  --diff  compare with the hand-written graphs: each edge added or removed, why\n"
           "Exit: 0 ok (with --diff: the graphs agree), 1 they differ, 2 bad input.\n";
  }
  if (command == "generate") {
    std::string out = "usage: cobuild generate NAME [--size N] [--layers L] [--hallway-width W] [--output FILE]\n\n"
                      "Writes a world file (to standard output without --output). The boxes' Gr is\n"
                      "read from their geometry and robots ('cobuild derive'); a size no robot can\n"
                      "build is refused (exit 2) with the reason. Worlds:\n";
    for (const auto& [name, what] : worlds::GeneratorNames()) out += "  " + name + "  " + what + "\n";
    return out;
  }
  return "cobuild - a physics-backed simulator for decentralized robot construction\n"
         "\n"
         "usage: cobuild <command> [options]     (cobuild <command> --help for each)\n"
         "\n"
         "commands:\n"
         "  validate   check a blueprint's graphs, structurally and with Bullet\n"
         "  inspect    show the demanding mass of every part\n"
         "  run        simulate a construction run\n"
         "  partition  run hull vertex swap standalone\n"
         "  sweep      many runs over controllers x orderings x robots x seeds, in parallel, resumable\n"
         "  plot       plots of a sweep's result directory (availability, throughput, work split)\n"
         "  render     replay a run log into frames or a movie\n"
         "  generate   write the shipped worlds (other sizes too)\n"
         "  derive     read Gp and Gr from the geometry; --diff against the blueprint's\n"
         "\n"
         "  --version  print the version\n"
         "\n"
         "exit codes: 0 success, 1 the build or blueprint failed, 2 bad input or usage,\n"
         "            3 internal error\n";
}

}  // namespace cobuild::cli
