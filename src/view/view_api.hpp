// The viewer's routes under /api, apart from HTTP: a route name and its query in, a Reply
// out, or a RequestError (4xx with its message). The server (view_server.hpp) only carries
// these over HTTP, so every route can be tested without a socket.
#pragma once

#include <map>
#include <string>

#include "view/frame_service.hpp"
#include "view/live_session.hpp"
#include "view/query_params.hpp"
#include "view/run_reader.hpp"

namespace crater {

struct Reply {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::map<std::string, std::string> headers;
};

class ViewApi {
 public:
  /// `live` is null for a stored run (`crater view RUN_DIR`).
  ViewApi(RunReader& run, FrameService& frames, LiveSession* live);

  /// GET /api/<route>: run, frame, pick, trajectory, colormap, file, export.png, export.mp4,
  /// live. Throws RequestError 404 for any other route.
  Reply get(const std::string& route, const QueryParams& params);
  /// POST /api/live/<action>: pause, resume, step (409 for a stored run).
  Reply post(const std::string& route, const QueryParams& params);

  /// The JSON the page gets on open and with every push: states, live status.
  std::string runJson();
  bool live() const { return live_ != nullptr; }
  LiveSession* liveSession() const { return live_; }
  RunReader& run() { return run_; }

 private:
  Reply frame(const QueryParams& params, bool download);
  Reply pick(const QueryParams& params);
  Reply trajectory();
  Reply colormap(const QueryParams& params);
  Reply file(const QueryParams& params);
  Reply movie(const QueryParams& params);

  RunReader& run_;
  FrameService& frames_;
  LiveSession* live_;
};

}  // namespace crater
