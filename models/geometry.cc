#include "models/geometry.h"

namespace cobuild::models {

std::vector<Eigen::AlignedBox3d> PartBounds(const Blueprint& bp) {
  std::vector<Eigen::AlignedBox3d> out;
  out.reserve(static_cast<std::size_t>(bp.size()));
  for (PartIndex v = 0; v < bp.size(); ++v) {
    const Eigen::AlignedBox3d local = ShapeBounds(bp.type_of(v).shape);
    Eigen::AlignedBox3d box;
    for (int corner = 0; corner < 8; ++corner) {
      box.extend(bp.part(v).position + bp.part(v).rotation * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
    }
    out.push_back(box);
  }
  return out;
}

Eigen::AlignedBox3d WallBounds(const Wall& wall) {
  const Eigen::AlignedBox3d local(-0.5 * wall.extents, 0.5 * wall.extents);
  Eigen::AlignedBox3d out;
  for (int c = 0; c < 8; ++c) {
    out.extend(wall.position + wall.rotation * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  }
  return out;
}

}  // namespace cobuild::models
