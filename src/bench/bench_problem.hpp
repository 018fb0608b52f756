// The performance reference problem at other sizes, for `crater bench`: the prepared
// reference bed cut into a narrower box (fewer grains) or laid side by side (more), the
// same packing and depth, the projectile in the middle; then a timed stretch of steps.
#pragma once

#include <cstdint>
#include <vector>

#include "core/particles.hpp"
#include "scene/scene_def.hpp"

namespace crater {

/// The bodies of a scene's bed and projectile as a World holds them before start().
struct BenchBed {
  std::vector<BodySpec> grains;
  std::vector<BodySpec> others;   ///< projectile(s) and explicit bodies
  double width = 0.0;             ///< box width [m]
};

/// Builds the scene's world (bed from the cache, or prepared) and takes its bodies.
BenchBed benchBedOf(const SceneDef& scene);

/// About `target` grains: the bed cut to the first target/N of its width, or copied
/// round(target/N) times side by side (a grain against a side wall meets its copy's
/// opposite grain, both against walls before, so no overlap appears at the seams).
/// The other bodies are moved to the middle of the new box at the same height.
BenchBed resizedBed(const BenchBed& base, std::size_t target);

struct BenchFigures {
  std::size_t particles = 0;
  int threads = 1;
  int pair_threads = 1;  ///< threads that ran the body-pair loop at the last step (World::pairThreads)
  std::int64_t steps = 0;
  double wall_s = 0.0;
  double particle_steps_per_s = 0.0;
  double contacts_per_particle = 0.0;     ///< touching pairs, walls included, at the end
  double pairs_per_particle = 0.0;        ///< in the neighbour lists
  double state_bytes_per_particle = 0.0;  ///< body arrays and per-body list data [B]
  double bytes_per_pair = 0.0;            ///< a neighbour-list entry with its history [B]
  /// the partial builds' second body list (the merge's buffer, with its room), per pair of
  /// all the lists [B]: kept between builds, not in bytes_per_pair
  double merge_bytes_per_pair = 0.0;
  double rss_bytes_per_particle = 0.0;    ///< resident memory the run added, per body [B]
  /// Share of the machine's CPU time (all CPUs) that its hypervisor took while the case was
  /// timed (/proc/stat's steal): above a percent or so, the host was busy and the timing
  /// says less about Crater than about the host.
  double steal_share = 0.0;
  std::uint64_t state_hash = 0;
  /// Interleaved cases only (runInterleavedCases): the slices, those in which the hypervisor
  /// took no tick from any case, and the steps and seconds of this case in the clean ones.
  std::int64_t slices = 0, clean_slices = 0, clean_steps = 0;
  double clean_wall_s = 0.0;           ///< World::stateHash at the end: the bits it ran to
};

/// Runs `warmup` untimed steps, then `steps` timed ones, of the scene's contact laws and
/// walls (box widened to bed.width) on these bodies.
BenchFigures runBenchCase(const SceneDef& scene, const BenchBed& bed, int threads,
                          std::int64_t steps, std::int64_t warmup);

/// runBenchCase for each thread count at once: one world each, warmed up, then stepped
/// `slice` steps at a time in turn (the order reversed every other slice) until each has
/// run `steps`. On a machine whose speed drifts over seconds, the thread counts then meet
/// the same drift, and their ratio is steadier than that of cases run one after another.
std::vector<BenchFigures> runInterleavedCases(const SceneDef& scene, const BenchBed& bed,
                                              const std::vector<int>& threads, std::int64_t steps,
                                              std::int64_t warmup, std::int64_t slice);

}  // namespace crater
