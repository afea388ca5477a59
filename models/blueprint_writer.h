#pragma once

#include <string>

#include "models/blueprint.h"

namespace cobuild::models {

/// Writes a blueprint in the file format of SPEC §2, one flow-style line per
/// part, numbers in shortest round-trip form: loading the text gives back an
/// equal blueprint (mesh paths as they were written). Generators use it.
std::string BlueprintToYaml(const Blueprint& blueprint);

/// A number in the shortest form that reads back to the same double.
std::string FormatNumber(double value);

}  // namespace cobuild::models
