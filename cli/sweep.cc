#include "cli/sweep.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <sstream>
#include <tuple>

#include "engine/report.h"
#include "engine/run.h"
#include "models/atomic_file.h"
#include "models/error.h"

namespace cobuild::cli {
namespace fs = std::filesystem;
namespace {

std::string RunName(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu", index);
  return name;
}

// A small file's text, without its trailing newlines.
std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') out.emplace_back();
    else if (c != '\n' && c != '\r') out.back() += c;
  }
  return out;
}

std::string HostName() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "host";
  for (char& c : name) {
    if (c == '.' || c == '/') c = '_';
  }
  return name;
}

// A runs.csv row's status column (the 8th: SweepCsvHeader) says "ok".
bool RowOk(const std::string& row) {
  const std::vector<std::string> cells = SplitCsv(row);
  return cells.size() > 7 && cells[7] == "ok";
}

const char* OrderingName(models::Ordering o) { return o == models::Ordering::kMass ? "mass" : "uniform"; }

// The time-weighted means of availability and throughput over the build (a
// timeline row holds until the next one).
std::pair<double, double> MeanAvailability(const engine::RunReport& r) {
  double area_a = 0.0, area_t = 0.0, span = 0.0;
  for (std::size_t k = 0; k + 1 < r.timeline.size(); ++k) {
    const double dt = r.timeline[k + 1].t - r.timeline[k].t;
    area_a += dt * r.timeline[k].availability;
    area_t += dt * r.timeline[k].throughput;
    span += dt;
  }
  if (span <= 0.0) {
    if (r.timeline.empty()) return {0.0, 0.0};
    return {static_cast<double>(r.timeline.front().availability), static_cast<double>(r.timeline.front().throughput)};
  }
  return {area_a / span, area_t / span};
}

std::string RowOf(const SweepRun& run, const engine::RunReport& r) {
  const auto [availability, throughput] = MeanAvailability(r);
  std::string per_robot;
  for (std::size_t i = 0; i < r.placed_by.size(); ++i) per_robot += (i ? "/" : "") + std::to_string(r.placed_by[i]);
  char row[512];
  std::snprintf(row, sizeof row, "%zu,%s,%s,%d,%d,%d,%llu,%s,%d,%d,%d,%zu,%lld,%d,%d,%.3f,%lld,%.4f,%.4f,%s", run.index,
                r.controller.c_str(), r.ordering.c_str(), run.assembly, run.delivery, run.replicate,
                static_cast<unsigned long long>(run.seed), r.ok() ? "ok" : "failed", r.complete ? 1 : 0,
                r.deadlock ? 1 : 0, r.stuck ? 1 : 0, r.violations.size(), static_cast<long long>(r.refusals), r.placed,
                r.parts, r.makespan_s, static_cast<long long>(r.messages), availability, throughput, per_robot.c_str());
  return row;
}

std::string CrashedRow(const SweepRun& run) {
  char row[256];
  std::snprintf(row, sizeof row, "%zu,%s,%s,%d,%d,%d,%llu,crashed,,,,,,,,,,,,", run.index, run.controller.c_str(),
                OrderingName(run.ordering), run.assembly, run.delivery, run.replicate,
                static_cast<unsigned long long>(run.seed));
  return row;
}

std::string CaseName(const SweepRun& run) {
  return std::to_string(run.index) + ": " + std::to_string(run.assembly) + "+" + std::to_string(run.delivery) +
         " seed " + std::to_string(run.seed) + " " + OrderingName(run.ordering) + " " + run.controller;
}

void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

// A worker: run K, its files written beside its directory, then renamed to it.
[[noreturn]] void Worker(const models::World& world, const SweepRun& run, bool physics, const fs::path& runs) {
  prctl(PR_SET_PDEATHSIG, SIGTERM);  // a killed sweep takes its workers with it
  int code = 0;
  try {
    engine::RunOptions o;
    o.assembly = run.assembly;
    o.delivery = run.delivery;
    o.seed = run.seed;
    o.ordering = run.ordering;
    o.controller = run.controller;
    o.physics = physics;
    o.timeline = true;
    o.log = false;
    const engine::RunReport r = engine::RunConstruction(world, o);
    const fs::path tmp = runs / ("." + RunName(run.index) + ".tmp." + HostName() + "." + std::to_string(getpid()));
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    WriteFile(tmp / "report.json", engine::RunReportJson(r));
    WriteFile(tmp / "timeline.csv", engine::TimelineCsv(r));
    WriteFile(tmp / "row.csv", RowOf(run, r) + "\n");
    WriteFile(tmp / "summary.txt", engine::SweepCaseOf(CaseName(run), r).summary + "\n");
    char wall[32];
    std::snprintf(wall, sizeof wall, "%.3f\n", r.wall_s);
    WriteFile(tmp / "wall.txt", wall);
    fs::rename(tmp, runs / RunName(run.index));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cobuild: error: sweep run %zu: %s\n", run.index, e.what());
    code = 3;
  }
  _exit(code);
}

