// The partial build of the small bodies' lists. In an impact a few hundred grains near the
// projectile move fast while the rest of the bed barely moves, yet in a full build the fastest
// grain alone triggers a search of every body. Here only the bodies that moved are searched again.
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

// List entries a piece of the merge: the pieces depend on the list alone, never on the team.
constexpr std::size_t kMergePiece = 8192;

// Room a list grows into before its arrays move: an eighth more entries. A list that grows
// by one entry past its capacity would otherwise be copied whole (and, at twice its size,
// into memory not yet touched).
std::size_t withHeadroom(std::size_t n) { return n + n / 8 + 64; }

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
  mergeFound(p, small_pairs_, /*wall_list=*/false, merged_);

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
  mergeFound(p, small_walls_, /*wall_list=*/true, scratch_);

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

void NeighbourSearch::mergeFound(const Particles& p, PairList& list, bool wall_list, PairList& out) {
  // Each piece of the list (kMergePiece entries, on up to threads_ threads) first counts what
  // it keeps, then writes it at its own offset of `out`: no piece is copied twice. `out`
  // keeps the size of the list it held last (the one this merge replaced last time), so
  // resizing it writes only the difference.
  const std::size_t n = list.size();
  const std::size_t piece = kMergePiece;
  const std::size_t used = std::max<std::size_t>(1, chunkCount(n, piece));
  // Piece c: entries [c piece, (c + 1) piece) and the found keys from the first of its key
  // range up to the next piece's first (all that are left, for the last piece).
  piece_found_.assign(used + 1, found_keys_.size());
  piece_found_[0] = 0;
  for (std::size_t c = 1; c < used; ++c) {
    const std::size_t k = c * piece;
    piece_found_[c] = static_cast<std::size_t>(
        std::lower_bound(found_keys_.begin(), found_keys_.end(), PairList::key(list.i[k], list.j[k])) -
        found_keys_.begin());
  }
  piece_out_.assign(used + 1, 0);
  const std::uint32_t* const li = list.i.data();
  const std::uint32_t* const lj = list.j.data();
  const std::uint8_t* const moved = moved_.data();
  forEachChunk(threads_, used, 1, [&](std::size_t c, std::size_t, std::size_t) {
    // Found keys all have a mover, so a piece keeps its entries without one, and the keys.
    std::size_t kept = 0;
    for (std::size_t k = c * piece, end = std::min(n, (c + 1) * piece); k < end; ++k) {
      // A wall list's j is a wall's index, not a body's: not read as one.
      kept += (moved[li[k]] | (wall_list ? 0 : moved[lj[k]])) == 0;
    }
    piece_out_[c + 1] = kept + piece_found_[c + 1] - piece_found_[c];
  });
  for (std::size_t c = 0; c < used; ++c) piece_out_[c + 1] += piece_out_[c];
  out.keep_history = wall_list ? wall_law_.frictional() : body_law_.frictional();
  if (out.capacity() < piece_out_[used]) out.reserve(withHeadroom(piece_out_[used]));
  out.resize(piece_out_[used]);
  forEachChunk(threads_, used, 1, [&](std::size_t c, std::size_t, std::size_t) {
    mergeRange(p, list, c * piece, std::min(n, (c + 1) * piece), piece_found_[c], piece_found_[c + 1],
               wall_list, out, piece_out_[c], piece_out_[c + 1]);
  });
  std::swap(out, list);
}

void NeighbourSearch::prepareMergeBuffer() {
  const std::size_t room = withHeadroom(small_pairs_.size());
  if (small_pairs_.capacity() < room) small_pairs_.reserve(room);
  merged_.keep_history = small_pairs_.keep_history;
  if (merged_.capacity() < room) {
    merged_.clear();
    merged_.resize(room);  // writes every page once
  }
}

void NeighbourSearch::mergeRange(const Particles& p, const PairList& list, std::size_t k,
                                 std::size_t k_end, std::size_t f, std::size_t f_end,
                                 bool wall_list, PairList& out, std::size_t w,
                                 std::size_t w_limit) const {
  LastDashpot last;
  constexpr std::uint64_t kEnd = ~std::uint64_t{0};  // above every key: indices are < 2^32 - 1
  const std::uint32_t* const li = list.i.data();
  const std::uint32_t* const lj = list.j.data();
  const double* const lgamma = list.gamma.data();
  const double* const lxi = list.xi.empty() ? nullptr : list.xi.data();
  const std::uint8_t* const ltouching = list.touching.data();
  std::uint32_t* const oi = out.i.data();
  std::uint32_t* const oj = out.j.data();
  double* const ogamma = out.gamma.data();
  double* const oxi = out.keep_history ? out.xi.data() : nullptr;
  std::uint8_t* const otouching = out.touching.data();
  const std::uint8_t* const moved = moved_.data();
  auto copy = [&](std::size_t from, std::size_t to) {
    oi[to] = li[from];
    oj[to] = lj[from];
    ogamma[to] = lgamma[from];
    if (oxi != nullptr) oxi[to] = lxi != nullptr ? lxi[from] : 0.0;
    otouching[to] = ltouching[from];
  };
  while (true) {
    const std::uint64_t next = f < f_end ? found_keys_[f] : kEnd;
    // The entries before the next found key: kept unless a mover is in it. Each is written
    // and the end advanced only if kept, without a branch on it: a dropped entry's write
    // lands on the slot the next kept entry or key takes, or, at the end of the piece, on
    // none (the next piece's slots are another thread's).
    for (; k < k_end && PairList::key(li[k], lj[k]) < next; ++k) {
      const bool mover = (moved[li[k]] | (wall_list ? 0 : moved[lj[k]])) != 0;
      if (w < w_limit) copy(k, w);
      w += mover ? 0 : 1;
    }
    if (f == f_end) break;
    if (k < k_end && PairList::key(li[k], lj[k]) == next) {
      copy(k, w);  // found again: its history is kept
      ++k;
    } else {
      // New to the list, so apart (the rule at the top of this file): no history.
      const auto a = static_cast<std::uint32_t>(next >> 32);
      const auto b = static_cast<std::uint32_t>(next & 0xffffffffu);
      oi[w] = a;
      oj[w] = b;
      ogamma[w] = wall_list ? wallDashpot(p, a) : pairDashpot(p, a, b, last);
      if (oxi != nullptr) oxi[w] = 0.0;
      otouching[w] = 0;
    }
    ++w;
    ++f;
  }
}

void NeighbourSearch::findAllPartners(const Particles& p, std::uint32_t m,
                                      std::vector<std::uint64_t>& keys) const {
  // findPartners' test, for partners on both sides of m: a pair is found from either end.
  const int cx = grid_.columnOf(p.x[m]);
  const int cy = grid_.rowOf(p.y[m]);
  const int x_lo = std::max(0, cx - 1), x_hi = std::min(grid_.columns() - 1, cx + 1);
  const int y_lo = std::max(0, cy - 1), y_hi = std::min(grid_.rows() - 1, cy + 1);
  grid_.forEachRun(x_lo, x_hi, y_lo, y_hi, [&](const std::uint32_t* from, const std::uint32_t* to) {
    for (const std::uint32_t* it = from; it != to; ++it) {
      const std::uint32_t b = *it;
      const double dx = p.x[b] - p.x[m];
      const double dy = p.y[b] - p.y[m];
      const double reach = p.radius[m] + p.radius[b] + skin_;
      if (b != m && dx * dx + dy * dy < reach * reach) {
        keys.push_back(PairList::key(std::min(m, b), std::max(m, b)));
      }
    }
  });
}

}  // namespace crater
