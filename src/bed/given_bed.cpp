#include "bed/given_bed.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <optional>

#include "core/errors.hpp"
#include "io/packing_file.hpp"

namespace crater {
namespace {

constexpr int kProgressEvery = 100;  // steps between progress reports while relaxing

std::string approx(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

[[noreturn]] void failAt(const std::string& file, int line, const std::string& what) {
  throw InputError(file + ":" + std::to_string(line) + ": " + what);
}

/// Every disk lies in the box, up to `tolerance` [m] into a wall (the wall's own overlap).
void checkInsideBox(const std::vector<PackedBody>& disks, double width, double height,
                    double tolerance, const std::string& file) {
  for (const PackedBody& d : disks) {
    const double reach = d.radius - tolerance;
    if (d.x >= reach && d.x <= width - reach && d.y >= reach && d.y <= height - reach) continue;
    failAt(file, d.line, "the disk at (" + approx(d.x) + ", " + approx(d.y) + ") m with r = " +
                             approx(d.radius) + " m reaches outside the box [0, " + approx(width) +
                             "] x [0, " + approx(height) +
                             "] m (domain.width, domain.height): enlarge the domain or move the disk");
  }
}

/// No two disks overlap by more than `tolerance` [m]. Sweep along x: only disks whose
/// x-extents meet can overlap, so the check is O(n log n) for beds of 1e5 disks. The pair
/// reported is the one whose later row comes first in the file, so the message is stable.
void checkOverlaps(const std::vector<PackedBody>& disks, double tolerance, double overlap_tolerance,
                   const std::string& file) {
  std::vector<std::size_t> order(disks.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return disks[a].x - disks[a].radius < disks[b].x - disks[b].radius;
  });
  std::optional<std::pair<std::size_t, std::size_t>> worst;  // (later row, earlier row)
  for (std::size_t oi = 0; oi < order.size(); ++oi) {
    const PackedBody& a = disks[order[oi]];
    for (std::size_t oj = oi + 1; oj < order.size(); ++oj) {
      const PackedBody& b = disks[order[oj]];
      if (b.x - b.radius > a.x + a.radius) break;
      const double overlap = a.radius + b.radius - std::hypot(b.x - a.x, b.y - a.y);
      if (overlap <= tolerance) continue;
      const auto [first, second] = std::minmax(order[oi], order[oj]);
      const std::pair<std::size_t, std::size_t> key{second, first};
      if (!worst || key < *worst) worst = key;
    }
  }
  if (!worst) return;
  const PackedBody& later = disks[worst->first];
  const PackedBody& earlier = disks[worst->second];
  const double overlap = later.radius + earlier.radius - std::hypot(later.x - earlier.x, later.y - earlier.y);
  failAt(file, later.line, "disk " + std::to_string(later.id) + " overlaps disk " +
                               std::to_string(earlier.id) + " (line " + std::to_string(earlier.line) +
                               ") by " + approx(overlap) + " m, more than bed.overlap_tolerance = " +
                               approx(overlap_tolerance) + " of the smallest radius (" +
                               approx(tolerance) + " m): a given bed must be a settled packing");
}

/// Steps the grains under `config` (the scene's own law and gravity) for `duration` [s].
std::vector<BedGrain> relaxed(const std::vector<BedGrain>& grains, double density,
                              const WorldConfig& config, double duration, PreparedBed& bed,
                              const SettleProgress& progress) {
  World world(config);
  for (const BedGrain& g : grains) {
    world.add({.x = g.x, .y = g.y, .vx = g.vx, .vy = g.vy, .omega = g.omega, .radius = g.radius,
               .density = density, .kind = BodyKind::kGrain});
  }
  world.start();
  // Progress reports the kinetic energy per grain over m g d of a mean grain, as settling does.
  double mean_r = 0.0;
  for (const BedGrain& g : grains) mean_r += g.radius / static_cast<double>(grains.size());
  const double m = density * std::numbers::pi * mean_r * mean_r * config.thickness;
  const double scale = static_cast<double>(grains.size()) * m * 2.0 * mean_r *
                       std::max(config.gravity.norm(), 1e-300);
  while (world.time() < duration) {
    for (int k = 0; k < kProgressEvery && world.time() < duration; ++k) world.step();
    if (progress) {
      const EnergyReport e = world.energy();
      progress(world.time(), (e.kinetic + e.rotational) / scale);
    }
  }
  bed.settle_time = world.time();
  bed.settle_steps = world.steps();
  return grainsOf(world);
}

}  // namespace

PreparedBed loadGivenBed(const BedDef& def, const WorldConfig& config, double width,
                         double height, const SettleProgress& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::string& file = def.file;
  std::vector<PackedBody> disks = readPacking(file, packingFormatNamed(def.format));
  PreparedBed bed;
  bed.density = def.density;
  bed.source_file = file;
  const auto grains_end = std::stable_partition(disks.begin(), disks.end(), [](const PackedBody& d) {
    return d.kind == BodyKind::kGrain;
  });
  bed.skipped_bodies = disks.end() - grains_end;
  disks.erase(grains_end, disks.end());
  if (disks.empty()) {
    throw InputError(file + ": holds no grains (rows of kind projectile and body are left out)");
  }
  double r_min = disks.front().radius;
  for (const PackedBody& d : disks) r_min = std::min(r_min, d.radius);
  const double tolerance = def.overlap_tolerance * r_min;
  checkInsideBox(disks, width, height, tolerance, file);
  checkOverlaps(disks, tolerance, def.overlap_tolerance, file);
  for (const PackedBody& d : disks) bed.grains.push_back({d.x, d.y, d.radius, d.vx, d.vy, d.omega});
  if (def.relax > 0) bed.grains = relaxed(bed.grains, def.density, config, def.relax, bed, progress);
  measureBed(bed, width);
  bed.preparation_wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return bed;
}

}  // namespace crater
