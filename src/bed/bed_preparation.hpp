// Bed preparation in one command, no hand-tuning: sequential ballistic deposition
// (ballistic_deposition.hpp), then DEM settling under gravity with the scene's own contact
// law and time step until the mean kinetic energy per grain falls below
// bed.settle_energy * m g d. A prepared bed is cached on disk, keyed by every parameter
// that shapes it, so that runs differing only in the projectile prepare it once.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/world.hpp"
#include "scene/scene_def.hpp"

namespace crater {

struct BedGrain {
  double x = 0, y = 0, radius = 0;   ///< [m]
  double vx = 0, vy = 0, omega = 0;  ///< at the end of settling [m/s, rad/s]
};

struct PreparedBed {
  std::vector<BedGrain> grains;
  double density = 0.0;            ///< grain density [kg/m^3]
  double packing_fraction = 0.0;   ///< in the bulk band [10 d, top - 10 d] [-]
  double surface_height = 0.0;     ///< median column top across the box [m]
  double settle_time = 0.0;        ///< simulated settling time [s]
  std::int64_t settle_steps = 0;
  double kinetic_ratio = 0.0;      ///< final mean KE per grain / (m g d) [-]
  double softening = 1.0;          ///< k_n / k_n of the soft compaction stage [-]
  std::int64_t soft_steps = 0;     ///< steps of the soft compaction stage
  std::int64_t ramp_steps = 0;     ///< steps of the stiffening ramp (the rest: final settling)
  double preparation_wall_s = 0.0; ///< wall time of deposition + settling [s]
  bool from_cache = false;
  std::string cache_file;          ///< where it is (or would be) cached
  std::string source_file;         ///< the packing file of a given bed (bed.file); else empty
  std::int64_t skipped_bodies = 0; ///< rows of a given bed's file of kind projectile or body
};

/// Progress callback: settling time so far [s] and the kinetic-energy ratio.
using SettleProgress = std::function<void(double settle_time, double kinetic_ratio)>;

/// Prepares (or loads from `cache_dir`) the bed of `bed` in a box of `width` [m] under
/// `config` (contact law, walls, gravity, thickness, step). With bed.level > 0 it is the
/// poured bed (prepared or loaded the same way, and cached apart) levelled by levelBed
/// (bed_levelling.hpp). Throws InputError for a bad or corrupt cache file or a level that
/// does not cut every column, NumericalFailure if settling blows up.
PreparedBed prepareBed(const BedDef& bed, const WorldConfig& config, double width,
                       const std::filesystem::path& cache_dir, const SettleProgress& progress = {});

/// The bed of `bed` as cached in `cache_dir`, without preparing it; nullopt when it is not
/// there (or bed.cache is false). Throws InputError for a corrupt cache file.
std::optional<PreparedBed> cachedBed(const BedDef& bed, const WorldConfig& config, double width,
                                     const std::filesystem::path& cache_dir);

/// The world's bodies in id order as bed grains (positions, radii, velocities, spins).
std::vector<BedGrain> grainsOf(const World& world);

/// Fills `bed`'s packing_fraction (bulk band [10 d, top - 10 d], or the whole pile when it
/// is under 20 d deep) and surface_height (median column top) from its grains.
void measureBed(PreparedBed& bed, double width);

/// The text every cached bed is keyed by (all parameters, full precision).
std::string bedCacheKey(const BedDef& bed, const WorldConfig& config, double width);

/// Default cache folder: $CRATER_CACHE_DIR, else $XDG_CACHE_HOME/crater/beds, else
/// $HOME/.cache/crater/beds.
std::filesystem::path defaultBedCacheDir();

}  // namespace crater
