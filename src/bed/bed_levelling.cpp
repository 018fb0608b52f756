#include "bed/bed_levelling.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "analysis/free_surface.hpp"
#include "bed/pile_settler.hpp"
#include "bed/settle_checkpoint.hpp"
#include "bed/size_distribution.hpp"
#include "core/errors.hpp"

namespace crater {

double lowestColumnTop(const std::vector<BedGrain>& grains, double width) {
  std::vector<double> x, y, r;
  double mean_d = 0.0;
  for (const BedGrain& g : grains) {
    x.push_back(g.x);
    y.push_back(g.y);
    r.push_back(g.radius);
    mean_d += 2.0 * g.radius / static_cast<double>(grains.size());
  }
  const std::vector<double> tops = columnTops(x, y, r, 0.5 * width, 0.5 * width - mean_d);
  if (tops.empty()) return std::numeric_limits<double>::quiet_NaN();
  return *std::min_element(tops.begin(), tops.end());
}

namespace {

std::string formatShort(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", metres);
  return text;
}

std::vector<BedGrain> grainsAtOrBelow(const std::vector<BedGrain>& grains, double level) {
  std::vector<BedGrain> kept;
  std::copy_if(grains.begin(), grains.end(), std::back_inserter(kept),
               [level](const BedGrain& g) { return g.y <= level; });
  return kept;
}

void checkLevel(const PreparedBed& bed, double level, double width) {
  const double lowest = lowestColumnTop(bed.grains, width);
  if (!(level <= lowest)) {
    throw InputError("bed.level = " + formatShort(level) +
                     " m lies above the lowest column top of the deposited bed's surface (" +
                     formatShort(lowest) + " m; its median height is " + formatShort(bed.surface_height) +
                     " m), so that column would stay unlevelled: set bed.level to at most " +
                     formatShort(lowest) + " m (crater check --bed prints it)");
  }
}

}  // namespace

void levelBed(PreparedBed& bed, const BedDef& def, const WorldConfig& config, double width,
              const SettleProgress& progress, const std::filesystem::path& checkpoint) {
  checkLevel(bed, def.level, width);
  const std::vector<BedGrain> kept = grainsAtOrBelow(bed.grains, def.level);
  if (kept.empty()) {
    throw InputError("bed.level = " + formatShort(def.level) + " m removes every grain of the bed");
  }
  SettleRecorder recorder(checkpoint, bedCacheKey(def, config, width), progress);
  recorder.mark.stage = SettleStage::kLevelRest;
  WorldConfig rest = config;
  rest.background_damping = kRestDamping;
  World world(rest);
  if (recorder.resumed()) {
    world.restore(recorder.resumed()->world);
  } else {
    for (const BedGrain& g : kept) {
      world.add({.x = g.x, .y = g.y, .vx = g.vx, .vy = g.vy, .omega = g.omega, .radius = g.radius,
                 .density = def.density, .kind = BodyKind::kGrain});
    }
    world.start();
  }
  double top = 0.0;  // of the grains kept, as they were when the rest began
  for (const BedGrain& g : kept) top = std::max(top, g.y + g.radius);
  recorder.watch(world);
  const double d = meanDiameter(def.size);
  const double m = def.density * std::numbers::pi * 0.25 * d * d * config.thickness;
  const double g = config.gravity.norm();
  if (g > 0) {
    PileSettler pile(world, kept.size(), m, d, g, top, recorder.progress());
    bed.kinetic_ratio = pile.finalRest(0.0, def.settle_energy, def.settle_max_time);
  }
  bed.settle_time += world.time();
  bed.settle_steps += world.steps();
  bed.grains = grainsOf(world);
  measureBed(bed, width);
  bed.preparation_wall_s += recorder.wallSeconds();
}

}  // namespace crater
