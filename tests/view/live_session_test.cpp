// The live run behind `crater view SCENE.yaml`: held before its first step it writes only the
// state at t = 0; each step adds exactly one stored state and holds again; resumed, it runs
// to the end and leaves an ordinary run folder (summary.json "done", every state).
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "io/state_store.hpp"
#include "scene/scene_reader.hpp"
#include "support/test_support.hpp"
#include "view/live_session.hpp"

namespace crater {
namespace {

using namespace std::chrono_literals;

/// Waits (up to 60 s) until `done(status)`; returns the status it saw last.
template <class Done>
LiveStatus waitFor(const LiveSession& session, Done done) {
  LiveStatus s = session.status();
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (!done(s) && std::chrono::steady_clock::now() < deadline) {
    s = session.waitForChange(s.version, 200ms);
  }
  return s;
}

TEST(ViewLiveSession, PauseStepResume) {
  const auto dir = test::freshDirectory("view_live") / "run";
  // Two disks, 2e-4 s, a state every 1e-5 s: 21 stored states.
  const SceneDef scene = readScene(std::string(CRATER_SOURCE_DIR) + "/scenes/two_disks.yaml");
  LiveSession session(scene, dir, /*start_paused=*/true);

  LiveStatus s = waitFor(session, [](const LiveStatus& x) { return x.phase == "paused"; });
  ASSERT_EQ(s.phase, "paused");
  EXPECT_EQ(s.outputs, 1);  // the state at t = 0, written before the first step
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(session.status().outputs, 1) << "a held run must not go on";
  EXPECT_EQ(listStates(dir).size(), 1u);

  for (int k = 2; k <= 4; ++k) {
    session.step();
    s = waitFor(session, [k](const LiveStatus& x) { return x.outputs >= k && x.phase == "paused"; });
    EXPECT_EQ(s.outputs, k);
    EXPECT_EQ(s.phase, "paused");
    EXPECT_NEAR(s.time, (k - 1) * 1e-5, 1e-7);
  }
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(session.status().outputs, 4);
  EXPECT_EQ(listStates(dir).size(), 4u);

  session.resume();
  s = waitFor(session, [](const LiveStatus& x) { return x.finished(); });
  EXPECT_EQ(s.phase, "done") << s.message;
  EXPECT_EQ(s.outputs, 21);
  EXPECT_EQ(listStates(dir).size(), 21u);
  EXPECT_NE(test::readFile(dir / "summary.json").find("\"status\": \"done\""), std::string::npos);
}

TEST(ViewLiveSession, StopEndsTheRunAsInterrupted) {
  const auto dir = test::freshDirectory("view_live_stop") / "run";
  const SceneDef scene = readScene(std::string(CRATER_SOURCE_DIR) + "/scenes/two_disks.yaml");
  LiveSession session(scene, dir, /*start_paused=*/true);
  waitFor(session, [](const LiveStatus& x) { return x.phase == "paused"; });
  session.stop();
  const LiveStatus s = waitFor(session, [](const LiveStatus& x) { return x.finished(); });
  EXPECT_EQ(s.phase, "interrupted");
  EXPECT_NE(test::readFile(dir / "summary.json").find("interrupted"), std::string::npos);
}

}  // namespace
}  // namespace crater