std::string Duration(double s) {
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%ds", static_cast<int>(s));
  return buf;
}

// summary.csv: per configuration, the runs' counts, and mean and sample
// standard deviation of makespan (complete runs), mean availability and
// messages.
std::string SummaryCsv(const std::vector<std::string>& rows) {
  struct Acc {
    int runs = 0, ok = 0, failed = 0;
    std::vector<double> makespan, availability, throughput, messages;
  };
  std::map<std::tuple<std::string, std::string, int, int>, Acc> by;
  for (const std::string& row : rows) {
    const std::vector<std::string> c = SplitCsv(row);
    Acc& a = by[{c[1], c[2], std::stoi(c[3]), std::stoi(c[4])}];
    ++a.runs;
    if (c[7] != "ok") {
      ++a.failed;
      if (c[7] == "crashed") continue;
    } else {
      ++a.ok;
      a.makespan.push_back(std::stod(c[15]));
    }
    a.messages.push_back(std::stod(c[16]));
    a.availability.push_back(std::stod(c[17]));
    a.throughput.push_back(std::stod(c[18]));
  }
  auto stats = [](const std::vector<double>& v) {
    char buf[64];
    if (v.empty()) return std::string(",");
    double mean = 0.0, sq = 0.0;
    for (double x : v) mean += x;
    const double n = static_cast<double>(v.size());
    mean /= n;
    for (double x : v) sq += (x - mean) * (x - mean);
    std::snprintf(buf, sizeof buf, "%.4f,%.4f", mean, n > 1 ? std::sqrt(sq / (n - 1)) : 0.0);
    return std::string(buf);
  };
  std::string out =
      "controller,ordering,assembly,delivery,runs,ok,failed,makespan_mean,makespan_sd,availability_mean,"
      "availability_sd,throughput_mean,throughput_sd,messages_mean,messages_sd\n";
  for (const auto& [key, a] : by) {
    out += std::get<0>(key) + "," + std::get<1>(key) + "," + std::to_string(std::get<2>(key)) + "," +
           std::to_string(std::get<3>(key)) + "," + std::to_string(a.runs) + "," + std::to_string(a.ok) + "," +
           std::to_string(a.failed) + "," + stats(a.makespan) + "," + stats(a.availability) + "," +
           stats(a.throughput) + "," + stats(a.messages) + "\n";
  }
  return out;
}

void WriteAtomically(const fs::path& path, const std::string& text) {
  std::string error;
  if (!models::WriteFileAtomically(path.string(), text, &error)) throw models::InputError({"cobuild", 0, 0}, error);
}

}  // namespace

std::uint64_t DeriveSeed(std::uint64_t base, int replicate) {
  // SplitMix64 (Steele, Lea, Flood 2014) of base, then of the replicate
  auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  return 1 + mix(mix(base) ^ static_cast<std::uint64_t>(replicate)) % 2147483646ULL;
}

std::string SweepCsvHeader() {
  return "index,controller,ordering,assembly,delivery,replicate,seed,status,complete,deadlock,stuck,violations,"
         "refused,placed,parts,makespan_s,messages,mean_availability,mean_throughput,placed_per_robot";
}

