#include "core/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/restitution_model.hpp"

namespace crater {

PairTimescale pairTimescale(const ContactLaw& law, double effective_mass) {
  PairTimescale t;
  t.omega0 = std::sqrt(law.kn / effective_mass);
  t.contact_time = clippedCollision(law.zeta).duration / t.omega0;
  const double damped = 1.0 - law.zeta * law.zeta;
  t.half_period = damped > 0.0 ? std::numbers::pi / (t.omega0 * std::sqrt(damped)) : 0.0;
  const double tangential = std::sqrt(3.0 * law.kt / law.kn);
  const double fastest = std::sqrt(3.0) * t.omega0 * std::max(1.0, tangential);
  t.critical_dt = 2.0 / fastest * (std::sqrt(1.0 + law.zeta * law.zeta) - law.zeta);
  return t;
}

}  // namespace crater
