#include "render/media_sink.hpp"

#include <cmath>
#include <cstdio>
#include <cinttypes>
#include <string>
#include <limits>
#include <optional>
#include <tuple>

#include "core/errors.hpp"
#include "render/auto_camera.hpp"
#include "render/image.hpp"
#include "render/movie_concat.hpp"
#include "render/movie_writer.hpp"
#include "render/png_io.hpp"
#include "render/renderer.hpp"

namespace crater {
namespace {

// Output k is due at k * interval. Computed by multiplication, not accumulation, so frame 500
// of a 2 ms interval is at 1.000 s and not 0.99999.
class Schedule {
 public:
  explicit Schedule(double interval) : interval_(interval) {}
  double next() const { return static_cast<double>(index_) * interval_; }
  /// How many outputs are due at time t (at least 1 when called at or after next()), and
  /// moves past them. A tiny slack lets a snapshot at 0.002 - 1e-15 count as 0.002.
  int take(double t) {
    int due = 0;
    while (next() <= t + 1e-9 * interval_) {
      ++index_;
      ++due;
    }
    return due;
  }
  std::int64_t index() const { return index_; }
  void setIndex(std::int64_t index) { index_ = index; }

 private:
  double interval_;
  std::int64_t index_ = 0;
};

Camera cameraOf(const CameraDef& def, Camera camera) {
  camera.mode = def.mode == "window"   ? Camera::Mode::kWindow
                : def.mode == "follow" ? Camera::Mode::kFollow
                : def.mode == "domain" ? Camera::Mode::kDomain
                                       : Camera::Mode::kAuto;
  if (def.window) {
    camera.x0 = (*def.window)[0];
    camera.y0 = (*def.window)[1];
    camera.x1 = (*def.window)[2];
    camera.y1 = (*def.window)[3];
  }
  camera.follow_width = def.width;
  camera.splash = def.splash;
  return camera;
}

template <class Def>
RenderSettings settingsOf(const Def& def, const RenderSettings& style) {
  RenderSettings settings = style;
  settings.width = def.width;
  settings.height = def.height;
  settings.colour = def.colour;
  settings.colormap = def.colormap;
  settings.colour_scale = def.colour_scale;
  if (def.fringe_value) settings.fringe_value = def.fringe_value;
  settings.force_chains = def.force_chains;
  settings.camera = cameraOf(def.camera, style.camera);
  return settings;
}

class MediaSink final : public SnapshotSink {
 public:
  MediaSink(const OutputDef& output, const std::filesystem::path& run_dir,
            const RenderSettings& style, double early,
            std::optional<std::filesystem::path> window_source)
      : run_dir_(run_dir), early_(early), window_source_(std::move(window_source)) {
    if (!(early >= 0.0) || !std::isfinite(early)) {
      throw InputError("media sink: the early allowance must be a time >= 0 [s]");
    }
    if (output.frames.present) {
      frames_schedule_.emplace(checkedInterval(output.frames.interval, "output.frames.interval"));
      frame_settings_ = frameSettings(output.frames, style);
      Renderer validate(frame_settings_);  // settings errors now, not at the first frame
    }
    if (output.movie.present) {
      const double interval = output.movie.interval.value_or(output.frames.interval);
      movie_schedule_.emplace(checkedInterval(interval, "output.movie.interval"));
      movie_settings_ = movieSettings(output.movie, style);
      Renderer validate(movie_settings_);
      movie_.width = output.movie.width;
      movie_.height = output.movie.height;
      movie_.fps = output.movie.fps;
      if (movie_.width % 2 != 0 || movie_.height % 2 != 0) {
        throw InputError("output.movie.width and height must be even (H.264 yuv420p), got " +
                         std::to_string(movie_.width) + "x" + std::to_string(movie_.height));
      }
      if (!(movie_.fps > 0.0)) throw InputError("output.movie.fps must be > 0");
    }
  }

  ~MediaSink() override {
    try {
      finish();
    } catch (...) {
      // Already failing; the movie stays as movie.mp4.part.
    }
  }

