#include "view/frame_service.hpp"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/auto_camera.hpp"
#include "render/body_colours.hpp"
#include "render/camera.hpp"
#include "render/movie_writer.hpp"
#include "render/png_io.hpp"

namespace crater {
namespace {

/// A file name for one movie export, unique in this process and among processes.
std::filesystem::path temporaryMoviePath() {
  static std::atomic<int> counter{0};
  return std::filesystem::temp_directory_path() /
         ("crater-view-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".mp4");
}

std::string readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace

FrameService::FrameService(RunReader& run) : run_(run) {}

FrameService::~FrameService() {
  // The renderer's GL context is the render thread's: destroy it there.
  thread_.run([this] { renderer_.reset(); });
}

RenderSettings FrameService::settingsFor(const FrameRequest& request) const {
  RenderSettings settings = frameSettings(request);
  if (settings.camera.mode == Camera::Mode::kAuto) {
    settings.camera = runCamera(settings.camera, run_.dir(), "frames", *run_.state(0));
  }
  return settings;
}

FrameResult FrameService::describe(const FrameRequest& request, const Snapshot& s) const {
  const RenderSettings settings = settingsFor(request);
  // The colour bar is the page's (frameSettings), so the viewport is the whole picture.
  const View view = makeView(settings.camera, s, settings.width, settings.height, 0, 0,
                             settings.width, settings.height);
  const ColourMode mode = parseColourMode(settings.colour);
  FrameResult result;
  result.time = s.time;
  result.centre_x = view.centre_x;
  result.centre_y = view.centre_y;
  result.pixels_per_metre = view.pixels_per_metre;
  result.range = colourRange(mode, settings, s);
  result.colour_label = colourBarLabel(mode, settings);
  return result;
}

FrameResult FrameService::frame(const FrameRequest& request) {
  const std::shared_ptr<const Snapshot> snapshot = run_.state(request.state);
  FrameResult result = describe(request, *snapshot);
  RenderSettings settings = settingsFor(request);
  thread_.run([&] {
    if (!renderer_) {
      renderer_ = std::make_unique<Renderer>(settings);
    } else {
      renderer_->setSettings(settings);
    }
    renderer_->render(*snapshot, image_);
    result.png = encodePng(image_);
  });
  return result;
}

std::string FrameService::movie(const MovieRequest& request) {
  const std::filesystem::path path = temporaryMoviePath();
  const RenderSettings settings = settingsFor(request.look);
  MovieSettings movie_settings;
  movie_settings.width = settings.width;
  movie_settings.height = settings.height;
  movie_settings.fps = request.fps;
  try {
    MovieWriter writer(path, movie_settings);
    for (int k = request.first; k <= request.last; ++k) {
      const std::shared_ptr<const Snapshot> snapshot = run_.state(k);
      thread_.run([&] {
        if (!renderer_) {
          renderer_ = std::make_unique<Renderer>(settings);
        } else {
          renderer_->setSettings(settings);
        }
        renderer_->render(*snapshot, image_);
        writer.addFrame(image_);
      });
    }
    writer.finish();
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
    std::filesystem::remove(std::filesystem::path(path.string() + ".part"), ignored);
    throw;
  }
  std::string bytes = readBytes(path);
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
  return bytes;
}

}  // namespace crater
