#include "core/neighbour_search.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "core/pair_kernel.hpp"
#include "core/parallel_chunks.hpp"

namespace crater {
namespace {

// Grid budget: a few cells per small body, so memory stays O(N).
std::size_t cellBudget(std::size_t bodies) { return std::max<std::size_t>(1024, 4 * bodies); }

void requireFinite(const Particles& p, const std::vector<std::uint32_t>& members) {
  for (std::uint32_t k : members) {
    if (!std::isfinite(p.x[k]) || !std::isfinite(p.y[k])) {
      throw NumericalFailure("body " + std::to_string(p.id[k]) +
                             " has a non-finite position (NaN or inf): the run blew up");
    }
  }
}

// takeHistoryFrom by blocks of pairs, on up to `threads` threads.
void takeHistoryInBlocks(PairList& fresh, const PairList& old, int threads) {
  forEachChunk(threads, fresh.size(), kPairBlock, [&](std::size_t begin, std::size_t end, std::size_t) {
    fresh.takeHistoryFrom(old, begin, end);
  });
}

}  // namespace

void NeighbourSearch::start(const Particles& p, const Walls& walls, const ContactLaw& body_law,
                            const ContactLaw& wall_law, const NeighbourSettings& settings) {
  walls_ = walls;
  body_law_ = body_law;
  wall_law_ = wall_law;
  partial_builds_ = settings.partial_builds;
  const std::size_t n = p.size();
  small_.clear();
  large_.clear();
  is_large_.assign(n, 0);
  if (n > 0) {
    std::vector<double> radii(p.radius.begin(), p.radius.end());
    std::nth_element(radii.begin(), radii.begin() + static_cast<long>(n / 2), radii.end());
    const double median = radii[n / 2];
    for (std::uint32_t k = 0; k < n; ++k) {
      if (p.radius[k] > settings.large_factor * median) large_.push_back(k);
    }
    if (large_.size() > settings.max_large) large_.clear();
    for (std::uint32_t k : large_) is_large_[k] = 1;
  }
  double max_small_radius = 0.0;
  for (std::uint32_t k = 0; k < n; ++k) {
    if (!is_large_[k]) {
      small_.push_back(k);
      max_small_radius = std::max(max_small_radius, p.radius[k]);
    }
  }
  skin_ = settings.skin > 0 ? settings.skin : 0.2 * max_small_radius;
  large_skin_ = settings.large_skin > 0 ? settings.large_skin : 1.0 * max_small_radius;
  cell_size_ = 2.0 * max_small_radius + skin_;
  rebuildAll(p);
  prepareMergeBuffer();
}

NeighbourState NeighbourSearch::exportState() const {
  // The stored state keeps the small bodies' reference positions in small_ order.
  std::vector<double> small_ref_x(small_.size()), small_ref_y(small_.size());
  for (std::size_t k = 0; k < small_.size(); ++k) {
    small_ref_x[k] = ref_x_[small_[k]];
    small_ref_y[k] = ref_y_[small_[k]];
  }
  const std::vector<char> is_large(is_large_.begin(), is_large_.end());  // bytes in the file
  return {skin_,       large_skin_,  cell_size_,   small_,       large_,
          is_large,    small_pairs_, large_pairs_, small_walls_, large_walls_,
          small_ref_x, small_ref_y,  large_ref_x_, large_ref_y_, small_drift_at_large_build_,
          carried_drift_, stats_};
}

void NeighbourSearch::restore(NeighbourState s, const Walls& walls, const ContactLaw& body_law,
                              const ContactLaw& wall_law) {
  walls_ = walls;
  body_law_ = body_law;
  wall_law_ = wall_law;
  skin_ = s.skin;
  large_skin_ = s.large_skin;
  cell_size_ = s.cell_size;
  small_ = std::move(s.small);
  large_ = std::move(s.large);
  is_large_.assign(s.is_large.begin(), s.is_large.end());
  small_pairs_ = std::move(s.small_pairs);
  large_pairs_ = std::move(s.large_pairs);
  small_walls_ = std::move(s.small_walls);
  large_walls_ = std::move(s.large_walls);
  ref_x_.assign(is_large_.size(), 0.0);
  ref_y_.assign(is_large_.size(), 0.0);
  for (std::size_t k = 0; k < small_.size(); ++k) {
    ref_x_[small_[k]] = s.small_ref_x[k];
    ref_y_[small_[k]] = s.small_ref_y[k];
  }
  large_ref_x_ = std::move(s.large_ref_x);
  large_ref_y_ = std::move(s.large_ref_y);
  small_drift_at_large_build_ = s.small_drift_at_large_build;
  carried_drift_ = s.carried_drift;
  stats_ = s.stats;
  prepareMergeBuffer();
}

void NeighbourSearch::rebuildAll(const Particles& p) {
  buildSmall(p);
  buildLarge(p, /*grid_is_current=*/true);
}

double NeighbourSearch::pairDashpot(const Particles& p, std::uint32_t a, std::uint32_t b) const {
  LastDashpot none;
  return pairDashpot(p, a, b, none);
}

double NeighbourSearch::pairDashpot(const Particles& p, std::uint32_t a, std::uint32_t b,
                                    LastDashpot& last) const {
  // m* = 1 / (1/m_a + 1/m_b); a fixed body has 1/m = 0 and acts as infinitely heavy.
  const double inv = p.inv_mass[a] + p.inv_mass[b];
  if (inv != last.inv_mass_sum) {
    last.inv_mass_sum = inv;
    last.gamma = inv > 0.0 ? body_law_.dashpot(1.0 / inv) : 0.0;
  }
  return last.gamma;
}

double NeighbourSearch::maxDisplacement(const Particles& p,
                                        const std::vector<std::uint32_t>& members,
                                        const std::vector<double>& rx,
                                        const std::vector<double>& ry, std::size_t begin,
                                        std::size_t end) const {
  double worst = 0.0;
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t b = members[k];
    const double dx = p.x[b] - rx[k];
    const double dy = p.y[b] - ry[k];
    const double d2 = dx * dx + dy * dy;
    // A NaN must force a rebuild (which reports it), so compare with !(<=).
    if (!(d2 <= worst)) worst = std::isnan(d2) ? INFINITY : d2;
  }
  return std::sqrt(worst);
}

