#include "controller/traffic.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cobuild::controller {
namespace {

constexpr double kLoadMargin = 0.005;  // m: loads this close count as meeting, so that none is missed between tests
constexpr double kTouch = 1e-6;      // m: bodies this much closer than touching meet

double FinalHeading(const Motion& m) { return m.path.headings.empty() ? m.heading : m.path.headings.back(); }

// Where a traveller is at t, and whether a motion moves it then.
struct Pose {
  Eigen::Vector2d at;
  double heading;
  Eigen::Vector2d load;
  bool moving;
};

Pose PoseAt(const Traveller& r, double t, const Timing& timing) {
  if (r.motions.empty()) return {r.at, r.heading, r.load_extent, false};
  for (const Motion* m : r.motions) {
    if (t < m->start) return {m->path.points.front(), m->heading, m->load_extent, false};
    if (t < m->end) {
      if (const auto along = Locate(*m, t, timing)) return {along->at, along->heading, m->load_extent, true};
    }
  }
  const Motion& last = *r.motions.back();
  return {last.path.points.back(), FinalHeading(last), last.load_extent, false};
}

// The times at which a traveller's motion changes: each motion's start, the
// end of its turn in place, the end of each leg.
void Breakpoints(const Traveller& r, const Timing& timing, std::vector<double>* out) {
  for (const Motion* m : r.motions) {
    const std::vector<Eigen::Vector2d>& p = m->path.points;
    const std::vector<double>& h = m->path.headings;
    double t = m->start;
    out->push_back(t);
    if (!h.empty()) t += std::abs(LoadTurn(m->heading, h.front())) / timing.turn_rate;
    out->push_back(t);
    for (std::size_t k = 1; k < p.size(); ++k) {
      const double turn = h.empty() ? 0.0 : LoadTurn(h[k - 1], h[k]);
      t += (p[k] - p[k - 1]).norm() / timing.speed + std::abs(turn) / timing.turn_rate;
      out->push_back(t);
    }
    out->push_back(m->end);
  }
}

// How far apart two loads' rectangles are: the widest gap on one of their
// axes (separating axes; negative when they overlap).
double LoadsGap(const Pose& a, const Pose& b) {
  const Eigen::Vector2d ua(std::cos(a.heading), std::sin(a.heading)), va(-ua.y(), ua.x());
  const Eigen::Vector2d ub(std::cos(b.heading), std::sin(b.heading)), vb(-ub.y(), ub.x());
  const Eigen::Vector2d d = b.at - a.at;
  double gap = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& n : {ua, va, ub, vb}) {
    const double ra = 0.5 * (a.load.x() * std::abs(ua.dot(n)) + a.load.y() * std::abs(va.dot(n)));
    const double rb = 0.5 * (b.load.x() * std::abs(ub.dot(n)) + b.load.y() * std::abs(vb.dot(n)));
    gap = std::max(gap, std::abs(d.dot(n)) - ra - rb);
  }
  return gap;
}

bool HasLoad(const Eigen::Vector2d& extent) { return extent.x() > 0.0 && extent.y() > 0.0; }

}  // namespace

double DriveDuration(const FloorPath& path, double heading, const Timing& timing) {
  double length = 0.0, turn = 0.0;
  for (std::size_t k = 1; k < path.points.size(); ++k) length += (path.points[k] - path.points[k - 1]).norm();
  for (double h : path.headings) {
    turn += std::abs(LoadTurn(heading, h));
    heading = h;
  }
  return length / timing.speed + turn / timing.turn_rate;
}

