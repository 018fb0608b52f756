#include "study/dt_ladder.hpp"

#include <cmath>
#include <limits>

namespace crater {

std::vector<double> defaultDtLadder() { return {0.1, 0.05, 0.02, 0.01, 0.005, 0.0025}; }

std::vector<IntegratorChoice> allIntegrators() {
  return {{Integrator::kVelocityVerlet, IntegratorKind::kVelocityVerlet,
           std::string(nameOf(IntegratorKind::kVelocityVerlet))},
          {Integrator::kSymplecticEuler, IntegratorKind::kSymplecticEuler,
           std::string(nameOf(IntegratorKind::kSymplecticEuler))}};
}

double observedOrder(const std::vector<double>& dt, const std::vector<double>& error, double floor) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t k = 0; k < dt.size() && k < error.size(); ++k) {
    const double e = std::abs(error[k]);
    if (!(e > floor) || !(dt[k] > 0)) continue;
    const double x = std::log(dt[k]), y = std::log(e);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    ++n;
  }
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  const double denom = n * sxx - sx * sx;
  return denom != 0 ? (n * sxy - sx * sy) / denom : std::numeric_limits<double>::quiet_NaN();
}

double pairOrder(double dt1, double e1, double dt2, double e2, double floor) {
  e1 = std::abs(e1);
  e2 = std::abs(e2);
  if (!(e1 > floor) || !(e2 > floor)) return std::numeric_limits<double>::quiet_NaN();
  return std::log(e1 / e2) / std::log(dt1 / dt2);
}

}  // namespace crater
