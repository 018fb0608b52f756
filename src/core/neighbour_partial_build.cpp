// The partial build of the small bodies' lists. In an impact a few hundred grains near the
// projectile move fast while the rest of the bed barely moves, yet the fastest grain alone
// used to trigger a search of every body. Here only the bodies that moved are searched again.
//
// Why the lists stay complete (the rule is in neighbour_search.hpp). A pair that is not in
// the list had a gap (distance - r_a - r_b) of at least `skin` when it was last checked: at
// the later of its two bodies' last searches, t_c. Say a was searched at t_c. Since then a
// has moved at most d_a (its distance from its reference, set at t_c) and b at most
// d_b + |x_b(t_c) - ref_b|. If b's reference is older than t_c, t_c was a partial build in
// which b was not searched, so b had then moved less than C. The gap is therefore still at
// least skin - d_a - d_b - C >= skin - 2 D - C, which is positive while 2 D + C < skin.
//
// Bodies that moved at least kMoverShare of the skin are searched again; the others had
// moved less, so C stays below kMoverShare of the skin. A pair that touches is always in the
// list, with its history; the list differs from a full build's only in pairs that are apart,
// which add +0.0 to the forces, so the run's bits are the same either way.
#include <algorithm>
#include <cmath>

#include "core/neighbour_search.hpp"
#include "core/parallel_chunks.hpp"

