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

namespace crater {
namespace {

// Copies old pair k to the end of `out`, history included.
void copyPair(const PairList& old, std::size_t k, PairList& out) {
  out.i.push_back(old.i[k]);
  out.j.push_back(old.j[k]);
  out.gamma.push_back(old.gamma[k]);
  if (out.keep_history) out.xi.push_back(old.xi.empty() ? 0.0 : old.xi[k]);
  out.touching.push_back(old.touching[k]);
}

}  // namespace

bool NeighbourSearch::buildMoved(const Particles& p) {
  const double threshold = kMoverShare * skin_;
  const std::size_t most = std::max<std::size_t>(16, small_.size() / kMaxMoverDivisor);
  movers_.clear();
  double rest2 = 0.0;  // the largest d^2 among the bodies not searched again
  for (std::uint32_t b : small_) {
    const double dx = p.x[b] - ref_x_[b];
    const double dy = p.y[b] - ref_y_[b];
    const double d2 = dx * dx + dy * dy;
    if (d2 < threshold * threshold) {
      rest2 = std::max(rest2, d2);
      continue;
    }
    // A NaN lands here too: the full build reports it.
    if (!std::isfinite(d2) || movers_.size() == most) return false;
    movers_.push_back(b);  // in increasing index order, as small_ is
  }
  ++stats_.partial_builds;
  binSmall(p);
  moved_.resize(p.size(), 0);
  for (std::uint32_t m : movers_) moved_[m] = 1;

  // Body pairs: every pair with a mover is replaced by what the search finds now; the
  // others are kept as they are. Both lists are sorted by key, so one merge does it.
  found_keys_.clear();
  for (std::uint32_t m : movers_) findAllPartners(p, m, found_keys_);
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
  const double rest = std::sqrt(rest2);
  carried_drift_ = std::max(carried_drift_, rest);
  // The large lists' rule measures the small bodies from their references, some of which
  // have just moved: build them now, with every small body within `rest` of its reference.
  buildLarge(p, /*grid_is_current=*/true);
  small_drift_at_large_build_ = rest;
  return true;
}

void NeighbourSearch::mergeFound(const Particles& p, PairList& list, bool wall_list) {
  scratch_.clear();
  scratch_.keep_history = wall_list ? wall_law_.frictional() : body_law_.frictional();
  LastDashpot last;
  const std::vector<std::uint64_t>& found = found_keys_;
  std::size_t k = 0, f = 0;
  constexpr std::uint64_t kEnd = ~std::uint64_t{0};
  while (k < list.size() || f < found.size()) {
    const std::uint64_t old_key = k < list.size() ? PairList::key(list.i[k], list.j[k]) : kEnd;
    const std::uint64_t new_key = f < found.size() ? found[f] : kEnd;
    if (old_key <= new_key) {
      // Kept if found again, or if no mover is in it (a wall's index is not a body's).
      const bool mover = moved_[list.i[k]] != 0 || (!wall_list && moved_[list.j[k]] != 0);
      if (old_key == new_key || !mover) copyPair(list, k, scratch_);
      if (old_key == new_key) ++f;
      ++k;
    } else {
      const auto a = static_cast<std::uint32_t>(new_key >> 32);
      const auto b = static_cast<std::uint32_t>(new_key & 0xffffffffu);
      // New to the list, so apart (the rule above): no history to keep.
      scratch_.push(a, b, wall_list ? wallDashpot(p, a) : pairDashpot(p, a, b, last));
      ++f;
    }
  }
  std::swap(scratch_, list);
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
