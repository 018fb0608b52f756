// crater render RUN_DIR: frames, movie, figure sheet and VTK series made again from a run
// folder's stored states with other settings, and the refusals (exit 2) when there is
// nothing to draw from or nothing asked for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "io/state_store.hpp"
#include "render/png_io.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

namespace fs = std::filesystem;
using test::runCrater;

const std::string kScene = std::string(CRATER_SOURCE_DIR) + "/scenes/two_disks.yaml";
const std::string kSmallFrames =
    " --set output.frames.interval=2e-5 --set output.frames.width=160"
    " --set output.frames.height=96";

std::string quoted(const fs::path& path) {
  std::string text(1, '\'');  // appended, not "'" + s: GCC 12 warns falsely (-Wrestrict)
  text += path.string();
  text += '\'';
  return text;
}

std::vector<fs::path> filesIn(const fs::path& dir, const std::string& suffix) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().filename().string().ends_with(suffix)) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<double> storedTimes(const fs::path& run_dir) {
  std::vector<double> times;
  for (const fs::path& file : listStates(run_dir)) times.push_back(readState(file).time);
  return times;
}

/// The rule of crater render: output k is due at k * interval; a stored state at or after
/// k * interval - spacing / 2 takes every output due by then (so each output gets the stored
/// state nearest it). Returns {frames (one per state that takes any), movie frames (one per
/// output due)}.
std::pair<int, int> dueOutputs(const std::vector<double>& times, double interval,
                               double spacing) {
  int frames = 0, movie = 0;
  long long index = 0;
  for (const double stored : times) {
    const double t = stored + 0.5 * spacing;
    int due = 0;
    while (static_cast<double>(index) * interval <= t + 1e-9 * interval) {
      ++index;
      ++due;
    }
    frames += due > 0 ? 1 : 0;
    movie += due;
  }
  return {frames, movie};
}

std::string probeFrames(const fs::path& movie) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,nb_read_frames -of default=noprint_wrappers=1 " + quoted(movie);
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char line[256];
  while (std::fgets(line, sizeof line, pipe) != nullptr) out += line;
  pclose(pipe);
  return out;
}

/// Two runs of the two-disk collision, made once: one with small force-coloured frames, one
/// with no frames or movie at all.
class RenderCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = test::freshDirectory("render-command");
    const auto with = runCrater("run '" + kScene + "' --quiet --out " + quoted(root_ / "run") +
                                kSmallFrames);
    ASSERT_EQ(with.exit_code, 0) << with.output;
    const auto without =
        runCrater("run '" + kScene + "' --quiet --out " + quoted(root_ / "bare"));
    ASSERT_EQ(without.exit_code, 0) << without.output;
  }
  static fs::path run() { return root_ / "run"; }
  static fs::path bare() { return root_ / "bare"; }
  static fs::path root_;
};

fs::path RenderCommand::root_;

TEST_F(RenderCommand, FramesAgainInAnotherColourAndSize) {
  const auto originals = filesIn(run() / "frames", ".png");
  ASSERT_FALSE(originals.empty());
  const auto result = runCrater("render " + quoted(run()) +
                                " --quiet --set output.frames.colour=photoelastic"
                                " --set output.frames.width=240 --set output.frames.height=144");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto frames = filesIn(run() / "render" / "frames", ".png");  // the default --out
  const auto [expected, unused] = dueOutputs(storedTimes(run()), 2e-5, 1e-5);
  EXPECT_EQ(static_cast<int>(frames.size()), expected);
  EXPECT_EQ(expected, 11);  // 0, 0.02, ..., 0.2 ms: the last state is a hair before the end
  EXPECT_GE(frames.size(), originals.size());
  for (const fs::path& frame : frames) {
    const Image image = readPng(frame);
    EXPECT_EQ(image.width, 240) << frame;
    EXPECT_EQ(image.height, 144) << frame;
  }
  // The run's own frames are left as they were.
  EXPECT_EQ(readPng(originals.front()).width, 160);
}

TEST_F(RenderCommand, SameSizeOtherColourDiffersFromTheOriginals) {
  const fs::path out = root_ / "speed";
  const auto result = runCrater("render " + quoted(run()) + " --quiet --out " + quoted(out) +
                                " --set output.frames.colour=speed"
                                " --set output.frames.colormap=inferno");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto originals = filesIn(run() / "frames", ".png");
  const auto frames = filesIn(out / "frames", ".png");
  ASSERT_FALSE(frames.empty());
  ASSERT_FALSE(originals.empty());
  const Image before = readPng(originals.front());
  const Image after = readPng(frames.front());
  ASSERT_EQ(after.width, before.width);
  ASSERT_EQ(after.height, before.height);
  EXPECT_NE(after.rgba, before.rgba);
}

