#pragma once
// Floor and bounding-box geometry of parts and walls at their target poses,
// shared by the planners, the checks and the controllers.

#include <Eigen/Geometry>
#include <vector>

#include "models/world.h"

namespace cobuild::models {

/// The world-frame bounding boxes of every part at its target pose.
std::vector<Eigen::AlignedBox3d> PartBounds(const Blueprint& blueprint);
/// A wall's world-frame bounding box.
Eigen::AlignedBox3d WallBounds(const Wall& wall);
/// The floor footprint of a box (its x-y extent).
inline Eigen::AlignedBox2d Footprint(const Eigen::AlignedBox3d& box) { return {box.min().head<2>(), box.max().head<2>()}; }
/// The distance from p to the box (0 inside).
inline double BoxDistance(const Eigen::AlignedBox2d& box, const Eigen::Vector2d& p) {
  return (box.min() - p).cwiseMax(p - box.max()).cwiseMax(Eigen::Vector2d::Zero()).norm();
}

}  // namespace cobuild::models
