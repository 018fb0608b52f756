#include "view/view_server.hpp"

#include <sys/socket.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <thread>

#include "core/errors.hpp"
#include "view/page_assets.hpp"
#include "view/request_error.hpp"
// Last: <resolv.h>, which httplib includes, defines _res, a name Eigen uses.
#include <httplib.h>

namespace crater {
namespace {

void sendText(httplib::Response& res, int status, const std::string& message) {
  res.status = status;
  res.set_content(message + "\n", "text/plain; charset=utf-8");
}

/// The query as a map; a parameter given twice is refused rather than guessed at.
QueryParams queryOf(const httplib::Request& req) {
  std::map<std::string, std::string> values;
  for (const auto& [name, value] : req.params) {
    if (!values.emplace(name, value).second) {
      throw RequestError(400, "parameter '" + name + "' given more than once");
    }
  }
  return QueryParams(std::move(values));
}

void sendReply(httplib::Response& res, Reply reply) {
  res.status = reply.status;
  for (const auto& [name, value] : reply.headers) res.set_header(name, value);
  res.set_content(std::move(reply.body), reply.content_type);
}

/// Runs a route, mapping what it throws onto the response.
template <class Route>
void answer(httplib::Response& res, Route route) {
  try {
    sendReply(res, route());
  } catch (const RequestError& e) {
    sendText(res, e.status(), e.what());
  } catch (const InputError& e) {
    // A damaged state file, a setting the renderer refuses: the request cannot be met.
    sendText(res, 422, e.what());
  } catch (const std::exception& e) {
    sendText(res, 500, std::string("crater view: ") + e.what());
  }
}

}  // namespace

struct ViewServer::Http {
  httplib::Server server;
};

ViewServer::ViewServer(ViewApi& api) : api_(api), http_(std::make_unique<Http>()) {
  httplib::Server& s = http_->server;
  s.set_payload_max_length(1 << 16);  // the page sends no bodies; nothing large is read
  // SO_REUSEADDR only: httplib's default adds SO_REUSEPORT, with which a second viewer would
  // share a port already in use instead of being told.
  s.set_socket_options([](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });

  s.Get("/", [](const httplib::Request&, httplib::Response& res) {
    const auto page = pageAsset("index.html");
    res.set_content(std::string(page->text), std::string(page->content_type));
  });
  s.Get(R"(/([A-Za-z0-9_\-]+\.(html|js|css)))",
        [](const httplib::Request& req, httplib::Response& res) {
          const auto asset = pageAsset(req.matches[1].str());
          if (!asset) return sendText(res, 404, "no page file " + req.matches[1].str());
          res.set_content(std::string(asset->text), std::string(asset->content_type));
        });
  s.Get("/api/events", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    auto seen = std::make_shared<std::string>();
    res.set_chunked_content_provider(
        "text/event-stream", [this, seen](std::size_t, httplib::DataSink& sink) {
          // One event now, then one whenever the run changes; a comment line each second
          // keeps proxies and tunnels from closing a quiet stream.
          for (int waited = 0; !stopping_.load(); ++waited) {
            std::string payload;
            if (api_.live()) {
              const LiveStatus before = api_.liveSession()->status();
              api_.liveSession()->waitForChange(before.version, std::chrono::milliseconds(500));
            } else {
              std::this_thread::sleep_for(std::chrono::milliseconds(500));
            }
            if (stopping_.load()) break;
            payload = api_.runJson();
            if (payload != *seen) {
              *seen = payload;
              const std::string event = "data: " + payload + "\n\n";
              if (!sink.write(event.data(), event.size())) return false;
            } else if (waited % 2 == 1) {
              if (!sink.write(": idle\n\n", 8)) return false;
            }
          }
          sink.done();
          return true;
        });
  });
  s.Get(R"(/api/(.+))", [this](const httplib::Request& req, httplib::Response& res) {
    answer(res, [&] { return api_.get(req.matches[1].str(), queryOf(req)); });
  });
  s.Post(R"(/api/(.+))", [this](const httplib::Request& req, httplib::Response& res) {
    answer(res, [&] { return api_.post(req.matches[1].str(), queryOf(req)); });
  });
  // Whatever matched no route (or failed with no body of its own): a message, not a blank.
  s.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    if (res.status == 404) {
      sendText(res, 404, "no such page or route: " + req.path.substr(0, 80));
    } else {
      sendText(res, res.status, "request refused (HTTP " + std::to_string(res.status) + ")");
    }
  });
  s.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr error) {
        try {
          std::rethrow_exception(error);
        } catch (const std::exception& e) {
          sendText(res, 500, std::string("crater view: ") + e.what());
        } catch (...) {
          sendText(res, 500, "crater view: unknown error");
        }
      });
}

ViewServer::~ViewServer() { stop(); }

int ViewServer::bind(const std::string& host, int port) {
  httplib::Server& s = http_->server;
  if (port == 0) {
    const int bound = s.bind_to_any_port(host);
    if (bound <= 0) throw InputError("cannot listen on " + host + " (not an address here?)");
    return bound;
  }
  if (!s.bind_to_port(host, port)) {
    throw InputError("cannot listen on " + host + ":" + std::to_string(port) +
                     " (in use? another --port, or --host an address of this machine)");
  }
  return port;
}

void ViewServer::serve() {
  serving_.store(true);
  if (!stopping_.load()) http_->server.listen_after_bind();
  serving_.store(false);
}

void ViewServer::stop() {
  stopping_.store(true);
  // serve() may have begun but not yet be listening, and httplib's stop() does nothing to
  // a server that is not running: wait until it runs (or serve() saw stopping_ and left).
  while (serving_.load() && !http_->server.is_running()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  http_->server.stop();
}

}  // namespace crater
