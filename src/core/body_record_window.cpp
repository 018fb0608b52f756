#include "core/body_record_window.hpp"

#include <algorithm>
#include <bit>

#include "core/simd_transpose.hpp"

namespace crater {

void BodyRecordWindow::reserve(std::size_t slots) {
  slots_ = slots;
  mask_ = static_cast<std::uint32_t>(slots - 1);
  // Slack of one record, so that the ring can start on a 64-byte boundary (one cache line
  // a record, and aligned vector loads).
  storage_.assign(slots * kRecordDoubles + kRecordDoubles, 0.0);
  const auto address = reinterpret_cast<std::uintptr_t>(storage_.data());
  data_ = storage_.data() + ((64 - address % 64) % 64) / sizeof(double);
  lo_ = hi_ = 0;
}

bool BodyRecordWindow::cover(const RecordSources& src, std::uint32_t first, std::uint32_t last) {
  const std::size_t need = std::size_t{last} - first + 1;
  if (need > slots_) {
    if (need > kMaxSlots) return false;
    reserve(std::max<std::size_t>(64, std::bit_ceil(need)));
  }
  if (first < lo_ || first >= hi_) lo_ = hi_ = first;  // nothing kept is of use
  if (last >= hi_) {
    fill(src, hi_, std::size_t{last} + 1);
    hi_ = std::size_t{last} + 1;
    lo_ = std::max(lo_, hi_ - std::min(hi_, slots_));
  }
  return true;
}

void BodyRecordWindow::fill(const RecordSources& src, std::size_t from, std::size_t to) {
  auto one = [&](std::size_t b) {
    double* r = data_ + kRecordDoubles * (b & mask_);
    r[kLaneX] = src.x[b];
    r[kLaneY] = src.y[b];
    r[kLaneVx] = -src.vx[b];
    r[kLaneVy] = -src.vy[b];
    r[kLanePvx] = -src.vx_pred[b];
    r[kLanePvy] = -src.vy_pred[b];
    r[kLaneRadius] = src.radius[b];
    r[kLaneSpin] = src.omega[b] * src.radius[b];
  };
  std::size_t b = from;
#if defined(__AVX512F__)
  // Eight bodies from b = 0 mod 8 lie in eight consecutive slots (the ring is a multiple of
  // 8 long): eight fields loaded, transposed into eight records.
  for (; b < to && b % 8 != 0; ++b) one(b);
  for (; b + 8 <= to; b += 8) {
    const __m512d radius = _mm512_loadu_pd(src.radius + b);
    __m512d rows[8] = {
        _mm512_loadu_pd(src.x + b),
        _mm512_loadu_pd(src.y + b),
        negate(_mm512_loadu_pd(src.vx + b)),
        negate(_mm512_loadu_pd(src.vy + b)),
        negate(_mm512_loadu_pd(src.vx_pred + b)),
        negate(_mm512_loadu_pd(src.vy_pred + b)),
        radius,
        _mm512_mul_pd(_mm512_loadu_pd(src.omega + b), radius),
    };
    transpose8x8(rows);
    double* r = data_ + kRecordDoubles * (b & mask_);
    for (std::size_t l = 0; l < 8; ++l) _mm512_store_pd(r + kRecordDoubles * l, rows[l]);
  }
#endif
  for (; b < to; ++b) one(b);
}

}  // namespace crater
