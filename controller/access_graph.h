#pragma once
// The reachability graph Gr read from geometry for ground robots (SPEC §1,
// "a robot standing at the location of w can access u", read physically).
// `cobuild derive` writes it; the generators use it where hand-written rules
// fail.

#include <vector>

#include "models/world.h"

namespace cobuild::controller {

using models::PartIndex;

/// A part whose bottom is within this of the floor stands on it: its place
/// is a place a robot may stand on (m).
constexpr double kOnTheFloor = 0.01;

/// A derived Gr: per part, the parts from whose location it is accessible,
/// and whether it is an entry.
struct DerivedAccess {
  std::vector<std::vector<PartIndex>> access_from;
  std::vector<char> entry;
};

/// Gr for the world's ground robots, with their radius, their load's
/// footprint and their reach (controller/floor_planner.h):
/// - u is an entry when a robot can stand within reach of it (no wall
///   between) on floor that stays connected to the depot when everything is
///   built, clear of u's own footprint;
/// - w is in access_from(u) when w stands on the floor (its bottom within
///   1 cm of it, low enough to be in the robots' way) and a robot carrying u
///   fits, at some heading, where w goes (w's footprint centre, among the
///   walls) and reaches u from there.
/// Parts that rest on others are no standing place: the floor under them is
/// the part below's.
DerivedAccess DeriveAccess(const models::World& world);

}  // namespace cobuild::controller
