#include "models/world.h"

#include "models/error.h"
#include "models/geometry.h"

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

Eigen::AlignedBox2d FloorExtent(const World& world) {
  Eigen::AlignedBox2d extent(world.site.min, world.site.max);
  extent.extend(world.depot);
  for (const Wall& wall : world.walls) extent.extend(Footprint(WallBounds(wall)));
  for (const Eigen::AlignedBox3d& box : PartBounds(*world.blueprint)) extent.extend(Footprint(box));
  return extent;
}

void CheckFloorLimits(const World& world, const SourceLocation& where) {
  const Eigen::Vector2d size = FloorExtent(world).sizes();
  const double area = size.x() * size.y();
  if (area <= FloorLimits::kMaxArea) return;
  throw InputError(where, "the floor (site, walls, depot and parts) spans " + Readable(size.x()) + " x " +
                              Readable(size.y()) + " m = " + Readable(area) + " m² (limit " +
                              Readable(FloorLimits::kMaxArea) + " m², e.g. 100 m x 100 m); place the parts "
                              "closer together or give a smaller site");
}

}  // namespace cobuild::models
