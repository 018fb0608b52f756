// Something that consumes snapshots at its own times while a run goes: the PNG frame
// writer, the movie encoder, the live viewer. The run loop asks each sink when it next
// wants a snapshot and builds one only then, so a scene with no sinks pays nothing.
#pragma once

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
};

}  // namespace crater
