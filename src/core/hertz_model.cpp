#include "core/hertz_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace crater {
namespace {

/// The overlap x and its rate v = dx/dt of the dimensionless collision.
struct Phase {
  double x = 0.0, v = 1.0;
};

/// The collision with the clock s = t^(1/4) (dt = 4 s^3 ds): near contact x = t - (16/45)
/// alpha t^(9/4) - (4/35) t^(7/2) + ..., a smooth function of s, while x^(1/4) is not smooth
/// in t. Plain RK4 in t loses its order there (error ~ alpha h^(5/4)); in s it keeps it.
struct DimensionlessHertz {
  double alpha;

  double force(const Phase& p) const {
    if (p.x <= 0.0) return 0.0;
    return p.x * std::sqrt(p.x) + alpha * std::sqrt(std::sqrt(p.x)) * p.v;
  }
  Phase rate(const Phase& p, double s) const {
    const double dt_ds = 4.0 * s * s * s;
    return {dt_ds * p.v, -dt_ds * force(p)};
  }
  Phase rk4(const Phase& p, double s, double h) const {
    auto add = [](const Phase& a, const Phase& d, double c) { return Phase{a.x + c * d.x, a.v + c * d.v}; };
    const Phase k1 = rate(p, s);
    const Phase k2 = rate(add(p, k1, h / 2), s + h / 2);
    const Phase k3 = rate(add(p, k2, h / 2), s + h / 2);
    const Phase k4 = rate(add(p, k3, h), s + h);
    return {p.x + h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x),
            p.v + h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v)};
  }
  /// Whatever ends the contact: the force at zero (alpha > 0) or the overlap at zero.
  bool ended(const Phase& p) const { return alpha > 0.0 ? force(p) <= 0.0 : p.x <= 0.0; }
  /// The length of an RK4 step from (p, s) in [0, h] at which `stop` first holds, by bisection.
  template <class Stop>
  double locate(const Phase& p, double s, double h, Stop stop) const {
    double lo = 0.0, hi = h;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (stop(rk4(p, s, mid)) ? hi : lo) = mid;
    }
    return hi;
  }
};

// Steps of the clock s: 1/20000 of the undamped contact's s_c = 3.22^(1/4) = 1.34, and short
// enough that the dashpot's decay rate alpha x^(1/4) times the step in t stays below 0.05,
// well inside RK4's stability for the heavily damped contacts of a small e.
constexpr double kStepOfS = 6.7e-5;
constexpr double kDecayPerStep = 0.05;

}  // namespace

double hertzEffectiveModulus(double youngs_i, double poisson_i, double youngs_j, double poisson_j) {
  return 1.0 / ((1.0 - poisson_i * poisson_i) / youngs_i + (1.0 - poisson_j * poisson_j) / youngs_j);
}

double mindlinEffectiveShear(double youngs_i, double poisson_i, double youngs_j, double poisson_j) {
  const double shear_i = youngs_i / (2.0 * (1.0 + poisson_i));
  const double shear_j = youngs_j / (2.0 * (1.0 + poisson_j));
  return 1.0 / ((2.0 - poisson_i) / shear_i + (2.0 - poisson_j) / shear_j);
}

double mindlinStiffnessRatio(double effective_modulus, double effective_shear) {
  return 4.0 * effective_shear / effective_modulus;
}

double hertzCoefficient(double effective_modulus, double effective_radius) {
  return 4.0 / 3.0 * effective_modulus * std::sqrt(effective_radius);
}

double hertzMaxOverlap(double effective_mass, double effective_radius, double effective_modulus,
                       double speed) {
  return std::pow(15.0 * effective_mass * speed * speed /
                      (16.0 * effective_modulus * std::sqrt(effective_radius)),
                  0.4);
}

double hertzContactTimeFactor() {
  // B(2/5, 1/2) = Gamma(2/5) Gamma(1/2) / Gamma(9/10).
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return 0.8 * beta;
}

double hertzContactTime(double effective_mass, double effective_radius, double effective_modulus,
                        double speed) {
  return hertzContactTimeFactor() *
         hertzMaxOverlap(effective_mass, effective_radius, effective_modulus, speed) / speed;
}

double hertzTimeUnit(double effective_mass, double hertz_coefficient, double speed) {
  return std::pow(effective_mass / hertz_coefficient, 0.4) * std::pow(speed, -0.2);
}

HertzCollision clippedHertzCollision(double alpha) {
  if (!(alpha >= 0.0) || !std::isfinite(alpha)) {
    throw std::invalid_argument("clippedHertzCollision: alpha must be finite and >= 0");
  }
  const DimensionlessHertz model{alpha};
  HertzCollision out;
  Phase p;
  double s = 0.0;
  constexpr long kMaxSteps = 50000000;
  for (long n = 0; n < kMaxSteps; ++n) {
    const double decay = 4.0 * s * s * s * alpha * std::sqrt(std::sqrt(std::max(p.x, 0.0)));
    const double h = decay > 0.0 ? std::min(kStepOfS, kDecayPerStep / decay) : kStepOfS;
    const Phase next = model.rk4(p, s, h);
    if (p.v > 0.0 && next.v <= 0.0) {
      const double at = model.locate(p, s, h, [](const Phase& q) { return q.v <= 0.0; });
      out.max_overlap = model.rk4(p, s, at).x;
    }
    if (n > 0 && model.ended(next)) {
      const double at = model.locate(p, s, h, [&](const Phase& q) { return model.ended(q); });
      const Phase end = model.rk4(p, s, at);
      const double s_end = s + at;
      out.duration = s_end * s_end * s_end * s_end;
      out.restitution = -end.v;
      if (out.max_overlap == 0.0) out.max_overlap = p.x;
      return out;
    }
    p = next;
    s += h;
  }
  throw std::runtime_error("clippedHertzCollision: the contact never ended");
}

double hertzDampingForRestitution(double restitution) {
  if (!(restitution > 0.0 && restitution <= 1.0)) {
    throw std::invalid_argument("restitution must be in (0, 1]");
  }
  if (restitution == 1.0) return 0.0;
  // e(alpha) falls monotonically from 1 at alpha = 0 towards 0: bracket it, then close the
  // bracket by regula falsi with the Illinois halving (a few collisions, not the 40 of a
  // bisection: each costs about a millisecond).
  double lo = 0.0, e_lo = 1.0;
  double hi = 1.0, e_hi = clippedHertzCollision(hi).restitution;
  while (e_hi > restitution) {
    lo = hi;
    e_lo = e_hi;
    hi *= 2.0;
    if (hi > 1e6) throw std::invalid_argument("restitution too small for the Hertz dashpot");
    e_hi = clippedHertzCollision(hi).restitution;
  }
  int kept_side = 0;  // which end stayed put at the last step: -1 lo, +1 hi
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = hi - (e_hi - restitution) * (hi - lo) / (e_hi - e_lo);
    const double e_mid = clippedHertzCollision(mid).restitution;
    if (e_mid == restitution) return mid;
    if (e_mid > restitution) {
      lo = mid;
      e_lo = e_mid;
      if (kept_side == 1) e_hi = restitution + 0.5 * (e_hi - restitution);
      kept_side = 1;
    } else {
      hi = mid;
      e_hi = e_mid;
      if (kept_side == -1) e_lo = restitution + 0.5 * (e_lo - restitution);
      kept_side = -1;
    }
  }
  return 0.5 * (lo + hi);
}

double hertzDampingRatio(double alpha) { return alpha / std::sqrt(6.0); }

}  // namespace crater
