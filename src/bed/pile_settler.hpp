// Settling a pile of grains to rest: the measure every stage of bed preparation stops on
// (the mean kinetic energy per grain over m g d) and the time its bounds are counted in
// (sound crossings of the pile).
#pragma once

#include <cstddef>

#include "bed/bed_preparation.hpp"
#include "core/world.hpp"

namespace crater {

/// Steps between kinetic-energy checks.
inline constexpr int kCheckEvery = 100;
/// Background damping of the last rest [1/s]: terminal speed g / c of 1 cm/s, so that
/// the rattling of a compacted pile dies out in a few ms.
inline constexpr double kRestDamping = 1000.0;
/// Bound on the last rest, in sound crossings of the pile.
inline constexpr double kRestCrossings = 400.0;

/// Watches `world`, which holds a pile of `grains` grains of mean mass `m` [kg] and mean
/// diameter `d` [m] under gravity `g` [m/s^2] whose top is at `top` [m] above the floor.
class PileSettler {
 public:
  PileSettler(World& world, std::size_t grains, double m, double d, double g, double top,
              const SettleProgress& progress);

  /// Mean kinetic energy (translation and rotation) per grain over m g d [-].
  double kineticRatio() const;

  /// Time for sound to cross the pile at the world's present k_n [s]:
  /// top / (d sqrt(k_n / m)), the top in grain rows over the contact frequency.
  double soundCrossing() const;

  /// Steps kCheckEvery steps and reports progress (when there is a progress callback).
  void stepBlock();

  /// Steps blocks until at least `min_time` [s] has passed since the stage began at world
  /// time `since` and the kinetic ratio is below `threshold`, or until `max_time` [s] has
  /// passed; returns the last ratio. A stage resumed from a checkpoint (the world's time past
  /// `since`) is first checked as it stands, as the block that was saved had been.
  double runUntilCalm(double since, double min_time, double threshold, double max_time);

  /// The last rest of a pile at the scene's stiffness, begun at world time `since`:
  /// runUntilCalm for at least 5 sound crossings, until `threshold`, at most
  /// min(`max_time`, kRestCrossings crossings).
  double finalRest(double since, double threshold, double max_time);

 private:
  World& world_;
  double grains_;
  double scale_;  ///< m g d [J]
  double m_, d_, top_;
  const SettleProgress& progress_;
};

}  // namespace crater
