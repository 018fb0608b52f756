#include "core/restitution_model.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

// CRATER_MUTATION_* blocks: deliberate faults that only scripts/mutations.sh builds.
namespace crater {
namespace {

// After the force clips at overlap x_end, the bodies part at speed e: x falls linearly to
// zero in x_end / e, adding x_end^2 / (2 e) to the integral of x.
ClippedCollision addFreeParting(ClippedCollision c, double x_end) {
  c.overlap_duration = c.duration + x_end / c.restitution;
  c.elastic_impulse += x_end * x_end / (2.0 * c.restitution);
  return c;
}

// Underdamped, 0 < zeta < 1, s = sqrt(1 - zeta^2):
//   x = exp(-zeta t) sin(s t) / s,  x' = exp(-zeta t) (cos(s t) - zeta/s sin(s t)).
// The force x + 2 zeta x' vanishes where tan(s t) = -2 zeta s / (1 - 2 zeta^2), i.e. at the
// phase phi = pi - atan2(2 zeta s, 1 - 2 zeta^2) in (0, pi].
ClippedCollision underdamped(double zeta) {
  const double s = std::sqrt(1.0 - zeta * zeta);
#if defined(CRATER_MUTATION_MODEL_NO_CLIP)  // scripts/mutations.sh: ends at x = 0, unclipped
  const double phi = std::numbers::pi;
#else
  const double phi = std::numbers::pi - std::atan2(2.0 * zeta * s, 1.0 - 2.0 * zeta * zeta);
#endif
  const double t = phi / s;
  const double decay = std::exp(-zeta * t);
  ClippedCollision c;
  c.duration = t;
  c.restitution = -decay * (std::cos(phi) - zeta / s * std::sin(phi));
  // integral_0^t exp(-zeta u) sin(s u) / s du, using zeta^2 + s^2 = 1.
  c.elastic_impulse = (s - decay * (zeta * std::sin(phi) + s * std::cos(phi))) / s;
  c.total_impulse = 1.0 + c.restitution;
  return addFreeParting(c, decay * std::sin(phi) / s);
}

// Overdamped, zeta > 1, roots r1,2 = -zeta +- q, q = sqrt(zeta^2 - 1):
//   x = (exp(r1 t) - exp(r2 t)) / (2q). The force vanishes where
//   exp(2 q t) = (1 + 2 zeta r2) / (1 + 2 zeta r1).
ClippedCollision overdamped(double zeta) {
  const double q = std::sqrt(zeta * zeta - 1.0);
  const double r1 = -zeta + q;
  const double r2 = -zeta - q;
  const double t = std::log((1.0 + 2.0 * zeta * r2) / (1.0 + 2.0 * zeta * r1)) / (2.0 * q);
  const double e1 = std::exp(r1 * t);
  const double e2 = std::exp(r2 * t);
  ClippedCollision c;
  c.duration = t;
  c.restitution = -(r1 * e1 - r2 * e2) / (2.0 * q);
  c.elastic_impulse = ((e1 - 1.0) / r1 - (e2 - 1.0) / r2) / (2.0 * q);
  c.total_impulse = 1.0 + c.restitution;
  return addFreeParting(c, (e1 - e2) / (2.0 * q));
}

}  // namespace

ClippedCollision clippedCollision(double zeta) {
  if (!(zeta >= 0.0) || !std::isfinite(zeta)) {
    throw std::invalid_argument("clippedCollision: zeta must be finite and >= 0");
  }
  if (zeta == 0.0) {
    return {1.0, std::numbers::pi, 2.0, std::numbers::pi, 2.0};
  }
  // Critical damping is the common limit of both branches; step just off it.
  constexpr double kCriticalBand = 1e-6;
  if (std::abs(zeta - 1.0) < kCriticalBand) {
    const ClippedCollision a = underdamped(1.0 - kCriticalBand);
    const ClippedCollision b = overdamped(1.0 + kCriticalBand);
    ClippedCollision c;
    c.restitution = (a.restitution + b.restitution) / 2;
    c.duration = (a.duration + b.duration) / 2;
    c.elastic_impulse = (a.elastic_impulse + b.elastic_impulse) / 2;
    c.overlap_duration = (a.overlap_duration + b.overlap_duration) / 2;
    c.total_impulse = (a.total_impulse + b.total_impulse) / 2;
    return c;
  }
  return zeta < 1.0 ? underdamped(zeta) : overdamped(zeta);
}

double dampingRatioForRestitution(double restitution) {
  if (!(restitution > 0.0 && restitution <= 1.0)) {
    throw std::invalid_argument("restitution must be in (0, 1]");
  }
  if (restitution == 1.0) return 0.0;
#if defined(CRATER_MUTATION_RESTITUTION_2PCT)  // scripts/mutations.sh: aims at 0.98 e
  restitution *= 0.98;
#endif
  // e(zeta) falls monotonically from 1 at zeta = 0 towards 0; bracket, then bisect.
  double lo = 0.0;
  double hi = 1.0;
  while (clippedCollision(hi).restitution > restitution) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e12) throw std::invalid_argument("restitution too small to represent");
  }
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (clippedCollision(mid).restitution > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double unclippedDampingRatio(double restitution) {
  const double l = std::log(restitution);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

}  // namespace crater
