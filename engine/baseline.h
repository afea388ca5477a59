#pragma once
// Baselines: what must not change in a build or a validation, as a plain
// YAML file that reviews well in a diff. `cobuild run WORLD
// --save-baseline FILE` writes one, `--baseline FILE` compares a run with it
// (the same for validate). Discrete results are compared exactly; final
// positions within the file's `final_position_tolerance_m` (default 1 mm:
// float noise across machines and compilers moves a settled part by
// micrometres; a part that slid or tipped moves by millimetres).
//
// A run baseline at `level: strict` holds completion, the violations (kind
// and part), each assembly robot's placements in order, and each part's
// position after the final check; at `level: completion`, completion and
// the violations only (for builds whose order may change: another seed,
// another controller). A validation baseline holds its verdicts: ok, the
// missing dependencies, superfluous edges, unreachable and unstable parts.

#include <string>
#include <vector>

#include "engine/report.h"
#include "engine/validation.h"

namespace cobuild::engine {

enum class BaselineLevel { kStrict, kCompletion };

std::string RunBaselineYaml(const RunReport& report, BaselineLevel level);
std::string ValidationBaselineYaml(const ValidationReport& report);

/// What differs from the baseline in `text` (read from `file`), one
/// readable line each (which part, what changed, by how much); empty when
/// nothing does. Throws models::InputError (FILE:LINE:COL) for a file that
/// is not such a baseline.
std::vector<std::string> CompareRunBaseline(const std::string& text, const std::string& file, const RunReport& report);
std::vector<std::string> CompareValidationBaseline(const std::string& text, const std::string& file,
                                                   const ValidationReport& report);

}  // namespace cobuild::engine