std::optional<Along> Locate(const Motion& m, double t, const Timing& timing) {
  const std::vector<Eigen::Vector2d>& p = m.path.points;
  const std::vector<double>& h = m.path.headings;
  if (t >= m.end || p.empty()) return std::nullopt;
  if (t < m.start) t = m.start;
  double elapsed = t - m.start;
  if (!h.empty()) {
    const double turn = LoadTurn(m.heading, h.front());
    const double turning = std::abs(turn) / timing.turn_rate;
    if (elapsed < turning) return Along{0, 0.0, p.front(), m.heading + turn * elapsed / turning};
    elapsed -= turning;
  }
  for (std::size_t k = 1; k < p.size(); ++k) {
    const double turn = h.empty() ? 0.0 : LoadTurn(h[k - 1], h[k]);
    const double leg = (p[k] - p[k - 1]).norm() / timing.speed + std::abs(turn) / timing.turn_rate;
    if (elapsed < leg || k + 1 == p.size()) {
      const double f = leg > 0.0 ? std::clamp(elapsed / leg, 0.0, 1.0) : 1.0;
      return Along{k, f, p[k - 1] + f * (p[k] - p[k - 1]), (h.empty() ? m.heading : h[k - 1]) + f * turn};
    }
    elapsed -= leg;
  }
  return Along{0, 0.0, p.front(), h.empty() ? m.heading : h.front()};  // a path of one point
}

std::optional<FloorPath> RestOf(const Motion& m, double now, const Timing& timing) {
  if (now < m.start) return m.path;
  const auto along = Locate(m, now, timing);
  if (!along) return std::nullopt;
  if (along->leg == 0) return m.path;  // turning in place before it sets off
  const std::vector<Eigen::Vector2d>& p = m.path.points;
  const std::vector<double>& h = m.path.headings;
  const auto k = static_cast<std::ptrdiff_t>(along->leg);
  FloorPath rest;
  rest.points.push_back(along->at);
  rest.points.insert(rest.points.end(), p.begin() + k, p.end());
  if (!h.empty()) {
    rest.headings.push_back(along->heading);
    rest.headings.insert(rest.headings.end(), h.begin() + k, h.end());
  }
  return rest;
}

FloorPath WayAhead(std::span<const Motion> ahead, double now, const Timing& timing) {
  FloorPath way;
  for (const Motion& m : ahead) {
    std::optional<FloorPath> rest = RestOf(m, now, timing);
    if (!rest) continue;
    if (rest->headings.empty()) rest->headings.assign(rest->points.size(), m.heading);
    const std::size_t skip = !way.points.empty() && (way.points.back() - rest->points.front()).norm() < 1e-9 ? 1 : 0;
    way.points.insert(way.points.end(), rest->points.begin() + static_cast<std::ptrdiff_t>(skip), rest->points.end());
    way.headings.insert(way.headings.end(), rest->headings.begin() + static_cast<std::ptrdiff_t>(skip), rest->headings.end());
  }
  for (std::size_t k = 1; k < way.points.size(); ++k) way.length += (way.points[k] - way.points[k - 1]).norm();
  return way;
}

Traveller TravellerOf(const Eigen::Vector2d& at, double heading, const Eigen::Vector2d& load_extent,
                      std::span<const Motion> ahead, double now) {
  Traveller t{at, heading, load_extent, {}};
  for (const Motion& m : ahead) {
    if (m.end > now) t.motions.push_back(&m);
  }
  return t;
}

