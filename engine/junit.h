#pragma once
// JUnit XML reports, the dialect GitLab, GitHub Actions test reporters and
// Jenkins read: <testsuites> holding one <testsuite> of <testcase>s, a failing
// case with a <failure message="..."> whose text is the whole story, times
// in seconds. tests/data/junit.xsd is the schema the tests check them with.

#include <string>
#include <vector>

#include "engine/report.h"
#include "engine/validation.h"
#include "models/blueprint.h"

namespace cobuild::engine {

/// `cobuild validate`: one case per part (stable with its Gp ancestors,
/// reachable, stands in every simulated build order; failures carry the
/// check's text and the fix validate suggests; superfluous edges to it are
/// printed as warnings in its system-out), and one for Gp's cycles. A file
/// that did not load is one failing case. `blueprint` is null then.
std::string ValidationJUnit(const ValidationReport& report, const models::Blueprint* blueprint, double seconds);

/// `cobuild run`: one case per rule (complete, order_gp, shut_in, unstable,
/// final_unstable), each failing with the violations of that rule.
std::string RunJUnit(const RunReport& report);

/// One run of a sweep.
struct SweepCase {
  std::string name;     ///< e.g. "3+2 seed 1 mass paper"
  bool ok{false};       ///< complete without violations
  std::string summary;  ///< the run's summary line (and what went wrong)
  double seconds{0.0};
};
/// A run of a sweep as its case: its summary line, and when it failed why
/// (as RunJUnit says it).
SweepCase SweepCaseOf(std::string name, const RunReport& report);
/// `cobuild sweep`: one case per run.
std::string SweepJUnit(const std::string& world, const std::vector<SweepCase>& cases);

}  // namespace cobuild::engine
