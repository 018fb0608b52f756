// The media outputs: PNG round trip, an H.264 movie checked with ffprobe, and the sink the
// engine feeds (frames at their interval, movie at its own, nothing at all when not asked).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "golden/golden_compare.hpp"
#include "golden/movie_probe.hpp"
#include "golden/golden_scenes.hpp"
#include "render/gl_context.hpp"
#include "render/media_sink.hpp"
#include "render/movie_writer.hpp"
#include "render/png_io.hpp"
#include "render/renderer.hpp"

namespace crater::golden {
namespace {

namespace fs = std::filesystem;

Image noise(int width, int height, unsigned seed) {
  Image image(width, height);
  std::mt19937 random(seed);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) {
    image.rgba[i] = i % 4 == 3 ? 255 : static_cast<std::uint8_t>(random() & 0xff);
  }
  return image;
}

TEST(Png, RoundTripIsExactAndAtomic) {
  const fs::path dir = scratchDir("png_round_trip");
  const Image image = noise(37, 21, 7);  // odd sizes: no row padding assumptions
  writePng(dir / "a.png", image);
  const Image back = readPng(dir / "a.png");
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 21);
  EXPECT_EQ(back.rgba, image.rgba);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "a.png");  // no temporary left behind
  }
  EXPECT_EQ(files, 1);
  std::FILE* junk = std::fopen((dir / "junk.png").c_str(), "wb");
  std::fputs("not a png", junk);
  std::fclose(junk);
  EXPECT_THROW(readPng(dir / "junk.png"), InputError);
  EXPECT_THROW(readPng(dir / "missing.png"), InputError);
  EXPECT_THROW(writePng(dir / "no" / "such" / "dir.png", image), std::runtime_error);
}

TEST(Movie, TenFramesOfH264WithTheirDuration) {
  const fs::path dir = scratchDir("movie_ten_frames");
  const fs::path path = dir / "movie.mp4";
  {
    MovieWriter movie(path, {64, 48, 25.0});
    for (int k = 0; k < 10; ++k) movie.addFrame(noise(64, 48, static_cast<unsigned>(k)));
    EXPECT_TRUE(fs::exists(dir / "movie.mp4.part"));
    EXPECT_FALSE(fs::exists(path));  // not there until it is playable
    movie.finish();
    EXPECT_EQ(movie.framesWritten(), 10);
  }
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(dir / "movie.mp4.part"));
  const auto info = probe(path);
  EXPECT_EQ(info.at("codec_name"), "h264");
  EXPECT_EQ(info.at("pix_fmt"), "yuv420p");
  EXPECT_EQ(info.at("width"), "64");
  EXPECT_EQ(info.at("height"), "48");
  EXPECT_EQ(info.at("nb_read_frames"), "10");
  EXPECT_NEAR(std::stod(info.at("duration")), 10 / 25.0, 1e-6);
  EXPECT_EQ(info.at("color_primaries"), "bt709");
  EXPECT_EQ(info.at("color_transfer"), "bt709");
  EXPECT_EQ(info.at("color_space"), "bt709");
}

TEST(Movie, OddSizesAreRejected) {
  const fs::path dir = scratchDir("movie_odd");
  EXPECT_THROW(MovieWriter(dir / "m.mp4", {65, 48, 25.0}), InputError);
  EXPECT_THROW(MovieWriter(dir / "m.mp4", {64, 48, 0.0}), InputError);
}

TEST(MediaSink, NoFramesNoMovieMeansNoContextAndNoEncoder) {
  const int contexts = GlContext::contextsCreated();
  const int encoders = MovieWriter::encodersCreated();
  const fs::path dir = scratchDir("sink_nothing");
  OutputDef output;  // frames and movie absent, as in a scene without them
  EXPECT_EQ(makeMediaSink(output, dir), nullptr);
  // A renderer that is made but never asked to draw costs no context either.
  { Renderer unused(RenderSettings{}); }
  EXPECT_EQ(GlContext::contextsCreated(), contexts);
  EXPECT_EQ(MovieWriter::encodersCreated(), encoders);
  EXPECT_TRUE(fs::is_empty(dir));
}

// Feeds the sink the way the engine does: a snapshot whenever time passes nextTime().
void run(SnapshotSink& sink, Snapshot scene, double end, double dt) {
  for (double t = 0.0; t <= end + 1e-12; t += dt) {
    if (t >= sink.nextTime()) {
      scene.time = t;
      sink.record(scene);
    }
  }
  sink.finish();
}

TEST(MediaSink, FramesAtTheirInterval) {
  const fs::path dir = scratchDir("sink_frames");
  OutputDef output;
  output.frames.present = true;
  output.frames.interval = 1.0e-3;
  output.frames.width = 64;
  output.frames.height = 48;
  const int encoders = MovieWriter::encodersCreated();
  auto sink = makeMediaSink(output, dir);
  ASSERT_NE(sink, nullptr);
  EXPECT_EQ(sink->nextTime(), 0.0);
  run(*sink, threeDisks(), 4.0e-3, 0.25e-3);  // frames at 0, 1, 2, 3, 4 ms
  for (int k = 0; k < 5; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", k);
    ASSERT_TRUE(fs::exists(dir / "frames" / name)) << name;
    const Image frame = readPng(dir / "frames" / name);
    EXPECT_EQ(frame.width, 64);
    EXPECT_EQ(frame.height, 48);
  }
  EXPECT_FALSE(fs::exists(dir / "frames" / "frame_00005.png"));
  EXPECT_FALSE(fs::exists(dir / "movie.mp4"));
  EXPECT_EQ(MovieWriter::encodersCreated(), encoders);
}

