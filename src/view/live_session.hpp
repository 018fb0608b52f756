// `crater view SCENE.yaml`: the scene simulated on a background thread into a run folder
// (the same runSimulation as `crater run`, so the folder is an ordinary run folder), with
// pause, resume and step-to-the-next-stored-state driven from the page. The run loop's
// per-step interrupt predicate is where it waits while paused: no change to the loop.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

#include "scene/scene_def.hpp"

namespace crater {

struct LiveStatus {
  /// preparing (bed settling), running, paused, done, failed, interrupted
  std::string phase = "preparing";
  double time = 0.0;          ///< simulated time of the last stored state [s]
  int outputs = 0;            ///< stored states written so far
  std::string message;        ///< why it failed
  std::uint64_t version = 0;  ///< grows with every change, for the page's pushes
  bool finished() const { return phase == "done" || phase == "failed" || phase == "interrupted"; }
};

class LiveSession {
 public:
  /// Starts the run at once (paused when `start_paused`: it then waits before its first
  /// step). Stored states are always written: they are what the page draws.
  LiveSession(SceneDef scene, std::filesystem::path run_dir, bool start_paused = false);
  ~LiveSession();  ///< stops the run (status interrupted, outputs kept) and joins
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;

  void pause();
  void resume();
  /// Runs on to the next stored state, then pauses.
  void step();
  /// Ends the run early, as Ctrl-C ends `crater run`.
  void stop();

  LiveStatus status() const;
  /// The status once its version is past `seen`, or after `timeout` whatever it is.
  LiveStatus waitForChange(std::uint64_t seen, std::chrono::milliseconds timeout) const;

  const std::filesystem::path& runDir() const { return run_dir_; }

 private:
  class Sink;
  void runThread(SceneDef scene);
  /// The run loop's interrupt predicate: waits while paused; true once stopped.
  bool holdOrStop();
  void onOutput(double time);
  void setPhase(const std::string& phase, const std::string& message = {});

  std::filesystem::path run_dir_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  LiveStatus status_;
  bool step_pending_ = false;
  std::atomic<bool> hold_{false};   ///< paused (read every step without the lock)
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace crater
