// The viewer's HTTP server (cpp-httplib): the embedded page at /, the routes of ViewApi under
// /api/, and /api/events, a Server-Sent Events stream that pushes the run's state count and
// live status whenever they change. Every failure becomes a 4xx/5xx with a text message;
// nothing a request says reaches the file system except through the checked routes.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "view/view_api.hpp"

namespace crater {

class ViewServer {
 public:
  explicit ViewServer(ViewApi& api);
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  /// Binds host:port (port 0: any free port) and returns the port. Throws InputError when
  /// the address cannot be taken (in use, not an address of this machine).
  int bind(const std::string& host, int port);
  /// Answers requests until stop() (from another thread or a signal watcher).
  void serve();
  void stop();

 private:
  struct Http;
  ViewApi& api_;
  std::unique_ptr<Http> http_;
  std::atomic<bool> stopping_{false};
  std::atomic<bool> serving_{false};
};

}  // namespace crater
