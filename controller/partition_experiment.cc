#include "controller/partition_experiment.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string_view>

#include "models/blueprint.h"
#include "models/error.h"

namespace cobuild::controller {

PointSet RandomPointSet(std::uint64_t seed, int n, PointDistribution distribution) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(5.0, 1.5);
  PointSet set;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p;
    if (distribution == PointDistribution::kUniform) {
      p = {10.0 * unit(rng), 10.0 * unit(rng), 3.0 * unit(rng)};
    } else {
      p = {std::clamp(gauss(rng), 0.0, 10.0), std::clamp(gauss(rng), 0.0, 10.0), 3.0 * unit(rng)};
    }
    set.positions.push_back(p);
    set.masses.push_back(0.1 + 0.9 * unit(rng));
  }
  return set;
}

std::vector<Eigen::Vector3d> DeploymentPoses(const PointSet& set, int robots, std::uint64_t seed) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  for (const auto& p : set.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> poses;
  for (int r = 0; r < robots; ++r) {
    poses.push_back(lo + (hi - lo).cwiseProduct(Eigen::Vector3d(unit(rng), unit(rng), unit(rng))));
  }
  return poses;
}

std::uint64_t SetSeed(std::uint64_t seed, int k) { return seed * 1000003ULL + static_cast<std::uint64_t>(k); }

ExperimentResult RunExperiment(const ExperimentConfig& config, int points, PointDistribution distribution,
                               const std::vector<PointSet>& given) {
  ExperimentResult out;
  const int count = given.empty() ? config.sets : static_cast<int>(given.size());
  std::vector<double> walls;
  double messages = 0.0;
  for (int k = 0; k < count; ++k) {
    const std::uint64_t seed = SetSeed(config.seed, k);
    const PointSet set = given.empty() ? RandomPointSet(seed, points, distribution) : given[k];
    std::vector<Site> sites = MergeSites(set.positions, set.masses, config.settings.planar);
    double mean_point = 0.0;
    for (double m : set.masses) mean_point += m;
    mean_point /= static_cast<double>(std::max<std::size_t>(set.masses.size(), 1));
    HullVertexSwap hvs(std::move(sites), DeploymentPoses(set, config.robots, seed), config.settings);
    const double voronoi = hvs.MassStddev() / mean_point;
    bool held = hvs.HullsPairwiseDisjoint();
    bool matched = hvs.HullsMatchPartitions();
    const bool rebuild_every_step = static_cast<int>(set.positions.size()) <= config.rebuild_hulls_every_step_up_to;
    out.rebuilt_every_step = out.rebuilt_every_step && rebuild_every_step;
    double wall = 0.0;
    int steps = 0;
    while (steps < config.settings.max_steps) {
      const auto t0 = std::chrono::steady_clock::now();
      hvs.Step();
      wall += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      ++steps;
      if (config.check_invariant_every_step) {
        held = held && hvs.HullsPairwiseDisjoint();
        if (rebuild_every_step || steps % 1000 == 0) matched = matched && hvs.HullsMatchPartitions();
      }
      if (hvs.converged()) break;
    }
    held = held && hvs.HullsPairwiseDisjoint();
    matched = matched && hvs.HullsMatchPartitions();
    out.hulls_matched = out.hulls_matched && matched;
    out.all_converged = out.all_converged && hvs.converged();
    out.invariant_held = out.invariant_held && held;
    const double ratio = hvs.MassStddev() / mean_point;
    out.sigma_ratio_mean += ratio;
    out.sigma_ratio_worst = std::max(out.sigma_ratio_worst, ratio);
    out.voronoi_ratio_mean += voronoi;
    out.voronoi_ratio_worst = std::max(out.voronoi_ratio_worst, voronoi);
    out.steps_mean += steps;
    out.steps_max = std::max<double>(out.steps_max, steps);
    for (int r = 0; r < hvs.robots(); ++r) messages += static_cast<double>(hvs.messages_sent(r));
    walls.push_back(wall);
  }
  out.sets = count;
  if (count > 0) {
    out.sigma_ratio_mean /= count;
    out.voronoi_ratio_mean /= count;
    out.steps_mean /= count;
    out.messages_per_robot_mean = messages / (static_cast<double>(count) * config.robots);
    double sum = 0.0;
    for (double w : walls) sum += w;
    out.wall_ms_mean = sum / count;
    out.wall_ms_max = *std::max_element(walls.begin(), walls.end());
    std::sort(walls.begin(), walls.end());
    out.wall_ms_median = walls[walls.size() / 2];
  }
  return out;
}

PointSet ParsePointsCsv(std::string_view text, const std::string& path) {
  PointSet set;
  std::size_t at = 0;
  int line = 0;
  int columns = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::string row(text.substr(at, end - at));
    at = end + 1;
    ++line;
    if (!row.empty() && row.back() == '\r') row.pop_back();
    if (row.empty()) continue;
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = row.find(',', start);
      cells.push_back(row.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    for (auto& c : cells) {
      while (!c.empty() && c.front() == ' ') c.erase(c.begin());
      while (!c.empty() && c.back() == ' ') c.pop_back();
    }
    if (columns == 0) {
      if (cells == std::vector<std::string>{"x", "y", "mass"}) columns = 3;
      else if (cells == std::vector<std::string>{"x", "y", "z", "mass"}) columns = 4;
      else throw models::InputError({path, line, 1}, "the header must be 'x,y,mass' or 'x,y,z,mass'");
      continue;
    }
    if (static_cast<int>(cells.size()) != columns) {
      throw models::InputError({path, line, 1}, "expected " + std::to_string(columns) + " values, got " +
                                            std::to_string(cells.size()));
    }
    std::vector<double> v(cells.size());
    int column = 1;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      char* end_ptr = nullptr;
      v[k] = std::strtod(cells[k].c_str(), &end_ptr);
      if (cells[k].empty() || *end_ptr != '\0' || !std::isfinite(v[k])) {
        throw models::InputError({path, line, column}, "expected a number, got '" + cells[k] + "'");
      }
      column += static_cast<int>(cells[k].size()) + 1;
    }
    const double mass = v.back();
    if (mass < 0.0) throw models::InputError({path, line, column}, "mass must be >= 0");
    for (std::size_t k = 0; k + 1 < v.size(); ++k) {
      if (std::abs(v[k]) > models::BlueprintLimits::kMaxCoordinate) {
        throw models::InputError({path, line, 1}, "coordinate " + cells[k] + " is absurd (limit " +
                                              std::to_string(static_cast<int>(models::BlueprintLimits::kMaxCoordinate)) +
                                              " m)");
      }
    }
    set.positions.push_back({v[0], v[1], columns == 4 ? v[2] : 0.0});
    set.masses.push_back(mass);
  }
  if (set.positions.empty()) throw models::InputError({path, 0, 0}, "no points");
  return set;
}

}  // namespace cobuild::controller
