#include "models/geometry.h"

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

}  // namespace cobuild::models
