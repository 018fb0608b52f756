// An independent reference for one linear spring-dashpot contact, written for the tests
// and sharing no code with src/core: the oscillator is integrated numerically (classical
// RK4 at 1/4000 of a period, the contact's end located inside its step by bisection), and
// the damping comes from the textbook closed form written here. Its only inputs are the
// stiffness k [N/m], the effective mass m* [kg], the restitution e asked for [-] (or a
// dashpot gamma [kg/s] derived from e here) and the impact speed v0 [m/s].
//
// The contact: m* x'' = -k x - gamma x' from x(0) = 0, x'(0) = v0, x the overlap [m].
// Clipped (the engine's law, never attractive): the force k x + gamma x' is applied until it
// reaches zero; from then on the bodies part freely at the speed they had, and the overlap
// falls linearly to zero. Unclipped (the textbook law): the contact lasts until x = 0.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace crater::reference {

/// One contact, in SI units.
struct OneContact {
  double restitution = 0.0;      ///< exit speed / v0 [-]
  double contact_time = 0.0;     ///< time the force acts [s]
  double overlap_time = 0.0;     ///< time the bodies overlap (>= contact_time) [s]
  double elastic_impulse = 0.0;  ///< integral of k x over the overlap [N s]
  double normal_impulse = 0.0;   ///< integral of the applied force [N s]
};

/// Textbook inverse for the unclipped law: gamma = -2 ln(e) sqrt(m* k / (pi^2 + ln^2 e)).
inline double textbookGamma(double k, double m, double e) {
  const double l = std::log(e);
  return -2.0 * l * std::sqrt(m * k / (std::numbers::pi * std::numbers::pi + l * l));
}

/// Textbook unclipped restitution, e = exp(-pi zeta / sqrt(1 - zeta^2)), zeta < 1.
inline double textbookRestitution(double zeta) {
  return std::exp(-std::numbers::pi * zeta / std::sqrt(1.0 - zeta * zeta));
}

/// Textbook unclipped contact time, t_c = pi / sqrt(k/m* - (gamma / 2 m*)^2) [s].
inline double textbookContactTime(double k, double m, double gamma) {
  const double b = gamma / (2.0 * m);
  return std::numbers::pi / std::sqrt(k / m - b * b);
}

/// zeta = gamma / (2 sqrt(m* k)) [-].
inline double dampingRatio(double k, double m, double gamma) {
  return gamma / (2.0 * std::sqrt(m * k));
}

namespace detail {

// State of the integration: overlap, its rate, and the two impulses so far.
struct State {
  double x = 0.0, v = 0.0, elastic = 0.0, total = 0.0;
};

struct Oscillator {
  double k, m, gamma;
  double force(const State& s) const { return k * s.x + gamma * s.v; }
  State rate(const State& s) const {
    const double f = force(s);
    return {s.v, -f / m, k * s.x, f};
  }
  State rk4(const State& s, double h) const {
    auto add = [](const State& a, const State& d, double c) {
      return State{a.x + c * d.x, a.v + c * d.v, a.elastic + c * d.elastic, a.total + c * d.total};
    };
    const State k1 = rate(s);
    const State k2 = rate(add(s, k1, h / 2));
    const State k3 = rate(add(s, k2, h / 2));
    const State k4 = rate(add(s, k3, h));
    State out = s;
    out.x += h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x);
    out.v += h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v);
    out.elastic += h / 6 * (k1.elastic + 2 * k2.elastic + 2 * k3.elastic + k4.elastic);
    out.total += h / 6 * (k1.total + 2 * k2.total + 2 * k3.total + k4.total);
    return out;
  }
};

}  // namespace detail

/// Integrates one contact. The step is 1/4000 of the undamped period and at most 1/50 of
/// the fast decay time m*/gamma (overdamped contacts), so RK4's error is far below 1e-10.
inline OneContact integrateContact(double k, double m, double gamma, double v0, bool clipped) {
  const detail::Oscillator osc{k, m, gamma};
  const double omega0 = std::sqrt(k / m);
  const double h = std::min(2.0 * std::numbers::pi / omega0 / 4000.0, 0.02 * m / std::max(gamma, 1e-300));
  // Whatever ends the contact: the force at zero (clipped) or the overlap at zero.
  auto ended = [&](const detail::State& s) { return clipped ? osc.force(s) <= 0.0 : s.x <= 0.0; };
  detail::State s{0.0, v0, 0.0, 0.0};
  double t = 0.0;
  const long max_steps = 100000000;
  for (long n = 0; n < max_steps; ++n) {
    const detail::State next = osc.rk4(s, h);
    if (n > 0 && ended(next)) {
      // The end lies inside this step: bisect the length of one RK4 step from s.
      double lo = 0.0, hi = h;
      for (int i = 0; i < 80; ++i) {
        const double mid = 0.5 * (lo + hi);
        (ended(osc.rk4(s, mid)) ? hi : lo) = mid;
      }
      const detail::State end = osc.rk4(s, hi);
      OneContact c;
      c.restitution = -end.v / v0;
      c.contact_time = t + hi;
      c.normal_impulse = end.total;
      c.elastic_impulse = end.elastic;
      c.overlap_time = c.contact_time;
      if (clipped && end.x > 0.0) {
        // Free parting at speed -end.v: x falls linearly to zero in x / |v|, adding
        // k x^2 / (2 |v|) to the elastic impulse.
        c.overlap_time += end.x / -end.v;
        c.elastic_impulse += k * end.x * end.x / (2.0 * -end.v);
      }
      return c;
    }
    s = next;
    t += h;
  }
  throw std::runtime_error("reference oscillator: the contact never ended");
}

/// The dashpot gamma [kg/s] that makes the clipped contact rebound with restitution e in
/// (0, 1): bisection on gamma (e falls monotonically with gamma), bracketed from the
/// textbook gamma, which the clipped law always out-rebounds.
inline double clippedGamma(double k, double m, double e) {
  if (e >= 1.0) return 0.0;
  auto rebound = [&](double gamma) { return integrateContact(k, m, gamma, 1.0, true).restitution; };
  double lo = textbookGamma(k, m, e);
  double hi = 2.0 * lo;
  while (rebound(hi) > e) {
    lo = hi;
    hi *= 2.0;
  }
  for (int i = 0; i < 60 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (rebound(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// The clipped contact that rebounds with e at speed v0: what the engine should do.
inline OneContact clippedContact(double k, double m, double e, double v0) {
  return integrateContact(k, m, clippedGamma(k, m, e), v0, true);
}

}  // namespace crater::reference
