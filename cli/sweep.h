#pragma once
// `cobuild sweep`: many runs of one world, each in a worker process of its
// own (a run that crashes takes only its worker with it), their results in
// a directory that a killed sweep resumes from.
//
//   DIR/runs/K/report.json    run K's report (SPEC §8)
//   DIR/runs/K/timeline.csv   its availability and throughput over time
//   DIR/runs/K/row.csv        its row of runs.csv
//   DIR/runs/K/summary.txt    its summary line, and what went wrong
//   DIR/runs/K/wall.txt       its wall time, s
//   DIR/runs.csv              every run's row, by index (no wall times: the
//                             same sweep gives the same file, whatever -j)
//   DIR/summary.csv           per configuration (controller, ordering, robots)
//   DIR/wall.csv              index, wall_s
// A run's directory appears whole (written beside it, then renamed): one
// that exists is finished, and a resumed sweep skips it.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/junit.h"
#include "models/world.h"

namespace cobuild::cli {

/// One run of a sweep. Runs are numbered in a fixed order (controller,
/// ordering, assembly, delivery, replicate), so that an index names the same
/// run on every machine.
struct SweepRun {
  std::size_t index{0};
  std::string controller;
  models::Ordering ordering{models::Ordering::kMass};
  int assembly{1}, delivery{1};
  int replicate{0};  ///< which seed of the sweep's list
  std::uint64_t seed{1};
};

/// The seed of replicate r of a sweep whose base seed is `base` (--runs N):
/// SplitMix64 of the pair, in 1..2^31-1. Every configuration's replicate r
/// has the same seed, so configurations are compared run for run.
std::uint64_t DeriveSeed(std::uint64_t base, int replicate);

struct SweepSettings {
  std::string out_dir;  ///< where the results go (a fresh temporary one when empty)
  int jobs{1};          ///< worker processes at once
  bool physics{true};
};

struct SweepResult {
  std::vector<std::string> rows;  ///< runs.csv's rows of the runs asked for, by index
  std::vector<double> wall_s;     ///< their wall times
  std::vector<engine::SweepCase> cases;
  int failed{0};    ///< runs not complete, or with violations
  int crashed{0};   ///< workers that died without a result (counted as failed)
  int resumed{0};   ///< runs found finished in DIR
};

/// runs.csv's header.
std::string SweepCsvHeader();

/// Runs `runs` (those not finished in settings.out_dir), settings.jobs at a
/// time, printing a line a run to stdout as it finishes and, on a terminal,
/// a progress line (done, failed, time left) to stderr. Throws
/// models::InputError when the directory cannot be made.
SweepResult RunSweep(const models::World& world, const std::vector<SweepRun>& runs, const SweepSettings& settings);

}  // namespace cobuild::cli
