// An independent reference for one Hertzian contact with a Tsuji dashpot, written for the
// tests and sharing no code with src/: the oscillator is integrated numerically in SI units
// (classical RK4 with a uniform step in t, the contact's end and the deepest overlap located
// inside their steps by bisection), and the closed forms are written here from Johnson,
// Contact Mechanics, ch. 11, with their constant found by quadrature. Its inputs are E*
// [Pa], R* [m], m* [kg], the impact speed v0 [m/s] and the dashpot coefficient c.
//
// The contact: m* x'' = -K x^(3/2) - c x^(1/4) x' from x(0) = 0, x'(0) = v0, x the overlap
// [m], K = (4/3) E* sqrt(R*) [N/m^(3/2)], c [kg/(s m^(1/4))]. Clipped (never attractive):
// the force acts until it reaches zero; the contact time is measured to there.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace crater::reference {

/// One Hertz contact, in SI units.
struct HertzContact {
  double restitution = 0.0;   ///< exit speed / v0 [-]
  double contact_time = 0.0;  ///< time the force acts [s]
  double max_overlap = 0.0;   ///< deepest overlap [m]
};

/// K = (4/3) E* sqrt(R*) [N/m^(3/2)].
inline double hertzK(double e_star, double r_star) { return 4.0 / 3.0 * e_star * std::sqrt(r_star); }

/// delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) [m]: m* v^2 / 2 = (2/5) K delta_max^(5/2).
inline double closedFormMaxOverlap(double e_star, double r_star, double m, double v) {
  return std::pow(15.0 * m * v * v / (16.0 * e_star * std::sqrt(r_star)), 0.4);
}

/// 2 integral_0^1 dx / sqrt(1 - x^(5/2)) by Simpson's rule in u, x = 1 - u^2, which removes
/// the end-point singularity: the integrand 2u / sqrt(1 - (1 - u^2)^(5/2)) tends to
/// 2 / sqrt(5/2) at u = 0.
inline double contactTimeConstant() {
  auto f = [](double u) {
    if (u == 0.0) return 2.0 / std::sqrt(2.5);
    return 2.0 * u / std::sqrt(1.0 - std::pow(1.0 - u * u, 2.5));
  };
  const int n = 200000;
  const double h = 1.0 / n;
  double sum = f(0.0) + f(1.0);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(i * h);
  return 2.0 * sum * h / 3.0;
}

/// The undamped contact time t_c = contactTimeConstant() delta_max / v [s].
inline double closedFormContactTime(double e_star, double r_star, double m, double v) {
  return contactTimeConstant() * closedFormMaxOverlap(e_star, r_star, m, v) / v;
}

namespace detail {

struct HertzState {
  double x = 0.0, v = 0.0;
};

struct HertzOscillator {
  double k, m, c;
  double force(const HertzState& s) const {
    if (s.x <= 0.0) return 0.0;
    return k * std::pow(s.x, 1.5) + c * std::pow(s.x, 0.25) * s.v;
  }
  HertzState rk4(const HertzState& s, double h) const {
    auto rate = [&](const HertzState& a) { return HertzState{a.v, -force(a) / m}; };
    auto add = [](const HertzState& a, const HertzState& d, double f) {
      return HertzState{a.x + f * d.x, a.v + f * d.v};
    };
    const HertzState k1 = rate(s);
    const HertzState k2 = rate(add(s, k1, h / 2));
    const HertzState k3 = rate(add(s, k2, h / 2));
    const HertzState k4 = rate(add(s, k3, h));
    return {s.x + h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x), s.v + h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v)};
  }
};

template <class Stop>
double bisectStep(const HertzOscillator& osc, const HertzState& s, double h, Stop stop) {
  double lo = 0.0, hi = h;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (stop(osc.rk4(s, mid)) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace detail

/// Integrates one clipped contact with `steps` RK4 steps per undamped contact time.
inline HertzContact integrateHertz(double e_star, double r_star, double m, double c, double v0,
                                   long steps = 400000) {
  const detail::HertzOscillator osc{hertzK(e_star, r_star), m, c};
  const double h = closedFormContactTime(e_star, r_star, m, v0) / static_cast<double>(steps);
  auto ended = [&](const detail::HertzState& s) { return c > 0.0 ? osc.force(s) <= 0.0 : s.x <= 0.0; };
  detail::HertzState s{0.0, v0};
  HertzContact out;
  double t = 0.0;
  for (long n = 0; n < 100 * steps; ++n) {
    const detail::HertzState next = osc.rk4(s, h);
    if (s.v > 0.0 && next.v <= 0.0) {
      const double at = detail::bisectStep(osc, s, h, [](const detail::HertzState& q) { return q.v <= 0.0; });
      out.max_overlap = osc.rk4(s, at).x;
    }
    if (n > 0 && ended(next)) {
      const double at = detail::bisectStep(osc, s, h, ended);
      out.contact_time = t + at;
      out.restitution = -osc.rk4(s, at).v / v0;
      return out;
    }
    s = next;
    t += h;
  }
  throw std::runtime_error("reference Hertz oscillator: the contact never ended");
}

/// The dashpot coefficient c = alpha sqrt(m* K) of a dimensionless alpha.
inline double tsujiCoefficient(double alpha, double e_star, double r_star, double m) {
  return alpha * std::sqrt(m * hertzK(e_star, r_star));
}

/// The closed form of the Hertz dashpot most codes use (Tsuji 1992 in the form of
/// Antypov and Elliott 2011, LIGGGHTS's hertz model): gamma = -2 sqrt(5/6) beta
/// sqrt(S_n m*), S_n = 2 E* sqrt(R* delta), beta = ln e / sqrt(ln^2 e + pi^2). With
/// S_n = (3/2) K delta^(1/2) this is alpha = -sqrt(5) beta.
inline double closedFormTsujiAlpha(double restitution) {
  const double l = std::log(restitution);
  const double pi = 3.14159265358979323846;
  return -std::sqrt(5.0) * l / std::sqrt(l * l + pi * pi);
}

/// The alpha that makes the clipped contact rebound with e in (0, 1), by bisection on the
/// reference itself (e falls monotonically with alpha); `steps` as in integrateHertz.
inline double clippedTsujiAlpha(double restitution, long steps = 100000) {
  if (restitution >= 1.0) return 0.0;
  const double e_star = 1.0, r_star = 1.0, m = 1.0, v0 = 1.0;  // e depends on alpha alone
  auto rebound = [&](double alpha) {
    return integrateHertz(e_star, r_star, m, tsujiCoefficient(alpha, e_star, r_star, m), v0, steps).restitution;
  };
  double lo = 0.0, hi = 1.0;
  while (rebound(hi) > restitution) {
    lo = hi;
    hi *= 2.0;
  }
  for (int i = 0; i < 50 && hi - lo > 1e-10 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (rebound(mid) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace crater::reference