TEST_F(RenderCommand, MovieAtItsOwnSettingsHasOneFramePerDueInterval) {
  const fs::path out = root_ / "movie";
  const auto result =
      runCrater("render " + quoted(bare()) + " --quiet --out " + quoted(out) +
                " --set output.movie.fps=24 --set output.movie.width=160"
                " --set output.movie.height=96 --set output.movie.interval=1e-5");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  ASSERT_TRUE(fs::is_regular_file(out / "movie.mp4")) << result.output;
  EXPECT_FALSE(fs::exists(out / "frames"));  // no frames asked for
  const auto [unused, expected] = dueOutputs(storedTimes(bare()), 1e-5, 1e-5);
  const std::string probe = probeFrames(out / "movie.mp4");
  EXPECT_NE(probe.find("codec_name=h264"), std::string::npos) << probe;
  EXPECT_NE(probe.find("nb_read_frames=" + std::to_string(expected)), std::string::npos)
      << probe << " expected " << expected;
}

TEST_F(RenderCommand, SheetOfTheStatesNearestTheTimes) {
  const fs::path out = root_ / "sheet";
  const auto result = runCrater("render " + quoted(bare()) + " --out " + quoted(out) +
                                " --sheet 0,1.04e-4,5 --set output.frames.width=160"
                                " --set output.frames.height=96");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const Image sheet = readPng(out / "sheet.png");
  // One row of panels under a band for the colour bar's title (one line of small text).
  EXPECT_GT(sheet.height, 96);
  EXPECT_LE(sheet.height, 96 + 24);
  EXPECT_GT(sheet.width, 3 * 160 + 2 * 8);  // three panels, two gaps, the colour bar strip
  // Nearest states: 0, 0.1 ms (states every 0.01 ms), and the last for a time past the end.
  EXPECT_NE(result.output.find("(t = 0 ms 0.1 ms 0.2 ms)"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(out / "frames"));  // only what was asked
}

TEST_F(RenderCommand, SheetOfTwoRunsHasARowEachAndATitle) {
  const fs::path out = root_ / "rows";
  const auto result = runCrater("render " + quoted(run()) + " " + quoted(bare()) + " --quiet --out " +
                                quoted(out) + " --sheet 0,1e-4 --set output.frames.width=160"
                                " --set output.frames.height=96 --set 'output.sheet.title=Two runs'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const Image sheet = readPng(out / "sheet.png");
  EXPECT_GT(sheet.height, 2 * 96 + 8);  // two rows, the gap and the title's band
  EXPECT_LT(sheet.height, 3 * 96);
  EXPECT_GT(sheet.width, 2 * 160 + 8);  // two columns (the times) and the colour bar
  EXPECT_LT(sheet.width, 3 * 160);
  // Several folders are for sheets only.
  EXPECT_EQ(runCrater("render " + quoted(run()) + " " + quoted(bare()) + " --quiet").exit_code, 2);
}

TEST_F(RenderCommand, VtkSeriesOfEveryStoredState) {
  const fs::path out = root_ / "vtk";
  const auto result = runCrater("render " + quoted(bare()) + " --quiet --vtk --out " + quoted(out));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto files = filesIn(out / "vtk", ".vtp");
  const auto times = storedTimes(bare());
  ASSERT_EQ(files.size(), times.size());
  const std::string pvd = test::readFile(out / "vtk" / "bodies.pvd");
  for (const fs::path& file : files) {
    EXPECT_NE(pvd.find("file=\"" + file.filename().string() + "\""), std::string::npos) << file;
    EXPECT_NE(test::readFile(file).find("NumberOfPoints=\"2\""), std::string::npos) << file;
  }
  EXPECT_NE(pvd.find("timestep=\"0\" part=\"0\" file=\"bodies_00000.vtp\""), std::string::npos);
}

TEST_F(RenderCommand, RefusesWhenNothingIsAskedFor) {
  const auto result = runCrater("render " + quoted(bare()));
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("neither frames nor a movie"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("output.frames."), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(bare() / "render"));
}

TEST_F(RenderCommand, RefusesARunWithoutStates) {
  const fs::path dir = root_ / "stateless";
  const auto made = runCrater("run '" + kScene + "' --quiet --out " + quoted(dir) +
                              kSmallFrames + " --set output.states=false");
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const auto result = runCrater("render " + quoted(dir));
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("no stored states"), std::string::npos) << result.output;
}

TEST_F(RenderCommand, RefusesBadInput) {
  const auto missing = runCrater("render " + quoted(root_ / "no-such-run"));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("no such run folder"), std::string::npos) << missing.output;
  const auto not_run = runCrater("render " + quoted(root_));
  EXPECT_EQ(not_run.exit_code, 2) << not_run.output;
  EXPECT_NE(not_run.output.find("has no scene.yaml"), std::string::npos) << not_run.output;
  const auto bad_time = runCrater("render " + quoted(run()) + " --sheet 0,soon");
  EXPECT_EQ(bad_time.exit_code, 2) << bad_time.output;
  EXPECT_NE(bad_time.output.find("--sheet"), std::string::npos) << bad_time.output;
  const auto bad_key = runCrater("render " + quoted(run()) + " --set output.frames.colur=size");
  EXPECT_EQ(bad_key.exit_code, 2) << bad_key.output;
  EXPECT_NE(bad_key.output.find("did you mean"), std::string::npos) << bad_key.output;
}

TEST_F(RenderCommand, HasHelp) {
  const auto result = runCrater("render --help");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.output.find("crater render RUN_DIR"), std::string::npos) << result.output;
}

}  // namespace
}  // namespace crater
