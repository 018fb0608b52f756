#include "bed/bed_preparation.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <sstream>

#include "analysis/free_surface.hpp"
#include "bed/ballistic_deposition.hpp"
#include "bed/bed_cache.hpp"
#include "bed/bed_levelling.hpp"
#include "bed/pile_settler.hpp"
#include "bed/random.hpp"
#include "bed/settle_checkpoint.hpp"
#include "bed/size_distribution.hpp"
#include "io/binary_codec.hpp"

namespace crater {
namespace {

constexpr double kMaxSoftening = 100.0;
constexpr double kRampPerCrossing = 0.3;  // relative growth of k_n per sound crossing

std::vector<double> gather(const std::vector<BedGrain>& g, double BedGrain::*field) {
  std::vector<double> out;
  out.reserve(g.size());
  for (const BedGrain& grain : g) out.push_back(grain.*field);
  return out;
}

}  // namespace

std::vector<BedGrain> grainsOf(const World& world) {
  std::vector<BedGrain> grains;
  const Particles& p = world.particles();
  for (std::uint32_t id = 0; id < p.size(); ++id) {
    const std::uint32_t k = world.indexOf(id);
    grains.push_back({p.x[k], p.y[k], p.radius[k], p.vx[k], p.vy[k], p.omega[k]});
  }
  return grains;
}

void measureBed(PreparedBed& bed, double width) {
  std::vector<PlacedDisk> disks;
  disks.reserve(bed.grains.size());
  double mean_d = 0.0;
  for (const BedGrain& g : bed.grains) {
    disks.push_back({g.x, g.y, g.radius});
    mean_d += 2.0 * g.radius;
  }
  mean_d /= static_cast<double>(std::max<std::size_t>(1, disks.size()));
  const double top = pileTop(disks);
  bed.packing_fraction = top > 20 * mean_d ? packingFraction(disks, width, 10 * mean_d, top - 10 * mean_d)
                                           : packingFraction(disks, width, top);
  bed.surface_height = freeSurfaceHeight(gather(bed.grains, &BedGrain::x),
                                         gather(bed.grains, &BedGrain::y),
                                         gather(bed.grains, &BedGrain::radius), 0.5 * width,
                                         0.5 * width - mean_d);
}

std::string bedCacheKey(const BedDef& bed, const WorldConfig& c, double width) {
  std::ostringstream k;
  k.precision(17);
  const SizeDistributionDef& s = bed.size;
  k << "crater-bed-v5 size " << nameOf(s.kind) << ' ' << s.diameter << ' ' << s.min << ' ' << s.max << ' '
    << s.mean << ' ' << s.sigma;
  for (double d : s.diameters) k << " d" << d;
  for (double f : s.fractions) k << " f" << f;
  k << " density " << bed.density << " count " << bed.count << " seed " << bed.seed << " prep "
    << nameOf(bed.preparation) << ' ' << bed.settle_energy << ' ' << bed.settle_max_time;
  for (const ContactLaw* law : {&c.body_law, &c.wall_law}) {
    k << " law " << law->kn << ' ' << law->kt << ' ' << law->mu << ' ' << law->zeta << ' '
      << static_cast<int>(law->cap) << ' ' << law->onset_correction;
    // Only under lammps damping, so that every other bed keeps its key.
    if (law->lammps) k << " lammps " << law->gamma_n << ' ' << law->gamma_t;
  }
  k << " walls";
  for (bool w : c.walls.present) k << ' ' << w;
  k << ' ' << c.walls.width << ' ' << c.walls.height << " box " << width << " g " << c.gravity.x()
    << ' ' << c.gravity.y() << " t " << c.thickness << " dt " << c.dt << ' ' << c.dt_fraction
    << " int " << static_cast<int>(c.integrator);
  // Only on a levelled bed, so that every other bed keeps its key.
  if (bed.level > 0) k << " level " << bed.level;
  return k.str();
}

std::filesystem::path defaultBedCacheDir() {
  if (const char* dir = std::getenv("CRATER_CACHE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
    return std::filesystem::path(xdg) / "crater" / "beds";
  }
  if (const char* home = std::getenv("HOME"); home && *home) {
    return std::filesystem::path(home) / ".cache" / "crater" / "beds";
  }
  return std::filesystem::temp_directory_path() / "crater-beds";
}

namespace {

std::filesystem::path bedCacheFile(const std::string& key, const std::filesystem::path& cache_dir) {
  char name[40];
  std::snprintf(name, sizeof name, "bed-%016llx.bin", static_cast<unsigned long long>(fnv1a(key)));
  return cache_dir / name;
}

}  // namespace

std::optional<PreparedBed> cachedBed(const BedDef& def, const WorldConfig& config, double width,
                                     const std::filesystem::path& cache_dir) {
  if (!def.cache) return std::nullopt;
  const std::string key = bedCacheKey(def, config, width);
  return loadBed(bedCacheFile(key, cache_dir), key);
}

namespace {

/// The world a preparation settles in: the deposit under `config`, or, when `recorder`
/// resumes a checkpoint, that world as it stood under the settings it had reached.
std::unique_ptr<World> settlingWorld(const std::vector<PlacedDisk>& disks, double density,
                                     WorldConfig config, const SettleRecorder& recorder) {
  const std::optional<SettleCheckpoint>& resumed = recorder.resumed();
  if (resumed) applySettings(resumed->settings, config);
  auto world = std::make_unique<World>(config);
  if (resumed) {
    world->restore(resumed->world);
    return world;
  }
  for (const PlacedDisk& disk : disks) {
    world->add({.x = disk.x, .y = disk.y, .radius = disk.r, .density = density,
                .kind = BodyKind::kGrain});
  }
  world->start();
  return world;
}

/// Deposits the bed of `def` and settles it (the three stages below), continuing from the
/// checkpoint `recorder` resumes, if any; not cached here.
PreparedBed depositAndSettle(const BedDef& def, const WorldConfig& config, double width,
                             SettleRecorder& recorder) {
  Rng rng(def.seed);
  std::vector<double> radii = sampleDiameters(def.size, def.count, rng);
  for (double& r : radii) r *= 0.5;
  const std::vector<PlacedDisk> disks = depositBallistic(radii, width, rng);

  PreparedBed bed;
  bed.density = def.density;
  const double d = meanDiameter(def.size);
  const double m = def.density * std::numbers::pi * 0.25 * d * d * config.thickness;
  const double g = config.gravity.norm();
  const double top = pileTop(disks);

  // Stage 1, soft: a ballistic pile of frictional disks that roll freely is not yet
  // mechanically stable; it compacts, in a time of order sqrt(H / g) (a tenth of a second
  // for a 0.14 m bed). The packing it reaches does not depend on k_n while overlaps stay
  // tiny, so it compacts with k_n / alpha (dt sqrt(alpha) longer), alpha chosen so the
  // deepest overlap stays below 2e-3 d, and for at least half of sqrt(H / g). alpha is
  // capped at 100: a softer pile closes more near-contacts, which open again on
  // stiffening and set it creeping (measured on a 4,000-grain, 100-row pile: alpha = 1000
  // needed 1.08M steps to come to rest, alpha = 100 needed 237k).
  const double rows = top / d;
  const double kn_soft = std::max(config.body_law.kn / kMaxSoftening, rows * m * g / (2e-3 * d));
  const double alpha = g > 0 ? std::clamp(config.body_law.kn / kn_soft, 1.0, kMaxSoftening) : 1.0;
  WorldConfig soft = config;
  for (ContactLaw* law : {&soft.body_law, &soft.wall_law}) {
    law->kn /= alpha;
    law->kt /= alpha;
  }
  if (soft.dt > 0) soft.dt *= std::sqrt(alpha);
  // Drag lets the pile's rattling die out (the tangential springs are undamped); it must
  // not slow the compaction: a free grain's terminal speed g / c is 0.3 m/s.
  soft.background_damping = g / 0.3;
  const double compaction_time = g > 0 ? 0.5 * std::sqrt(top / g) : 0.0;
  const std::unique_ptr<World> settling = settlingWorld(disks, def.density, soft, recorder);
  World& world = *settling;
  recorder.watch(world);
  SettleCheckpoint& mark = recorder.mark;
  PileSettler pile(world, disks.size(), m, d, g, top, recorder.progress());
  if (g > 0 && !disks.empty()) {
    if (mark.stage == SettleStage::kSoft) {
      pile.runUntilCalm(mark.stage_start, std::max(compaction_time, 5 * pile.soundCrossing()),
                        def.settle_energy, def.settle_max_time);
      // Compacted, the pile only has to relax elastically: damp harder.
      world.setBackgroundDamping(kRestDamping);
      mark.soft_steps = world.steps();
      mark.stage = SettleStage::kRamp;
      mark.stage_start = world.time();
    }
    // Stage 2: stiffen to the scene's own law slowly, by 30 % per crossing of the pile by
    // sound, so that the overlaps relax quasi-statically: a jump in k_n stores that much
    // more elastic energy at once, and even doublings set the pile rattling and slipping
    // again. Then settle.
    if (mark.stage == SettleStage::kRamp) {
      while (world.config().body_law.kn < config.body_law.kn * (1 - 1e-12)) {
        const double grow = std::exp(kRampPerCrossing * kCheckEvery * world.dt() / pile.soundCrossing());
        world.scaleStiffness(std::min(grow, config.body_law.kn / world.config().body_law.kn));
        pile.stepBlock();
      }
      mark.ramp_steps = world.steps() - mark.soft_steps;
      mark.stage = SettleStage::kFinalRest;
      mark.stage_start = world.time();
    }
    // At the scene's stiffness the pile still creeps a little as the contacts the soft
    // stage had closed open again; the rest is bounded, and its ratio reported.
    bed.kinetic_ratio = pile.finalRest(mark.stage_start, def.settle_energy, def.settle_max_time);
    bed.softening = alpha;
    bed.soft_steps = mark.soft_steps;
    bed.ramp_steps = mark.ramp_steps;
  }
  bed.settle_time = world.time();
  bed.settle_steps = world.steps();
  bed.grains = grainsOf(world);
  measureBed(bed, width);
  bed.preparation_wall_s = recorder.wallSeconds();
  return bed;
}

}  // namespace

PreparedBed prepareBed(const BedDef& def, const WorldConfig& config, double width,
                       const std::filesystem::path& cache_dir, const SettleProgress& progress) {
  const std::string key = bedCacheKey(def, config, width);
  const std::filesystem::path file = bedCacheFile(key, cache_dir);
  const std::filesystem::path checkpoint = settleCheckpointPath(file);
  if (def.cache) {
    if (auto cached = loadBed(file, key)) return *cached;
  }
  PreparedBed bed;
  if (def.level > 0) {
    // A levelled bed is the deposited one (itself cached) scraped flat and rested again.
    BedDef deposited = def;
    deposited.level = 0.0;
    bed = prepareBed(deposited, config, width, cache_dir, progress);
    levelBed(bed, def, config, width, progress, def.cache ? checkpoint : std::filesystem::path());
    bed.from_cache = false;
  } else {
    SettleRecorder recorder(def.cache ? checkpoint : std::filesystem::path(), key, progress);
    bed = depositAndSettle(def, config, width, recorder);
  }
  bed.cache_file = file.string();
  if (def.cache) {
    saveBed(file, key, bed);
    std::error_code ignored;
    std::filesystem::remove(checkpoint, ignored);
  }
  return bed;
}

}  // namespace crater
