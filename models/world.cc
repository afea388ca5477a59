#include "models/world.h"

#include <algorithm>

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

double DeliveryRoundTrip(const World& world) {
  double far = 0.0;
  for (const Eigen::Vector2d& corner : {world.site.min, world.site.max, Eigen::Vector2d(world.site.min.x(), world.site.max.y()),
                                        Eigen::Vector2d(world.site.max.x(), world.site.min.y())}) {
    far = std::max(far, (corner - world.depot).norm());
  }
  return 2.0 * far / world.robots.speed + world.robots.load_time + world.robots.place_time;
}

std::optional<FaultsConfig::LostRobot> ParseRobotName(std::string_view name) {
  if (name.size() < 2 || name.size() > 5 || (name[0] != 'a' && name[0] != 'd')) return std::nullopt;
  int index = 0;
  for (char c : name.substr(1)) {
    if (c < '0' || c > '9') return std::nullopt;
    index = index * 10 + (c - '0');
  }
  if (name.size() > 2 && name[1] == '0') return std::nullopt;  // "a01"
  FaultsConfig::LostRobot robot;
  robot.delivery = name[0] == 'd';
  robot.index = index;
  return robot;
}

}  // namespace cobuild::models
