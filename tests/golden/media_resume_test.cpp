// Frames and movie across an interruption: the interrupted run leaves a playable movie of
// the frames so far; the resumed run ends with the frames of a run never stopped, byte for
// byte, and a movie of as many frames and the same duration.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "golden/movie_probe.hpp"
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
}

}  // namespace
}  // namespace crater::golden