std::optional<Meeting> FirstMeeting(const Traveller& a, const Traveller& b, double from, double radius,
                                    const Timing& timing) {
  std::vector<double> times;
  Breakpoints(a, timing, &times);
  Breakpoints(b, timing, &times);
  if (times.empty()) return std::nullopt;
  const double until = *std::max_element(times.begin(), times.end());
  if (until <= from) return std::nullopt;
  times.push_back(from);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());

  const double touch = 2.0 * radius - kTouch;
  // two that overlap already at `from` (a load taken up beside another) only
  // part: that is no meeting, until they have been apart
  const Pose a_from = PoseAt(a, from, timing), b_from = PoseAt(b, from, timing);
  bool bodies_in = (b_from.at - a_from.at).norm() < touch;
  // loads: overlapping at `from` (ignored until apart by the margin), near
  // (closer than the margin: only a true overlap meets, until they are apart
  // by the margin), or apart
  enum class Loads { kOverlap, kNear, kApart } loads = Loads::kApart;
  if (HasLoad(a_from.load) && HasLoad(b_from.load)) {
    const double gap = LoadsGap(a_from, b_from);
    if (gap < 0.0) loads = Loads::kOverlap;
    else if (gap <= kLoadMargin) loads = Loads::kNear;
  }
  for (std::size_t i = 0; i + 1 < times.size(); ++i) {
    const double t0 = times[i], t1 = times[i + 1];
    if (t1 <= from || t1 - t0 < 1e-12) continue;
    const Pose a0 = PoseAt(a, t0, timing), b0 = PoseAt(b, t0, timing);
    const double mid = 0.5 * (t0 + t1);
    const Pose am = PoseAt(a, mid, timing), bm = PoseAt(b, mid, timing);
    if (!am.moving && !bm.moving) continue;  // both standing: the drive checker's
    const Pose a1 = PoseAt(a, t1, timing), b1 = PoseAt(b, t1, timing);
    // the bodies: each moves along a straight line in [t0, t1]
    const Eigen::Vector2d d0 = b0.at - a0.at, v = (b1.at - a1.at) - d0;
    const double vv = v.squaredNorm();
    const double s_near = vv > 0.0 ? std::clamp(-d0.dot(v) / vv, 0.0, 1.0) : 0.0;
    const double nearest = (d0 + s_near * v).norm();
    if (bodies_in) {
      // the distance is convex in time: once it has grown past touching it does not come back in this interval
      bodies_in = (d0 + v).norm() < touch;
    } else if (nearest < touch) {
      // the first s at which |d0 + s v| = touch (0 when they touch at t0)
      double s = 0.0;
      if (d0.norm() >= touch && vv > 0.0) {
        const double bq = d0.dot(v), cq = d0.squaredNorm() - touch * touch;
        s = std::clamp((-bq - std::sqrt(std::max(0.0, bq * bq - vv * cq))) / vv, 0.0, 1.0);
      }
      const double t = t0 + s * (t1 - t0);
      const Pose at_a = PoseAt(a, t, timing), at_b = PoseAt(b, t, timing);
      return Meeting{t, 0.5 * (at_a.at + at_b.at), false};
    }
    // the loads, where both carry one in [t0, t1]
    const double reach = 0.5 * (am.load.norm() + bm.load.norm());
    if (!HasLoad(am.load) || !HasLoad(bm.load) || nearest > reach + kLoadMargin) {
      loads = Loads::kApart;  // apart all the while
      continue;
    }
    // how fast their corners move at most (each moves and turns at a steady
    // rate in [t0, t1]): a gap g cannot close in less than g over that
    auto corner_speed = [&](const Pose& start, const Pose& halfway) {
      if (!halfway.moving) return 0.0;
      const double half = 0.5 * (t1 - t0);
      return ((halfway.at - start.at).norm() + std::abs(LoadTurn(start.heading, halfway.heading)) * 0.5 * halfway.load.norm()) / half;
    };
    const double closing = corner_speed(a0, am) + corner_speed(b0, bm);
    for (double t = t0; t < t1;) {
      const Pose pa = PoseAt(a, t, timing), pb = PoseAt(b, t, timing);
      const double gap = LoadsGap(pa, pb);
      if ((loads == Loads::kApart && gap <= kLoadMargin) || (loads == Loads::kNear && gap < 0.0)) {
        return Meeting{t, 0.5 * (pa.at + pb.at), true};
      }
      if (gap > kLoadMargin) loads = Loads::kApart;
      if (closing <= 0.0) break;
      // on to where the gap may have closed to the margin, or a margin's
      // closing on while they are that near
      t += std::max(gap - kLoadMargin, kLoadMargin) / closing;
    }
  }
  return std::nullopt;
}

std::optional<Meeting> TakingUpMeets(const Traveller& a, const Traveller& b, double from, double radius,
                                     const Timing& timing) {
  const Pose pa = PoseAt(a, from, timing), pb = PoseAt(b, from, timing);
  if (HasLoad(pa.load) && HasLoad(pb.load) && LoadsGap(pa, pb) < 0.0) return Meeting{from, 0.5 * (pa.at + pb.at), true};
  return FirstMeeting(a, b, from, radius, timing);
}

}  // namespace cobuild::controller