  double nextTime() const override {
    double t = std::numeric_limits<double>::infinity();
    if (frames_schedule_) t = std::min(t, frames_schedule_->next());
    if (movie_schedule_) t = std::min(t, movie_schedule_->next());
    return t;
  }

  void record(const Snapshot& snapshot) override {
    if (finished_) return;
    if (!cameras_fixed_) fixCameras(snapshot);
    if (frames_schedule_ && frames_schedule_->take(snapshot.time + early_) > 0) {
      // One PNG per snapshot even when it covers several intervals: frames are pictures of
      // instants, and the file index counts the pictures.
      if (!frame_renderer_) {
        std::filesystem::create_directories(run_dir_ / "frames");
        frame_renderer_ = std::make_unique<Renderer>(frame_settings_);
      }
      frame_renderer_->render(snapshot, frame_image_);
      frames_rendered_at_ = snapshot.time;
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", frame_index_++);
      writePng(run_dir_ / "frames" / name, frame_image_);
    }
    if (movie_schedule_) {
      const int due = movie_schedule_->take(snapshot.time + early_);
      if (due == 0) return;
      const Image* image = nullptr;
      if (frame_renderer_ && sameLook(frame_settings_, movie_settings_) &&
          frame_image_.width > 0 && frames_rendered_at_ == snapshot.time) {
        image = &frame_image_;  // drawn above for this very snapshot
      } else {
        if (!movie_renderer_) movie_renderer_ = std::make_unique<Renderer>(movie_settings_);
        movie_renderer_->render(snapshot, movie_image_);
        image = &movie_image_;
      }
      if (!movie_writer_) {
        std::filesystem::create_directories(run_dir_ / kSegmentDir);
        movie_writer_ = std::make_unique<MovieWriter>(segmentPath(segments_), movie_);
      }
      // Repeat the picture for every interval this snapshot covers, so movie time stays
      // proportional to simulated time even when snapshots come less often than frames.
      for (int k = 0; k < due; ++k) movie_writer_->addFrame(*image);
    }
  }

  void finish() override {
    if (finished_) return;
    finished_ = true;
    closeSegment();
    if (segments_ == 0) return;
    std::vector<std::filesystem::path> parts;
    for (int k = 0; k < segments_; ++k) parts.push_back(segmentPath(k));
    concatenateMovies(parts, run_dir_ / "movie.mp4");
  }

  // The movie so far becomes complete segments; the frames are complete files already.
  std::string checkpoint() override {
    closeSegment();
    char text[128];
    std::snprintf(text, sizeof text, "%" PRId64 " %" PRId64 " %d %d",
                  frames_schedule_ ? frames_schedule_->index() : 0,
                  movie_schedule_ ? movie_schedule_->index() : 0, frame_index_, segments_);
    return text;
  }

  void resume(std::string_view state) override {
    std::int64_t frames = 0, movie = 0;
    int frame_index = 0, segments = 0;
    const std::string text(state);
    if (std::sscanf(text.c_str(), "%" SCNd64 " %" SCNd64 " %d %d", &frames, &movie, &frame_index,
                    &segments) != 4 || segments < 0 || frame_index < 0) {
      throw InputError("the checkpoint's frame and movie state is not readable: '" + text + "'");
    }
    for (int k = 0; k < segments; ++k) {
      if (!std::filesystem::exists(segmentPath(k))) {
        throw InputError("cannot resume the movie: " + segmentPath(k).string() + " is missing");
      }
    }
    if (frames_schedule_) frames_schedule_->setIndex(frames);
    if (movie_schedule_) movie_schedule_->setIndex(movie);
    frame_index_ = frame_index;
    segments_ = segments;
    window_source_ = run_dir_;  // the windows the run's first frames used, not this state's
    resumed_ = true;
  }

  void discardResumeData() override {
    std::error_code ignored;
    std::filesystem::remove_all(run_dir_ / kSegmentDir, ignored);
  }

