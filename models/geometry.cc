#include "models/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cobuild::models {

const std::vector<Eigen::AlignedBox3d>& PartBounds(const Blueprint& bp) { return bp.part_bounds(); }

Eigen::AlignedBox3d WallBounds(const Wall& wall) {
  const Eigen::AlignedBox3d local(-0.5 * wall.extents, 0.5 * wall.extents);
  Eigen::AlignedBox3d out;
  for (int c = 0; c < 8; ++c) {
    out.extend(wall.position + wall.rotation * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  }
  return out;
}

double BoxPenetration(const OrientedBox& a, const OrientedBox& b) {
  const Eigen::Vector3d d = b.centre - a.centre;
  double depth = std::numeric_limits<double>::infinity();
  auto on = [&](const Eigen::Vector3d& axis) {
    const double n = axis.norm();
    if (n < 1e-9) return;  // parallel edges: their cross product is no axis
    const Eigen::Vector3d l = axis / n;
    const double ra = (a.axes.transpose() * l).cwiseAbs().dot(a.half);
    const double rb = (b.axes.transpose() * l).cwiseAbs().dot(b.half);
    depth = std::min(depth, ra + rb - std::abs(l.dot(d)));
  };
  for (int i = 0; i < 3; ++i) {
    on(a.axes.col(i));
    on(b.axes.col(i));
    for (int j = 0; j < 3; ++j) on(a.axes.col(i).cross(b.axes.col(j)));
  }
  return depth;
}

std::optional<OrientedBox> InnerBox(const PartType& type, const Eigen::Vector3d& position,
                                    const Eigen::Quaterniond& rotation) {
  if (const auto* box = std::get_if<Box>(&type.shape)) return OrientedBox{position, rotation.toRotationMatrix(), 0.5 * box->extents};
  if (const auto* cylinder = std::get_if<Cylinder>(&type.shape)) {
    const double side = cylinder->radius / std::sqrt(2.0);  // half the inscribed square's side
    return OrientedBox{position, rotation.toRotationMatrix(), {side, side, 0.5 * cylinder->length}};
  }
  return std::nullopt;
}

}  // namespace cobuild::models
