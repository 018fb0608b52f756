#include "core/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/restitution_model.hpp"

namespace crater {

namespace {

/// The largest stable dt of a pair with normal mode omega0 [rad/s], damping ratio zeta [-]
/// and tangential and normal stiffnesses kt and kn [N/m] (or any two in their ratio), in a
/// hexagonal packing.
double stableStep(double omega0, double zeta, double kt, double kn) {
  // Fastest modes of a hexagonal packing: normal w^2 = 3 w0^2 (time_step.hpp). The dashpots
  // act along the same normals as the springs, so that mode's damping ratio is raised by
  // the same sqrt(3): zeta_mode = sqrt(3) zeta.
  //
  // The dashpot of velocity Verlet sees the predicted v(t) + dt a(t) (world.cpp), which
  // doubles the damping's weight in the amplification matrix: a damped mode is stable for
  // w dt < 2 (sqrt(1 + (2 zeta)^2) - 2 zeta), not the textbook central-difference
  // 2 (sqrt(1 + zeta^2) - zeta) (symplectic Euler's; the tighter bound is kept for both).
  // `crater study stability` (docs/accuracy.md) found a pile unstable at 0.23 t_c for
  // e = 0.5 where the textbook bound with the pair's zeta allowed 0.33 t_c.
  const double packing = std::sqrt(3.0);
  const double w_normal = packing * omega0;
  const double z2 = 2.0 * packing * zeta;
  const double normal_dt = 2.0 / w_normal * (std::sqrt(1.0 + z2 * z2) - z2);
  // The tangential springs have no dashpot: their mode (contact point 3x as mobile) is undamped.
  const double w_tangential = packing * omega0 * std::sqrt(3.0 * kt / kn);
  const double tangential_dt = w_tangential > 0 ? 2.0 / w_tangential : normal_dt;
  return std::min(normal_dt, tangential_dt);
}

}  // namespace

PairTimescale pairTimescale(const ContactLaw& law, double effective_mass) {
  PairTimescale t;
  t.omega0 = std::sqrt(law.kn / effective_mass);
  // The pair's damping ratio: the law's, or under lammps damping that of m* gamma_n,
  // m* gamma_n = 2 zeta sqrt(m* k_n).
  const double zeta = law.lammps ? 0.5 * law.gamma_n * std::sqrt(effective_mass / law.kn) : law.zeta;
  t.contact_time = clippedCollision(zeta).duration / t.omega0;
  const double damped = 1.0 - zeta * zeta;
  t.half_period = damped > 0.0 ? std::numbers::pi / (t.omega0 * std::sqrt(damped)) : 0.0;
  t.critical_dt = stableStep(t.omega0, zeta, law.kt, law.kn);
  return t;
}

PairTimescale hertzPairTimescale(const HertzPair& pair) {
  const double m = pair.effective_mass;
  const double r = pair.effective_radius;
  const double e_star = pair.effective_modulus;
  const double v = pair.impact_speed;
  PairTimescale t;
  const double delta_max = hertzMaxOverlap(m, r, e_star, v);
  t.omega0 = std::sqrt(2.0 * e_star * std::sqrt(r * delta_max) / m);
  const double unit = hertzTimeUnit(m, hertzCoefficient(e_star, r), v);
  t.contact_time = clippedHertzCollision(pair.alpha).duration * unit;
  t.half_period = hertzContactTime(m, r, e_star, v);
  t.critical_dt = stableStep(t.omega0, hertzDampingRatio(pair.alpha), pair.kt_ratio, 1.0);
  return t;
}

}  // namespace crater