 private:
  static double checkedInterval(double interval, const char* key) {
    if (!(interval > 0.0) || !std::isfinite(interval)) {
      throw InputError(std::string(key) + " must be a positive time [s]");
    }
    return interval;
  }
  // The frame picture can go into the movie as it is.
  static bool sameLook(const RenderSettings& a, const RenderSettings& b) {
    const auto camera = [](const Camera& c) {
      return std::tuple(c.mode, c.x0, c.y0, c.x1, c.y1, c.follow_width, c.margin, c.splash);
    };
    return a.width == b.width && a.height == b.height && a.colour == b.colour &&
           a.colormap == b.colormap && a.colour_scale == b.colour_scale &&
           a.force_chains == b.force_chains && a.fringe_value == b.fringe_value &&
           camera(a.camera) == camera(b.camera);
  }

  // Before the first picture: an auto camera becomes the window of the run's first state.
  // A fresh run works it out from this snapshot (its t = 0) and stores it; a resumed run and
  // `crater render` read it back from window_source_, or, where that has no record (a run
  // from before the record, a --set splash), work it out from this snapshot, which for
  // `crater render` is the first stored state, the run's t = 0.
  void fixCameras(const Snapshot& snapshot) {
    cameras_fixed_ = true;
    fixCamera("frames", frames_schedule_.has_value(), frame_settings_.camera, snapshot);
    fixCamera("movie", movie_schedule_.has_value(), movie_settings_.camera, snapshot);
  }
  void fixCamera(const std::string& output, bool used, Camera& camera, const Snapshot& snapshot) {
    if (!used || camera.mode != Camera::Mode::kAuto) return;
    if (!hasGrains(snapshot)) {
      camera = fixedCamera(camera, std::nullopt);  // no bed: the domain, as mode domain draws it
      return;
    }
    std::optional<WorldWindow> window;
    if (window_source_) window = storedAutoWindow(*window_source_, output, camera);
    if (resumed_ && !window) {
      throw InputError("cannot resume the " + output + ": " +
                       cameraWindowPath(run_dir_).string() + " does not hold its auto window");
    }
    if (!window) {
      window = autoWindow(camera, snapshot);
      if (!window_source_) {
        std::filesystem::create_directories(run_dir_);
        storeAutoWindow(run_dir_, output, camera, *window);
      }
    }
    camera = fixedCamera(camera, *window);
  }

  static constexpr const char* kSegmentDir = "movie_segments";
  std::filesystem::path segmentPath(int k) const {
    char name[32];
    std::snprintf(name, sizeof name, "segment_%03d.mp4", k);
    return run_dir_ / kSegmentDir / name;
  }
  void closeSegment() {
    if (!movie_writer_) return;
    movie_writer_->finish();
    movie_writer_.reset();
    ++segments_;
  }

  std::filesystem::path run_dir_;
  double early_ = 0.0;  ///< a snapshot this much before a due time counts as at it [s]
  /// Where the auto windows are read from; absent: worked out and stored in run_dir_.
  std::optional<std::filesystem::path> window_source_;
  bool cameras_fixed_ = false;
  bool resumed_ = false;
  std::optional<Schedule> frames_schedule_, movie_schedule_;
  RenderSettings frame_settings_, movie_settings_;
  MovieSettings movie_;
  std::unique_ptr<Renderer> frame_renderer_, movie_renderer_;
  std::unique_ptr<MovieWriter> movie_writer_;
  Image frame_image_, movie_image_;
  double frames_rendered_at_ = -1.0;
  int frame_index_ = 0;
  int segments_ = 0;  ///< complete movie segments
  bool finished_ = false;
};

}  // namespace

RenderSettings frameSettings(const FramesDef& frames, const RenderSettings& style) {
  return settingsOf(frames, style);
}

RenderSettings movieSettings(const MovieDef& movie, const RenderSettings& style) {
  return settingsOf(movie, style);
}

std::unique_ptr<SnapshotSink> makeMediaSink(const OutputDef& output,
                                            const std::filesystem::path& run_dir,
                                            const RenderSettings& style, double early,
                                            std::optional<std::filesystem::path> window_source) {
  if (!output.frames.present && !output.movie.present) return nullptr;
  return std::make_unique<MediaSink>(output, run_dir, style, early, std::move(window_source));
}

}  // namespace crater