TEST(MediaSink, MovieAtItsIntervalAndFps) {
  const fs::path dir = scratchDir("sink_movie");
  OutputDef output;
  output.movie.present = true;
  output.movie.fps = 30.0;
  output.movie.width = 64;
  output.movie.height = 48;
  output.movie.interval = 0.5e-3;
  auto sink = makeMediaSink(output, dir);
  ASSERT_NE(sink, nullptr);
  // 0 .. 4.5 ms every 0.5 ms: 10 movie frames, 1/3 s at 30 fps.
  Snapshot scene = pile();
  for (int k = 0; k < 10; ++k) {
    scene.time = k * 0.5e-3;
    ASSERT_GE(scene.time + 1e-12, sink->nextTime());
    scene.angle.back() = 0.3f * static_cast<float>(k);
    sink->record(scene);
  }
  EXPECT_FALSE(fs::exists(dir / "movie.mp4"));
  sink->finish();
  sink->finish();  // idempotent
  ASSERT_TRUE(fs::exists(dir / "movie.mp4"));
  EXPECT_FALSE(fs::exists(dir / "frames"));
  const auto info = probe(dir / "movie.mp4");
  EXPECT_EQ(info.at("codec_name"), "h264");
  EXPECT_EQ(info.at("nb_read_frames"), "10");
  EXPECT_NEAR(std::stod(info.at("duration")), 10 / 30.0, 1e-6);
}

TEST(MediaSink, FramesAndMovieOfOneLookShareOneContext) {
  const fs::path dir = scratchDir("sink_both");
  OutputDef output;
  output.frames.present = true;
  output.frames.interval = 1.0e-3;
  output.frames.width = output.movie.width = 64;
  output.frames.height = output.movie.height = 48;
  output.movie.present = true;  // movie.interval absent: frames.interval
  const int contexts = GlContext::contextsCreated();
  auto sink = makeMediaSink(output, dir);
  run(*sink, threeDisks(), 2.0e-3, 0.5e-3);
  EXPECT_EQ(GlContext::contextsCreated(), contexts + 1);
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_00002.png"));
  EXPECT_EQ(probe(dir / "movie.mp4").at("nb_read_frames"), "3");
}

TEST(MediaSink, EarlyAllowanceTakesTheStoredStateNearestEachFrame) {
  // Stored states are taken at the step nearest each output time, here 1 us before it.
  std::vector<Snapshot> states;
  for (int k = 0; k <= 4; ++k) {
    Snapshot s = threeDisks();
    s.time = k == 0 ? 0.0 : k * 1.0e-3 - 1.0e-6;
    states.push_back(s);
  }
  OutputDef output;
  output.frames.present = true;
  output.frames.interval = 2.0e-3;
  output.frames.width = 64;
  output.frames.height = 48;
  const auto framesWith = [&](double early, const std::string& name) {
    const fs::path dir = scratchDir(name);
    auto sink = makeMediaSink(output, dir, {}, early);
    for (const Snapshot& s : states) sink->record(s);
    sink->finish();
    int n = 0;
    for (const auto& entry : fs::directory_iterator(dir / "frames")) n += entry.is_regular_file();
    return n;
  };
  EXPECT_EQ(framesWith(0.5e-3, "sink_early"), 3);  // 0, 2 and 4 ms
  EXPECT_EQ(framesWith(0.0, "sink_not_early"), 2);  // 0 and 3 ms: 2 and 4 ms were not yet due
  EXPECT_THROW(makeMediaSink(output, scratchDir("sink_early_bad"), {}, -1.0), InputError);
}

TEST(MediaSink, SceneLookKeysReachTheFrames) {
  OutputDef output;
  output.frames.present = true;
  output.frames.width = 64;
  output.frames.height = 48;
  const auto firstFrame = [&](const std::string& name) {
    const fs::path dir = scratchDir(name);
    auto sink = makeMediaSink(output, dir);
    sink->record(pile());
    sink->finish();
    return readPng(dir / "frames" / "frame_00000.png").rgba;
  };
  const auto plain = firstFrame("sink_look_plain");
  output.frames.colormap = "inferno";
  const auto inferno = firstFrame("sink_look_inferno");
  EXPECT_NE(inferno, plain);
  output.frames.force_chains = true;
  EXPECT_NE(firstFrame("sink_look_chains"), inferno);
  output.frames.camera = {"window", std::array<double, 4>{0.0, 0.0, 0.005, 0.004}, 0.05};
  EXPECT_NE(firstFrame("sink_look_window"), plain);
  const RenderSettings settings = frameSettings(output.frames);
  EXPECT_EQ(settings.colormap, "inferno");
  EXPECT_TRUE(settings.force_chains);
  EXPECT_EQ(settings.camera.mode, Camera::Mode::kWindow);
  EXPECT_DOUBLE_EQ(settings.camera.x1, 0.005);
}

TEST(MediaSink, BadSettingsFailAtOnce) {
  const fs::path dir = scratchDir("sink_bad");
  OutputDef output;
  output.movie.present = true;
  output.movie.width = 63;
  EXPECT_THROW(makeMediaSink(output, dir), InputError);
  output.movie.width = 64;
  output.movie.colour = "mood";
  EXPECT_THROW(makeMediaSink(output, dir), InputError);
  OutputDef frames;
  frames.frames.present = true;
  frames.frames.interval = 0.0;
  EXPECT_THROW(makeMediaSink(frames, dir), InputError);
}

}  // namespace
}  // namespace crater::golden
