#pragma once

#include <memory>
#include <string>

#include "render/image.h"

namespace cobuild::render {

/// Writes frames on a thread of its own (so rendering and PNG/ffmpeg work
/// overlap on two cores): numbered PNGs into a folder (fast zlib level 1)
/// and/or raw RGBA piped into ffmpeg (libx264, yuv420p). The movie is written
/// to a temporary file and renamed when complete.
class FrameWriter {
 public:
  /// `frames_dir` or `movie` may be empty. Width and height must be even for
  /// a movie. Returns null and sets `error` when ffmpeg is missing or the
  /// folder cannot be made.
  static std::unique_ptr<FrameWriter> Open(const std::string& frames_dir, const std::string& movie, int width,
                                           int height, double fps, std::string* error);
  ~FrameWriter();

  /// Queues a frame; waits while `kQueue` frames are pending.
  void Push(Image image);
  /// Waits for every frame, closes ffmpeg and puts the movie in place.
  /// Returns false and sets `error` if anything failed.
  bool Finish(std::string* error);
  int frames() const;

  static constexpr std::size_t kQueue = 3;

 private:
  FrameWriter() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Whether an ffmpeg executable is on the PATH.
bool FfmpegAvailable();

}  // namespace cobuild::render