double NeighbourSearch::smallDrift(const Particles& p) {
  // By body index, as a pass over the bodies measures it; large bodies count zero.
  auto worst = [&](std::size_t begin, std::size_t end) {
    double d2_max = 0.0;
    for (std::size_t b = begin; b < end; ++b) {
      const double dx = p.x[b] - ref_x_[b];
      const double dy = p.y[b] - ref_y_[b];
      const double d2 = is_large_[b] ? 0.0 : dx * dx + dy * dy;
      // A NaN must force a rebuild (which reports it), so compare with !(<=).
      if (!(d2 <= d2_max)) d2_max = std::isnan(d2) ? INFINITY : d2;
    }
    return d2_max;
  };
  // A maximum is exact in any order: the chunks' maxima give the serial one.
  chunk_max_.assign(chunkCount(p.size(), kBodyChunk), 0.0);
  forEachChunk(threads_, p.size(), kBodyChunk, [&](std::size_t begin, std::size_t end, std::size_t c) {
    chunk_max_[c] = worst(begin, end);
  });
  double d2_max = 0.0;
  for (double d2 : chunk_max_) d2_max = std::max(d2_max, d2);
  return std::sqrt(d2_max);
}

void NeighbourSearch::update(const Particles& p) { update(p, smallDrift(p)); }

void NeighbourSearch::update(const Particles& p, double small_drift) {
  if (!(2.0 * small_drift + carried_drift_ < skin_)) {
    if (!(partial_builds_ && buildMoved(p))) rebuildAll(p);
    return;
  }
  if (large_.empty()) return;
  const double large_drift = maxDisplacement(p, large_, large_ref_x_, large_ref_y_, 0, large_.size());
  if (!(large_drift + small_drift + small_drift_at_large_build_ < large_skin_)) {
    buildLarge(p, /*grid_is_current=*/false);
    small_drift_at_large_build_ = small_drift;
  }
}

