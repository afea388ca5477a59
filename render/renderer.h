#pragma once
// Construction frames rendered off-screen (OSMesa): shaded parts coloured by
// the assembly robot that placed them (paper Fig. 6), unplaced parts as faint
// ghosts, the robots (a delivery robot shows what it carries), the depot,
// walls, a ground grid and a small overlay. One instanced draw per shape.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "models/world.h"
#include "render/image.h"
#include "render/osmesa_context.h"

namespace cobuild::render {

/// A robot in a snapshot.
struct RobotPose {
  Eigen::Vector2d position{Eigen::Vector2d::Zero()};  ///< m, on the floor
  bool delivery{false};
  int team_index{0};                  ///< which assembly (or delivery) robot
  models::PartIndex carrying{-1};     ///< the part a delivery robot carries, or -1
};

/// What the world looks like at one moment: the only input of a frame.
struct Snapshot {
  double t{0.0};                       ///< simulated s
  std::vector<int> placed_by;          ///< per part: the assembly robot that placed it, -1 if not placed
  std::vector<RobotPose> robots;
  /// A part drawn away from its blueprint pose.
  struct PartPose {
    models::PartIndex part{-1};
    Eigen::Vector3d position{Eigen::Vector3d::Zero()};
    Eigen::Quaterniond rotation{Eigen::Quaterniond::Identity()};
  };
  /// parts drawn away from their blueprint poses (a collapse as a check
  /// simulated it)
  std::vector<PartPose> moved;
  /// per part: 1 drawn as moving (red), 2 as the part just placed (amber)
  std::vector<char> highlight;
  std::string caption;  ///< the overlay's text instead of time and parts, when set
};

/// Where the camera is.
struct Camera {
  Eigen::Vector3d eye{-3.0, -4.0, 3.0};    ///< m
  Eigen::Vector3d target{0.0, 0.0, 0.3};   ///< m
  double fov_deg{40.0};
  double orbit_deg_per_s{0.0};             ///< turn around the target's vertical axis over time
};

/// Frame settings.
struct FrameSettings {
  int width{1280};
  int height{720};
  Camera camera;
  bool ghosts{true};      ///< draw unplaced parts faintly
  bool overlay{true};     ///< simulated time and placed / total parts
  RenderTarget target{RenderTarget::kFramebufferObject};  ///< where GL draws
};

/// A camera that frames the world's structure and depot (the site when there
/// are no parts) from above and aside, as close as keeps them inside a frame
/// of this width / height.
Camera DefaultCamera(const models::World& world, double aspect = 16.0 / 9.0);

/// Renders snapshots of one world. Owns an OSMesa context (OpenGL 3.3 core on
/// llvmpipe) drawing into a framebuffer object. Throws std::runtime_error
/// when no context can be made. Several renderers may live in one process:
/// each frame makes its own context current.
class Renderer {
 public:
  Renderer(const models::World& world, const FrameSettings& settings);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// The frame of `snapshot`, top row first.
  Image Render(const Snapshot& snapshot);
  /// Moves the camera for the frames to come.
  void SetCamera(const Camera& camera);
  /// How many draw calls the last frame took (one per shape and pass).
  int last_draw_calls() const;
  /// GL_RENDERER and GL_VERSION.
  std::string Description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The colour of assembly robot i (and of the parts it placed).
Eigen::Vector3f RobotColor(int i);

/// Draws `text` (digits, letters, . / = : and space) in a 5x7 pixel font,
/// `scale` pixels per font pixel, with its top-left corner at (x, y).
void DrawText(Image& image, int x, int y, const std::string& text, int scale, const Eigen::Vector3f& color);

}  // namespace cobuild::render
