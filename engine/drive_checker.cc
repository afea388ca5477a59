#include "engine/drive_checker.h"

#include "engine/bullet_scene.h"

namespace cobuild::engine {

using models::PartIndex;

DriveChecker::DriveChecker(const models::World& world, double robot_height)
    : world_(&world),
      robot_height_(robot_height),
      scene_(std::make_unique<BulletScene>(world, SceneSettings{})),
      part_body_(static_cast<std::size_t>(world.blueprint->size()), -1) {}

DriveChecker::~DriveChecker() = default;

int DriveChecker::FirstCollidingSegment(std::span<const char> placed, std::span<const Eigen::Vector2d> parked,
                                        const FloorPath& path, const Eigen::Vector3d& load_extents,
                                        double heading, Eigen::Vector3d* hit_point) {
  const models::Blueprint& bp = *world_->blueprint;
  for (PartIndex v = 0; v < bp.size(); ++v) {
    const bool is_placed = v < static_cast<PartIndex>(placed.size()) && placed[v];
    int& body = part_body_[static_cast<std::size_t>(v)];
    if (is_placed && body < 0) {
      body = scene_->AddPart(bp.type_of(v), bp.part(v).type, {bp.part(v).position, bp.part(v).rotation}, false);
    } else if (body >= 0) {
      scene_->SetPresent(body, is_placed);
    }
  }
  models::PartType robot;
  robot.name = "parked robot";
  robot.shape = models::Cylinder{world_->robots.radius, robot_height_};
  constexpr int kRobotType = -1;
  for (std::size_t k = 0; k < std::max(parked.size(), robot_body_.size()); ++k) {
    if (k >= parked.size()) {
      scene_->SetPresent(robot_body_[k], false);
      continue;
    }
    const Pose at{{parked[k].x(), parked[k].y(), 0.5 * robot_height_ + 0.001}, Eigen::Quaterniond::Identity()};
    if (k >= robot_body_.size()) {
      robot_body_.push_back(scene_->AddPart(robot, kRobotType, at, false));
    } else {
      scene_->MoveFixed(robot_body_[k], at);
      scene_->SetPresent(robot_body_[k], true);
    }
  }
  for (std::size_t k = 1; k < path.points.size(); ++k) {
    const double from = path.headings.empty() ? heading : path.headings[k - 1];
    const double to = path.headings.empty() ? heading : path.headings[k];
    const double turn = controller::LoadTurn(from, to);
    if (scene_->SweepFootprint(path.points[k - 1], path.points[k], from, from + turn, world_->robots.radius, robot_height_,
                               load_extents, hit_point) < 1.0) {
      return static_cast<int>(k - 1);
    }
  }
  return -1;
}

int FirstCollidingSegment(const models::World& world, std::span<const char> placed,
                          std::span<const Eigen::Vector2d> parked, const FloorPath& path,
                          const Eigen::Vector3d& load_extents, double heading, double robot_height,
                          Eigen::Vector3d* hit_point) {
  DriveChecker checker(world, robot_height);
  return checker.FirstCollidingSegment(placed, parked, path, load_extents, heading, hit_point);
}

}  // namespace cobuild::engine
