// Contact time and the stability limit of the explicit step, from the pair that is hardest
// to integrate (the lightest pair, or the lightest body on a wall).
#pragma once

#include <string>

#include "core/contact_law.hpp"
#include "core/hertz_model.hpp"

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

/// A pair under the Hertz law (hertz_model.hpp) at the fastest impact the scene expects.
struct HertzPair {
  double effective_mass = 0.0;     ///< m* [kg]
  double effective_radius = 0.0;   ///< R* [m] (R on a flat wall)
  double effective_modulus = 0.0;  ///< E* [Pa]
  double kt_ratio = 0.0;           ///< Mindlin k_t / k_n at the same overlap [-]
  double alpha = 0.0;              ///< the dashpot's alpha (hertzDampingForRestitution) [-]
  double impact_speed = 0.0;       ///< relative approach speed v > 0 [m/s]
};

/// The Hertz contact's time scales at speed v: t_c ~ v^(-1/5) shortens as v grows, so the
/// fastest expected impact sets it. contact_time is the damped, clipped collision's;
/// half_period the undamped closed form 2.86825 (m*^2 / (R* E*^2 v))^(1/5); omega0 the
/// normal mode sqrt(k_n / m*) at the stiffest point, k_n = 2 E* sqrt(R* delta_max) with the
/// undamped delta_max (an upper bound on the damped one). The stability limit is that of a
/// linear pair with these stiffnesses (pairTimescale): the normal mode with the Tsuji
/// dashpot's damping ratio alpha / sqrt(6), and the undamped Mindlin mode
/// sqrt(3 k_t / m*), k_t = kt_ratio k_n, about 0.86 k_n, so the tangential mode is the faster.
PairTimescale hertzPairTimescale(const HertzPair& pair);

struct StepChoice {
  double dt = 0.0;             ///< the step used [s]
  double contact_time = 0.0;   ///< smallest t_c [s]
  double limit = 0.0;          ///< largest stable dt [s]
  std::string limiting_pair;   ///< "grain-grain", "grain-wall", ...
};

}  // namespace crater
