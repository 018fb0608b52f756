// Levelling a prepared bed, as an experimenter scrapes a poured bed flat with a blade: the
// grains whose centre lies above a plane are removed and the rest settle again. A poured
// bed's surface undulates by several grain diameters over a wide box; a levelled bed
// presents the same flat surface to a projectile in a box of any width.
#pragma once

#include <filesystem>
#include <vector>

#include "bed/bed_preparation.hpp"
#include "core/world.hpp"
#include "scene/scene_def.hpp"

namespace crater {

/// The lowest column top of the bed's surface [m]: the surface split into columns one mean
/// diameter wide over [d, width - d] (freeSurfaceHeight's columns), each column's highest
/// grain top, the least of them. A plane at or below it cuts every column. NaN without grains.
double lowestColumnTop(const std::vector<BedGrain>& grains, double width);

/// Scrapes `bed` flat at def.level [m above the floor]: removes every grain whose centre
/// lies above it, then rests the others under `config` (the scene's own law) as the last
/// stage of preparation does: background damping kRestDamping, at least 5 sound crossings
/// and until the mean kinetic energy per grain is below def.settle_energy m g d, at most
/// min(def.settle_max_time, kRestCrossings crossings). Adds the rest's steps and time to
/// the bed's settle_steps and settle_time, its wall time to preparation_wall_s, and
/// measures the bed again. Throws InputError when the level lies above the lowest column
/// top (it would leave that column unlevelled) or leaves no grain. With a `checkpoint`
/// file, the rest is checkpointed there and continues from it (settle_checkpoint.hpp).
void levelBed(PreparedBed& bed, const BedDef& def, const WorldConfig& config, double width,
              const SettleProgress& progress, const std::filesystem::path& checkpoint = {});

}  // namespace crater
