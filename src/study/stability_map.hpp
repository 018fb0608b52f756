// crater study stability: where the explicit step is stable, over k_n, impact speed and
// dt / t_c. The test problem is the scene's projectile (or a grain) dropped onto a small
// hexagonal pile of the scene's grains in a box: a packing has the fastest modes
// (w^2 = 3 k / m*, time_step.hpp), and the impact sets the overlaps. Each run goes on for
// five times the time the projectile needs to cross the pile (plus 20 of its contact
// times with a wall), at most max_steps.
//
// Outcome of each run:
//   blow-up     stopped with NumericalFailure (overlap above time.max_overlap, tunnelling,
//               NaN: the exit-3 kind)
//   unstable    finished, but the energy balance is off by > 10 % of the energy moved: the
//               step creates energy that the dashpots then burn (a damped blow-up)
//   overlap     finished, but an overlap exceeded kOverlapFraction of the smaller radius
//               (tunnelling risk: the contact is too soft for the speed)
//   inaccurate  finished, overlaps small, energy balance residual above 1 %
//   stable      none of these
// For a linear contact the instability depends on dt / t_c (and the damping ratio) alone,
// the overlap on v / (omega_0 r), i.e. on v sqrt(m / k_n) / r, and not on the step.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene_def.hpp"

namespace crater {

constexpr double kOverlapFraction = 0.1;  ///< "overlap" outcome above this delta / r [-]

struct StabilityOptions {
  std::vector<double> kn;            ///< [N/m]
  std::vector<double> speeds;        ///< impact speeds [m/s]
  std::vector<double> dt_fractions;  ///< dt / t_c
  std::int64_t max_steps = 200000;   ///< per run
  bool quiet = false;
};
StabilityOptions defaultStabilityOptions();

struct StabilityPoint {
  double kn = 0, speed = 0, dt_fraction = 0;
  std::string outcome;            ///< stable, inaccurate, overlap, unstable, blow-up
  std::string failure;            ///< the NumericalFailure message, if any
  double dt = 0, contact_time = 0, core_limit = 0;  ///< [s]
  double max_overlap = 0;         ///< [-] of the smaller radius
  double residual = 0;            ///< [-] of the energy moved
  std::int64_t steps = 0;
  double wall_s = 0;
};

/// One run of the test problem.
StabilityPoint runStabilityPoint(const SceneDef& scene, double kn, double speed, double dt_fraction,
                                 std::int64_t max_steps);

/// The whole map: stability.csv, stability_limits.csv, summary.txt (+ plots) in `out_dir`.
/// Returns summary.txt's text.
std::string runStabilityStudy(const SceneDef& scene, const StabilityOptions& options,
                              const std::filesystem::path& out_dir);

}  // namespace crater
