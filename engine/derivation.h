#pragma once
// `cobuild derive`: a blueprint's Gp and Gr read from its geometry and the
// world's robots, and how they differ from the hand-written ones.

#include <string>
#include <vector>

#include "models/world.h"

namespace cobuild::engine {

using models::PartIndex;

/// A derived graph for every part, with the reasons.
struct Derivation {
  std::vector<std::vector<PartIndex>> needs;        ///< Gp parents
  std::vector<std::vector<PartIndex>> access_from;  ///< Gr
  std::vector<char> entry;
  /// Parts the derivation could not make stable with what they touch (from
  /// below, then beside): fasten them, or add a support. Their needs are
  /// every part they rest on.
  std::vector<std::string> not_stable;
};

/// Gp: the parts each part rests on (bounding boxes in contact from below,
/// overlapping in x-y, within 5 mm), reduced with the physics check of
/// `validate` (each part with exactly its ancestors placed; each edge, with
/// the parent and what depends on it taken away): an edge the part stands
/// without is dropped; a part not stable on what is below it gets the parts
/// beside it that come before it too. Gr: controller::DeriveAccess.
Derivation DeriveGraphs(const models::World& world);

/// The blueprint with the derived graphs (YAML, SPEC §2).
std::string DerivedBlueprintYaml(const models::Blueprint& blueprint, const Derivation& derived);

/// The derived graphs against the hand-written ones: edge counts, then
/// every edge added or removed and why.
std::string DerivationDiff(const models::World& world, const Derivation& derived);

}  // namespace cobuild::engine
