// A request the viewer refuses: the HTTP status (4xx) and a message the page shows. Thrown
// by the parsing and the routes, turned into the response once in the server.
#pragma once

#include <stdexcept>
#include <string>

namespace crater {

class RequestError : public std::runtime_error {
 public:
  RequestError(int status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

}  // namespace crater
