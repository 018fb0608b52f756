// A sliding window of per-body records for the gather of the pair kernel.
//
// The kernel needs eight numbers of each body of a pair. Read from the structure of arrays,
// that is 16 scalar loads and 9 stores a pair, the largest part of the step after the
// kernel. Here each body's eight numbers are first copied once
// into one 64-byte record, so that a pair reads its two bodies with two vector loads and
// eight pairs are turned into the kernel's lanes by one 8x8 transpose.
//
// The pairs are sorted by (i, j) and bodies by space, so the pairs of a batch only touch
// bodies [i of its first pair, largest j]: a span of about two rows of grains. The window
// keeps the records of the latest span in a ring of 2^k slots (body b in slot b mod 2^k),
// filled just before the pairs that need them, while the bodies' arrays are still in the
// cache. It costs about 16 kB at 4k bodies and 1 MB at 256k, not 64 bytes per body, and no
// pass over memory.
//
// The records hold the same numbers the scalar gather reads, and the kernel gets the same
// bits from them (tests/unit/body_record_window_test.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace crater {

/// Doubles per record: x, y [m], -vx, -vy, -vx_pred, -vy_pred [m/s], r [m], omega r [m/s].
/// The velocities are negated so that one subtraction, record_b - record_a, gives x_b - x_a
/// and v_a - v_b together; (-v_b) - (-v_a) is v_a - v_b exactly, signed zeros included.
constexpr std::size_t kRecordDoubles = 8;
enum RecordLane : std::size_t {
  kLaneX = 0, kLaneY, kLaneVx, kLaneVy, kLanePvx, kLanePvy, kLaneRadius, kLaneSpin
};

/// Where the records' numbers come from (views of Particles' arrays).
struct RecordSources {
  const double* x;
  const double* y;
  const double* vx;
  const double* vy;
  const double* vx_pred;
  const double* vy_pred;
  const double* radius;
  const double* omega;
};

// A cache line of its own: the threads' windows lie side by side in a vector, and each
// thread writes its own window's bounds at every batch.
class alignas(64) BodyRecordWindow {
 public:
  /// The most slots a window grows to (4 MiB). A batch whose bodies span more is gathered
  /// from the arrays instead (the same numbers, only slower).
  static constexpr std::size_t kMaxSlots = std::size_t{1} << 16;

  /// Forgets every record: the bodies have moved since they were copied.
  void invalidate() { lo_ = hi_ = 0; }

  /// Makes the records of bodies [first, last] present, copying from `src` those that are
  /// not; grows the ring if the span needs it. False if the span is wider than kMaxSlots.
  /// Fastest when `first` never decreases (the pairs' order); a call below what the window
  /// holds copies its span anew.
  bool cover(const RecordSources& src, std::uint32_t first, std::uint32_t last);

  /// The record of body b (covered by the last cover()).
  const double* record(std::uint32_t b) const { return data_ + kRecordDoubles * (b & mask_); }
  const double* data() const { return data_; }
  std::uint32_t mask() const { return mask_; }
  /// Bytes held (the ring and its alignment slack).
  std::size_t bytes() const { return storage_.capacity() * sizeof(double); }

 private:
  /// Copies the records of bodies [from, to) into their slots.
  void fill(const RecordSources& src, std::size_t from, std::size_t to);
  void reserve(std::size_t slots);

  std::vector<double> storage_;
  double* data_ = nullptr;  ///< storage_ from its first 64-byte boundary
  std::uint32_t mask_ = 0;  ///< slots - 1
  std::size_t slots_ = 0;
  std::size_t lo_ = 0, hi_ = 0;  ///< bodies [lo_, hi_) have their records in the ring
};

}  // namespace crater
