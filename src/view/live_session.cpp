#include "view/live_session.hpp"

#include <cmath>
#include <limits>
#include <memory>

#include "core/errors.hpp"
#include "core/snapshot_sink.hpp"
#include "run/simulation.hpp"
#include "scene/scene_reader.hpp"

namespace crater {

/// Told of every stored state as the run writes it: the run writes state k at the step
/// nearest k * output.interval and feeds its sinks just after, by the same rule.
class LiveSession::Sink : public SnapshotSink {
 public:
  Sink(LiveSession& session, double interval) : session_(session), interval_(interval) {}
  double nextTime() const override { return static_cast<double>(next_) * interval_; }
  void record(const Snapshot& snapshot) override {
    ++next_;
    // The last state of a run comes at its end time, which need not be on the grid.
    while (static_cast<double>(next_) * interval_ <= snapshot.time) ++next_;
    session_.onOutput(snapshot.time);
  }
  void finish() override {}

 private:
  LiveSession& session_;
  double interval_;
  long long next_ = 0;
};

LiveSession::LiveSession(SceneDef scene, std::filesystem::path run_dir, bool start_paused)
    : run_dir_(std::move(run_dir)) {
  scene.output.states = true;
  status_.phase = "preparing";
  hold_.store(start_paused);
  thread_ = std::thread([this, scene = std::move(scene)]() mutable { runThread(std::move(scene)); });
}

LiveSession::~LiveSession() {
  stop();
  if (thread_.joinable()) thread_.join();
}

void LiveSession::runThread(SceneDef scene) {
  RunOptions options;
  options.out_dir = run_dir_;
  options.resolved_scene_yaml = writeScene(scene);
  options.quiet = true;
  options.interrupted = [this] { return holdOrStop(); };
  options.sinks.push_back(std::make_unique<Sink>(*this, scene.output.interval));
  try {
    const RunResult result = runSimulation(scene, options);
    setPhase(result.status, result.message);
  } catch (const Interrupted& e) {
    setPhase("interrupted", e.what());
  } catch (const std::exception& e) {
    setPhase("failed", e.what());
  }
}

bool LiveSession::holdOrStop() {
  if (!hold_.load(std::memory_order_relaxed)) return stop_.load(std::memory_order_relaxed);
  std::unique_lock lock(mutex_);
  if (status_.phase != "paused" && hold_.load()) {
    status_.phase = "paused";
    ++status_.version;
    changed_.notify_all();
  }
  changed_.wait(lock, [this] { return !hold_.load() || stop_.load(); });
  if (!stop_.load() && status_.phase == "paused") {
    status_.phase = "running";
    ++status_.version;
    changed_.notify_all();
  }
  return stop_.load();
}

void LiveSession::onOutput(double time) {
  std::lock_guard lock(mutex_);
  status_.time = time;
  ++status_.outputs;
  if (status_.phase == "preparing") status_.phase = "running";
  if (step_pending_) {
    step_pending_ = false;
    hold_.store(true);
  }
  ++status_.version;
  changed_.notify_all();
}

void LiveSession::pause() {
  std::lock_guard lock(mutex_);
  if (status_.finished()) return;
  hold_.store(true);
  ++status_.version;
  changed_.notify_all();
}

void LiveSession::resume() {
  std::lock_guard lock(mutex_);
  step_pending_ = false;
  hold_.store(false);
  ++status_.version;
  changed_.notify_all();
}

void LiveSession::step() {
  std::lock_guard lock(mutex_);
  if (status_.finished()) return;
  step_pending_ = true;
  hold_.store(false);
  ++status_.version;
  changed_.notify_all();
}

void LiveSession::stop() {
  std::lock_guard lock(mutex_);
  stop_.store(true);
  changed_.notify_all();
}

void LiveSession::setPhase(const std::string& phase, const std::string& message) {
  std::lock_guard lock(mutex_);
  status_.phase = phase;
  status_.message = message;
  ++status_.version;
  changed_.notify_all();
}

LiveStatus LiveSession::status() const {
  std::lock_guard lock(mutex_);
  LiveStatus s = status_;
  // Asked to pause but not yet at the next step's poll: the page sees it paused already.
  if (hold_.load() && !s.finished() && s.phase == "running") s.phase = "pausing";
  return s;
}

LiveStatus LiveSession::waitForChange(std::uint64_t seen, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return status_.version > seen || stop_.load(); });
  return status_;
}

}  // namespace crater
