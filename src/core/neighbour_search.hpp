// Verlet lists with a skin over a cell grid: O(N) pair search, rebuilt only when bodies
// have moved far enough to make a missed contact possible.
//
// Bodies much larger than the median (a projectile 5-30x a grain) would force huge cells,
// so they are kept out of the grid: each queries the cells its own reach covers, with a
// wider skin of its own, and is rebuilt on its own schedule.
//   small list valid while 2 D_small < skin
//   large list valid while D_large + D_small(now) + D_small(at its build) < large skin
// where D is the largest displacement since the last build (triangle inequality through the
// small bodies' reference positions).
//
// In an impact a few hundred grains move and the rest barely do, so most rebuilds search
// again only the bodies that moved (a partial build, neighbour_partial_build.cpp): the
// small list then stays valid while 2 D_small + C < skin, C being the farthest any body
// left out of a partial build since the last full one had moved. Which pairs a list holds
// beyond the touching ones does not change the forces (an apart pair adds +0.0), so a run
// gives the same bits with partial builds or without (tests/unit/partial_build_test.cpp).
#pragma once

#include <cstdint>
#include <vector>

#include "core/cell_grid.hpp"
#include "core/contact_law.hpp"
#include "core/pair_list.hpp"
#include "core/particles.hpp"
#include "core/walls.hpp"

namespace crater {

struct NeighbourSettings {
  double skin = 0.0;          ///< [m]; 0 = 0.1 of the largest small diameter
  double large_skin = 0.0;    ///< [m]; 0 = 0.5 of the largest small diameter
  double large_factor = 3.0;  ///< a body is large above this multiple of the median radius
  std::size_t max_large = 256;  ///< beyond this many large bodies, all go into the grid
  /// Whether a rebuild may search again only the bodies that moved (false: every rebuild
  /// is a full one, as before; the tests compare the two).
  bool partial_builds = true;
};

struct NeighbourStats {
  std::int64_t small_builds = 0;    ///< full builds of the small bodies' lists
  std::int64_t large_builds = 0;
  std::int64_t partial_builds = 0;  ///< builds that searched only the bodies that moved
  /// Changes whenever the small list does (its layout is cached by the threaded forces).
  std::int64_t smallGeneration() const { return small_builds + partial_builds; }
};

/// The neighbour lists as built, their reference positions and their contact history. The
/// cell grid is not here: every list build bins the bodies afresh.
struct NeighbourState {
  double skin = 0.0, large_skin = 0.0, cell_size = 0.0;  ///< [m]
  std::vector<std::uint32_t> small, large;
  std::vector<char> is_large;
  PairList small_pairs, large_pairs, small_walls, large_walls;
  std::vector<double> small_ref_x, small_ref_y, large_ref_x, large_ref_y;  ///< [m]
  double small_drift_at_large_build = 0.0;  ///< [m]
  double carried_drift = 0.0;               ///< [m], NeighbourSearch::carriedDrift
  NeighbourStats stats;
};

class NeighbourSearch {
 public:
  /// A partial build searches again the small bodies that moved at least this share of the
  /// skin; so C < kMoverShare skin.
  static constexpr double kMoverShare = 0.125;
  /// It gives way to a full build when more than 1/kMaxMoverDivisor of the small bodies
  /// (and more than 16) moved that far: a full build then costs about as much, and sets C to 0.
  static constexpr std::size_t kMaxMoverDivisor = 8;

  /// Classifies bodies as small or large and builds every list.
  void start(const Particles& p, const Walls& walls, const ContactLaw& body_law,
             const ContactLaw& wall_law, const NeighbourSettings& settings);
  /// Rebuilds the lists that motion since their build has made stale; keeps history.
  void update(const Particles& p);
  /// update() given the small bodies' largest displacement since the last build [m], as
  /// a pass over the bodies measured it from driftReference() (World's drift does).
  void update(const Particles& p, double small_drift);