SweepResult RunSweep(const models::World& world, const std::vector<SweepRun>& runs, const SweepSettings& settings) {
  fs::path dir = settings.out_dir;
  const bool temporary = dir.empty();
  std::error_code ec;
  if (temporary) {
    std::string templ = (fs::temp_directory_path() / "cobuild-sweep-XXXXXX").string();
    if (mkdtemp(templ.data()) == nullptr) throw models::InputError({"cobuild", 0, 0}, "cannot make a temporary directory");
    dir = templ;
  }
  const fs::path run_dir = dir / "runs";
  fs::create_directories(run_dir, ec);
  if (ec) throw models::InputError({dir.string(), 0, 0}, "cannot make the sweep's directory: " + ec.message());
  // what a killed sweep on this machine left half written (not the halves
  // other sweeps sharing DIR are writing now: their workers are alive)
  const std::string host = HostName();
  for (const auto& entry : fs::directory_iterator(run_dir)) {
    const std::string name = entry.path().filename().string();
    const auto at = name.rfind(".tmp." + host + ".");
    if (name.rfind('.', 0) != 0 || at == std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::atol(name.c_str() + at + 6 + host.size()));
    if (pid > 0 && kill(pid, 0) != 0 && errno == ESRCH) fs::remove_all(entry.path(), ec);
  }

  SweepResult result;
  std::vector<std::string> row(runs.size()), summary(runs.size());
  std::vector<double> wall(runs.size(), 0.0);
  std::vector<char> finished(runs.size(), 0);
  auto collect = [&](std::size_t k) {
    const fs::path d = run_dir / RunName(runs[k].index);
    if (!fs::exists(d / "row.csv", ec)) return false;
    row[k] = Slurp(d / "row.csv");
    summary[k] = Slurp(d / "summary.txt");
    wall[k] = std::atof(Slurp(d / "wall.txt").c_str());
    finished[k] = 1;
    return true;
  };
  std::vector<std::size_t> queue;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (collect(k)) ++result.resumed;
    else queue.push_back(k);
  }

  if (result.resumed > 0) {
    std::fprintf(stderr, "sweep: %d of %zu runs are finished in %s already\n", result.resumed, runs.size(),
                 dir.string().c_str());
  }
  const bool tty = isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, done_now = 0;
  int failed = 0;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (finished[k] && !RowOk(row[k])) ++failed;
  }
  auto progress = [&] {
    if (!tty) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::size_t done = result.resumed + done_now, left = runs.size() - done;
    std::string eta = done_now > 0 ? ", " + Duration(elapsed / static_cast<double>(done_now) * static_cast<double>(left)) + " left" : "";
    std::fprintf(stderr, "\r\033[K[%zu/%zu] %d failed, %zu running%s", done, runs.size(), failed, running.size(),
                 eta.c_str());
    std::fflush(stderr);
  };
  const int jobs = std::max(1, settings.jobs);
  std::fflush(stdout);
  progress();
  while (next < queue.size() || !running.empty()) {
    while (next < queue.size() && static_cast<int>(running.size()) < jobs) {
      const std::size_t k = queue[next++];
      const pid_t pid = fork();
      if (pid < 0) throw models::InputError({"cobuild", 0, 0}, "cannot start a sweep worker (fork failed)");
      if (pid == 0) Worker(world, runs[k], settings.physics, run_dir);
      running[pid] = k;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t k = it->second;
    running.erase(it);
    ++done_now;
    const bool exited_ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (!exited_ok || !collect(k)) {
      row[k] = CrashedRow(runs[k]);
      summary[k] = CaseName(runs[k]) + ": the worker died without a result (" +
                   (WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status)) : "exit " + std::to_string(WEXITSTATUS(status))) +
                   ")";
      ++result.crashed;
    }
    if (!RowOk(row[k])) ++failed;
    if (tty) std::fprintf(stderr, "\r\033[K");
    std::printf("%zu: %s\n", runs[k].index, summary[k].substr(0, summary[k].find('\n')).c_str());
    std::fflush(stdout);
    progress();
  }
  if (tty) std::fprintf(stderr, "\n");

  for (std::size_t k = 0; k < runs.size(); ++k) {
    result.rows.push_back(row[k]);
    result.wall_s.push_back(wall[k]);
    engine::SweepCase c;
    c.name = CaseName(runs[k]);
    c.ok = RowOk(row[k]);
    c.summary = summary[k];
    c.seconds = wall[k];
    result.cases.push_back(std::move(c));
  }
  result.failed = failed;
  if (temporary) {
    fs::remove_all(dir, ec);
  } else {
    // the aggregate of every run in DIR (with --index, more than this call's):
    // the finished ones, and this call's crashed ones
    std::map<std::size_t, std::string> all, walls;
    for (const auto& entry : fs::directory_iterator(run_dir)) {
      const std::string name = entry.path().filename().string();
      const bool numbered = !name.empty() && name.find_first_not_of("0123456789") == std::string::npos;
      if (!numbered || !fs::exists(entry.path() / "row.csv", ec)) continue;
      all[std::stoul(name)] = Slurp(entry.path() / "row.csv");
      walls[std::stoul(name)] = Slurp(entry.path() / "wall.txt");
    }
    for (std::size_t k = 0; k < runs.size(); ++k) all.emplace(runs[k].index, row[k]);
    std::vector<std::string> rows;
    for (const auto& [index, r] : all) rows.push_back(r);
    std::string wall_csv = "index,wall_s\n";
    for (const auto& [index, w] : walls) wall_csv += std::to_string(index) + "," + w + "\n";
    std::string csv = SweepCsvHeader() + "\n";
    for (const std::string& r : rows) csv += r + "\n";
    WriteAtomically(dir / "runs.csv", csv);
    WriteAtomically(dir / "summary.csv", SummaryCsv(rows));
    WriteAtomically(dir / "wall.csv", wall_csv);
  }
  return result;
}

}  // namespace cobuild::cli
