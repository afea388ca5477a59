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

FloorShadow::FloorShadow(const Eigen::AlignedBox2d& box) : bounds_(box) {
  if (box.isEmpty()) return;
  vertices_ = {box.corner(Eigen::AlignedBox2d::BottomLeft), box.corner(Eigen::AlignedBox2d::BottomRight),
               box.corner(Eigen::AlignedBox2d::TopRight), box.corner(Eigen::AlignedBox2d::TopLeft)};
}

FloorShadow::FloorShadow(const Eigen::AlignedBox3d& local, const Eigen::Vector3d& position,
                         const Eigen::Quaterniond& rotation) {
  std::vector<Eigen::Vector2d> points;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d p = position + rotation * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c));
    points.push_back(p.head<2>());
    bounds_.extend(p.head<2>());
  }
  // aligned when every corner lies on a corner of the bounding box
  const double tol = 1e-9 * (1.0 + bounds_.sizes().norm());
  aligned_ = std::all_of(points.begin(), points.end(), [&](const Eigen::Vector2d& p) {
    return (std::abs(p.x() - bounds_.min().x()) <= tol || std::abs(p.x() - bounds_.max().x()) <= tol) &&
           (std::abs(p.y() - bounds_.min().y()) <= tol || std::abs(p.y() - bounds_.max().y()) <= tol);
  });
  if (aligned_) {
    *this = FloorShadow(bounds_);
    return;
  }
  // Andrew's monotone chain, dropping collinear points
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= tol * tol) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= tol * tol) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point is the first
  vertices_ = std::move(hull);
}

double FloorShadow::Distance(const Eigen::Vector2d& p) const {
  if (aligned_) return BoxDistance(bounds_, p);
  const std::size_t n = vertices_.size();
  bool inside = true;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = vertices_[i];
    const Eigen::Vector2d e = vertices_[(i + 1) % n] - a;
    const Eigen::Vector2d ap = p - a;
    if (e.x() * ap.y() - e.y() * ap.x() < 0.0) inside = false;  // right of a counter-clockwise edge: outside
    const double t = std::clamp(ap.dot(e) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
    best = std::min(best, (ap - t * e).norm());
  }
  return inside ? 0.0 : best;
}

bool FloorShadow::SegmentCrosses(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const Eigen::Vector2d d = b - a;
  double t0 = 0.0, t1 = 1.0;
  if (aligned_) {  // slab test
    if (bounds_.isEmpty()) return false;
    for (int i = 0; i < 2; ++i) {
      if (std::abs(d[i]) < 1e-12) {
        if (a[i] <= bounds_.min()[i] || a[i] >= bounds_.max()[i]) return false;
        continue;
      }
      double lo = (bounds_.min()[i] - a[i]) / d[i], hi = (bounds_.max()[i] - a[i]) / d[i];
      if (lo > hi) std::swap(lo, hi);
      t0 = std::max(t0, lo);
      t1 = std::min(t1, hi);
      if (t0 >= t1) return false;
    }
    return true;
  }
  // Cyrus-Beck: clip the segment by each edge's inner half-plane
  const std::size_t n = vertices_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& v = vertices_[i];
    const Eigen::Vector2d e = vertices_[(i + 1) % n] - v;
    const Eigen::Vector2d inward(-e.y(), e.x());  // left of a counter-clockwise edge
    const double at = inward.dot(a - v), rate = inward.dot(d);
    if (std::abs(rate) < 1e-12 * inward.norm()) {
      if (at <= 0.0) return false;  // along the edge or outside it
      continue;
    }
    const double t = -at / rate;
    if (rate > 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 >= t1) return false;
  }
  return true;
}

FloorShadow PartShadow(const Blueprint& bp, PartIndex v) {
  const Part& part = bp.part(v);
  return {ShapeBounds(bp.type_of(v).shape), part.position, part.rotation};
}

FloorShadow WallShadow(const Wall& wall) {
  return {Eigen::AlignedBox3d(-0.5 * wall.extents, 0.5 * wall.extents), wall.position, wall.rotation};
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