void NeighbourSearch::findPartners(const Particles& p, std::uint32_t a,
                                   std::vector<std::uint32_t>& out) const {
  // Without a branch per candidate: which half of a cell's bodies have b > a, and which of
  // those are within reach, changes from one candidate to the next, so branches on them
  // are mispredicted often. Every candidate is written at the end of `out` and kept by
  // advancing the end.
  const std::size_t first = out.size();
  const int cx = grid_.columnOf(p.x[a]);
  const int cy = grid_.rowOf(p.y[a]);
  const int x_lo = std::max(0, cx - 1), x_hi = std::min(grid_.columns() - 1, cx + 1);
  const int y_lo = std::max(0, cy - 1), y_hi = std::min(grid_.rows() - 1, cy + 1);
  std::size_t candidates = 0;
  grid_.forEachRun(x_lo, x_hi, y_lo, y_hi, [&](const std::uint32_t* from, const std::uint32_t* to) {
    candidates += static_cast<std::size_t>(to - from);
  });
  out.resize(first + candidates);
  std::uint32_t* const kept = out.data() + first;
  std::size_t n = 0;
  const double xa = p.x[a], ya = p.y[a], ra = p.radius[a];
  // A row's (or a column's) cells are contiguous in the grid: one run of bodies each.
  grid_.forEachRun(x_lo, x_hi, y_lo, y_hi, [&](const std::uint32_t* from, const std::uint32_t* to) {
    for (const std::uint32_t* it = from; it != to; ++it) {
      const std::uint32_t b = *it;
      const double dx = p.x[b] - xa;
      const double dy = p.y[b] - ya;
      const double reach = ra + p.radius[b] + skin_;
      kept[n] = b;
      n += (b > a) & (dx * dx + dy * dy < reach * reach);
    }
  });
  out.resize(first + n);
  std::sort(out.begin() + static_cast<long>(first), out.end());
}

void NeighbourSearch::findSmallPairs(const Particles& p) {
  // Each chunk of bodies finds its pairs on its own; the chunks are then laid end to end in
  // body order, which is the list the serial search pushes.
  const std::size_t chunks = chunkCount(small_.size(), kBodyChunk);
  chunk_partners_.resize(chunks);
  chunk_owners_.resize(chunks);
  forEachChunk(threads_, small_.size(), kBodyChunk, [&](std::size_t begin, std::size_t end, std::size_t c) {
    std::vector<std::uint32_t>& partners = chunk_partners_[c];
    std::vector<std::uint32_t>& owners = chunk_owners_[c];
    partners.clear();
    owners.clear();
    for (std::size_t q = begin; q < end; ++q) {
      findPartners(p, small_[q], partners);
      owners.resize(partners.size(), small_[q]);
    }
  });
  chunk_offset_.assign(chunks + 1, 0);
  for (std::size_t c = 0; c < chunks; ++c) chunk_offset_[c + 1] = chunk_offset_[c] + chunk_partners_[c].size();
  const std::size_t total = chunk_offset_[chunks];
  scratch_.i.resize(total);
  scratch_.j.resize(total);
  scratch_.gamma.resize(total);
  scratch_.xi.assign(scratch_.keep_history ? total : 0, 0.0);
  scratch_.touching.assign(total, 0);
  forEachChunk(threads_, chunks, 1, [&](std::size_t c, std::size_t, std::size_t) {
    std::size_t k = chunk_offset_[c];
    LastDashpot last;
    for (std::size_t q = 0; q < chunk_partners_[c].size(); ++q, ++k) {
      const std::uint32_t a = chunk_owners_[c][q], b = chunk_partners_[c][q];
      scratch_.i[k] = a;
      scratch_.j[k] = b;
      scratch_.gamma[k] = pairDashpot(p, a, b, last);
    }
  });
}

void NeighbourSearch::buildSmall(const Particles& p) {
  requireFinite(p, small_);
  ++stats_.small_builds;
  binSmall(p);
  scratch_.keep_history = body_law_.frictional();
  findSmallPairs(p);
  takeHistoryInBlocks(scratch_, small_pairs_, threads_);
  std::swap(scratch_, small_pairs_);

  buildWalls(p, small_, skin_, scratch_);
  scratch_.takeHistoryFrom(small_walls_);
  std::swap(scratch_, small_walls_);

  ref_x_.resize(p.size());
  ref_y_.resize(p.size());
  for (std::uint32_t b : small_) {
    ref_x_[b] = p.x[b];
    ref_y_[b] = p.y[b];
  }
  small_drift_at_large_build_ = 0.0;
  carried_drift_ = 0.0;
}

