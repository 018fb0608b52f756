// Something that consumes snapshots at its own times while a run goes: the PNG frame
// writer, the movie encoder, the live viewer. The run loop asks each sink when it next
// wants a snapshot and builds one only then, so a scene with no sinks pays nothing.
#pragma once

#include <string>
#include <string_view>

#include "core/snapshot.hpp"

namespace crater {

class SnapshotSink {
 public:
  virtual ~SnapshotSink() = default;
  /// Simulated time [s] of the next snapshot this sink wants; +infinity when done.
  virtual double nextTime() const = 0;
  /// Consume the snapshot taken at (or just after) nextTime().
  virtual void record(const Snapshot& snapshot) = 0;
  /// Flush and close every output (also on failure or interruption).
  virtual void finish() = 0;
  /// At a checkpoint: makes everything recorded so far complete on disk and returns what
  /// resume() needs to go on from here (a sink with no state returns nothing).
  virtual std::string checkpoint() { return {}; }
  /// Before the first record() of a resumed run: continue from a checkpoint() result.
  virtual void resume(std::string_view /*state*/) {}
  /// After finish() of a run that is done: what only a resume would have needed can go.
  virtual void discardResumeData() {}
};

}  // namespace crater
