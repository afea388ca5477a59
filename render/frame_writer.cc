#include "render/frame_writer.h"

#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <mutex>
#include <thread>

namespace cobuild::render {

struct FrameWriter::Impl {
  std::string dir, movie, movie_tmp;
  int width{0}, height{0};
  std::FILE* pipe{nullptr};
  std::thread worker;
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<Image> queue;
  bool closing{false};
  int written{0};
  std::string error;

  void Run() {
    while (true) {
      Image frame;
      {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [&] { return !queue.empty() || closing; });
        if (queue.empty()) return;
        frame = std::move(queue.front());
        queue.pop_front();
      }
      changed.notify_all();
      if (!dir.empty()) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%06d.png", written);
        std::string e;
        if (!WritePng((std::filesystem::path(dir) / name).string(), frame, 1, &e) && error.empty()) error = e;
      }
      if (pipe != nullptr && std::fwrite(frame.rgba.data(), 1, frame.rgba.size(), pipe) != frame.rgba.size() &&
          error.empty()) {
        error = "writing to ffmpeg failed";
      }
      ++written;
    }
  }
};

bool FfmpegAvailable() { return std::system("command -v ffmpeg > /dev/null 2>&1") == 0; }

std::unique_ptr<FrameWriter> FrameWriter::Open(const std::string& frames_dir, const std::string& movie, int width,
                                               int height, double fps, std::string* error) {
  std::unique_ptr<FrameWriter> w(new FrameWriter());
  w->impl_ = std::make_unique<Impl>();
  Impl& impl = *w->impl_;
  impl.dir = frames_dir;
  impl.movie = movie;
  impl.width = width;
  impl.height = height;
  if (!frames_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(frames_dir, ec);
    if (ec) {
      if (error) *error = "cannot create '" + frames_dir + "': " + ec.message();
      return nullptr;
    }
  }
  if (!movie.empty()) {
    if (width % 2 != 0 || height % 2 != 0) {
      if (error) *error = "a movie needs an even width and height (yuv420p), got " + std::to_string(width) + "x" + std::to_string(height);
      return nullptr;
    }
    if (!FfmpegAvailable()) {
      if (error) *error = "ffmpeg is not installed (apt-get install ffmpeg, or run scripts/setup.sh)";
      return nullptr;
    }
    const std::filesystem::path target(movie);
    impl.movie_tmp = (target.parent_path() / ("." + target.filename().string() + ".tmp.mp4")).string();
    char cmd[1024];
    std::snprintf(cmd, sizeof cmd,
                  "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgba -s %dx%d -r %g -i - -c:v libx264 "
                  "-preset veryfast -pix_fmt yuv420p -f mp4 '%s'",
                  width, height, fps, impl.movie_tmp.c_str());
    impl.pipe = popen(cmd, "w");
    if (impl.pipe == nullptr) {
      if (error) *error = "cannot start ffmpeg";
      return nullptr;
    }
  }
  impl.worker = std::thread([&impl] { impl.Run(); });
  return w;
}

FrameWriter::~FrameWriter() {
  if (impl_ && impl_->worker.joinable()) {
    std::string ignored;
    Finish(&ignored);
  }
}

void FrameWriter::Push(Image image) {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  impl_->changed.wait(lock, [&] { return impl_->queue.size() < kQueue; });
  impl_->queue.push_back(std::move(image));
  impl_->changed.notify_all();
}

bool FrameWriter::Finish(std::string* error) {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->closing = true;
  }
  impl_->changed.notify_all();
  if (impl_->worker.joinable()) impl_->worker.join();
  bool ok = impl_->error.empty();
  if (impl_->pipe != nullptr) {
    const int status = pclose(impl_->pipe);
    impl_->pipe = nullptr;
    if (status != 0 && ok) {
      impl_->error = "ffmpeg failed (exit status " + std::to_string(status) + ")";
      ok = false;
    }
    std::error_code ec;
    if (ok) {
      std::filesystem::rename(impl_->movie_tmp, impl_->movie, ec);
      if (ec) {
        impl_->error = "cannot rename the movie into place: " + ec.message();
        ok = false;
      }
    } else {
      std::filesystem::remove(impl_->movie_tmp, ec);
    }
  }
  if (!ok && error) *error = impl_->error;
  return ok;
}

int FrameWriter::frames() const { return impl_->written; }

}  // namespace cobuild::render