  /// What a pass over the bodies needs to measure the small bodies' displacement since the
  /// last build: their positions then, by body index (a large body's entries are unused),
  /// and which bodies are large (1) or not (0). 16 bits a body, not 8: that pass vectorises
  /// 32 bodies at a time with them and 64 with bytes, which is slower.
  /// The state files keep them as bytes.
  struct DriftReference {
    const double* x;
    const double* y;
    const std::int16_t* is_large;
  };
  DriftReference driftReference() const { return {ref_x_.data(), ref_y_.data(), is_large_.data()}; }
  /// Threads of the displacement check and the small-body build; the lists are the same
  /// for any number (the same chunks, 1 runs them on the calling thread).
  void setThreads(int threads) { threads_ = threads; }
  /// NeighbourSettings::partial_builds, for a search made by restore().
  void setPartialBuilds(bool on) { partial_builds_ = on; }

  PairList& bodyPairs() { return small_pairs_; }
  PairList& largePairs() { return large_pairs_; }
  PairList& smallWallPairs() { return small_walls_; }
  PairList& largeWallPairs() { return large_walls_; }
  const PairList& bodyPairs() const { return small_pairs_; }
  /// Bytes the cell grid keeps between builds (CellGrid::bytes).
  std::size_t gridBytes() const { return grid_.bytes(); }
  /// Bytes the partial builds keep between builds: a flag a body, the movers, their keys.
  std::size_t partialBuildBytes() const {
    return moved_.capacity() + movers_.capacity() * sizeof(std::uint32_t) +
           found_keys_.capacity() * sizeof(std::uint64_t);
  }
  /// Bytes of the partial builds' second body list (the merge's buffer), kept between builds.
  std::size_t mergeBufferBytes() const { return merged_.bytesKept(); }
  const PairList& largePairs() const { return large_pairs_; }
  const PairList& smallWallPairs() const { return small_walls_; }
  const PairList& largeWallPairs() const { return large_walls_; }
  const NeighbourStats& stats() const { return stats_; }
  double skin() const { return skin_; }
  /// C in the validity rule above [m]; 0 after a full build.
  double carriedDrift() const { return carried_drift_; }
  double largeSkin() const { return large_skin_; }
  const std::vector<std::uint32_t>& largeBodies() const { return large_; }

  /// Rebuilds every list now (after bodies were added, moved by hand or reordered).
  void rebuildAll(const Particles& p);

  /// The lists and their history as data, and back (checkpoints): restore() gives a search
  /// that continues exactly as the exported one would have.
  NeighbourState exportState() const;
  void restore(NeighbourState state, const Walls& walls, const ContactLaw& body_law,
               const ContactLaw& wall_law);

