// Frames and movie across an interruption: the interrupted run leaves a playable movie of
// the frames so far; the resumed run ends with the frames of a run never stopped, byte for
// byte, and a movie of as many frames and the same duration.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "golden/golden_compare.hpp"
#include "golden/movie_probe.hpp"
#include "render/png_io.hpp"
#include "support/test_support.hpp"

namespace crater::golden {
namespace {

namespace fs = std::filesystem;
using test::readFile;

constexpr const char* kScene = R"(name: media-resume
domain: {width: 0.03, height: 0.1}
bed: {count: 150, seed: 11}
projectile: {diameter: 6.0e-3, density: 7800, velocity: [0, -8]}
time: {end: 0.016}
output:
  interval: 2.0e-4
  checkpoint: {interval: 4.0e-3}
  frames: {interval: 1.0e-3, width: 160, height: 120}
  movie: {fps: 25, width: 160, height: 120, interval: 5.0e-4}
)";

int countFrames(const fs::path& dir) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) n += entry.path().extension() == ".png";
  return n;
}

TEST(MediaResume, InterruptedMovieIsPlayableAndResumedOutputsMatch) {
  const fs::path dir = test::freshDirectory("media-resume");
  test::writeFile(dir / "scene.yaml", kScene);
  auto r = test::runCrater("run scene.yaml --quiet --out whole", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const int pid = test::startCrater("run scene.yaml --quiet --out cut", dir, dir / "cut.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(3);
  while (!fs::exists(dir / "cut" / "frames" / "frame_00006.png") &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGINT);
  ASSERT_EQ(test::waitCrater(pid), 130) << readFile(dir / "cut.log");
  const int frames_so_far = countFrames(dir / "cut" / "frames");
  EXPECT_LT(frames_so_far, countFrames(dir / "whole" / "frames"));
  const auto partial = probe(dir / "cut" / "movie.mp4");
  ASSERT_TRUE(partial.count("nb_read_frames")) << "the interrupted run's movie must play";
  EXPECT_GE(std::stoi(partial.at("nb_read_frames")), 2 * (frames_so_far - 1));

  r = test::runCrater("run --resume cut --quiet", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(countFrames(dir / "cut" / "frames"), countFrames(dir / "whole" / "frames"));
  for (const auto& entry : fs::directory_iterator(dir / "whole" / "frames")) {
    EXPECT_EQ(readFile(entry.path()), readFile(dir / "cut" / "frames" / entry.path().filename()))
        << entry.path().filename();
  }
  const auto whole = probe(dir / "whole" / "movie.mp4");
  const auto resumed = probe(dir / "cut" / "movie.mp4");
  ASSERT_TRUE(whole.count("nb_read_frames") && resumed.count("nb_read_frames"));
  EXPECT_EQ(resumed.at("nb_read_frames"), whole.at("nb_read_frames"));
  EXPECT_EQ(resumed.at("duration"), whole.at("duration"));
  EXPECT_FALSE(fs::exists(dir / "cut" / "movie_segments")) << "a finished run keeps no segments";
  // The auto camera's window is the one the run's first state gave, kept over the resume.
  ASSERT_TRUE(fs::exists(dir / "whole" / "camera_window.txt"));
  EXPECT_EQ(readFile(dir / "cut" / "camera_window.txt"),
            readFile(dir / "whole" / "camera_window.txt"));
}

/// Every channel of every pixel within the golden tolerance: the live and the rendered frame
/// come from different GL contexts, whose anti-aliased edges may round 1 apart.
bool withinTolerance(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return false;
  for (std::size_t k = 0; k < a.rgba.size(); ++k) {
    if (std::abs(int{a.rgba[k]} - int{b.rgba[k]}) > kGoldenTolerance) return false;
  }
  return true;
}

// `crater render` with the run's own settings draws the run's frames again (within the
// golden tolerance):
// the same auto window (read from camera_window.txt) and the same colour range rule. With the
// record gone it works the window out from the first stored state, the run's t = 0, and
// still draws the same frames.
TEST(MediaResume, RenderDrawsTheLiveFramesAgain) {
  const fs::path dir = test::freshDirectory("media-render-again");
  test::writeFile(dir / "scene.yaml", kScene);
  // Coloured by size, which the positions alone set: the live frames' snapshots and the stored
  // states are taken at the same steps, but the contact forces a snapshot reports may differ
  // by a little between them (a few disks one colour step apart).
  auto r = test::runCrater(
      "run scene.yaml --quiet --out live --set time.end=0.004 --set output.frames.colour=size",
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::runCrater("render live --quiet --out again", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  fs::remove(dir / "live" / "camera_window.txt");
  r = test::runCrater("render live --quiet --out unrecorded", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_GE(countFrames(dir / "live" / "frames"), 4);  // 0, 1, 2, 3 ms
  for (const auto& entry : fs::directory_iterator(dir / "live" / "frames")) {
    const fs::path name = entry.path().filename();
    const Image live = readPng(entry.path());
    EXPECT_TRUE(withinTolerance(live, readPng(dir / "again" / "frames" / name))) << name;
    EXPECT_TRUE(withinTolerance(live, readPng(dir / "unrecorded" / "frames" / name))) << name;
  }
}

}  // namespace
}  // namespace crater::golden
