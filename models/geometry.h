#pragma once
// Floor and bounding-box geometry of parts and walls at their target poses,
// shared by the planners, the checks and the controllers.

#include <Eigen/Geometry>
#include <optional>
#include <span>
#include <vector>

#include "models/world.h"

namespace cobuild::models {

/// The world-frame bounding boxes of every part at its target pose (worked
/// out once, when the blueprint is built).
const std::vector<Eigen::AlignedBox3d>& PartBounds(const Blueprint& blueprint);
/// A wall's world-frame bounding box.
Eigen::AlignedBox3d WallBounds(const Wall& wall);
/// The floor footprint of a box (its x-y extent).
inline Eigen::AlignedBox2d Footprint(const Eigen::AlignedBox3d& box) { return {box.min().head<2>(), box.max().head<2>()}; }
/// What a part or a wall covers of the floor: the shadow of its box at its
/// pose (the convex hull of the x-y of the box's eight corners), a convex
/// polygon. A shadow whose hull is its bounding box (a pose turned by
/// quarter turns only) keeps box arithmetic, so axis-aligned worlds get the
/// answers of their bounding boxes exactly.
class FloorShadow {
 public:
  FloorShadow() = default;
  /// An axis-aligned rectangle.
  explicit FloorShadow(const Eigen::AlignedBox2d& box);
  /// The shadow of the box `local` (in the frame of the pose) at a pose.
  FloorShadow(const Eigen::AlignedBox3d& local, const Eigen::Vector3d& position, const Eigen::Quaterniond& rotation);

  /// The bounding box of the shadow.
  const Eigen::AlignedBox2d& bounds() const { return bounds_; }
  /// Whether the shadow is its bounding box.
  bool aligned() const { return aligned_; }
  /// The vertices, counter-clockwise (the bounding box's four when aligned).
  std::span<const Eigen::Vector2d> vertices() const { return vertices_; }
  /// The distance from p to the shadow (0 on or inside it).
  double Distance(const Eigen::Vector2d& p) const;
  /// Whether the segment a-b passes through the inside of the shadow (a
  /// segment that only touches its edge does not).
  bool SegmentCrosses(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

 private:
  std::vector<Eigen::Vector2d> vertices_;
  Eigen::AlignedBox2d bounds_;
  bool aligned_{true};
};
/// Part v's floor shadow at its target pose.
FloorShadow PartShadow(const Blueprint& blueprint, PartIndex v);
/// A wall's floor shadow.
FloorShadow WallShadow(const Wall& wall);

/// The gap between two boxes along each axis (0 where they overlap); its
/// norm is their distance.
template <int N>
Eigen::Matrix<double, N, 1> BoxGap(const Eigen::AlignedBox<double, N>& a, const Eigen::AlignedBox<double, N>& b) {
  return (a.min() - b.max()).cwiseMax(b.min() - a.max()).cwiseMax(Eigen::Matrix<double, N, 1>::Zero());
}
/// The distance from p to the box (0 inside).
inline double BoxDistance(const Eigen::AlignedBox2d& box, const Eigen::Vector2d& p) {
  return BoxGap(box, Eigen::AlignedBox2d(p, p)).norm();
}

/// A box at a pose: its centre, its axes (the columns of `axes`) and its
/// half extents along them.
struct OrientedBox {
  Eigen::Vector3d centre;
  Eigen::Matrix3d axes;
  Eigen::Vector3d half;
};
/// How deep two boxes overlap: the smallest overlap of their projections on
/// the 15 separating axes (each box's face normals and the cross products of
/// their edges), m; 0 or less when they are apart or only touch.
double BoxPenetration(const OrientedBox& a, const OrientedBox& b);
/// A box inside a part type's solid at a pose: a box part's own box; for a
/// cylinder (its axis along the part's z), the square prism inscribed in it;
/// none for a mesh. Two solids overlap at least as deep as their inner boxes.
std::optional<OrientedBox> InnerBox(const PartType& type, const Eigen::Vector3d& position,
                                    const Eigen::Quaterniond& rotation);

}  // namespace cobuild::models
