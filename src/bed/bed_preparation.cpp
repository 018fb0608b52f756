#include "bed/bed_preparation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <sstream>

#include "analysis/free_surface.hpp"
#include "bed/ballistic_deposition.hpp"
#include "bed/bed_cache.hpp"
#include "bed/random.hpp"
#include "bed/size_distribution.hpp"
#include "io/binary_codec.hpp"

namespace crater {
namespace {

constexpr int kCheckEvery = 100;  // steps between kinetic-energy checks

std::vector<double> gather(const std::vector<BedGrain>& g, double BedGrain::*field) {
  std::vector<double> out;
  out.reserve(g.size());
  for (const BedGrain& grain : g) out.push_back(grain.*field);
  return out;
}

void measure(PreparedBed& bed, double width) {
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

}  // namespace

std::string bedCacheKey(const BedDef& bed, const WorldConfig& c, double width) {
  std::ostringstream k;
  k.precision(17);
  const SizeDistributionDef& s = bed.size;
  k << "crater-bed-v1 size " << s.kind << ' ' << s.diameter << ' ' << s.min << ' ' << s.max << ' '
    << s.mean << ' ' << s.sigma;
  for (double d : s.diameters) k << " d" << d;
  for (double f : s.fractions) k << " f" << f;
  k << " density " << bed.density << " count " << bed.count << " seed " << bed.seed << " prep "
    << bed.preparation << ' ' << bed.settle_energy << ' ' << bed.settle_max_time;
  for (const ContactLaw* law : {&c.body_law, &c.wall_law}) {
    k << " law " << law->kn << ' ' << law->kt << ' ' << law->mu << ' ' << law->zeta << ' '
      << static_cast<int>(law->cap) << ' ' << law->onset_correction;
  }
  k << " walls";
  for (bool w : c.walls.present) k << ' ' << w;
  k << ' ' << c.walls.width << ' ' << c.walls.height << " box " << width << " g " << c.gravity.x()
    << ' ' << c.gravity.y() << " t " << c.thickness << " dt " << c.dt << ' ' << c.dt_fraction
    << " int " << static_cast<int>(c.integrator);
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

PreparedBed prepareBed(const BedDef& def, const WorldConfig& config, double width,
                       const std::filesystem::path& cache_dir, const SettleProgress& progress) {
  const std::string key = bedCacheKey(def, config, width);
  char name[40];
  std::snprintf(name, sizeof name, "bed-%016llx.bin", static_cast<unsigned long long>(fnv1a(key)));
  const std::filesystem::path file = cache_dir / name;
  if (def.cache) {
    if (auto cached = loadBed(file, key)) return *cached;
  }
  const auto wall_start = std::chrono::steady_clock::now();
  Rng rng(def.seed);
  std::vector<double> radii = sampleDiameters(def.size, def.count, rng);
  for (double& r : radii) r *= 0.5;
  const std::vector<PlacedDisk> disks = depositBallistic(radii, width, rng);

  World world(config);
  for (const PlacedDisk& d : disks) {
    world.add({.x = d.x, .y = d.y, .radius = d.r, .density = def.density, .kind = BodyKind::kGrain});
  }
  world.start();
  PreparedBed bed;
  bed.density = def.density;
  bed.cache_file = file.string();
  const double g = config.gravity.norm();
  if (g > 0.0 && !disks.empty()) {
    // Settle until KE per grain < settle_energy * m g d, but not before the weight of the
    // pile has had time to load it: five crossings of the bed depth at the contact sound
    // speed c ~ d sqrt(k_n / m).
    const double d = meanDiameter(def.size);
    const double m = def.density * std::numbers::pi * 0.25 * d * d * config.thickness;
    const double sound = d * std::sqrt(config.body_law.kn / m);
    const double t_min = 5.0 * pileTop(disks) / sound;
    const double scale = m * g * d;
    const auto n = static_cast<double>(disks.size());
    for (;;) {
      for (int k = 0; k < kCheckEvery; ++k) world.step();
      const EnergyReport e = world.energy();
      bed.kinetic_ratio = (e.kinetic + e.rotational) / n / scale;
      if (progress) progress(world.time(), bed.kinetic_ratio);
      if (world.time() >= t_min && bed.kinetic_ratio < def.settle_energy) break;
      if (world.time() >= def.settle_max_time) break;
    }
  }
  bed.settle_time = world.time();
  bed.settle_steps = world.steps();
  const Particles& p = world.particles();
  bed.grains.reserve(p.size());
  for (std::uint32_t id = 0; id < p.size(); ++id) {
    const std::uint32_t k = world.indexOf(id);
    bed.grains.push_back({p.x[k], p.y[k], p.radius[k], p.vx[k], p.vy[k], p.omega[k]});
  }
  measure(bed, width);
  bed.preparation_wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (def.cache) saveBed(file, key, bed);
  return bed;
}

}  // namespace crater
