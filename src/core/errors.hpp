// The three ways a run can fail, each mapped to an exit code in main (INTERFACES.md):
// InputError -> 2, NumericalFailure -> 3, Interrupted -> 130.
#pragma once

#include <stdexcept>
#include <string>

namespace crater {

/// Bad input: a scene, an option or a file. The message names what and where.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A blow-up: NaN, or an overlap beyond the allowed fraction of a radius.
class NumericalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// SIGINT or SIGTERM arrived; the run stopped cleanly after a step.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace crater