 private:
  void buildSmall(const Particles& p);
  /// The partial build: searches again the small bodies that moved at least a set share
  /// of the skin, merges what it finds into the lists and rebuilds the large ones. False,
  /// with nothing changed, when so many moved (or a position is not finite) that a full
  /// build is the better one.
  bool buildMoved(const Particles& p);
  /// Merges found_keys_ (sorted) into `list`: a pair with a body in moved_ is kept only if
  /// found again; a found pair not listed comes in apart. For a wall list only i is a body.
  /// On several threads, each merges a piece of the list (the same list either way). The
  /// merged list is built in `out`, then swapped with `list`.
  void mergeFound(const Particles& p, PairList& list, bool wall_list, PairList& out);
  /// Gives the body list and the merge's buffer room for an eighth more entries and writes
  /// the buffer's pages once, so that the partial builds of a run neither reallocate
  /// nor fault in memory while it steps (a partial build into a buffer not yet faulted
  /// in takes more than twice as long).
  void prepareMergeBuffer();
  /// mergeFound for list entries [k, k_end) and found keys [f, f_end), written to `out`
  /// from entry w; [w, w_limit) is exactly what they leave.
  void mergeRange(const Particles& p, const PairList& list, std::size_t k, std::size_t k_end,
                  std::size_t f, std::size_t f_end, bool wall_list, PairList& out, std::size_t w,
                  std::size_t w_limit) const;
  /// The small bodies that moved at least `threshold` into movers_, in index order, and the
  /// largest displacement of the others [m]; false if more than `most` moved or one is not
  /// finite.
  bool findMovers(const Particles& p, double threshold, std::size_t most, double& rest);
  /// Bins the small bodies where they are now.
  void binSmall(const Particles& p);
  double wallDashpot(const Particles& p, std::uint32_t b) const;
  /// The keys of the pairs of small body m with every small body within reach now.
  void findAllPartners(const Particles& p, std::uint32_t m, std::vector<std::uint64_t>& keys) const;
  /// scratch_ = the pairs of small bodies, sorted, with their dashpots (no history yet):
  /// each chunk of bodies finds its pairs on its own, on up to threads_ threads.
  void findSmallPairs(const Particles& p);
  /// Appends to `out` the pairs (a, b > a) within reach of small body a, sorted by b.
  void findPartners(const Particles& p, std::uint32_t a, std::vector<std::uint32_t>& out) const;
  void buildLarge(const Particles& p, bool grid_is_current);
  void buildWalls(const Particles& p, const std::vector<std::uint32_t>& members, double skin,
                  PairList& out) const;
  double pairDashpot(const Particles& p, std::uint32_t a, std::uint32_t b) const;
  /// The last dashpot pairDashpot gave and the 1/m_a + 1/m_b it came from.
  struct LastDashpot {
    double inv_mass_sum = -1.0;  ///< never a sum of inverse masses, which are >= 0
    double gamma = 0.0;
  };
  /// pairDashpot, reusing `last` when the pair's 1/m_a + 1/m_b is the same: the same
  /// number, without a division and a square root (in a mono-sized bed every pair's).
  double pairDashpot(const Particles& p, std::uint32_t a, std::uint32_t b, LastDashpot& last) const;
  double maxDisplacement(const Particles& p, const std::vector<std::uint32_t>& members,
                         const std::vector<double>& rx, const std::vector<double>& ry,
                         std::size_t begin, std::size_t end) const;
  /// The small bodies' largest displacement since the last build [m].
  double smallDrift(const Particles& p);

  Walls walls_;
  ContactLaw body_law_, wall_law_;
  double skin_ = 0.0, large_skin_ = 0.0, cell_size_ = 0.0;
  std::vector<std::uint32_t> small_, large_;
  std::vector<std::int16_t> is_large_;  ///< by body index, see DriftReference
  CellGrid grid_;
  PairList small_pairs_, large_pairs_, small_walls_, large_walls_, scratch_;
  /// Positions at the last small build by body index (ref_x_[k] for body k), and of the large
  /// bodies at theirs, in large_ order.
  std::vector<double> ref_x_, ref_y_, large_ref_x_, large_ref_y_;
  double small_drift_at_large_build_ = 0.0;
  double carried_drift_ = 0.0;  ///< C [m], see the top of this file
  bool partial_builds_ = true;
  NeighbourStats stats_;
  /// Scratch of the partial build: which bodies moved (by index), the movers, the keys found.
  std::vector<std::uint8_t> moved_;
  std::vector<std::uint32_t> movers_;
  std::vector<std::uint64_t> found_keys_;
  /// Scratch of the threaded partial build, one entry a chunk.
  std::vector<std::vector<std::uint32_t>> chunk_movers_;
  std::vector<std::vector<std::uint64_t>> chunk_keys_;
  /// Scratch of the merge: the body list it builds (the list it replaced last time, so
  /// that its size is about right), and each piece's first found key and first entry out.
  PairList merged_;
  std::vector<std::size_t> piece_found_, piece_out_;
  std::vector<double> chunk_rest_;
  int threads_ = 1;
  /// Scratch of the threaded build: each chunk's pairs (owner a, partner b) and where they go.
  std::vector<std::vector<std::uint32_t>> chunk_partners_, chunk_owners_;
  std::vector<std::size_t> chunk_offset_;
  std::vector<double> chunk_max_;
};

}  // namespace crater
