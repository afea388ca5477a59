#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "engine/report.h"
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

/// A build order that showed an instability: the shortest prefix of it.
struct UnstableOrder {
  int order{0};                     ///< which random order (0-based)
  std::vector<std::string> prefix;  ///< the placements up to and including the failing one
  std::string part;                 ///< the placement that failed ("final check" for the end)
  std::string detail;
};

/// The result of `cobuild validate` (SPEC §8).
struct ValidationReport {
  std::string source;                          ///< the file validated
  bool ok{false};                              ///< no error found
  int parts{0};
  std::size_t gp_edges{0}, gr_edges{0};
  std::vector<MissingDependency> missing;      ///< not stable with exactly its Gp ancestors
  std::vector<SuperfluousEdge> superfluous;    ///< stands without this parent (a warning)
  std::vector<std::vector<std::string>> cycles;  ///< Gp cycles (ids on one cycle)
  std::vector<std::string> unreachable;        ///< dist = ∞ with nothing placed, or no robot can drive there
  std::vector<std::string> unreachable_detail; ///< why, for the physically unreachable ones
  std::vector<std::string> unstable;           ///< parts that fell in a build order or the final check
  std::vector<UnstableOrder> unstable_orders;  ///< the orders that showed it, shortest prefix
  std::vector<UnstableCheck> unstable_checks;  ///< the checks behind missing and unstable, to be seen again
  bool physics_checked{false};                 ///< whether the Bullet checks ran
  std::string error;                           ///< the input error, if loading failed
};

/// The structural checks of `cobuild validate` on a loaded world: every part
/// reachable through Gr from an entry (the loader already checked ids,
/// types, references and that Gp is acyclic).
ValidationReport ValidateStructure(const models::World& world);

/// Settings of the physical checks of `cobuild validate`.
struct PhysicalValidationOptions {
  int random_orders{3};       ///< random build orders allowed by Gp, each fully simulated
  std::uint64_t seed{1};
  bool suggest_supports{true};  ///< for a missing dependency, try the touching parts
};

/// A random build order allowed by Gp (a random topological order).
std::vector<models::PartIndex> RandomBuildOrder(const models::Blueprint& blueprint, std::mt19937_64& rng);

/// The structural checks, then the physical checks of Gp with Bullet:
/// sufficiency (each part with exactly its Gp ancestors placed: missing
/// dependency), necessity (each edge: superfluous when the part stands
/// without the parent and what depends on it), random build orders, and the
/// final structure. ok = no missing dependency, no instability, nothing
/// unreachable.
ValidationReport ValidateWorld(const models::World& world, const PhysicalValidationOptions& options);

/// The report for a file that failed to load: ok = false, the error, and the
/// cycle when the error is a Gp cycle.
ValidationReport FailedLoadReport(const std::string& source, const models::InputError& error);

/// The report as JSON (SPEC §8 fields first).
std::string ValidationReportJson(const ValidationReport& report);

/// A few human-readable lines.
std::string ValidationSummary(const ValidationReport& report);

}  // namespace cobuild::engine
