#pragma once

#include <vector>

#include <boost/align/aligned_allocator.hpp>

namespace crater {

/// A std::vector whose storage starts on a 64-byte cache line. The per-body and per-pair
/// arrays are read and written 8 doubles (64 bytes) at a time by the pair loop and the
/// integrator; from an array that malloc placed 16 bytes past a line, every such access
/// straddles two lines.
template <class T>
using AlignedVector = std::vector<T, boost::alignment::aligned_allocator<T, 64>>;

}  // namespace crater
