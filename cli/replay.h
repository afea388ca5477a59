#pragma once
// Replays a run log (t,event,robot,part,x,y) into snapshots for the renderer:
// the CLI is the one place that sees both the engine's log and render's input.

#include <string>
#include <vector>

#include "engine/run.h"
#include "engine/stability.h"
#include "models/world.h"
#include "render/renderer.h"

namespace cobuild::cli {

/// The events of a run, in time order.
class Replay {
 public:
  Replay(const models::World& world, std::vector<engine::LogEvent> events);
  /// The world a run log file names ("# world: PATH"), or "".
  static std::string LoggedWorld(const std::string& path);
  /// Reads a run log file of a run of `world`; throws models::InputError for
  /// a bad file (a part or robot `world` does not have, among others).
  static std::vector<engine::LogEvent> ReadLog(const std::string& path, const models::World& world);

  /// The world at time t: placed parts and who placed them, robots where they
  /// were (interpolated between their logged positions), loads carried.
  render::Snapshot At(double t) const;
  double end_time() const { return end_; }

 private:
  struct Track {
    bool delivery{false};
    int index{0};
    std::vector<std::pair<double, Eigen::Vector2d>> positions;
    std::vector<std::pair<double, models::PartIndex>> loads;  // part from t on (-1: nothing)
  };
  const models::World& world_;
  std::vector<std::pair<double, std::pair<models::PartIndex, int>>> placements_;  // t, part, robot
  std::vector<Track> tracks_;
  double end_{0.0};
};

/// Renders frames every `every` simulated seconds from 0 to the end (plus a
/// second), into `frames_dir` and/or `movie`. Returns the number of frames,
/// or -1 with `error` set.
int RenderReplay(const models::World& world, const Replay& replay, const render::FrameSettings& settings,
                 double every, const std::string& frames_dir, const std::string& movie, std::string* error);

/// Clips of collapses: each unstable check is run again with its motion
/// recorded (engine::RecordCheck) and drawn step by step, 8x slower than
/// simulated (one 1/240 s step a frame at 30 frames/s), after half a second
/// of the structure as it was: the parts that moved in red, the part just
/// placed in amber, the others as placed. Frames go to DIR/NN_PART/ and,
/// when ffmpeg is there, a movie to DIR/NN_PART.mp4 (NN from 01; PART
/// "final" for a full check). At most `max_clips`. Returns the clips
/// written, or -1 with *error.
int WriteFailureMovies(const models::World& world, const std::vector<engine::UnstableCheck>& checks,
                       const std::string& dir, int max_clips, std::string* error);

}  // namespace cobuild::cli