void NeighbourSearch::buildLarge(const Particles& p, bool grid_is_current) {
  if (large_.empty()) {
    large_pairs_.clear();
    large_walls_.clear();
    return;
  }
  requireFinite(p, large_);
  ++stats_.large_builds;
  // The grid must bin the small bodies where they are now.
  if (!grid_is_current) binSmall(p);
  std::vector<std::uint64_t> keys;
  const double max_small_radius = 0.5 * (cell_size_ - skin_);
  for (std::uint32_t a : large_) {
    const double reach = p.radius[a] + max_small_radius + large_skin_;
    const int x0 = grid_.columnOf(p.x[a] - reach), x1 = grid_.columnOf(p.x[a] + reach);
    const int y0 = grid_.rowOf(p.y[a] - reach), y1 = grid_.rowOf(p.y[a] + reach);
    for (int gy = y0; gy <= y1; ++gy) {
      for (int gx = x0; gx <= x1; ++gx) {
        for (const std::uint32_t* it = grid_.begin(gx, gy); it != grid_.end(gx, gy); ++it) {
          const std::uint32_t b = *it;
          const double dx = p.x[b] - p.x[a];
          const double dy = p.y[b] - p.y[a];
          const double cut = p.radius[a] + p.radius[b] + large_skin_;
          if (dx * dx + dy * dy < cut * cut) keys.push_back(PairList::key(std::min(a, b), std::max(a, b)));
        }
      }
    }
    for (std::uint32_t b : large_) {
      if (b <= a) continue;
      const double dx = p.x[b] - p.x[a];
      const double dy = p.y[b] - p.y[a];
      const double cut = p.radius[a] + p.radius[b] + 2.0 * large_skin_;
      if (dx * dx + dy * dy < cut * cut) keys.push_back(PairList::key(a, b));
    }
  }
  std::sort(keys.begin(), keys.end());
  scratch_.clear();
  scratch_.keep_history = body_law_.frictional();
  for (std::uint64_t k : keys) {
    const auto a = static_cast<std::uint32_t>(k >> 32);
    const auto b = static_cast<std::uint32_t>(k & 0xffffffffu);
    scratch_.push(a, b, pairDashpot(p, a, b));
  }
  scratch_.takeHistoryFrom(large_pairs_);
  std::swap(scratch_, large_pairs_);

  buildWalls(p, large_, large_skin_, scratch_);
  scratch_.takeHistoryFrom(large_walls_);
  std::swap(scratch_, large_walls_);

  large_ref_x_.resize(large_.size());
  large_ref_y_.resize(large_.size());
  for (std::size_t k = 0; k < large_.size(); ++k) {
    large_ref_x_[k] = p.x[large_[k]];
    large_ref_y_[k] = p.y[large_[k]];
  }
}

void NeighbourSearch::binSmall(const Particles& p) {
  grid_.build(p.x, p.y, small_, cell_size_, cellBudget(small_.size()), threads_);
}

double NeighbourSearch::wallDashpot(const Particles& p, std::uint32_t b) const {
  return p.inv_mass[b] > 0.0 ? wall_law_.dashpot(1.0 / p.inv_mass[b]) : 0.0;
}

void NeighbourSearch::buildWalls(const Particles& p, const std::vector<std::uint32_t>& members,
                                 double skin, PairList& out) const {
  out.clear();
  out.keep_history = wall_law_.frictional();
  if (!walls_.any()) return;
  for (std::uint32_t b : members) {
    for (int w = 0; w < 4; ++w) {
      if (!walls_.present[w]) continue;
      if (walls_.distance(w, p.x[b], p.y[b]) < p.radius[b] + skin) {
        out.push(b, static_cast<std::uint32_t>(w), wallDashpot(p, b));
      }
    }
  }
}

}  // namespace crater