namespace crater {
namespace {

// Below this many list entries the merge stays on one thread.
constexpr std::size_t kThreadedMergeMin = 4096;

// Copies old pair k to the end of `out`, history included.
void copyPair(const PairList& old, std::size_t k, PairList& out) {
  out.i.push_back(old.i[k]);
  out.j.push_back(old.j[k]);
  out.gamma.push_back(old.gamma[k]);
  if (out.keep_history) out.xi.push_back(old.xi.empty() ? 0.0 : old.xi[k]);
  out.touching.push_back(old.touching[k]);
}

// Appends `piece` to `out` at entry `at` (out already sized).
void copyInto(const PairList& piece, std::size_t at, PairList& out) {
  std::copy(piece.i.begin(), piece.i.end(), out.i.begin() + static_cast<long>(at));
  std::copy(piece.j.begin(), piece.j.end(), out.j.begin() + static_cast<long>(at));
  std::copy(piece.gamma.begin(), piece.gamma.end(), out.gamma.begin() + static_cast<long>(at));
  if (out.keep_history) std::copy(piece.xi.begin(), piece.xi.end(), out.xi.begin() + static_cast<long>(at));
  std::copy(piece.touching.begin(), piece.touching.end(), out.touching.begin() + static_cast<long>(at));
}

}  // namespace

bool NeighbourSearch::buildMoved(const Particles& p) {
  const std::size_t most = std::max<std::size_t>(16, small_.size() / kMaxMoverDivisor);
  double rest = 0.0;  // the farthest any body not searched again has moved
  if (!findMovers(p, kMoverShare * skin_, most, rest)) return false;
  ++stats_.partial_builds;
  binSmall(p);
  moved_.resize(p.size(), 0);
  for (std::uint32_t m : movers_) moved_[m] = 1;

  // Body pairs: every pair with a mover is replaced by what the search finds now; the
  // others are kept as they are. Both lists are sorted by key, so one merge does it.
  const std::size_t chunks = chunkCount(movers_.size(), kBodyChunk);
  chunk_keys_.resize(chunks);
  forEachChunk(threads_, movers_.size(), kBodyChunk, [&](std::size_t begin, std::size_t end, std::size_t c) {
    chunk_keys_[c].clear();
    for (std::size_t q = begin; q < end; ++q) findAllPartners(p, movers_[q], chunk_keys_[c]);
  });
  found_keys_.clear();
  for (std::size_t c = 0; c < chunks; ++c) found_keys_.insert(found_keys_.end(), chunk_keys_[c].begin(), chunk_keys_[c].end());
  std::sort(found_keys_.begin(), found_keys_.end());
  found_keys_.erase(std::unique(found_keys_.begin(), found_keys_.end()), found_keys_.end());
  mergeFound(p, small_pairs_, /*wall_list=*/false);

  // Wall pairs of the movers, the same way (the walls do not move).
  found_keys_.clear();
  if (walls_.any()) {
    for (std::uint32_t m : movers_) {
      for (int w = 0; w < 4; ++w) {
        if (walls_.present[w] && walls_.distance(w, p.x[m], p.y[m]) < p.radius[m] + skin_) {
          found_keys_.push_back(PairList::key(m, static_cast<std::uint32_t>(w)));
        }
      }
    }
  }
  mergeFound(p, small_walls_, /*wall_list=*/true);

  for (std::uint32_t m : movers_) {
    ref_x_[m] = p.x[m];
    ref_y_[m] = p.y[m];
    moved_[m] = 0;
  }
  carried_drift_ = std::max(carried_drift_, rest);
  // The large lists' rule measures the small bodies from their references, some of which
  // have just moved: build them now, with every small body within `rest` of its reference.
  buildLarge(p, /*grid_is_current=*/true);
  small_drift_at_large_build_ = rest;
  return true;
}

bool NeighbourSearch::findMovers(const Particles& p, double threshold, std::size_t most, double& rest) {
  const std::size_t chunks = chunkCount(small_.size(), kBodyChunk);
  chunk_movers_.resize(chunks);
  chunk_rest_.assign(chunks, 0.0);
  forEachChunk(threads_, small_.size(), kBodyChunk, [&](std::size_t begin, std::size_t end, std::size_t c) {
    std::vector<std::uint32_t>& found = chunk_movers_[c];
    found.clear();
    double rest2 = 0.0;
    for (std::size_t q = begin; q < end; ++q) {
      const std::uint32_t b = small_[q];
      const double dx = p.x[b] - ref_x_[b];
      const double dy = p.y[b] - ref_y_[b];
      const double d2 = dx * dx + dy * dy;
      if (d2 < threshold * threshold) {
        rest2 = std::max(rest2, d2);
      } else {
        found.push_back(b);  // a NaN too: see below
      }
    }
    chunk_rest_[c] = rest2;
  });
  movers_.clear();
  double rest2 = 0.0;
  for (std::size_t c = 0; c < chunks; ++c) {
    if (movers_.size() + chunk_movers_[c].size() > most) return false;
    for (std::uint32_t b : chunk_movers_[c]) {
      // A position that is not finite: the full build reports it.
      if (!std::isfinite(p.x[b] - ref_x_[b]) || !std::isfinite(p.y[b] - ref_y_[b])) return false;
    }
    movers_.insert(movers_.end(), chunk_movers_[c].begin(), chunk_movers_[c].end());
    rest2 = std::max(rest2, chunk_rest_[c]);
  }
  rest = std::sqrt(rest2);
  return true;
}

void NeighbourSearch::mergeFound(const Particles& p, PairList& list, bool wall_list) {
  scratch_.clear();
  scratch_.keep_history = wall_list ? wall_law_.frictional() : body_law_.frictional();
  const std::size_t n = list.size();
  if (threads_ <= 1 || n < kThreadedMergeMin) {
    mergeRange(p, list, 0, n, 0, found_keys_.size(), wall_list, scratch_);
    std::swap(scratch_, list);
    return;
  }
  // One piece of the list a thread, each with the found keys that fall in its key range.
  const auto pieces = static_cast<std::size_t>(threads_);
  const std::size_t piece = chunkCount(n, pieces);
  chunk_lists_.resize(pieces);
  auto foundFrom = [&](std::size_t k) {
    if (k == 0) return std::size_t{0};
    if (k >= n) return found_keys_.size();
    const auto at = std::lower_bound(found_keys_.begin(), found_keys_.end(), PairList::key(list.i[k], list.j[k]));
    return static_cast<std::size_t>(at - found_keys_.begin());
  };
  forEachChunk(threads_, n, piece, [&](std::size_t begin, std::size_t end, std::size_t c) {
    PairList& out = chunk_lists_[c];
    out.clear();
    out.keep_history = scratch_.keep_history;
    mergeRange(p, list, begin, end, foundFrom(begin), foundFrom(end), wall_list, out);
  });
  const std::size_t used = chunkCount(n, piece);
  std::vector<std::size_t> at(used + 1, 0);
  for (std::size_t c = 0; c < used; ++c) at[c + 1] = at[c] + chunk_lists_[c].size();
  scratch_.i.resize(at[used]);
  scratch_.j.resize(at[used]);
  scratch_.gamma.resize(at[used]);
  scratch_.xi.resize(scratch_.keep_history ? at[used] : 0);
  scratch_.touching.resize(at[used]);
  forEachChunk(threads_, used, 1, [&](std::size_t c, std::size_t, std::size_t) {
    copyInto(chunk_lists_[c], at[c], scratch_);
  });
  std::swap(scratch_, list);
}

void NeighbourSearch::mergeRange(const Particles& p, const PairList& list, std::size_t k,
                                 std::size_t k_end, std::size_t f, std::size_t f_end,
                                 bool wall_list, PairList& out) const {
  LastDashpot last;
  constexpr std::uint64_t kEnd = ~std::uint64_t{0};
  while (k < k_end || f < f_end) {
    const std::uint64_t old_key = k < k_end ? PairList::key(list.i[k], list.j[k]) : kEnd;
    const std::uint64_t new_key = f < f_end ? found_keys_[f] : kEnd;
    if (old_key <= new_key) {
      // Kept if found again, or if no mover is in it (a wall's index is not a body's).
      const bool mover = moved_[list.i[k]] != 0 || (!wall_list && moved_[list.j[k]] != 0);
      if (old_key == new_key || !mover) copyPair(list, k, out);
      if (old_key == new_key) ++f;
      ++k;
    } else {
      const auto a = static_cast<std::uint32_t>(new_key >> 32);
      const auto b = static_cast<std::uint32_t>(new_key & 0xffffffffu);
      // New to the list, so apart (the rule above): no history to keep.
      out.push(a, b, wall_list ? wallDashpot(p, a) : pairDashpot(p, a, b, last));
      ++f;
    }
  }
}

void NeighbourSearch::findAllPartners(const Particles& p, std::uint32_t m,
                                      std::vector<std::uint64_t>& keys) const {
  // findPartners' test, for partners on both sides of m: a pair is found from either end.
  const int cx = grid_.columnOf(p.x[m]);
  const int cy = grid_.rowOf(p.y[m]);
  const int x_lo = std::max(0, cx - 1), x_hi = std::min(grid_.columns() - 1, cx + 1);
  const int y_lo = std::max(0, cy - 1), y_hi = std::min(grid_.rows() - 1, cy + 1);
  for (int gy = y_lo; gy <= y_hi; ++gy) {
    for (const std::uint32_t* it = grid_.begin(x_lo, gy); it != grid_.end(x_hi, gy); ++it) {
      const std::uint32_t b = *it;
      const double dx = p.x[b] - p.x[m];
      const double dy = p.y[b] - p.y[m];
      const double reach = p.radius[m] + p.radius[b] + skin_;
      if (b != m && dx * dx + dy * dy < reach * reach) {
        keys.push_back(PairList::key(std::min(m, b), std::max(m, b)));
      }
    }
  }
}

}  // namespace crater
