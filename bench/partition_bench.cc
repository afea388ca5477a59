// Hull vertex swap against a centralized reference on the same sets, in the
// same run (issue #22): the sets of `cobuild partition --random N --robots K`
// (same seeds, same deployment poses), hull vertex swap stepped to
// convergence (the steps timed, as `cobuild partition` times them), and an
// exact centralized solver of the balanced assignment: a transport problem
// (each site ships its mass, each robot takes the same share, the cost is
// the squared distance from the site to the robot's pose) solved by LEMON's
// network simplex on integer masses, then rounded (each site to the robot
// that takes most of it). Prints per solver the median and max time per set
// and σ(M) / mean point mass (mean and worst), and the ratio of the medians.
//
// Usage: partition_bench [POINTS] [ROBOTS] [SETS] [plain|swap] [uniform|gauss]
//        (defaults 500 12 300 swap uniform)
#include <lemon/network_simplex.h>
#include <lemon/smart_graph.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "controller/hull_vertex_swap.h"
#include "controller/partition_experiment.h"

namespace {

using cobuild::controller::Site;

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// σ of the robots' masses over the mean point mass.
double SigmaRatio(const std::vector<double>& robot_mass, double mean_point) {
  double mean = 0.0;
  for (double m : robot_mass) mean += m;
  mean /= static_cast<double>(robot_mass.size());
  double var = 0.0;
  for (double m : robot_mass) var += (m - mean) * (m - mean);
  return std::sqrt(var / static_cast<double>(robot_mass.size())) / mean_point;
}

// The centralized reference: each robot's mass after the balanced transport
// is rounded to whole sites.
std::vector<double> TransportPartition(const std::vector<Site>& sites, const std::vector<Eigen::Vector3d>& poses) {
  constexpr double kUnits = 1e6;  // the total mass in integer units
  const int n = static_cast<int>(sites.size()), k = static_cast<int>(poses.size());
  double total = 0.0;
  for (const Site& s : sites) total += s.mass;
  lemon::SmartDigraph g;
  std::vector<lemon::SmartDigraph::Node> site_node, robot_node;
  for (int i = 0; i < n; ++i) site_node.push_back(g.addNode());
  for (int r = 0; r < k; ++r) robot_node.push_back(g.addNode());
  lemon::SmartDigraph::NodeMap<long long> supply(g);
  long long units = 0;
  for (int i = 0; i < n; ++i) {
    supply[site_node[i]] = std::llround(sites[i].mass / total * kUnits);
    units += supply[site_node[i]];
  }
  for (int r = 0; r < k; ++r) supply[robot_node[r]] = -(units / k + (r < units % k ? 1 : 0));
  lemon::SmartDigraph::ArcMap<long long> cost(g);
  std::vector<lemon::SmartDigraph::Arc> arcs;
  arcs.reserve(static_cast<std::size_t>(n) * k);
  for (int i = 0; i < n; ++i) {
    for (int r = 0; r < k; ++r) {
      const lemon::SmartDigraph::Arc a = g.addArc(site_node[i], robot_node[r]);
      cost[a] = std::llround((sites[i].position - poses[r]).head<2>().squaredNorm() * 1e4);  // cm²
      arcs.push_back(a);
    }
  }
  lemon::NetworkSimplex<lemon::SmartDigraph, long long, long long> simplex(g);
  simplex.costMap(cost).supplyMap(supply);
  if (simplex.run() != lemon::NetworkSimplex<lemon::SmartDigraph, long long, long long>::OPTIMAL) {
    std::fprintf(stderr, "partition_bench: the transport problem has no optimum\n");
    std::exit(1);
  }
  std::vector<double> mass(static_cast<std::size_t>(k), 0.0);
  for (int i = 0; i < n; ++i) {
    int best = 0;
    for (int r = 1; r < k; ++r) {
      if (simplex.flow(arcs[static_cast<std::size_t>(i) * k + r]) > simplex.flow(arcs[static_cast<std::size_t>(i) * k + best])) best = r;
    }
    mass[best] += sites[i].mass;
  }
  return mass;
}

}  // namespace

int main(int argc, char** argv) {
  namespace c = cobuild::controller;
  const int points = argc > 1 ? std::atoi(argv[1]) : 500;
  const int robots = argc > 2 ? std::atoi(argv[2]) : 12;
  const int sets = argc > 3 ? std::atoi(argv[3]) : 300;
  const std::string variant = argc > 4 ? argv[4] : "swap";
  const std::string dist = argc > 5 ? argv[5] : "uniform";
  if (points < 1 || robots < 1 || sets < 1 || (variant != "plain" && variant != "swap") ||
      (dist != "uniform" && dist != "gauss")) {
    std::fprintf(stderr, "usage: partition_bench [POINTS] [ROBOTS] [SETS] [plain|swap] [uniform|gauss]\n");
    return 2;
  }
  c::PartitionSettings settings;
  settings.comm_radius = 1e9;  // as `cobuild partition --random`: every robot in range
  settings.pair_swaps = variant == "swap";
  const c::PointDistribution distribution = dist == "gauss" ? c::PointDistribution::kGauss : c::PointDistribution::kUniform;
  std::vector<double> hvs_ms, ref_ms, hvs_sigma, ref_sigma;
  bool converged = true;
  for (int k = 0; k < sets; ++k) {
    const std::uint64_t seed = c::SetSeed(1, k);
    const c::PointSet set = c::RandomPointSet(seed, points, distribution);
    const std::vector<Eigen::Vector3d> poses = c::DeploymentPoses(set, robots, seed);
    double mean_point = 0.0;
    for (double m : set.masses) mean_point += m;
    mean_point /= static_cast<double>(set.masses.size());
    // the two solvers alternate set by set, so that both see the same host
    {
      c::HullVertexSwap hvs(c::MergeSites(set.positions, set.masses, true), poses, settings);
      double wall = 0.0;
      for (int step = 0; step < settings.max_steps && !hvs.converged(); ++step) {
        const auto t0 = std::chrono::steady_clock::now();
        hvs.Step();
        wall += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      }
      converged = converged && hvs.converged();
      std::vector<double> mass;
      for (int r = 0; r < robots; ++r) mass.push_back(hvs.mass_of(r));
      hvs_ms.push_back(wall);
      hvs_sigma.push_back(SigmaRatio(mass, mean_point));
    }
    {
      const std::vector<Site> sites = c::MergeSites(set.positions, set.masses, true);
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<double> mass = TransportPartition(sites, poses);
      ref_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      ref_sigma.push_back(SigmaRatio(mass, mean_point));
    }
  }
  auto mean = [](const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  auto worst = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); };
  std::printf("%d sets of %d points (%s), %d robots; hull vertex swap %s%s\n", sets, points, dist.c_str(), robots,
              variant.c_str(), converged ? ", converged on every set" : ", NOT converged on every set");
  std::printf("| solver | median ms/set | max ms/set | σ/mean point mean | worst |\n| --- | ---: | ---: | ---: | ---: |\n");
  std::printf("| hull vertex swap (%s) | %.3f | %.3f | %.3f | %.3f |\n", variant.c_str(), Median(hvs_ms), worst(hvs_ms),
              mean(hvs_sigma), worst(hvs_sigma));
  std::printf("| balanced transport, network simplex, rounded | %.3f | %.3f | %.3f | %.3f |\n", Median(ref_ms),
              worst(ref_ms), mean(ref_sigma), worst(ref_sigma));
  std::printf("ratio of the medians (hull vertex swap / transport): %.2f\n", Median(hvs_ms) / Median(ref_ms));
  return converged ? 0 : 1;
}
