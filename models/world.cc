#include "models/world.h"

namespace cobuild::models {

SiteRect DefaultSite(const Blueprint& blueprint) {
  Eigen::AlignedBox2d floor;
  for (PartIndex v = 0; v < blueprint.size(); ++v) {
    const Eigen::AlignedBox3d local = ShapeBounds(blueprint.type_of(v).shape);
    const double r = local.max().head<2>().norm();
    const Eigen::Vector2d at = blueprint.part(v).position.head<2>();
    floor.extend(at - Eigen::Vector2d(r, r));
    floor.extend(at + Eigen::Vector2d(r, r));
  }
  const Eigen::Vector2d margin(0.5, 0.5);
  return {floor.min() - margin, floor.max() + margin};
}

Eigen::Vector2d DefaultDepot(const SiteRect& site) {
  return {site.max.x() + 2.0, 0.5 * (site.min.y() + site.max.y())};
}

}  // namespace cobuild::models
