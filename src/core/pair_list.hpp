// A list of candidate contacts (pairs within the cut-off plus skin) with their contact
// history, sorted by (i, j). Kept beside the neighbour search so that a rebuild can carry
// every touching pair's tangential displacement over to the new list in one merge.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/aligned_vector.hpp"

namespace crater {

struct PairList {
  AlignedVector<std::uint32_t> i;       ///< first body, i < j for body pairs
  AlignedVector<std::uint32_t> j;       ///< second body, or the wall index for wall lists
  AlignedVector<double> gamma;          ///< dashpot of the pair [kg/s]
  AlignedVector<double> xi;             ///< tangential displacement [m]; 0 when not touching;
                                        ///< empty when the pairs' law has no friction
  /// Whether push() and the builds give each pair a tangential history (xi): false for a
  /// frictionless law, which then keeps 8 bytes a pair less.
  bool keep_history = true;
  /// state at the last evaluation: 0 apart, 1 touching and pushing, 2 touching but clipped
  AlignedVector<std::uint8_t> touching;

  std::size_t size() const { return i.size(); }
  void clear() {
    i.clear();
    j.clear();
    gamma.clear();
    xi.clear();
    touching.clear();
  }
  /// n entries; those added are zero (and xi is empty without history).
  void resize(std::size_t n) {
    i.resize(n);
    j.resize(n);
    gamma.resize(n);
    xi.resize(keep_history ? n : 0);
    touching.resize(n);
  }
  /// Room for n entries in every array (xi only with history), without changing the size.
  void reserve(std::size_t n) {
    i.reserve(n);
    j.reserve(n);
    gamma.reserve(n);
    if (keep_history) xi.reserve(n);
    touching.reserve(n);
  }
  /// Entries the arrays have room for.
  std::size_t capacity() const { return i.capacity(); }
  /// Bytes the arrays hold, their room included.
  std::size_t bytesKept() const {
    return (i.capacity() + j.capacity()) * sizeof(std::uint32_t) + (gamma.capacity() + xi.capacity()) * sizeof(double) +
           touching.capacity() * sizeof(std::uint8_t);
  }
  void push(std::uint32_t a, std::uint32_t b, double dashpot) {
    i.push_back(a);
    j.push_back(b);
    gamma.push_back(dashpot);
    if (keep_history) xi.push_back(0.0);
    touching.push_back(0);
  }
  /// The tangential displacement of pair k [m]; 0 for a list without history.
  double history(std::size_t k) const { return xi.empty() ? 0.0 : xi[k]; }
  static std::uint64_t key(std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t{a} << 32) | b;
  }

  /// Copies xi and touching of every pair of [begin, end) present in `old` (both lists sorted
  /// by key), merging from where the range's first key lies in `old`, so that a range finds the
  /// same old pairs as the whole list's one merge. A pair missing from the new list was beyond
  /// the cut-off, so it had no history to keep.
  void takeHistoryFrom(const PairList& old, std::size_t begin = 0, std::size_t end = SIZE_MAX) {
    end = std::min(end, size());
    if (begin >= end) return;
    const bool with_xi = !xi.empty() && !old.xi.empty();
    const std::uint64_t first = key(i[begin], j[begin]);
    std::size_t m = 0, hi = old.size();
    while (m < hi) {
      const std::size_t mid = m + (hi - m) / 2;
      if (key(old.i[mid], old.j[mid]) < first) m = mid + 1; else hi = mid;
    }
    for (std::size_t k = begin; k < end; ++k) {
      const std::uint64_t want = key(i[k], j[k]);
      while (m < old.size() && key(old.i[m], old.j[m]) < want) ++m;
      if (m < old.size() && key(old.i[m], old.j[m]) == want) {
        if (with_xi) xi[k] = old.xi[m];
        touching[k] = old.touching[m];
      }
    }
  }
};

}  // namespace crater
