// One thread that does all the drawing. An OSMesa context belongs to the thread that made it
// current, and the HTTP server answers on many threads, so every job that touches GL is
// handed to this thread and the caller waits for it: frames are drawn one at a time, in the
// order asked.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

namespace crater {

class RenderThread {
 public:
  RenderThread();
  ~RenderThread();  ///< finishes the queued jobs, then joins
  RenderThread(const RenderThread&) = delete;
  RenderThread& operator=(const RenderThread&) = delete;

  /// Runs `job` on the render thread and waits for it; its exception is rethrown here.
  void run(const std::function<void()>& job);

 private:
  void loop();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> jobs_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace crater
