// Contact time and the stability limit of the explicit step, from the pair that is hardest
// to integrate (the lightest pair, or the lightest body on a wall).
#pragma once

#include <string>

#include "core/contact_law.hpp"

namespace crater {

struct PairTimescale {
  double omega0 = 0.0;         ///< sqrt(k_n / m*) [rad/s]
  double contact_time = 0.0;   ///< duration of one clipped collision, t_c [s]
  double half_period = 0.0;    ///< pi / sqrt(k/m* - (gamma/2m*)^2) (unclipped) [s]; 0 if overdamped
  double critical_dt = 0.0;    ///< explicit stability limit of this pair in a packing [s]
};

/// For a pair of effective mass m* [kg] under `law`.
///
/// Stability: velocity Verlet with the dashpot on the predicted velocity is stable for a
/// damped oscillator for dt < (2 / w) (sqrt(1 + 4 zeta^2) - 2 zeta) (docs/accuracy.md). The fastest mode w is the larger of the
/// normal w0 and the tangential sqrt(3 k_t / m*) (a disk's contact point moves 3x faster
/// under a tangential force than its centre: 1/m + R^2/I = 3/m), raised by sqrt(3) for a
/// hexagonal packing, whose highest normal mode has w^2 = 6 k / m = 3 w0^2.
PairTimescale pairTimescale(const ContactLaw& law, double effective_mass);

struct StepChoice {
  double dt = 0.0;             ///< the step used [s]
  double contact_time = 0.0;   ///< smallest t_c [s]
  double limit = 0.0;          ///< largest stable dt [s]
  std::string limiting_pair;   ///< "grain-grain", "grain-wall", ...
};

}  // namespace crater
