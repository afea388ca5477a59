#pragma once

#include <string>
#include <vector>

#include "models/error.h"
#include "models/world.h"

namespace cobuild::engine {

/// A part that is not stable with exactly its Gp ancestors placed.
struct MissingDependency {
  std::string part;
  std::string detail;
};

/// A Gp edge (from, to) that `to` does not need to stand.
struct SuperfluousEdge {
  std::string from, to;
};

/// The result of `cobuild validate` (SPEC §8).
struct ValidationReport {
  std::string source;                          ///< the file validated
  bool ok{false};                              ///< no error found
  int parts{0};
  std::size_t gp_edges{0}, gr_edges{0};
  std::vector<MissingDependency> missing;      ///< physical check (engine issue)
  std::vector<SuperfluousEdge> superfluous;    ///< physical check (engine issue)
  std::vector<std::vector<std::string>> cycles;  ///< Gp cycles (ids on one cycle)
  std::vector<std::string> unreachable;        ///< parts with dist = ∞ when nothing is placed
  std::vector<std::string> unstable;           ///< physical check (engine issue)
  bool physics_checked{false};                 ///< whether the Bullet checks ran
  std::string error;                           ///< the input error, if loading failed
};

/// The structural checks of `cobuild validate` on a loaded world: every part
/// reachable through Gr from an entry (the loader already checked ids,
/// types, references and that Gp is acyclic).
ValidationReport ValidateStructure(const models::World& world);

/// The report for a file that failed to load: ok = false, the error, and the
/// cycle when the error is a Gp cycle.
ValidationReport FailedLoadReport(const std::string& source, const models::InputError& error);

/// The report as JSON (SPEC §8 fields first).
std::string ValidationReportJson(const ValidationReport& report);

/// A few human-readable lines.
std::string ValidationSummary(const ValidationReport& report);

}  // namespace cobuild::engine
