#pragma once
// The model airplane of the paper's evaluation (V-A): scaffolding, mesh skin
// panels and wings (worlds/README.md describes its constraint families).

#include "worlds/generators/shipped.h"

namespace cobuild::worlds {

/// The airplane world with `stations` stations along the fuselage (at least
/// 6: the wings span the middle 5) and `storeys` storeys of scaffolding,
/// with its two mesh files.
GeneratedWorld AirplaneWorld(int stations, int storeys);

}  // namespace cobuild::worlds
